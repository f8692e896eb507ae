// Minification: a GL_GENERATE_MIPMAP texture updated by glTexSubImage2D and drawn with
// GL_LINEAR_MIPMAP_LINEAR, a texture whose levels are given one by one with glTexImage2D (a solid
// colour each) drawn with GL_NEAREST_MIPMAP_NEAREST at levels of detail 0, 1 and 2, and a
// GL_NEAREST minification filter under a GL_LINEAR magnification filter. Pixel coordinates
// (glOrthof). Three rows, each drawn twice: in the left half (x < 64) as said, and 64 pixels to the
// right with the state gazelight implements instead — level 0 with GL_LINEAR, level 0 with
// GL_NEAREST, and GL_LINEAR minification — so that the test can tell the two apart in Mesa's image and hold
// gazelight's to what it does (conformance_test.cpp, Gles1Conformance.MipmapsKnownGazelightBugs).
// The rows, from the top: image rows 0-32, 33-66 and 67-95.
#include "conformance_program.hpp"

#include <vector>

namespace {

constexpr GLfloat kRight = 64.0f;  // the right half's offset

void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat u1, GLfloat v1) {
  const GLfloat positions[] = {x0, y0, x1, y0, x0, y1, x1, y1};
  const GLfloat coordinates[] = {0.0f, 0.0f, u1, 0.0f, 0.0f, v1, u1, v1};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glTexCoordPointer(2, GL_FLOAT, 0, coordinates);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

/// The top row: the 32 × 32 texture on 13 × 13 pixels (a level of detail near 1.3), four times in a
/// 2 × 2 block, from x = 8.25 + `dx`.
void mipmapped_block(GLfloat dx) {
  for (int i = 0; i < 4; ++i) {
    const GLfloat x = dx + 8.25f + 15.0f * static_cast<GLfloat>(i % 2);
    const GLfloat y = 64.25f + 15.0f * static_cast<GLfloat>(i / 2);
    quad(x, y, x + 13.0f, y + 13.0f, 1.0f, 1.0f);
  }
}

/// The middle row: the texture of solid levels on 32, 16 and 8 pixels (levels of detail 0, 1, 2).
void level_quads(GLfloat dx) {
  quad(dx + 2.25f, 30.25f, dx + 34.25f, 62.25f, 1.0f, 1.0f);
  quad(dx + 36.25f, 30.25f, dx + 52.25f, 46.25f, 1.0f, 1.0f);
  quad(dx + 54.25f, 30.25f, dx + 62.25f, 38.25f, 1.0f, 1.0f);
}

/// The bottom row: 1.5 texels a pixel from a quad on pixel edges, so that every pixel centre samples
/// a quarter texel from a texel edge.
void checker_quad(GLfloat dx) {
  quad(dx + 8.0f, 2.0f, dx + 32.0f, 26.0f, 2.25f, 2.25f);
}

void draw() {
  glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  conformance::pixel_projection();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  GLuint textures[3] = {};
  glGenTextures(3, textures);
  conformance::check_error("glOrthof, the arrays and glGenTextures");

  // Top: a 32 × 32 RGB gradient with GL_GENERATE_MIPMAP, then a brighter 16 × 16 block in its top
  // right quarter, which the smaller levels follow.
  std::vector<GLubyte> gradient;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      gradient.insert(gradient.end(), {static_cast<GLubyte>(30 + 7 * x), static_cast<GLubyte>(40 + 6 * y),
                                       static_cast<GLubyte>(220 - 3 * (x + y))});
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, gradient.data());
  std::vector<GLubyte> block(16 * 16 * 3);
  for (size_t i = 0; i < block.size(); i += 3) {
    block[i] = 250;
    block[i + 1] = 230;
    block[i + 2] = static_cast<GLubyte>(60 + i % 48);
  }
  glTexSubImage2D(GL_TEXTURE_2D, 0, 16, 16, 16, 16, GL_RGB, GL_UNSIGNED_BYTE, block.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  mipmapped_block(0.0f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  mipmapped_block(kRight);
  conformance::check_error("GL_GENERATE_MIPMAP, glTexSubImage2D and GL_LINEAR_MIPMAP_LINEAR");

  // Middle: 32 × 32 down to 1 × 1, each level given by glTexImage2D in its own colour.
  const GLubyte level_colours[6][4] = {{230, 60, 50, 255},  {60, 210, 80, 255},  {70, 90, 235, 255},
                                       {240, 220, 60, 255}, {220, 70, 210, 255}, {60, 220, 220, 255}};
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  for (int level = 0, size = 32; level < 6; ++level, size /= 2) {
    const std::vector<GLubyte> texels = [&] {
      std::vector<GLubyte> t;
      for (int i = 0; i < size * size; ++i) t.insert(t.end(), level_colours[level], level_colours[level] + 4);
      return t;
    }();
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glColor4f(0.9f, 0.85f, 0.8f, 1.0f);
  level_quads(0.0f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  level_quads(kRight);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  conformance::check_error("levels by glTexImage2D and GL_NEAREST_MIPMAP_NEAREST");

  // Bottom: a 16 × 16 checker of single texels, GL_NEAREST minified, GL_LINEAR magnified.
  std::vector<GLubyte> checker;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const bool odd = ((x + y) & 1) != 0;
      checker.insert(checker.end(),
                     {static_cast<GLubyte>(odd ? 200 : 70), static_cast<GLubyte>(odd ? 170 : 90),
                      static_cast<GLubyte>(odd ? 60 : 190)});
    }
  }
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  checker_quad(0.0f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  checker_quad(kRight);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  conformance::check_error("GL_NEAREST minification with GL_LINEAR magnification");

  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(3, textures);
  conformance::check_error("glDeleteTextures");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
