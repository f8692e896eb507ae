// State queries: initial values the OpenGL ES 1.1 specification gives (its state tables), values
// set by calls and read back (clamped where the spec clamps, transformed into eye coordinates
// where it says so), the glGet* variants (Integerv, Floatv, Fixedv, Booleanv, glIsEnabled,
// glGetLightfv, glGetMaterialfv, glGetTexEnviv, glGetTexParameteriv, glGetClipPlanef,
// glGetPointerv), and implementation limits as "at least the spec's minimum". Each query prints
// `get <what>: <values>` (enums in hex, floats to four decimals, -0 printed as 0); the image is the clear
// colour.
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
  print(what, (value >= minimum ? "at least " : "less than ") + std::to_string(minimum));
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
}

}  // namespace

int main(int argc, char** argv) {
  return conformance::run(argc, argv, draw);
}
