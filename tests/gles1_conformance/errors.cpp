// GL errors that the OpenGL ES 1.1 specification requires for invalid calls, one glGetError() after
// each. Every check is unambiguous in the spec: no two different errors are pending at once (the
// spec lets glGetError return either), and no check depends on an implementation limit except
// through its queried value. The image is the clear colour only.
#include "conformance_program.hpp"

namespace {

// Enums of desktop OpenGL that OpenGL ES 1.1 does not have (GLES/gl.h does not define them).
constexpr GLenum kLineStipple = 0x0B24;   // GL_LINE_STIPPLE
constexpr GLenum kColorMatrix = 0x1800;   // GL_COLOR (the ARB_imaging colour matrix)
constexpr GLenum kQuads = 0x0007;         // GL_QUADS
constexpr GLenum kLocalViewer = 0x0B51;   // GL_LIGHT_MODEL_LOCAL_VIEWER
constexpr GLenum kColorIndexes = 0x1603;  // GL_COLOR_INDEXES (a material parameter)
constexpr GLenum kFrontLeft = 0x0400;     // GL_FRONT_LEFT
constexpr GLenum kTexture1d = 0x0DE0;     // GL_TEXTURE_1D
constexpr GLenum kStereo = 0x0C33;        // GL_STEREO (a glGet name)
constexpr GLenum kUnsignedInt = 0x1405;   // GL_UNSIGNED_INT (an index type of GL_OES_element_index_uint)

void draw() {
  glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  conformance::check_error("glClear");

  // GL_INVALID_ENUM (0x0500): an enum outside the accepted set.
  glEnable(kLineStipple);
  conformance::check_error("glEnable GL_LINE_STIPPLE");
  glDisable(kTexture1d);
  conformance::check_error("glDisable GL_TEXTURE_1D");
  glEnableClientState(GL_LIGHTING);
  conformance::check_error("glEnableClientState GL_LIGHTING");
  glMatrixMode(kColorMatrix);
  conformance::check_error("glMatrixMode GL_COLOR");
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLfloat>(GL_LINEAR));
  conformance::check_error("glTexEnvf GL_TEXTURE_ENV_MODE GL_LINEAR");
  glTexEnvf(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, static_cast<GLfloat>(GL_MODULATE));
  conformance::check_error("glTexEnvf target GL_TEXTURE_2D");
  glTexEnvf(GL_TEXTURE_ENV, GL_FOG_DENSITY, 1.0f);
  conformance::check_error("glTexEnvf pname GL_FOG_DENSITY");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_CLAMP_TO_EDGE);
  conformance::check_error("glTexParameteri GL_TEXTURE_MIN_FILTER GL_CLAMP_TO_EDGE");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  conformance::check_error("glTexParameteri GL_TEXTURE_MAG_FILTER GL_LINEAR_MIPMAP_LINEAR");
  glLightModelf(kLocalViewer, 1.0f);
  conformance::check_error("glLightModelf GL_LIGHT_MODEL_LOCAL_VIEWER");
  GLint max_lights = 0;
  glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
  conformance::check_error("glGetIntegerv GL_MAX_LIGHTS");
  const GLfloat red[] = {1.0f, 0.0f, 0.0f, 1.0f};
  glLightfv(static_cast<GLenum>(GL_LIGHT0 + max_lights), GL_DIFFUSE, red);
  conformance::check_error("glLightfv GL_LIGHT0 + GL_MAX_LIGHTS");
  glLightf(GL_LIGHT0, GL_SHININESS, 1.0f);
  conformance::check_error("glLightf pname GL_SHININESS");
  glMaterialf(GL_FRONT_AND_BACK, kColorIndexes, 1.0f);
  conformance::check_error("glMaterialf GL_COLOR_INDEXES");
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  conformance::check_error("glMaterialfv face GL_FRONT");
  glDrawArrays(kQuads, 0, 0);
  conformance::check_error("glDrawArrays GL_QUADS");
  glDepthFunc(GL_FRONT);
  conformance::check_error("glDepthFunc GL_FRONT");
  glCullFace(GL_LESS);
  conformance::check_error("glCullFace GL_LESS");
  glFrontFace(GL_FRONT);
  conformance::check_error("glFrontFace GL_FRONT");
  glBlendFunc(GL_SRC_ALPHA, GL_LESS);
  conformance::check_error("glBlendFunc dfactor GL_LESS");
  glAlphaFunc(GL_ONE, 0.5f);
  conformance::check_error("glAlphaFunc GL_ONE");
  glShadeModel(GL_FLAT + 2);
  conformance::check_error("glShadeModel GL_FLAT + 2");
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FRONT);
  conformance::check_error("glHint mode GL_FRONT");
  glHint(kFrontLeft, GL_NICEST);
  conformance::check_error("glHint target GL_FRONT_LEFT");
  glFogf(GL_FOG_MODE, static_cast<GLfloat>(GL_NEAREST));
  conformance::check_error("glFogf GL_FOG_MODE GL_NEAREST");
  GLint value = 0;
  glGetIntegerv(kStereo, &value);
  conformance::check_error("glGetIntegerv GL_STEREO");
  const GLfloat vertices[] = {0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f};
  glVertexPointer(2, GL_UNSIGNED_BYTE, 0, vertices);
  conformance::check_error("glVertexPointer type GL_UNSIGNED_BYTE");
  glNormalPointer(GL_UNSIGNED_BYTE, 0, vertices);
  conformance::check_error("glNormalPointer type GL_UNSIGNED_BYTE");
  glColorPointer(4, GL_SHORT, 0, vertices);
  conformance::check_error("glColorPointer type GL_SHORT");
  glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, vertices);
  conformance::check_error("glTexCoordPointer type GL_UNSIGNED_BYTE");

  // Core OpenGL ES 1.1 has GL_UNSIGNED_BYTE and GL_UNSIGNED_SHORT indices only; GL_UNSIGNED_INT is
  // GL_OES_element_index_uint (which Mesa lists). The test expects 0x0500 without the extension and
  // 0x0000 with it, so the line names the extension it depends on.
  glVertexPointer(2, GL_FLOAT, 0, vertices);
  glEnableClientState(GL_VERTEX_ARRAY);
  conformance::check_error("glVertexPointer and glEnableClientState GL_VERTEX_ARRAY");
  conformance::report_extension("GL_OES_element_index_uint");
  const GLuint uint_indices[] = {0, 1, 2};
  glDrawElements(GL_TRIANGLES, 3, kUnsignedInt, uint_indices);
  conformance::check_error("glDrawElements GL_UNSIGNED_INT (valid with GL_OES_element_index_uint)");
  const GLushort short_indices[] = {0, 1, 2};
  glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, short_indices);
  conformance::check_error("glDrawElements type GL_FLOAT");

  // GL_INVALID_VALUE (0x0501): a numeric argument out of range.
  glDrawArrays(GL_TRIANGLES, 0, -1);
  conformance::check_error("glDrawArrays count -1");
  glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_SHORT, short_indices);
  conformance::check_error("glDrawElements count -3");
  glVertexPointer(1, GL_FLOAT, 0, vertices);
  conformance::check_error("glVertexPointer size 1");
  glVertexPointer(2, GL_FLOAT, -4, vertices);
  conformance::check_error("glVertexPointer stride -4");
  glColorPointer(3, GL_FLOAT, 0, vertices);
  conformance::check_error("glColorPointer size 3");
  glTexCoordPointer(1, GL_FLOAT, 0, vertices);
  conformance::check_error("glTexCoordPointer size 1");
  GLubyte texels[4 * 4 * 4] = {};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  conformance::check_error("glTexImage2D width -1");
  glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  conformance::check_error("glTexImage2D level -1");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  conformance::check_error("glTexImage2D border 1");
  glViewport(0, 0, -1, 10);
  conformance::check_error("glViewport width -1");
  glScissor(0, 0, 10, -1);
  conformance::check_error("glScissor height -1");
  glPointSize(-1.0f);
  conformance::check_error("glPointSize -1");
  glLineWidth(0.0f);
  conformance::check_error("glLineWidth 0");
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 120.0f);
  conformance::check_error("glLightf GL_SPOT_CUTOFF 120");
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0f);
  conformance::check_error("glLightf GL_SPOT_EXPONENT 129");
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1.0f);
  conformance::check_error("glLightf GL_CONSTANT_ATTENUATION -1");
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 200.0f);
  conformance::check_error("glMaterialf GL_SHININESS 200");
  glFogf(GL_FOG_DENSITY, -1.0f);
  conformance::check_error("glFogf GL_FOG_DENSITY -1");
  glFrustumf(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f, 10.0f);
  conformance::check_error("glFrustumf near 0");
  glFrustumf(-1.0f, -1.0f, -1.0f, 1.0f, 1.0f, 10.0f);
  conformance::check_error("glFrustumf left == right");
  glOrthof(-1.0f, 1.0f, 2.0f, 2.0f, -1.0f, 1.0f);
  conformance::check_error("glOrthof bottom == top");
  glGenTextures(-1, nullptr);
  conformance::check_error("glGenTextures n -1");
  glDeleteTextures(-1, nullptr);
  conformance::check_error("glDeleteTextures n -1");
  glClear(0x00000001);  // not a buffer bit
  conformance::check_error("glClear bit 0x1");

  // GL_INVALID_OPERATION (0x0502): ES requires the internal format to equal the format.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  conformance::check_error("glTexImage2D internalformat GL_RGB format GL_RGBA");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  conformance::check_error("glTexImage2D 4x4 GL_RGBA");
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  conformance::check_error("glTexSubImage2D past the edge");  // GL_INVALID_VALUE

  // Matrix stacks: GL_STACK_UNDERFLOW (0x0504) popping the last matrix, GL_STACK_OVERFLOW (0x0503)
  // pushing past the queried depth.
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  conformance::check_error("glPopMatrix on the modelview stack of depth 1");
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  conformance::check_error("glPopMatrix on the projection stack of depth 1");
  GLint max_depth = 0;
  glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &max_depth);
  conformance::check_error("glGetIntegerv GL_MAX_PROJECTION_STACK_DEPTH");
  for (GLint i = 1; i < max_depth; ++i) glPushMatrix();
  conformance::check_error("glPushMatrix up to GL_MAX_PROJECTION_STACK_DEPTH");
  glPushMatrix();
  conformance::check_error("glPushMatrix past GL_MAX_PROJECTION_STACK_DEPTH");
  GLint depth = 0;
  glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &depth);
  std::printf("projection stack full: %s\n", depth == max_depth ? "yes" : "no");
  for (GLint i = 1; i < max_depth; ++i) glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  conformance::check_error("glPopMatrix back to depth 1");

  // One flag per error code: two GL_INVALID_ENUM calls leave one error, cleared by one glGetError.
  glEnable(kLineStipple);
  glEnable(kLineStipple);
  conformance::check_error("glEnable GL_LINE_STIPPLE twice");
  conformance::check_error("nothing after the first glGetError");

  // An invalid call changes no state: the clear colour set before is still the one cleared with.
  glClearColor(2.0f, -1.0f, 0.5f, 1.0f);  // clamped, valid
  glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | 0x00000001);
  conformance::check_error("glClear with an extra bit 0x1");
  glEnable(GL_SCISSOR_TEST);
  glScissor(8, 8, -5, 5);  // rejected: the scissor box stays the whole surface
  conformance::check_error("glScissor width -5");
  glClearColor(0.6f, 0.5f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  conformance::check_error("glClear in the unchanged scissor box");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
