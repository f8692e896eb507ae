// Points and lines in pixel coordinates (glOrthof): GL_POINTS of sizes 1 to 4 with glPointSize,
// GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP of width 1 with colours interpolated along them, and
// lines of width 3. Where implementations may legitimately differ, the geometry stays clear:
// odd-sized points centred on pixel centres and even-sized ones on pixel corners (their squares'
// edges then lie on pixel edges), and lines along pixel rows and columns only, where the spec's
// diamond-exit rule, its column rule for wide lines and a rectangle agree.
#include "conformance_program.hpp"

#include <vector>

namespace {

void draw() {
  glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  conformance::pixel_projection();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  // Points: a row for each size, eight points a row, colours along the row.
  std::vector<GLfloat> positions;
  std::vector<GLubyte> colours;
  for (int size = 1; size <= 4; ++size) {
    positions.clear();
    colours.clear();
    const GLfloat offset = size % 2 == 1 ? 0.5f : 0.0f;  // pixel centre or pixel corner
    for (int i = 0; i < 8; ++i) {
      positions.push_back(static_cast<GLfloat>(6 + 8 * i) + offset);
      positions.push_back(static_cast<GLfloat>(90 - 7 * size) + offset);
      colours.insert(colours.end(), {static_cast<GLubyte>(255 - 25 * i), static_cast<GLubyte>(60 + 24 * i),
                                     static_cast<GLubyte>(50 * size), 255});
    }
    glPointSize(static_cast<GLfloat>(size));
    glVertexPointer(2, GL_FLOAT, 0, positions.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours.data());
    glDrawArrays(GL_POINTS, 0, 8);
  }
  glPointSize(1.0f);
  conformance::check_error("GL_POINTS of sizes 1 to 4");

  // GL_POINTS from GL_SHORT positions, one colour.
  glDisableClientState(GL_COLOR_ARRAY);
  glColor4f(0.9f, 0.9f, 0.3f, 1.0f);
  const GLshort short_points[] = {72, 88, 76, 84, 80, 80, 84, 76, 88, 72};
  glPushMatrix();
  glTranslatef(0.5f, 0.5f, 0.0f);  // onto pixel centres
  glVertexPointer(2, GL_SHORT, 0, short_points);
  glDrawArrays(GL_POINTS, 0, 5);
  glPopMatrix();
  glEnableClientState(GL_COLOR_ARRAY);
  conformance::check_error("GL_POINTS from GL_SHORT positions");

  // Lines run along pixel rows and columns (y or x at a pixel centre) and end a fifth of a pixel
  // past a pixel edge: there the diamond-exit rule and a half-open rectangle cover the same pixels.
  // (Thin lines at other slopes are left out: Mesa's own rasterizers differ on them, llvmpipe and
  // softpipe by more than 2/255 on 1.6 % of this image's pixels when it had a fan of them.)
  // GL_LINES: horizontal and vertical segments, colours interpolated along each.
  const GLfloat segments[] = {4.2f,  40.5f, 50.2f, 40.5f, 4.2f,  34.5f, 40.2f, 34.5f, 10.2f, 28.5f,
                              50.2f, 28.5f, 8.5f,  4.2f,  8.5f,  24.2f, 16.5f, 24.2f, 16.5f, 6.2f,
                              24.5f, 8.2f,  24.5f, 22.2f, 50.5f, 4.2f,  50.5f, 24.2f};
  const GLubyte segment_colours[] = {255, 60,  60,  255, 60,  60,  255, 255, 60,  255, 60,  255, 255, 255,
                                     60,  255, 255, 255, 255, 255, 60,  60,  255, 255, 255, 200, 60,  255,
                                     60,  200, 255, 255, 200, 60,  255, 255, 60,  255, 200, 255, 255, 255,
                                     255, 255, 40,  40,  40,  255, 255, 120, 200, 255, 120, 255, 200, 255};
  glVertexPointer(2, GL_FLOAT, 0, segments);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, segment_colours);
  glDrawArrays(GL_LINES, 0, 14);
  conformance::check_error("GL_LINES");

  // GL_LINE_STRIP: a staircase whose corners are pixel centres; GL_LINE_LOOP: a rectangle, drawn
  // with glDrawElements.
  const GLfloat stairs[] = {60.2f, 6.5f,  70.5f, 6.5f,  70.5f, 16.5f,  80.5f, 16.5f,  80.5f,
                            26.5f, 90.5f, 26.5f, 90.5f, 36.5f, 104.5f, 36.5f, 104.5f, 44.2f};
  const GLubyte stairs_colours[] = {255, 80,  80,  255, 255, 160, 80,  255, 255, 255, 80,  255,
                                    160, 255, 80,  255, 80,  255, 80,  255, 80,  255, 160, 255,
                                    80,  255, 255, 255, 80,  160, 255, 255, 80,  80,  255, 255};
  glVertexPointer(2, GL_FLOAT, 0, stairs);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, stairs_colours);
  glDrawArrays(GL_LINE_STRIP, 0, 9);
  conformance::check_error("GL_LINE_STRIP");
  const GLfloat rectangle[] = {84.5f, 52.5f, 122.5f, 52.5f, 122.5f, 88.5f, 84.5f, 88.5f};
  const GLubyte rectangle_colours[] = {255, 200, 60,  255, 60, 200, 255, 255,
                                       200, 60,  255, 255, 60, 255, 120, 255};
  const GLushort loop[] = {0, 1, 2, 3};
  glVertexPointer(2, GL_FLOAT, 0, rectangle);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, rectangle_colours);
  glDrawElements(GL_LINE_LOOP, 4, GL_UNSIGNED_SHORT, loop);
  conformance::check_error("GL_LINE_LOOP with glDrawElements");

  // Width 3: two horizontal and two vertical segments.
  glDisableClientState(GL_COLOR_ARRAY);
  glLineWidth(3.0f);
  glColor4f(0.3f, 0.8f, 1.0f, 1.0f);
  const GLfloat wide[] = {58.2f,  50.5f, 80.2f,  50.5f, 58.2f,  58.5f, 80.2f,  58.5f,
                          112.5f, 6.2f,  112.5f, 40.2f, 120.5f, 6.2f,  120.5f, 40.2f};
  glVertexPointer(2, GL_FLOAT, 0, wide);
  glDrawArrays(GL_LINES, 0, 8);
  glLineWidth(1.0f);
  conformance::check_error("glLineWidth 3 GL_LINES");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
