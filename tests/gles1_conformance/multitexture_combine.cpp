// Two texture units and the GL_COMBINE texture environment (both core in OpenGL ES 1.1):
// glActiveTexture, glClientActiveTexture and glMultiTexCoord4f, a light map modulating a base
// texture, GL_INTERPOLATE, GL_ADD_SIGNED with GL_RGB_SCALE 2, GL_DOT3_RGB, GL_SUBTRACT with a
// separate GL_COMBINE_ALPHA, the sources GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR and GL_PREVIOUS
// with their operands, and a GL_GENERATE_MIPMAP texture updated by glTexSubImage2D, drawn
// minified with GL_LINEAR_MIPMAP_LINEAR. Six cells in pixel coordinates (glOrthof), corners a
// quarter pixel off the grid; the textures are smooth, so filtering rounds alike.
#include "conformance_program.hpp"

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

void combine(GLenum rgb, GLenum alpha) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(rgb));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(alpha));
}

void source(GLenum which, GLenum source, GLenum operand_name, GLenum operand) {
  glTexEnvi(GL_TEXTURE_ENV, which, static_cast<GLint>(source));
  glTexEnvi(GL_TEXTURE_ENV, operand_name, static_cast<GLint>(operand));
}

void draw() {
  glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // Textures: a smooth RGBA base 16 × 16, a LUMINANCE light map 4 × 4, an RGB normal map 8 × 8
  // (normals tilting across the texture, encoded as 0.5 + n / 2), and a 32 × 32 RGB gradient for
  // the mipmaps.
  GLuint textures[4] = {};
  glGenTextures(4, textures);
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
  std::vector<GLubyte> gradient;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      gradient.insert(gradient.end(), {static_cast<GLubyte>(30 + 7 * x), static_cast<GLubyte>(40 + 6 * y),
                                       static_cast<GLubyte>(220 - 3 * (x + y))});
    }
  }
  glBindTexture(GL_TEXTURE_2D, textures[3]);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, gradient.data());
  // A brighter 16 × 16 block in the top right quarter: the smaller levels follow it.
  std::vector<GLubyte> block(16 * 16 * 3);
  for (size_t i = 0; i < block.size(); i += 3) {
    block[i] = 250;
    block[i + 1] = 230;
    block[i + 2] = static_cast<GLubyte>(60 + i % 48);
  }
  glTexSubImage2D(GL_TEXTURE_2D, 0, 16, 16, 16, 16, GL_RGB, GL_UNSIGNED_BYTE, block.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  conformance::check_error("the textures, GL_GENERATE_MIPMAP and glTexSubImage2D");

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(0.0f, static_cast<GLfloat>(conformance::kWidth), 0.0f, static_cast<GLfloat>(conformance::kHeight),
           -1.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);  // client unit 0
  glColor4f(1.0f, 0.9f, 0.8f, 1.0f);

  // Top left: base × primary colour on unit 0, × the light map on unit 1. Unit 1's coordinates
  // come from its own array (glClientActiveTexture), a quarter of the way into the light map.
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const GLfloat light_coordinates[] = {0.125f, 0.125f, 0.875f, 0.125f, 0.125f, 0.875f, 0.875f, 0.875f};
  glClientActiveTexture(GL_TEXTURE1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, light_coordinates);
  glClientActiveTexture(GL_TEXTURE0);
  quad(4.25f, 52.25f, 40.25f, 88.25f);
  glClientActiveTexture(GL_TEXTURE1);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  conformance::check_error("two units: base and light map");

  // Top middle: unit 1 keeps the light map with a constant coordinate from glMultiTexCoord4f
  // (the array is off), its inverse added to unit 0's result by GL_ADD_SIGNED with GL_RGB_SCALE 2:
  // 2 (previous + (1 - light) - 0.5).
  glMultiTexCoord4f(GL_TEXTURE1, 0.3f, 0.6f, 0.0f, 1.0f);
  combine(GL_ADD_SIGNED, GL_MODULATE);
  source(GL_SRC0_RGB, GL_PREVIOUS, GL_OPERAND0_RGB, GL_SRC_COLOR);
  source(GL_SRC1_RGB, GL_TEXTURE, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR);
  source(GL_SRC0_ALPHA, GL_PREVIOUS, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
  source(GL_SRC1_ALPHA, GL_TEXTURE, GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
  quad(46.25f, 52.25f, 82.25f, 88.25f);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
  glDisable(GL_TEXTURE_2D);  // unit 1 off from here on
  glActiveTexture(GL_TEXTURE0);
  conformance::check_error("GL_ADD_SIGNED with GL_RGB_SCALE 2 and glMultiTexCoord4f");

  // Top right: GL_INTERPOLATE between the texture and the constant colour by the primary colour's
  // alpha (1 - alpha through GL_ONE_MINUS_SRC_ALPHA); alpha GL_REPLACE by the texture's.
  const GLfloat constant[] = {0.1f, 0.3f, 0.9f, 0.5f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
  combine(GL_INTERPOLATE, GL_REPLACE);
  source(GL_SRC0_RGB, GL_TEXTURE, GL_OPERAND0_RGB, GL_SRC_COLOR);
  source(GL_SRC1_RGB, GL_CONSTANT, GL_OPERAND1_RGB, GL_SRC_COLOR);
  source(GL_SRC2_RGB, GL_PRIMARY_COLOR, GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_ALPHA);
  source(GL_SRC0_ALPHA, GL_TEXTURE, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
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
  combine(GL_DOT3_RGB, GL_REPLACE);
  source(GL_SRC0_RGB, GL_TEXTURE, GL_OPERAND0_RGB, GL_SRC_COLOR);
  source(GL_SRC1_RGB, GL_PRIMARY_COLOR, GL_OPERAND1_RGB, GL_SRC_COLOR);
  source(GL_SRC0_ALPHA, GL_PRIMARY_COLOR, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
  glColor4f(0.65f, 0.7f, 0.933f, 1.0f);
  quad(4.25f, 6.25f, 40.25f, 42.25f);
  conformance::check_error("GL_DOT3_RGB");

  // Bottom middle: GL_SUBTRACT, texture minus constant colour; alpha GL_MODULATE of
  // (1 - texture alpha) and the primary alpha.
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  const GLfloat subtract_constant[] = {0.2f, 0.05f, 0.3f, 1.0f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, subtract_constant);
  combine(GL_SUBTRACT, GL_MODULATE);
  source(GL_SRC0_RGB, GL_TEXTURE, GL_OPERAND0_RGB, GL_SRC_COLOR);
  source(GL_SRC1_RGB, GL_CONSTANT, GL_OPERAND1_RGB, GL_SRC_COLOR);
  source(GL_SRC0_ALPHA, GL_TEXTURE, GL_OPERAND0_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  source(GL_SRC1_ALPHA, GL_PRIMARY_COLOR, GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
  glColor4f(1.0f, 1.0f, 1.0f, 0.8f);
  quad(46.25f, 6.25f, 82.25f, 42.25f);
  conformance::check_error("GL_SUBTRACT and GL_COMBINE_ALPHA GL_MODULATE");

  // Bottom right: the mipmapped gradient, 32 texels on 13 pixels (a level of detail near 1.3),
  // four times in a 2 × 2 block, with GL_REPLACE.
  glBindTexture(GL_TEXTURE_2D, textures[3]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  for (int i = 0; i < 4; ++i) {
    const GLfloat x = 92.25f + 15.0f * static_cast<GLfloat>(i % 2);
    const GLfloat y = 10.25f + 15.0f * static_cast<GLfloat>(i / 2);
    quad(x, y, x + 13.0f, y + 13.0f);
  }
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(4, textures);
  conformance::check_error("GL_LINEAR_MIPMAP_LINEAR");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
