// State queries: initial values the OpenGL ES 1.1 specification gives (its state tables), values
// set by calls and read back (clamped where the spec clamps, transformed into eye coordinates
// where it says so), the glGet* variants (Integerv, Floatv, Fixedv, Booleanv, glIsEnabled,
// glGetLightfv, glGetMaterialfv, glGetTexEnviv, glGetTexParameteriv, glGetClipPlanef,
// glGetPointerv), implementation limits as "at least the spec's minimum" (or the value and the
// minimum when below it), and the state of what gazelight refuses to enable, which can still be set
// and read. Each query prints `get <what>: <values>` (enums in hex, floats to four decimals, -0
// printed as 0); the image is the clear colour.
#include "conformance_program.hpp"

#include <string>

namespace {

std::string number(GLfloat value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", std::fabs(value) < 0.00005f ? 0.0 : static_cast<double>(value));
  return text;
}

std::string hex(GLint value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", static_cast<unsigned>(value));
  return text;
}

void print(const char* what, const std::string& values) {
  std::printf("get %s: %s\n", what, values.c_str());
}

void floats(const char* what, const GLfloat* values, int count) {
  std::string text;
  for (int i = 0; i < count; ++i) text += (i > 0 ? " " : "") + number(values[i]);
  print(what, text);
}

void get_floats(const char* what, GLenum pname, int count) {
  GLfloat values[16] = {};
  glGetFloatv(pname, values);
  floats(what, values, count);
}

void get_ints(const char* what, GLenum pname, int count) {
  GLint values[16] = {};
  glGetIntegerv(pname, values);
  std::string text;
  for (int i = 0; i < count; ++i) text += (i > 0 ? " " : "") + std::to_string(values[i]);
  print(what, text);
}

/// An enum-valued state, in hex as GLES/gl.h defines it.
void get_enum(const char* what, GLenum pname) {
  GLint value = 0;
  glGetIntegerv(pname, &value);
  print(what, hex(value));
}

void get_at_least(const char* what, GLenum pname, GLint minimum) {
  GLint value = 0;
  glGetIntegerv(pname, &value);
  print(what, value >= minimum ? "at least " + std::to_string(minimum)
                               : std::to_string(value) + ", less than " + std::to_string(minimum));
}

void yes_no(const char* what, bool value) {
  print(what, value ? "yes" : "no");
}

void draw() {
  glClearColor(0.25f, 0.3f, 0.35f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  conformance::check_error("glClear");

  // Identification and limits.
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  yes_no("GL_VERSION starts with \"OpenGL ES-CM 1.1\"",
         version != nullptr && std::strncmp(version, "OpenGL ES-CM 1.1", 16) == 0);
  yes_no("GL_VENDOR, GL_RENDERER and GL_EXTENSIONS are strings", glGetString(GL_VENDOR) != nullptr &&
                                                                     glGetString(GL_RENDERER) != nullptr &&
                                                                     glGetString(GL_EXTENSIONS) != nullptr);
  get_at_least("GL_MAX_LIGHTS", GL_MAX_LIGHTS, 8);
  get_at_least("GL_MAX_CLIP_PLANES", GL_MAX_CLIP_PLANES, 1);
  get_at_least("GL_MAX_TEXTURE_UNITS", GL_MAX_TEXTURE_UNITS, 2);
  get_at_least("GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH, 16);
  get_at_least("GL_MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH, 2);
  get_at_least("GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH, 2);
  get_at_least("GL_MAX_TEXTURE_SIZE", GL_MAX_TEXTURE_SIZE, 64);
  get_at_least("GL_DEPTH_BITS", GL_DEPTH_BITS, 16);
  get_ints("GL_RED_BITS", GL_RED_BITS, 1);
  get_ints("GL_GREEN_BITS", GL_GREEN_BITS, 1);
  get_ints("GL_BLUE_BITS", GL_BLUE_BITS, 1);
  get_ints("GL_ALPHA_BITS", GL_ALPHA_BITS, 1);
  GLfloat range[2] = {};
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, range);
  yes_no("GL_ALIASED_POINT_SIZE_RANGE includes 1", range[0] <= 1.0f && range[1] >= 1.0f);
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  yes_no("GL_ALIASED_LINE_WIDTH_RANGE includes 1", range[0] <= 1.0f && range[1] >= 1.0f);
  conformance::check_error("the limits");

  // Initial state (the spec's state tables).
  get_enum("GL_MATRIX_MODE", GL_MATRIX_MODE);
  get_ints("GL_VIEWPORT", GL_VIEWPORT, 4);
  get_ints("GL_SCISSOR_BOX", GL_SCISSOR_BOX, 4);
  get_floats("GL_DEPTH_RANGE", GL_DEPTH_RANGE, 2);
  get_floats("GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16);
  get_enum("GL_DEPTH_FUNC", GL_DEPTH_FUNC);
  get_enum("GL_CULL_FACE_MODE", GL_CULL_FACE_MODE);
  get_enum("GL_FRONT_FACE", GL_FRONT_FACE);
  get_enum("GL_SHADE_MODEL", GL_SHADE_MODEL);
  get_enum("GL_BLEND_SRC", GL_BLEND_SRC);
  get_enum("GL_BLEND_DST", GL_BLEND_DST);
  get_enum("GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC);
  get_enum("GL_FOG_MODE", GL_FOG_MODE);
  get_floats("GL_FOG_DENSITY", GL_FOG_DENSITY, 1);
  get_floats("GL_FOG_END", GL_FOG_END, 1);
  get_floats("GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4);
  get_floats("GL_CURRENT_COLOR", GL_CURRENT_COLOR, 4);
  get_floats("GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
  get_floats("GL_CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, 4);
  get_floats("GL_POINT_SIZE", GL_POINT_SIZE, 1);
  get_floats("GL_LINE_WIDTH", GL_LINE_WIDTH, 1);
  // Point parameters and multisample buffers of a single-sampled pbuffer (spec initial values).
  get_floats("GL_POINT_SIZE_MIN", GL_POINT_SIZE_MIN, 1);
  get_floats("GL_POINT_FADE_THRESHOLD_SIZE", GL_POINT_FADE_THRESHOLD_SIZE, 1);
  get_floats("GL_POINT_DISTANCE_ATTENUATION", GL_POINT_DISTANCE_ATTENUATION, 3);
  get_ints("GL_SAMPLE_BUFFERS", GL_SAMPLE_BUFFERS, 1);
  get_ints("GL_SAMPLES", GL_SAMPLES, 1);
  get_enum("GL_POINT_SIZE_ARRAY_TYPE_OES", GL_POINT_SIZE_ARRAY_TYPE_OES);
  get_enum("GL_ACTIVE_TEXTURE", GL_ACTIVE_TEXTURE);
  get_enum("GL_CLIENT_ACTIVE_TEXTURE", GL_CLIENT_ACTIVE_TEXTURE);
  yes_no("glIsEnabled GL_DITHER", glIsEnabled(GL_DITHER) == GL_TRUE);
  yes_no("glIsEnabled GL_MULTISAMPLE", glIsEnabled(GL_MULTISAMPLE) == GL_TRUE);
  yes_no("glIsEnabled GL_DEPTH_TEST", glIsEnabled(GL_DEPTH_TEST) == GL_TRUE);
  yes_no("glIsEnabled GL_LIGHTING", glIsEnabled(GL_LIGHTING) == GL_TRUE);
  yes_no("glIsEnabled GL_VERTEX_ARRAY", glIsEnabled(GL_VERTEX_ARRAY) == GL_TRUE);
  GLboolean mask[4] = {};
  glGetBooleanv(GL_DEPTH_WRITEMASK, mask);
  yes_no("GL_DEPTH_WRITEMASK", mask[0] == GL_TRUE);
  GLfloat values[4] = {};
  glGetLightfv(GL_LIGHT0, GL_DIFFUSE, values);
  floats("GL_LIGHT0 GL_DIFFUSE", values, 4);
  glGetLightfv(GL_LIGHT1, GL_DIFFUSE, values);
  floats("GL_LIGHT1 GL_DIFFUSE", values, 4);
  glGetLightfv(GL_LIGHT1, GL_POSITION, values);
  floats("GL_LIGHT1 GL_POSITION", values, 4);
  glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, values);
  floats("GL_LIGHT1 GL_SPOT_CUTOFF", values, 1);
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, values);
  floats("GL_FRONT GL_AMBIENT", values, 4);
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, values);
  floats("GL_BACK GL_DIFFUSE", values, 4);
  GLint env_mode = 0;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &env_mode);
  print("GL_TEXTURE_ENV_MODE", hex(env_mode));
  GLint parameter = 0;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &parameter);
  print("GL_TEXTURE_MIN_FILTER", hex(parameter));
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &parameter);
  print("GL_TEXTURE_WRAP_T", hex(parameter));
  conformance::check_error("the initial state");

  // Values set and read back.
  // Not queried: GL_COLOR_CLEAR_VALUE after glClearColor(2, -1, 0.5, 0.25). The ES 1.1 spec clamps
  // the values to [0, 1] when they are given; Mesa 22.3 returns them unclamped (2, -1, 0.5, 0.25).
  glClearColor(0.1f, 0.9f, 0.5f, 0.25f);
  get_floats("GL_COLOR_CLEAR_VALUE after glClearColor(0.1, 0.9, 0.5, 0.25)", GL_COLOR_CLEAR_VALUE, 4);
  glClearColor(0.25f, 0.3f, 0.35f, 1.0f);
  glClearDepthf(0.25f);
  get_floats("GL_DEPTH_CLEAR_VALUE", GL_DEPTH_CLEAR_VALUE, 1);
  glDepthRangef(0.25f, 0.75f);
  get_floats("GL_DEPTH_RANGE after glDepthRangef(0.25, 0.75)", GL_DEPTH_RANGE, 2);
  glDepthRangef(0.0f, 1.0f);
  glColor4f(0.5f, 0.25f, 1.0f, 0.75f);
  GLfixed fixed[4] = {};
  glGetFixedv(GL_CURRENT_COLOR, fixed);
  print("GL_CURRENT_COLOR as fixed point", std::to_string(fixed[0]) + " " + std::to_string(fixed[1]) + " " +
                                               std::to_string(fixed[2]) + " " + std::to_string(fixed[3]));
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  conformance::check_error("glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE)");
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  print("GL_COLOR_WRITEMASK", std::to_string(mask[0]) + " " + std::to_string(mask[1]) + " " +
                                  std::to_string(mask[2]) + " " + std::to_string(mask[3]));
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  get_enum("GL_BLEND_SRC after glBlendFunc", GL_BLEND_SRC);
  get_enum("GL_BLEND_DST after glBlendFunc", GL_BLEND_DST);
  glEnable(GL_DEPTH_TEST);
  yes_no("glIsEnabled GL_DEPTH_TEST after glEnable", glIsEnabled(GL_DEPTH_TEST) == GL_TRUE);
  glDisable(GL_DITHER);
  yes_no("glIsEnabled GL_DITHER after glDisable", glIsEnabled(GL_DITHER) == GL_TRUE);
  glPointSize(3.5f);
  get_floats("GL_POINT_SIZE after glPointSize(3.5)", GL_POINT_SIZE, 1);
  glFogf(GL_FOG_MODE, GL_LINEAR);
  get_enum("GL_FOG_MODE after glFogf", GL_FOG_MODE);
  glActiveTexture(GL_TEXTURE1);
  conformance::check_error("glActiveTexture(GL_TEXTURE1)");
  get_enum("GL_ACTIVE_TEXTURE after glActiveTexture(GL_TEXTURE1)", GL_ACTIVE_TEXTURE);
  glActiveTexture(GL_TEXTURE0);
  conformance::check_error("values set and read back");

  // Matrices: glTranslatef and glScalef compose exactly; the projection from glOrthof.
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glTranslatef(1.0f, 2.0f, 3.0f);
  glScalef(2.0f, 0.5f, 4.0f);
  get_floats("GL_MODELVIEW_MATRIX after glTranslatef(1, 2, 3) and glScalef(2, 0.5, 4)", GL_MODELVIEW_MATRIX,
             16);
  get_ints("GL_MODELVIEW_STACK_DEPTH after glPushMatrix", GL_MODELVIEW_STACK_DEPTH, 1);
  // Light positions and spot directions are stored in eye coordinates, clip planes too (by the
  // inverse of the modelview matrix).
  const GLfloat origin[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightfv(GL_LIGHT1, GL_POSITION, origin);
  glGetLightfv(GL_LIGHT1, GL_POSITION, values);
  floats("GL_LIGHT1 GL_POSITION set at the origin", values, 4);
  const GLfloat down[] = {0.0f, -1.0f, 0.0f};
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, down);
  glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, values);
  floats("GL_LIGHT1 GL_SPOT_DIRECTION set to (0, -1, 0)", values, 3);
  const GLfloat plane[] = {1.0f, 0.0f, 0.0f, -1.0f};  // x >= 1 in object coordinates
  glClipPlanef(GL_CLIP_PLANE0, plane);
  glGetClipPlanef(GL_CLIP_PLANE0, values);
  floats("GL_CLIP_PLANE0 set to (1, 0, 0, -1)", values, 4);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glOrthof(0.0f, 128.0f, 0.0f, 96.0f, -1.0f, 1.0f);
  get_floats("GL_PROJECTION_MATRIX after glOrthof(0, 128, 0, 96, -1, 1)", GL_PROJECTION_MATRIX, 16);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  conformance::check_error("matrices");

  // Arrays and textures.
  GLshort shorts[12] = {};
  glVertexPointer(3, GL_SHORT, 8, shorts);
  get_ints("GL_VERTEX_ARRAY_SIZE", GL_VERTEX_ARRAY_SIZE, 1);
  get_enum("GL_VERTEX_ARRAY_TYPE", GL_VERTEX_ARRAY_TYPE);
  get_ints("GL_VERTEX_ARRAY_STRIDE", GL_VERTEX_ARRAY_STRIDE, 1);
  void* pointer = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &pointer);
  yes_no("GL_VERTEX_ARRAY_POINTER is the pointer given", pointer == static_cast<void*>(shorts));
  GLuint texture = 0;
  glGenTextures(1, &texture);
  yes_no("glIsTexture before glBindTexture", glIsTexture(texture) == GL_TRUE);
  glBindTexture(GL_TEXTURE_2D, texture);
  yes_no("glIsTexture after glBindTexture", glIsTexture(texture) == GL_TRUE);
  GLint bound = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  yes_no("GL_TEXTURE_BINDING_2D is the name bound", bound == static_cast<GLint>(texture));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &parameter);
  print("GL_TEXTURE_WRAP_S after glTexParameteri", hex(parameter));
  glDeleteTextures(1, &texture);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  print("GL_TEXTURE_BINDING_2D after glDeleteTextures", std::to_string(bound));
  conformance::check_error("arrays and textures");

  // What gazelight refuses to enable (docs/gles1.md) is off, and its state can be set and read.
  yes_no("glIsEnabled GL_ALPHA_TEST", glIsEnabled(GL_ALPHA_TEST) == GL_TRUE);
  yes_no("glIsEnabled GL_FOG", glIsEnabled(GL_FOG) == GL_TRUE);
  yes_no("glIsEnabled GL_STENCIL_TEST", glIsEnabled(GL_STENCIL_TEST) == GL_TRUE);
  yes_no("glIsEnabled GL_COLOR_LOGIC_OP", glIsEnabled(GL_COLOR_LOGIC_OP) == GL_TRUE);
  yes_no("glIsEnabled GL_POLYGON_OFFSET_FILL", glIsEnabled(GL_POLYGON_OFFSET_FILL) == GL_TRUE);
  yes_no("glIsEnabled GL_CLIP_PLANE0", glIsEnabled(GL_CLIP_PLANE0) == GL_TRUE);
  yes_no("glIsEnabled GL_POINT_SMOOTH", glIsEnabled(GL_POINT_SMOOTH) == GL_TRUE);
  yes_no("glIsEnabled GL_LINE_SMOOTH", glIsEnabled(GL_LINE_SMOOTH) == GL_TRUE);
  yes_no("glIsEnabled GL_SAMPLE_COVERAGE", glIsEnabled(GL_SAMPLE_COVERAGE) == GL_TRUE);
  yes_no("glIsEnabled GL_SAMPLE_ALPHA_TO_COVERAGE", glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE) == GL_TRUE);
  conformance::check_error("glIsEnabled of the capabilities gazelight refuses");
  glAlphaFunc(GL_GEQUAL, 0.25f);
  get_enum("GL_ALPHA_TEST_FUNC after glAlphaFunc(GL_GEQUAL, 0.25)", GL_ALPHA_TEST_FUNC);
  get_floats("GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF, 1);
  conformance::check_error("the alpha test's state");
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 8.0f);
  const GLfloat fog_colour[] = {0.25f, 0.5f, 0.75f, 1.0f};
  glFogfv(GL_FOG_COLOR, fog_colour);
  get_floats("GL_FOG_START after glFogf(GL_FOG_START, 2)", GL_FOG_START, 1);
  get_floats("GL_FOG_END after glFogf(GL_FOG_END, 8)", GL_FOG_END, 1);
  get_floats("GL_FOG_COLOR after glFogfv(GL_FOG_COLOR, (0.25, 0.5, 0.75, 1))", GL_FOG_COLOR, 4);
  conformance::check_error("fog's state");
  // Not queried: GL_STENCIL_REF, which the spec clamps to the stencil buffer's range (none here).
  glStencilFunc(GL_NOTEQUAL, 0, 0x0F);
  glStencilOp(GL_KEEP, GL_INCR, GL_ZERO);
  glStencilMask(0x33);
  glClearStencil(5);
  conformance::check_error("glStencilFunc, glStencilOp, glStencilMask and glClearStencil");
  get_enum("GL_STENCIL_FUNC after glStencilFunc(GL_NOTEQUAL, 0, 0x0F)", GL_STENCIL_FUNC);
  get_ints("GL_STENCIL_VALUE_MASK", GL_STENCIL_VALUE_MASK, 1);
  get_enum("GL_STENCIL_FAIL after glStencilOp(GL_KEEP, GL_INCR, GL_ZERO)", GL_STENCIL_FAIL);
  get_enum("GL_STENCIL_PASS_DEPTH_FAIL", GL_STENCIL_PASS_DEPTH_FAIL);
  get_enum("GL_STENCIL_PASS_DEPTH_PASS", GL_STENCIL_PASS_DEPTH_PASS);
  get_ints("GL_STENCIL_WRITEMASK after glStencilMask(0x33)", GL_STENCIL_WRITEMASK, 1);
  get_ints("GL_STENCIL_CLEAR_VALUE after glClearStencil(5)", GL_STENCIL_CLEAR_VALUE, 1);
  conformance::check_error("the stencil state");
  glLogicOp(GL_XOR);
  conformance::check_error("glLogicOp(GL_XOR)");
  get_enum("GL_LOGIC_OP_MODE after glLogicOp(GL_XOR)", GL_LOGIC_OP_MODE);
  conformance::check_error("the logic op's state");
  glPolygonOffset(1.5f, -2.0f);
  get_floats("GL_POLYGON_OFFSET_FACTOR after glPolygonOffset(1.5, -2)", GL_POLYGON_OFFSET_FACTOR, 1);
  get_floats("GL_POLYGON_OFFSET_UNITS", GL_POLYGON_OFFSET_UNITS, 1);
  conformance::check_error("the polygon offset's state");
  glSampleCoverage(0.5f, GL_TRUE);
  conformance::check_error("glSampleCoverage(0.5, GL_TRUE)");
  get_floats("GL_SAMPLE_COVERAGE_VALUE after glSampleCoverage(0.5, GL_TRUE)", GL_SAMPLE_COVERAGE_VALUE, 1);
  mask[0] = GL_FALSE;
  glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, mask);
  yes_no("GL_SAMPLE_COVERAGE_INVERT", mask[0] == GL_TRUE);
  conformance::check_error("the sample coverage state");
  const GLfloat env_colour[] = {1.0f, 0.0f, 0.5f, 0.25f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
  GLfloat env_values[4] = {};
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_values);
  floats("GL_TEXTURE_ENV_COLOR after glTexEnvfv(1, 0, 0.5, 0.25)", env_values, 4);
  conformance::check_error("glGetTexEnvfv GL_TEXTURE_ENV_COLOR");
  GLint env_integers[4] = {};
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_integers);
  for (int i = 0; i < 4; ++i) env_values[i] = static_cast<GLfloat>(env_integers[i] / 2147483647.0);
  floats("GL_TEXTURE_ENV_COLOR by glGetTexEnviv, over 2^31 - 1", env_values, 4);
  conformance::check_error("glGetTexEnviv GL_TEXTURE_ENV_COLOR");
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
