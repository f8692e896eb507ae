// Texturing: RGBA, RGB and LUMINANCE 8-bit textures made here, GL_NEAREST and GL_LINEAR
// magnification, the texture environments GL_REPLACE, GL_MODULATE and GL_DECAL, GL_REPEAT and
// GL_CLAMP_TO_EDGE, glTexCoordPointer with interleaved arrays, and the three triangle modes of
// glDrawArrays. Six cells of a 3 × 2 grid in pixel coordinates (glOrthof), the last one under a
// perspective projection. Quad corners sit a quarter pixel off the pixel grid so that no edge and
// no texel boundary of a GL_NEAREST texture passes through a pixel centre.
#include "conformance_program.hpp"

#include <vector>

namespace {

struct Vertex {
  GLfloat x, y, u, v;
};

/// Interleaved position (2 floats) and texture coordinate (2 floats), 16 bytes a vertex.
void point_arrays(const Vertex* vertices) {
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &vertices[0].x);
  glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &vertices[0].u);
}

/// An axis-aligned quad as two GL_TRIANGLES, texture coordinates u0..u1 × v0..v1.
std::vector<Vertex> quad_triangles(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat u0, GLfloat v0,
                                   GLfloat u1, GLfloat v1) {
  return {{x0, y0, u0, v0}, {x1, y0, u1, v0}, {x1, y1, u1, v1},
          {x0, y0, u0, v0}, {x1, y1, u1, v1}, {x0, y1, u0, v1}};
}

/// The same quad as a GL_TRIANGLE_STRIP.
std::vector<Vertex> quad_strip(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat u0, GLfloat v0,
                               GLfloat u1, GLfloat v1) {
  return {{x0, y0, u0, v0}, {x1, y0, u1, v0}, {x0, y1, u0, v1}, {x1, y1, u1, v1}};
}

void set_filter(GLint filter, GLint wrap) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
}

void draw() {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // The textures, made in code. RGBA 8 × 8: a two-colour checker whose alpha falls along x + y.
  GLuint textures[3] = {};
  glGenTextures(3, textures);
  std::vector<GLubyte> rgba;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool odd = ((x + y) & 1) != 0;
      rgba.insert(rgba.end(), {static_cast<GLubyte>(odd ? 230 : 40), static_cast<GLubyte>(odd ? 90 : 200),
                               static_cast<GLubyte>(20 + 28 * x), static_cast<GLubyte>(255 - 14 * (x + y))});
    }
  }
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  conformance::check_error("glTexImage2D GL_RGBA 8x8");

  // RGB 16 × 16: smooth gradients in red and green, a coarse 4-texel checker in blue.
  std::vector<GLubyte> rgb;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      rgb.insert(rgb.end(), {static_cast<GLubyte>(8 + 15 * x), static_cast<GLubyte>(240 - 14 * y),
                             static_cast<GLubyte>((((x / 4) + (y / 4)) & 1) != 0 ? 220 : 60)});
    }
  }
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  conformance::check_error("glTexImage2D GL_RGB 16x16");

  // LUMINANCE 4 × 4 rows of 4 bytes, with GL_UNPACK_ALIGNMENT 1 (the rows would be aligned anyway).
  const GLubyte luminance[16] = {255, 30, 200, 90, 60, 240, 120, 180, 150, 20, 255, 70, 100, 210, 40, 160};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, luminance);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  conformance::check_error("glTexImage2D GL_LUMINANCE 4x4");

  conformance::pixel_projection();
  glEnable(GL_TEXTURE_2D);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  conformance::check_error("glOrthof and the arrays");

  // Top left: RGBA, GL_NEAREST, GL_REPLACE (the texture's alpha is written), GL_TRIANGLES.
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  set_filter(GL_NEAREST, GL_REPEAT);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const std::vector<Vertex> a = quad_triangles(4.25f, 54.25f, 36.25f, 86.25f, 0.0f, 0.0f, 1.0f, 1.0f);
  point_arrays(a.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(a.size()));
  conformance::check_error("RGBA GL_NEAREST GL_REPLACE GL_TRIANGLES");

  // Top middle: RGB, GL_LINEAR, GL_MODULATE with a colour per vertex, GL_TRIANGLE_STRIP.
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  set_filter(GL_LINEAR, GL_REPEAT);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const std::vector<Vertex> b = quad_strip(46.25f, 52.25f, 82.25f, 88.25f, 0.0f, 0.0f, 1.0f, 1.0f);
  const GLubyte b_colours[] = {255, 255, 255, 255, 255, 120, 60, 200, 80, 200, 255, 160, 255, 255, 120, 255};
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, b_colours);
  point_arrays(b.data());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, static_cast<GLsizei>(b.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  conformance::check_error("RGB GL_LINEAR GL_MODULATE GL_TRIANGLE_STRIP");

  // Top right: LUMINANCE, GL_NEAREST, GL_MODULATE with glColor4f, an octagon as a GL_TRIANGLE_FAN.
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  set_filter(GL_NEAREST, GL_REPEAT);
  glColor4f(1.0f, 0.8f, 0.45f, 0.75f);
  std::vector<Vertex> c = {{106.25f, 70.25f, 0.5f, 0.5f}};
  for (int i = 0; i <= 8; ++i) {
    const double angle = std::numbers::pi * (0.125 + 0.25 * (i % 8));
    const auto dx = static_cast<GLfloat>(std::cos(angle));
    const auto dy = static_cast<GLfloat>(std::sin(angle));
    c.push_back({106.25f + 17.0f * dx, 70.25f + 17.0f * dy, 0.5f + 0.5f * dx, 0.5f + 0.5f * dy});
  }
  point_arrays(c.data());
  glDrawArrays(GL_TRIANGLE_FAN, 0, static_cast<GLsizei>(c.size()));
  conformance::check_error("LUMINANCE GL_NEAREST GL_MODULATE GL_TRIANGLE_FAN");

  // Bottom left: RGBA, GL_LINEAR, GL_REPEAT over 2.5 repeats, GL_MODULATE, turned by 20 degrees.
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  set_filter(GL_LINEAR, GL_REPEAT);
  glColor4f(0.9f, 0.9f, 1.0f, 1.0f);
  glPushMatrix();
  glTranslatef(21.0f, 24.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
  const std::vector<Vertex> d = quad_strip(-14.6f, -14.6f, 14.6f, 14.6f, 0.0f, 0.0f, 2.5f, 2.5f);
  point_arrays(d.data());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, static_cast<GLsizei>(d.size()));
  glPopMatrix();
  conformance::check_error("RGBA GL_LINEAR GL_REPEAT GL_MODULATE rotated");

  // Bottom middle: RGBA, GL_LINEAR, GL_CLAMP_TO_EDGE past both ends, GL_DECAL over a colour per
  // vertex: C = Cf (1 - At) + Ct At, A = Af. (GL_BLEND, the environment colour's mode, is in
  // refused_features.)
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  set_filter(GL_LINEAR, GL_CLAMP_TO_EDGE);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  const GLubyte e_colours[] = {240, 140, 30, 255, 240, 140, 30,  255, 40, 90,  230, 160,
                               240, 140, 30, 255, 40,  90,  230, 160, 60, 210, 200, 200};
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, e_colours);
  const std::vector<Vertex> e = quad_triangles(46.25f, 6.25f, 82.25f, 42.25f, -0.25f, -0.25f, 1.25f, 1.25f);
  point_arrays(e.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(e.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  conformance::check_error("RGBA GL_LINEAR GL_CLAMP_TO_EDGE GL_DECAL");

  // Bottom right: RGB, GL_LINEAR, GL_REPLACE on a quad leaning away under a perspective
  // projection in its own viewport, so texture coordinates need perspective correction.
  glViewport(88, 4, 38, 40);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustumf(-0.1f, 0.1f, -0.105f, 0.105f, 0.2f, 10.0f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.1f, -2.2f);
  glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  set_filter(GL_LINEAR, GL_REPEAT);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const std::vector<Vertex> f = quad_strip(-0.85f, -1.2f, 0.85f, 1.2f, 0.0f, 0.0f, 1.0f, 1.0f);
  point_arrays(f.data());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, static_cast<GLsizei>(f.size()));
  conformance::check_error("RGB GL_LINEAR GL_REPLACE in perspective");

  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(3, textures);
  conformance::check_error("glDeleteTextures");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
