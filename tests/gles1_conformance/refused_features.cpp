// OpenGL ES 1.1 that gazelight refuses, each call through conformance::refused() and drawn where it
// shows, beside fragment operations it does that sit next to them. Refused by design
// (docs/gles1.md, "What is implemented"): the GL_BLEND and GL_ADD texture environments; a
// compressed (paletted) texture; and, without a draw, point and line smoothing. Drawn: blend
// functions beyond the three common pairs, a partial glColorMask, GL_XOR, polygon offset, a user
// clip plane, and a quad under the stencil test and multisample coverage, which this surface
// (without stencil or multisample buffers) must ignore. Fog is in fog_alpha_flat, the second
// texture unit and GL_COMBINE in multitexture_combine, points and lines in points_lines. Pixel
// coordinates (glOrthof), corners a quarter pixel off the pixel grid.
//
// Mesa must accept every call; gazelight must refuse each with the error the test lists, and,
// since a refused call changes nothing, draw what Mesa draws without them.
#include "conformance_program.hpp"

#include <vector>

namespace {

/// glOrthof(0, W, 0, H, -1, 1) maps z to window depth (1 - z) / 2: larger z is nearer.
void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z = 0.0f) {
  const GLfloat vertices[] = {x0, y0, z, x1, y0, z, x0, y1, z, x1, y1, z};
  glVertexPointer(3, GL_FLOAT, 0, vertices);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

/// The same quad with texture coordinates -0.25 … 1.25 (past both ends) from the texture
/// coordinate array.
void textured_quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat t0, GLfloat t1) {
  const GLfloat coordinates[] = {t0, t0, t1, t0, t0, t1, t1, t1};
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, coordinates);
  quad(x0, y0, x1, y1);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

void set_filter(GLint filter, GLint wrap) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
}

void draw() {
  glClearColor(0.12f, 0.12f, 0.16f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  conformance::pixel_projection();
  glEnableClientState(GL_VERTEX_ARRAY);
  conformance::check_error("glOrthof and the vertex array");

  // Top left: blend functions beyond the three common pairs, over a two-colour backdrop.
  glColor4f(0.8f, 0.55f, 0.25f, 0.6f);
  quad(4.25f, 50.25f, 58.25f, 71.25f);
  glColor4f(0.25f, 0.5f, 0.75f, 0.3f);
  quad(4.25f, 71.25f, 58.25f, 92.25f);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  conformance::check_error("the backdrop and GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA");
  glColor4f(0.9f, 0.7f, 0.5f, 0.4f);
  glBlendFunc(GL_ZERO, GL_SRC_COLOR);
  quad(6.25f, 54.25f, 17.25f, 88.25f);
  glBlendFunc(GL_DST_COLOR, GL_ZERO);
  quad(19.25f, 54.25f, 30.25f, 88.25f);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  quad(32.25f, 54.25f, 43.25f, 88.25f);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  quad(45.25f, 54.25f, 56.25f, 88.25f);
  glBlendFunc(GL_ONE, GL_ZERO);
  glDisable(GL_BLEND);
  conformance::check_error("the blended quads");

  // Top middle: glColorMask writing green and alpha only, over the clear colour.
  glColor4f(1.0f, 0.75f, 1.0f, 0.3f);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  conformance::check_error("glColorMask GL_FALSE GL_TRUE GL_FALSE GL_TRUE");
  quad(62.25f, 50.25f, 74.25f, 92.25f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  conformance::check_error("the masked quad and glColorMask back to GL_TRUE");

  // Textures: LUMINANCE 4 × 4 and RGB 8 × 8, smooth so that filtering rounds alike.
  GLuint textures[3] = {};
  glGenTextures(3, textures);
  const GLubyte luminance[16] = {255, 30, 200, 90, 60, 240, 120, 180, 150, 20, 255, 70, 100, 210, 40, 160};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, luminance);
  std::vector<GLubyte> rgb;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      rgb.insert(rgb.end(), {static_cast<GLubyte>(20 + 20 * x), static_cast<GLubyte>(150 - 12 * y),
                             static_cast<GLubyte>(40 + 10 * (x + y))});
    }
  }
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glEnable(GL_TEXTURE_2D);
  conformance::check_error("the textures");

  // Top right: the LUMINANCE texture, GL_LINEAR, GL_CLAMP_TO_EDGE past both ends, GL_BLEND with an
  // environment colour: C = Cf (1 - Ct) + Cc Ct.
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  set_filter(GL_LINEAR, GL_CLAMP_TO_EDGE);
  const GLfloat env_colour[] = {0.2f, 0.5f, 1.0f, 1.0f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
  glColor4f(0.95f, 0.55f, 0.1f, 1.0f);
  conformance::check_error("GL_TEXTURE_ENV_COLOR");
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  textured_quad(78.25f, 50.25f, 124.25f, 92.25f, -0.25f, 1.25f);
  conformance::check_error("the GL_BLEND quad");

  // Bottom left: the RGB texture, GL_LINEAR, GL_ADD to a colour: C = Cf + Ct, clamped.
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  set_filter(GL_LINEAR, GL_CLAMP_TO_EDGE);
  glColor4f(0.35f, 0.2f, 0.3f, 1.0f);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  textured_quad(4.25f, 4.25f, 30.25f, 44.25f, 0.0f, 1.0f);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  conformance::check_error("the GL_ADD quad");

  // A 4 × 4 GL_PALETTE4_RGB8_OES texture (core in OpenGL ES 1.1): 16 palette entries, then two
  // 4-bit indices a byte, the first texel in the high nibble. GL_NEAREST, GL_REPLACE. Refused, the
  // texture object keeps no image and the quad is drawn untextured in the current colour.
  GLubyte paletted[16 * 3 + 8] = {};
  for (int i = 0; i < 16; ++i) {
    paletted[3 * i] = static_cast<GLubyte>(40 + 13 * i);
    paletted[3 * i + 1] = static_cast<GLubyte>(230 - 11 * i);
    paletted[3 * i + 2] = static_cast<GLubyte>(i % 2 == 0 ? 200 : 60);
  }
  const GLubyte indices[8] = {0x01, 0x23, 0x45, 0x67, 0x89, 0xAB, 0xCD, 0xEF};
  std::memcpy(paletted + 48, indices, sizeof indices);
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  set_filter(GL_NEAREST, GL_CLAMP_TO_EDGE);
  glColor4f(0.7f, 0.7f, 0.3f, 1.0f);
  conformance::check_error("the paletted texture's object");
  conformance::refused("glCompressedTexImage2D GL_PALETTE4_RGB8_OES", [&paletted] {
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 4, 4, 0, sizeof paletted, paletted);
  });
  textured_quad(34.25f, 8.25f, 58.25f, 32.25f, 0.0f, 1.0f);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(3, textures);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  conformance::check_error("the paletted quad and glDeleteTextures");

  // Bottom middle: GL_XOR of a quad over a backdrop and the clear colour.
  glColor4f(0.2f, 0.75f, 0.45f, 1.0f);
  quad(62.25f, 4.25f, 84.25f, 44.25f);
  glLogicOp(GL_XOR);
  conformance::check_error("the logic op's backdrop and glLogicOp GL_XOR");
  glEnable(GL_COLOR_LOGIC_OP);
  glColor4f(0.9f, 0.4f, 0.85f, 1.0f);
  quad(68.25f, 10.25f, 90.25f, 38.25f);
  glDisable(GL_COLOR_LOGIC_OP);
  conformance::check_error("the GL_XOR quad");

  // Bottom right, lower: polygon offset. A quad at depth 0.5, then a smaller one at the same depth
  // with GL_LESS, which only an offset towards the eye lets through.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor4f(0.3f, 0.35f, 0.85f, 1.0f);
  quad(94.25f, 4.25f, 124.25f, 24.25f);
  glPolygonOffset(0.0f, -8.0f);
  conformance::check_error("the first depth quad and glPolygonOffset");
  glEnable(GL_POLYGON_OFFSET_FILL);
  glColor4f(0.95f, 0.85f, 0.3f, 1.0f);
  quad(100.25f, 8.25f, 118.25f, 20.25f);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_DEPTH_TEST);
  conformance::check_error("the offset quad");

  // Bottom right, upper: clip plane 0 keeps x <= 109.25 (given with the modelview at identity: in
  // eye coordinates, which glOrthof maps to pixels).
  const GLfloat plane[] = {-1.0f, 0.0f, 0.0f, 109.25f};
  glClipPlanef(GL_CLIP_PLANE0, plane);
  conformance::check_error("glClipPlanef");
  glEnable(GL_CLIP_PLANE0);
  glColor4f(0.85f, 0.3f, 0.3f, 1.0f);
  quad(94.25f, 28.25f, 124.25f, 44.25f);
  glDisable(GL_CLIP_PLANE0);
  conformance::check_error("the clipped quad");

  // Without a draw: smoothing applies to points and lines.
  conformance::refused("glEnable GL_POINT_SMOOTH", [] { glEnable(GL_POINT_SMOOTH); });
  glDisable(GL_POINT_SMOOTH);
  conformance::refused("glEnable GL_LINE_SMOOTH", [] { glEnable(GL_LINE_SMOOTH); });
  glDisable(GL_LINE_SMOOTH);
  conformance::check_error("glDisable of each");

  // Accepted, and changing nothing on this surface: it has no stencil buffer (the stencil test
  // passes, GL ES 1.1 section 4.1.5) and no multisample buffer (the coverage operations are
  // skipped, section 4.1.3). A quad drawn with all three enabled must look as without them.
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 1, 0xFF);
  glEnable(GL_SAMPLE_COVERAGE);
  glSampleCoverage(0.0f, GL_FALSE);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  conformance::check_error("glEnable GL_STENCIL_TEST, GL_SAMPLE_COVERAGE, GL_SAMPLE_ALPHA_TO_COVERAGE");
  glColor4f(0.55f, 0.85f, 0.35f, 0.5f);
  quad(38.25f, 36.25f, 56.25f, 46.25f);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SAMPLE_COVERAGE);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  conformance::check_error("the quad under the stencil test and the coverage operations");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
