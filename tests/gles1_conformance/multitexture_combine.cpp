// Two texture units and the GL_COMBINE texture environment (both core in OpenGL ES 1.1):
// glActiveTexture, glClientActiveTexture and glMultiTexCoord4f, a light map modulating a base
// texture, GL_INTERPOLATE, GL_ADD_SIGNED with GL_RGB_SCALE 2, GL_DOT3_RGB, GL_SUBTRACT with a
// separate GL_COMBINE_ALPHA, GL_MODULATE with GL_ONE_MINUS_SRC_COLOR, the sources GL_TEXTURE,
// GL_CONSTANT, GL_PRIMARY_COLOR and GL_PREVIOUS with their operands. Six cells in pixel coordinates
// (glOrthof), corners a quarter pixel off the grid; the textures are smooth, so filtering rounds
// alike.
//
// gazelight has one texture unit and no GL_COMBINE: it refuses selecting unit 1 and every
// GL_COMBINE parameter (GL_INVALID_ENUM, docs/gles1.md). Those calls go through
// conformance::refused(), so that Mesa without them draws what gazelight must: every call meant
// for unit 1 then lands on unit 0, as it does in gazelight.
#include "conformance_program.hpp"

#include <initializer_list>
#include <vector>

namespace {

void linear(GLint wrap) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
}

/// A quad x0..x1 × y0..y1 as a strip, with texture coordinates 0..1 on the client unit in use.
void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1) {
  const GLfloat positions[] = {x0, y0, x1, y0, x0, y1, x1, y1};
  const GLfloat coordinates[] = {0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glTexCoordPointer(2, GL_FLOAT, 0, coordinates);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

/// A GL_COMBINE source (GL_SRCn_RGB or GL_SRCn_ALPHA) and its operand.
struct Source {
  GLenum source;
  GLenum operand;
};

/// A GL_COMBINE environment: the mode, its two functions and up to three RGB and alpha sources with
/// their operands, made through conformance::refused() as one call, `what`.
void combine(const char* what, GLenum rgb, GLenum alpha, std::initializer_list<Source> rgb_sources,
             std::initializer_list<Source> alpha_sources) {
  conformance::refused(what, [&] {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(rgb));
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(alpha));
    GLenum i = 0;
    for (const Source& s : rgb_sources) {
      glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB + i, static_cast<GLint>(s.source));
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, static_cast<GLint>(s.operand));
      ++i;
    }
    i = 0;
    for (const Source& s : alpha_sources) {
      glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_ALPHA + i, static_cast<GLint>(s.source));
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, static_cast<GLint>(s.operand));
      ++i;
    }
  });
}

void draw() {
  glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // Textures: a smooth RGBA base 16 × 16, a LUMINANCE light map 4 × 4 and an RGB normal map 8 × 8
  // (normals tilting across the texture, encoded as 0.5 + n / 2).
  GLuint textures[3] = {};
  glGenTextures(3, textures);
  std::vector<GLubyte> base;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      base.insert(base.end(), {static_cast<GLubyte>(40 + 13 * x), static_cast<GLubyte>(200 - 8 * y),
                               static_cast<GLubyte>(90 + 5 * (x + y)), static_cast<GLubyte>(255 - 9 * x)});
    }
  }
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, base.data());
  linear(GL_CLAMP_TO_EDGE);
  const GLubyte light_map[16] = {60, 120, 180, 120, 120, 200, 255, 180, 90, 170, 220, 150, 40, 90, 130, 90};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, light_map);
  linear(GL_CLAMP_TO_EDGE);
  std::vector<GLubyte> normal_map;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const double nx = (x - 3.5) / 6.0;
      const double ny = (y - 3.5) / 6.0;
      const double nz = std::sqrt(1.0 - nx * nx - ny * ny);
      for (const double n : {nx, ny, nz})
        normal_map.push_back(static_cast<GLubyte>(std::lround(127.5 + 127.0 * n)));
    }
  }
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, normal_map.data());
  linear(GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  conformance::check_error("the textures");

  conformance::pixel_projection();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);  // client unit 0
  glColor4f(1.0f, 0.9f, 0.8f, 1.0f);

  // Top left: base × primary colour on unit 0, × the light map on unit 1. Unit 1's coordinates
  // come from its own array (glClientActiveTexture), a quarter of the way into the light map.
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  conformance::check_error("unit 0: the base texture");
  conformance::refused("glActiveTexture GL_TEXTURE1", [] { glActiveTexture(GL_TEXTURE1); });
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const GLfloat light_coordinates[] = {0.125f, 0.125f, 0.875f, 0.125f, 0.125f, 0.875f, 0.875f, 0.875f};
  conformance::check_error("unit 1: the light map");
  conformance::refused("glClientActiveTexture GL_TEXTURE1 to give its array",
                       [] { glClientActiveTexture(GL_TEXTURE1); });
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, light_coordinates);
  glClientActiveTexture(GL_TEXTURE0);
  quad(4.25f, 52.25f, 40.25f, 88.25f);
  conformance::check_error("unit 1's coordinate array and the quad");
  conformance::refused("glClientActiveTexture GL_TEXTURE1 to disable its array",
                       [] { glClientActiveTexture(GL_TEXTURE1); });
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  conformance::check_error("two units: base and light map");

  // Top middle: unit 1 keeps the light map with a constant coordinate from glMultiTexCoord4f
  // (the array is off), its inverse added to unit 0's result by GL_ADD_SIGNED with GL_RGB_SCALE 2:
  // 2 (previous + (1 - light) - 0.5).
  glMultiTexCoord4f(GL_TEXTURE1, 0.3f, 0.6f, 0.0f, 1.0f);
  conformance::check_error("glMultiTexCoord4f GL_TEXTURE1");
  combine("GL_COMBINE GL_ADD_SIGNED", GL_ADD_SIGNED, GL_MODULATE,
          {{GL_PREVIOUS, GL_SRC_COLOR}, {GL_TEXTURE, GL_ONE_MINUS_SRC_COLOR}},
          {{GL_PREVIOUS, GL_SRC_ALPHA}, {GL_TEXTURE, GL_SRC_ALPHA}});
  conformance::refused("glTexEnvf GL_RGB_SCALE 2", [] { glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f); });
  quad(46.25f, 52.25f, 82.25f, 88.25f);
  conformance::check_error("the GL_ADD_SIGNED quad");
  conformance::refused("glTexEnvf GL_RGB_SCALE 1", [] { glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f); });
  glDisable(GL_TEXTURE_2D);  // unit 1 off from here on
  glActiveTexture(GL_TEXTURE0);
  conformance::check_error("unit 1 off and glActiveTexture GL_TEXTURE0");

  // Top right: GL_INTERPOLATE between the texture and the constant colour by the primary colour's
  // alpha (1 - alpha through GL_ONE_MINUS_SRC_ALPHA); alpha GL_REPLACE by the texture's.
  const GLfloat constant[] = {0.1f, 0.3f, 0.9f, 0.5f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
  combine(
      "GL_COMBINE GL_INTERPOLATE", GL_INTERPOLATE, GL_REPLACE,
      {{GL_TEXTURE, GL_SRC_COLOR}, {GL_CONSTANT, GL_SRC_COLOR}, {GL_PRIMARY_COLOR, GL_ONE_MINUS_SRC_ALPHA}},
      {{GL_TEXTURE, GL_SRC_ALPHA}});
  const GLfloat colours[] = {1.0f, 1.0f, 1.0f, 0.1f, 1.0f, 1.0f, 1.0f, 0.9f,
                             1.0f, 1.0f, 1.0f, 0.3f, 1.0f, 1.0f, 1.0f, 0.7f};
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_FLOAT, 0, colours);
  quad(88.25f, 52.25f, 124.25f, 88.25f);
  glDisableClientState(GL_COLOR_ARRAY);
  conformance::check_error("GL_INTERPOLATE with GL_CONSTANT and GL_PRIMARY_COLOR");

  // Bottom left: GL_DOT3_RGB of the normal map and a light direction in the primary colour
  // (0.5 + l / 2 for l = (0.3, 0.4, 0.866)), scaled to a grey shade.
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  combine("GL_COMBINE GL_DOT3_RGB", GL_DOT3_RGB, GL_REPLACE,
          {{GL_TEXTURE, GL_SRC_COLOR}, {GL_PRIMARY_COLOR, GL_SRC_COLOR}}, {{GL_PRIMARY_COLOR, GL_SRC_ALPHA}});
  glColor4f(0.65f, 0.7f, 0.933f, 1.0f);
  quad(4.25f, 6.25f, 40.25f, 42.25f);
  conformance::check_error("GL_DOT3_RGB");

  // Bottom middle: GL_SUBTRACT, texture minus constant colour; alpha GL_MODULATE of
  // (1 - texture alpha) and the primary alpha.
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  const GLfloat subtract_constant[] = {0.2f, 0.05f, 0.3f, 1.0f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, subtract_constant);
  combine("GL_COMBINE GL_SUBTRACT", GL_SUBTRACT, GL_MODULATE,
          {{GL_TEXTURE, GL_SRC_COLOR}, {GL_CONSTANT, GL_SRC_COLOR}},
          {{GL_TEXTURE, GL_ONE_MINUS_SRC_ALPHA}, {GL_PRIMARY_COLOR, GL_SRC_ALPHA}});
  glColor4f(1.0f, 1.0f, 1.0f, 0.8f);
  quad(46.25f, 6.25f, 82.25f, 42.25f);
  conformance::check_error("GL_SUBTRACT and GL_COMBINE_ALPHA GL_MODULATE");

  // Bottom right: GL_MODULATE of the inverted light map and a colour per vertex.
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  combine("GL_COMBINE GL_MODULATE", GL_MODULATE, GL_MODULATE,
          {{GL_TEXTURE, GL_ONE_MINUS_SRC_COLOR}, {GL_PRIMARY_COLOR, GL_SRC_COLOR}},
          {{GL_TEXTURE, GL_SRC_ALPHA}, {GL_PRIMARY_COLOR, GL_SRC_ALPHA}});
  const GLubyte corner_colours[] = {255, 80,  60,  255, 60,  255, 120, 255,
                                    90,  140, 255, 255, 255, 230, 90,  255};
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, corner_colours);
  quad(88.25f, 6.25f, 124.25f, 42.25f);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(3, textures);
  conformance::check_error("the GL_MODULATE quad");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
