// Conformance: the lighting engine against Mesa's fixed-function GL (OSMesa), through feedback mode
// (GL_3D_COLOR returns each lit, clamped primary colour without rasterising), on thousands of random
// configurations plus hand-made edge cases. Parts feedback cannot show (the secondary colour) and
// Mesa's known bugs (see mesa_known_bug) are checked against the double-precision spec model
// (lighting_spec_test_support.hpp).
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gazelight/lighting/batch.hpp"
#include "gazelight/lighting/gl_state.hpp"
#include "lighting_spec_test_support.hpp"
#include "mesa_context.hpp"

namespace gazelight::lighting {
namespace {

constexpr int kRandomConfigs = 2600;
constexpr float kHalfExtent = 16.0f;  // glOrtho box: eye-space vertices stay inside, nothing is clipped
constexpr int kViewport = 256;

struct TestVertex {
  glm::vec3 position;  // object space
  glm::vec3 normal;    // object space
  glm::vec4 color;
};

struct Config {
  std::string name;
  SurfaceState surface;
  std::vector<Light> lights;  // as given to glLight, under light_modelview
  glm::mat4 light_modelview{1.0f};
  glm::mat4 modelview{1.0f};
  NormalMode normal_mode = NormalMode::kAsIs;
  std::vector<TestVertex> vertices;  // three per triangle
};

// Everything the engine and the references produce for one configuration.
struct Evaluated {
  std::vector<glm::vec4> float_primary, fixed_primary;
  std::vector<glm::vec3> float_secondary, fixed_secondary;
  std::vector<test::ReferenceResult> reference;
  std::vector<uint8_t> back_facing;
  std::vector<glm::vec3> eye_positions;
};

// Configurations where Mesa 22.3 is known to be wrong; they are checked against the spec model only.
// Returns the reason, or null.
const char* mesa_known_bug(const Config& c) {
  // Shininess 0 with an attenuated positional light or a spot light: Mesa's specular term is
  // (n·L)^(n·L) instead of 1 (design notes). Only when the specular term reaches the colour.
  const bool zero = c.surface.material.front.shininess == 0.0f ||
                    (c.surface.model.two_side && c.surface.material.back.shininess == 0.0f);
  if (zero) {
    for (const Light& l : c.lights) {
      const bool attenuated =
          l.constant_attenuation != 1.0f || l.linear_attenuation != 0.0f || l.quadratic_attenuation != 0.0f;
      // A spot cone on a directional light triggers it too.
      if ((l.position.w != 0.0f && attenuated) || l.spot_cutoff != 180.0f) return "shininess 0";
    }
  }
  // glColorMaterial(GL_BACK, anything but GL_EMISSION): Mesa takes only the red channel of the
  // colour for the tracked back material; green and blue come from elsewhere (0 or 1 for GL_DIFFUSE,
  // the front material's for GL_AMBIENT_AND_DIFFUSE), and with GL_AMBIENT the front alpha follows the
  // colour. Found by this test; GL_FRONT, GL_FRONT_AND_BACK and back GL_EMISSION are right.
  const ColorMaterial& cm = c.surface.color_material;
  if (cm.enabled && cm.faces == Faces::kBack && cm.mode != ColorMaterialMode::kEmission) {
    return "back-only colour material";
  }
  return nullptr;
}

Evaluated evaluate(const Config& c) {
  Evaluated e;
  std::vector<Light> eye_lights;
  for (const Light& l : c.lights) eye_lights.push_back(light_to_eye(l, c.light_modelview));
  PreparedLighting prepared;
  const Status status = prepared.prepare(c.surface, eye_lights);
  EXPECT_TRUE(status.ok()) << c.name << ": " << status.error().message;
  const size_t n = c.vertices.size();
  std::vector<float> x(n), y(n), z(n), nx(n), ny(n), nz(n), r(n), g(n), b(n), a(n);
  e.back_facing.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const TestVertex& v = c.vertices[i];
    const glm::vec3 eye = glm::vec3(c.modelview * glm::vec4(v.position, 1.0f));
    e.eye_positions.push_back(eye);
    x[i] = eye.x, y[i] = eye.y, z[i] = eye.z;
    nx[i] = v.normal.x, ny[i] = v.normal.y, nz[i] = v.normal.z;
    r[i] = v.color.r, g[i] = v.color.g, b[i] = v.color.b, a[i] = v.color.a;
  }
  // GL decides facing from the window-space winding: with glOrtho that is the eye-space xy winding.
  for (size_t t = 0; t + 2 < n; t += 3) {
    const glm::vec3 p0 = e.eye_positions[t], p1 = e.eye_positions[t + 1], p2 = e.eye_positions[t + 2];
    const float area = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
    const uint8_t back = area < 0.0f ? 1 : 0;
    e.back_facing[t] = e.back_facing[t + 1] = e.back_facing[t + 2] = back;
  }
  const NormalTransform normals = NormalTransform::from_modelview(c.modelview, c.normal_mode);
  const VertexBatch in{x, y, z, nx, ny, nz, r, g, b, a, e.back_facing};
  for (const Path path : {Path::kFloat, Path::kFixed}) {
    std::vector<float> pr(n), pg(n), pb(n), pa(n), sr(n), sg(n), sb(n);
    EXPECT_TRUE(light_vertices(prepared, path, normals, in, LitBatch{pr, pg, pb, pa, sr, sg, sb}));
    for (size_t i = 0; i < n; ++i) {
      (path == Path::kFloat ? e.float_primary : e.fixed_primary).emplace_back(pr[i], pg[i], pb[i], pa[i]);
      (path == Path::kFloat ? e.float_secondary : e.fixed_secondary).emplace_back(sr[i], sg[i], sb[i]);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 normal = test::reference_eye_normal(c.modelview, c.vertices[i].normal, c.normal_mode);
    const glm::dvec4 color =
        c.surface.color_material.enabled ? glm::dvec4(c.vertices[i].color) : glm::dvec4(1.0);
    e.reference.push_back(test::reference_light(c.surface, eye_lights, glm::dvec3(e.eye_positions[i]), normal,
                                                color, e.back_facing[i] != 0));
  }
  return e;
}

GLenum gl_face(Faces f) {
  return f == Faces::kFront ? GL_FRONT : f == Faces::kBack ? GL_BACK : GL_FRONT_AND_BACK;
}
GLenum gl_mode(ColorMaterialMode m) {
  switch (m) {
    case ColorMaterialMode::kAmbient:
      return GL_AMBIENT;
    case ColorMaterialMode::kDiffuse:
      return GL_DIFFUSE;
    case ColorMaterialMode::kSpecular:
      return GL_SPECULAR;
    case ColorMaterialMode::kEmission:
      return GL_EMISSION;
    case ColorMaterialMode::kAmbientAndDiffuse:
      return GL_AMBIENT_AND_DIFFUSE;
  }
  return GL_AMBIENT_AND_DIFFUSE;
}

// Mesa's lit primary colour for every vertex of `c`, in vertex order.
std::vector<glm::vec4> mesa_colors(const Config& c, const Evaluated& e) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-kHalfExtent, kHalfExtent, -kHalfExtent, kHalfExtent, -kHalfExtent, kHalfExtent);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(glm::value_ptr(c.light_modelview));
  GLint max_lights = 0;
  glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
  for (int i = 0; i < max_lights; ++i) {
    const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
    if (i >= static_cast<int>(c.lights.size())) {
      glDisable(id);
      continue;
    }
    load_gl_light(id, c.lights[static_cast<size_t>(i)]);
  }
  load_gl_light_model(c.surface.model);
  glDisable(GL_COLOR_MATERIAL);
  load_gl_material(GL_FRONT, c.surface.material.front);
  load_gl_material(GL_BACK, c.surface.material.back);
  if (c.surface.color_material.enabled) {
    glColorMaterial(gl_face(c.surface.color_material.faces), gl_mode(c.surface.color_material.mode));
    glEnable(GL_COLOR_MATERIAL);
  }
  glLoadMatrixf(glm::value_ptr(c.modelview));
  glDisable(GL_NORMALIZE);
  glDisable(GL_RESCALE_NORMAL);
  if (c.normal_mode == NormalMode::kNormalize) glEnable(GL_NORMALIZE);
  if (c.normal_mode == NormalMode::kRescale) glEnable(GL_RESCALE_NORMAL);
  glEnable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);

  std::vector<GLfloat> buffer(c.vertices.size() * 16 + 64);
  glFeedbackBuffer(static_cast<GLsizei>(buffer.size()), GL_3D_COLOR, buffer.data());
  glRenderMode(GL_FEEDBACK);
  for (size_t t = 0; t * 3 < c.vertices.size(); ++t) {
    glPassThrough(static_cast<GLfloat>(t));
    glBegin(GL_TRIANGLES);
    for (size_t k = 0; k < 3; ++k) {
      const TestVertex& v = c.vertices[t * 3 + k];
      glColor4fv(glm::value_ptr(v.color));
      glNormal3fv(glm::value_ptr(v.normal));
      glVertex3fv(glm::value_ptr(v.position));
    }
    glEnd();
  }
  const GLint count = glRenderMode(GL_RENDER);
  EXPECT_GT(count, 0) << c.name << ": feedback buffer overflow or empty";

  std::vector<glm::vec4> colors(c.vertices.size(), glm::vec4(-1.0f));
  size_t triangle = SIZE_MAX;
  for (GLint i = 0; i < count;) {
    const auto token = static_cast<GLenum>(buffer[static_cast<size_t>(i++)]);
    if (token == GL_PASS_THROUGH_TOKEN) {
      triangle = static_cast<size_t>(buffer[static_cast<size_t>(i++)]);
    } else if (token == GL_POLYGON_TOKEN) {
      const int n = static_cast<int>(buffer[static_cast<size_t>(i++)]);
      EXPECT_EQ(n, 3) << c.name << ": triangle " << triangle << " was clipped";
      for (int k = 0; k < n; ++k, i += 7) {
        const GLfloat* f = &buffer[static_cast<size_t>(i)];
        // Match by window position: Mesa may start the polygon at another vertex.
        size_t best = SIZE_MAX;
        float best_distance = 1e30f;
        for (size_t j = triangle * 3; j < triangle * 3 + 3 && j < c.vertices.size(); ++j) {
          const glm::vec3 p = e.eye_positions[j];
          const float wx = (p.x / kHalfExtent + 1.0f) * 0.5f * kViewport;
          const float wy = (p.y / kHalfExtent + 1.0f) * 0.5f * kViewport;
          const float d = std::abs(wx - f[0]) + std::abs(wy - f[1]);
          if (d < best_distance) best_distance = d, best = j;
        }
        if (best != SIZE_MAX) colors[best] = glm::vec4(f[3], f[4], f[5], f[6]);
      }
    } else {
      ADD_FAILURE() << c.name << ": unexpected feedback token " << token;
      break;
    }
  }
  return colors;
}

// ---------------------------------------------------------------------------------------------
// Random configurations.

struct Random {
  std::mt19937 engine{20261213u};
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(engine); }
  bool chance(float p) { return uniform(0.0f, 1.0f) < p; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine); }
  glm::vec3 unit() {
    glm::vec3 v;
    do v = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    while (glm::length(v) < 0.1f || glm::length(v) > 1.0f);
    return glm::normalize(v);
  }
  glm::vec4 color(float lo, float hi) {
    return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(0, 1)};
  }
  glm::mat4 rigid(float translation) {
    const glm::mat4 r = glm::rotate(glm::mat4(1.0f), uniform(0.0f, 6.28f), unit());
    return glm::translate(glm::mat4(1.0f),
                          glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) * translation) *
           r;
  }
};

Light random_light(Random& rnd, bool is_light0) {
  Light l = Light::gl_default(is_light0);
  if (!rnd.chance(0.1f)) {  // else keep GL's defaults
    const bool negative = rnd.chance(0.2f);
    l.ambient = negative ? rnd.color(-0.6f, 0.0f) : rnd.color(0.0f, 0.5f);
    l.diffuse = negative ? rnd.color(-1.0f, 0.0f) : rnd.color(0.0f, 1.0f);
    l.specular = negative ? rnd.color(-1.0f, 0.0f) : rnd.color(0.0f, 1.0f);
  }
  const int kind = rnd.integer(0, 2);  // directional, positional, spot
  if (kind == 0) {
    l.position = glm::vec4(rnd.unit() * rnd.uniform(0.2f, 3.0f), 0.0f);
  } else {
    const float w = rnd.chance(0.3f) ? rnd.uniform(0.5f, 2.0f) : 1.0f;
    l.position = glm::vec4(glm::vec3(rnd.uniform(-6, 6), rnd.uniform(-6, 6), rnd.uniform(-6, 6)) * w, w);
    if (rnd.chance(0.6f)) {
      l.constant_attenuation = rnd.uniform(0.3f, 2.0f);
      l.linear_attenuation = rnd.chance(0.7f) ? rnd.uniform(0.0f, 0.5f) : 0.0f;
      l.quadratic_attenuation = rnd.chance(0.6f) ? rnd.uniform(0.0f, 0.1f) : 0.0f;
    }
  }
  // Spot parameters also on directional lights: GL (and Mesa) ignore them there.
  if (kind == 2 || rnd.chance(0.15f)) {
    const int cutoff = rnd.integer(0, 5);
    l.spot_cutoff = cutoff == 0 ? 90.0f : cutoff == 1 ? rnd.uniform(1.0f, 20.0f) : rnd.uniform(20.0f, 90.0f);
    const int exponent = rnd.integer(0, 4);
    l.spot_exponent = exponent == 0   ? 0.0f
                      : exponent == 1 ? 128.0f
                                      : rnd.uniform(0.0f, exponent == 2 ? 4.0f : 128.0f);
    // Aim roughly at the vertex cloud so most vertices are inside the cone.
    const glm::vec3 towards = -glm::vec3(l.position) / (l.position.w != 0.0f ? l.position.w : 1.0f);
    l.spot_direction =
        glm::normalize(towards + rnd.unit() * rnd.uniform(0.0f, 2.0f)) * rnd.uniform(0.5f, 2.0f);
  }
  return l;
}

MaterialFace random_material(Random& rnd) {
  MaterialFace m;
  if (rnd.chance(0.04f)) return m;  // GL's defaults (shininess 0)
  m.ambient = rnd.color(0, 1);
  m.diffuse = rnd.color(0, 1);
  m.specular = rnd.color(0, 1);
  m.emission = rnd.chance(0.3f) ? rnd.color(0, 0.4f) : glm::vec4(0, 0, 0, 1);
  const int s = rnd.integer(0, 5);
  m.shininess = s == 0 && rnd.chance(0.3f) ? 0.0f
                : s <= 1                   ? 128.0f
                : s == 2                   ? rnd.uniform(0.0f, 2.0f)
                                           : rnd.uniform(0.0f, 128.0f);
  return m;
}

Config random_config(Random& rnd, int index) {
  Config c;
  c.name = "random config " + std::to_string(index);
  c.surface.model.ambient = rnd.color(0, 0.4f);
  c.surface.model.local_viewer = rnd.chance(0.5f);
  c.surface.model.two_side = rnd.chance(0.5f);
  c.surface.model.color_control =
      rnd.chance(0.3f) ? ColorControl::kSeparateSpecular : ColorControl::kSingleColor;
  c.surface.material.front = random_material(rnd);
  c.surface.material.back = random_material(rnd);
  if (rnd.chance(0.3f)) {
    c.surface.color_material.enabled = true;
    c.surface.color_material.faces = static_cast<Faces>(rnd.integer(0, 2));
    c.surface.color_material.mode = static_cast<ColorMaterialMode>(rnd.integer(0, 4));
  }
  const int light_count = rnd.integer(1, 8);  // Mesa's GL_MAX_LIGHTS
  for (int i = 0; i < light_count; ++i) c.lights.push_back(random_light(rnd, i == 0));
  if (rnd.chance(0.5f)) c.light_modelview = rnd.rigid(3.0f);  // lights set under a view matrix
  const int transform = rnd.integer(0, 3);
  if (transform == 0) {
    c.normal_mode = rnd.chance(0.5f) ? NormalMode::kAsIs : NormalMode::kNormalize;
  } else if (transform == 1) {
    c.modelview = rnd.rigid(3.0f);
    c.normal_mode = static_cast<NormalMode>(rnd.integer(0, 2));
  } else if (transform == 2) {  // uniform scale: RESCALE_NORMAL is exact
    c.modelview = glm::scale(rnd.rigid(3.0f), glm::vec3(rnd.uniform(0.5f, 2.0f)));
    c.normal_mode = rnd.chance(0.5f) ? NormalMode::kRescale : NormalMode::kNormalize;
  } else {  // non-uniform scale
    c.modelview = glm::scale(rnd.rigid(3.0f), glm::vec3(rnd.uniform(0.5f, 2.0f), rnd.uniform(0.5f, 2.0f),
                                                        rnd.uniform(0.5f, 2.0f)));
    c.normal_mode = NormalMode::kNormalize;
  }
  const glm::mat4 to_object = glm::inverse(c.modelview);
  const int triangles = 4;
  while (c.vertices.size() < static_cast<size_t>(triangles * 3)) {
    // Pick eye-space positions so everything stays inside the ortho box, then go to object space.
    std::array<glm::vec3, 3> eye;
    for (auto& p : eye) p = {rnd.uniform(-5, 5), rnd.uniform(-5, 5), rnd.uniform(-8, 2)};
    const float area =
        (eye[1].x - eye[0].x) * (eye[2].y - eye[0].y) - (eye[2].x - eye[0].x) * (eye[1].y - eye[0].y);
    if (std::abs(area) < 1.0f) continue;  // keep the facing unambiguous
    for (const glm::vec3& p : eye) {
      TestVertex v;
      v.position = glm::vec3(to_object * glm::vec4(p, 1.0f));
      v.normal = rnd.unit();
      if (c.normal_mode == NormalMode::kNormalize && rnd.chance(0.3f)) v.normal *= rnd.uniform(0.3f, 3.0f);
      v.color = rnd.color(0, 1);
      c.vertices.push_back(v);
    }
  }
  return c;
}

// Hand-made edge cases: vertices exactly on a spot cone, spot exponent 0, cutoff 180, lights exactly
// behind the surface, negative lights that cancel.
std::vector<Config> edge_configs() {
  std::vector<Config> configs;
  const auto triangle_at = [](Config& c, glm::vec3 p, glm::vec3 normal, bool ccw) {
    const glm::vec3 a = p, b = p + glm::vec3(ccw ? 1.0f : 0.0f, ccw ? 0.0f : 1.0f, 0.0f),
                    d = p + glm::vec3(ccw ? 0.0f : 1.0f, ccw ? 1.0f : 0.0f, 0.0f);
    for (const glm::vec3& q : {a, b, d}) c.vertices.push_back({q, normal, glm::vec4(1.0f)});
  };
  for (const float exponent : {0.0f, 1.0f, 20.0f}) {
    // Cutoff 90, spot direction −z from the origin: the plane z = 0 is exactly the cone.
    Config cone90;
    cone90.name = "on the 90° cone, exponent " + std::to_string(exponent);
    Light l = Light::gl_default(true);
    l.position = {0, 0, 0, 1};
    l.spot_cutoff = 90.0f;
    l.spot_exponent = exponent;
    cone90.lights.push_back(l);
    cone90.surface.material.front.specular = glm::vec4(0.5f);
    cone90.surface.material.front.shininess = 10.0f;
    triangle_at(cone90, {2, 1, 0}, {0, 0, 1}, true);        // on the cone (z = 0)
    triangle_at(cone90, {2, 1, -0.001f}, {0, 0, 1}, true);  // just inside
    triangle_at(cone90, {-3, -2, 0}, {1, 0, 0}, true);
    configs.push_back(cone90);
    // Cutoff 0: only the axis itself is on the cone.
    Config cone0 = cone90;
    cone0.name = "on the 0° cone, exponent " + std::to_string(exponent);
    cone0.lights[0].spot_cutoff = 0.0f;
    cone0.lights[0].position = {0, 0, 4, 1};
    cone0.vertices.clear();
    triangle_at(cone0, {0, 0, -2}, {0, 0, 1}, true);
    triangle_at(cone0, {0, 0, 1}, {0, 0, 1}, false);
    configs.push_back(cone0);
  }
  {
    Config c;
    c.name = "cutoff 180 and exponent 128 (spot term skipped)";
    Light l = Light::gl_default(true);
    l.position = {1, 2, 3, 1};
    l.spot_exponent = 128.0f;
    l.spot_direction = {0, 0, 1};  // pointing away: ignored with cutoff 180
    l.linear_attenuation = 0.2f;
    c.lights.push_back(l);
    c.surface.material.front.specular = glm::vec4(1.0f);
    c.surface.material.front.shininess = 40.0f;
    triangle_at(c, {0, 0, -1}, glm::normalize(glm::vec3(0.2f, 0.4f, 1.0f)), true);
    triangle_at(c, {-2, 1, -3}, {0, 0, 1}, true);
    configs.push_back(c);
  }
  {
    Config c;
    c.name = "negative light cancelling, light exactly behind, two-sided";
    c.surface.model.two_side = true;
    c.surface.material.back.diffuse = {0.1f, 0.9f, 0.3f, 0.5f};
    Light bright = Light::gl_default(true);
    bright.diffuse = {2.0f, 2.0f, 2.0f, 1.0f};
    Light dark = Light::gl_default(false);
    dark.diffuse = {-1.5f, -0.5f, -3.0f, 1.0f};
    dark.position = {0, 0, 1, 0};
    Light behind = Light::gl_default(false);
    behind.diffuse = {1, 1, 1, 1};
    behind.specular = {1, 1, 1, 1};
    behind.position = {0, 0, -1, 0};  // n·VP = −1 for front faces
    c.lights = {bright, dark, behind};
    triangle_at(c, {0, 0, -1}, {0, 0, 1}, true);
    triangle_at(c, {1, 1, -1}, {0, 0, 1}, false);
    triangle_at(c, {-2, 1, -1}, {1, 0, 0}, true);  // n·VP = 0 exactly
    configs.push_back(c);
  }
  return configs;
}

std::string describe(const Config& c) {
  std::string out;
  char line[512];
  const auto v4 = [](const glm::vec4& v) {
    char b[96];
    std::snprintf(b, sizeof b, "(%g, %g, %g, %g)", v.x, v.y, v.z, v.w);
    return std::string(b);
  };
  std::snprintf(line, sizeof line,
                "%s: local_viewer %d two_side %d separate %d colour material %d/%d/%d normals %d\n",
                c.name.c_str(), c.surface.model.local_viewer, c.surface.model.two_side,
                c.surface.model.color_control == ColorControl::kSeparateSpecular,
                c.surface.color_material.enabled, static_cast<int>(c.surface.color_material.faces),
                static_cast<int>(c.surface.color_material.mode), static_cast<int>(c.normal_mode));
  out += line;
  for (const MaterialFace* m : {&c.surface.material.front, &c.surface.material.back}) {
    out += "  material a" + v4(m->ambient) + " d" + v4(m->diffuse) + " s" + v4(m->specular) + " e" +
           v4(m->emission) + " shininess " + std::to_string(m->shininess) + "\n";
  }
  for (const Light& l : c.lights) {
    std::snprintf(line, sizeof line, " dir (%g, %g, %g) exp %g cutoff %g k %g %g %g\n", l.spot_direction.x,
                  l.spot_direction.y, l.spot_direction.z, l.spot_exponent, l.spot_cutoff,
                  l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation);
    out += "  light a" + v4(l.ambient) + " d" + v4(l.diffuse) + " s" + v4(l.specular) + " p" +
           v4(l.position) + line;
  }
  return out;
}

double max_abs(const glm::vec4& a, const glm::dvec4& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
}
double max_abs(const glm::vec3& a, const glm::dvec3& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

struct Worst {
  double error = 0.0;
  std::string where;
  void update(double e, const std::string& w) {
    if (e > error) error = e, where = w;
  }
};

TEST(LightingMesaConformance, FloatMatchesMesaAndFixedMatchesFloat) {
  // The draw module's interpreted vertex path: LLVM would compile one shader per lighting state.
  setenv("DRAW_USE_LLVM", "0", 0);
  auto context = test::MesaContext::create(kViewport, kViewport);
  ASSERT_TRUE(context.ok()) << context.error().message;
  glViewport(0, 0, kViewport, kViewport);

  Random rnd;
  std::vector<Config> configs = edge_configs();
  // GAZELIGHT_LIGHTING_DEBUG_CONFIG=N prints random configuration N with the engine's and Mesa's
  // colours per vertex, and compares nothing.
  if (const char* only = std::getenv("GAZELIGHT_LIGHTING_DEBUG_CONFIG")) {
    Random debug_rnd;
    for (int i = 0; i <= std::atoi(only); ++i) configs.push_back(random_config(debug_rnd, i));
    const Config& c = configs.back();
    const Evaluated e = evaluate(c);
    const std::vector<glm::vec4> mesa = mesa_colors(c, e);
    std::printf("%s", describe(c).c_str());
    for (size_t v = 0; v < c.vertices.size(); ++v) {
      const glm::vec4 f = e.float_primary[v];
      const glm::vec3 p = e.eye_positions[v];
      std::printf("  v%zu eye (%g %g %g) back %d float (%g %g %g %g) mesa (%g %g %g %g)\n", v, p.x, p.y, p.z,
                  e.back_facing[v], f.r, f.g, f.b, f.a, mesa[v].r, mesa[v].g, mesa[v].b, mesa[v].a);
    }
    GTEST_SKIP() << "GAZELIGHT_LIGHTING_DEBUG_CONFIG is set: printed one configuration, compared nothing";
  }
  const size_t edge_count = configs.size();
  for (int i = 0; i < kRandomConfigs; ++i) configs.push_back(random_config(rnd, i));

  Worst float_vs_mesa, fixed_vs_float, fixed_vs_float_secondary, float_vs_spec, float_vs_spec_secondary,
      mesa_vs_spec, bug_float_vs_spec;
  size_t compared_with_mesa = 0, bug_configs = 0, vertices = 0;
  std::map<std::string, int> features;
  for (size_t ci = 0; ci < configs.size(); ++ci) {
    const Config& c = configs[ci];
    const Evaluated e = evaluate(c);
    const char* bug_reason = mesa_known_bug(c);
    const bool bug = bug_reason != nullptr;
    std::vector<glm::vec4> mesa;
    if (!bug) {
      mesa = mesa_colors(c, e);
      ++compared_with_mesa;
    } else {
      ++bug_configs;
      ++features[std::string("Mesa bug (spec only): ") + bug_reason];
    }
    // Feature coverage, so a change of the generator cannot silently drop a feature.
    const SurfaceState& s = c.surface;
    features["local viewer"] += s.model.local_viewer;
    features["two-sided"] += s.model.two_side;
    features["separate specular"] += s.model.color_control == ColorControl::kSeparateSpecular;
    features["colour material"] += s.color_material.enabled;
    features["normalize"] += c.normal_mode == NormalMode::kNormalize;
    features["rescale normal"] += c.normal_mode == NormalMode::kRescale;
    for (const Light& l : c.lights) {
      features["directional light"] += l.position.w == 0.0f;
      features["positional light"] += l.position.w != 0.0f && l.spot_cutoff == 180.0f;
      features["spot light"] += l.position.w != 0.0f && l.spot_cutoff != 180.0f;
      features["spot cone on a directional light"] += l.position.w == 0.0f && l.spot_cutoff != 180.0f;
      features["spot exponent 0"] +=
          l.position.w != 0.0f && l.spot_cutoff != 180.0f && l.spot_exponent == 0.0f;
      features["negative light"] += l.diffuse.r < 0.0f;
      features["attenuated light"] +=
          l.position.w != 0.0f && (l.linear_attenuation > 0 || l.quadratic_attenuation > 0);
    }
    for (size_t v = 0; v < c.vertices.size(); ++v, ++vertices) {
      features["back-facing vertex"] += e.back_facing[v];
      const std::string where = c.name + ", vertex " + std::to_string(v);
      const test::ReferenceResult& ref = e.reference[v];
      if (!bug) {
        ASSERT_GE(mesa[v].r, 0.0f) << where << ": Mesa returned no colour";
        float_vs_mesa.update(max_abs(e.float_primary[v], glm::dvec4(mesa[v])), where);
        mesa_vs_spec.update(max_abs(mesa[v], ref.primary), where);
        float_vs_spec.update(max_abs(e.float_primary[v], ref.primary), where);
      } else {
        bug_float_vs_spec.update(max_abs(e.float_primary[v], ref.primary), where);
      }
      float_vs_spec_secondary.update(max_abs(e.float_secondary[v], ref.secondary), where);
      fixed_vs_float.update(max_abs(e.fixed_primary[v], glm::dvec4(e.float_primary[v])), where);
      fixed_vs_float_secondary.update(max_abs(e.fixed_secondary[v], glm::dvec3(e.float_secondary[v])), where);
    }
    if (ci < edge_count) {  // edge cases also checked one by one, with their names
      for (size_t v = 0; v < c.vertices.size(); ++v) {
        if (!bug) {
          EXPECT_LE(max_abs(e.float_primary[v], glm::dvec4(mesa[v])), 1.0 / 255) << c.name << " vertex " << v;
        }
        EXPECT_LE(max_abs(e.fixed_primary[v], glm::dvec4(e.float_primary[v])), 2.0 / 255)
            << c.name << " vertex " << v;
      }
    }
  }
  std::printf(
      "configurations: %zu (%zu edge cases), vertices: %zu, compared with Mesa: %zu, "
      "known-Mesa-bug configurations (spec only): %zu\n",
      configs.size(), edge_count, vertices, compared_with_mesa, bug_configs);
  const auto report = [](const char* what, const Worst& w) {
    std::printf("  %-44s max %.3g (= %.4f/255) at %s\n", what, w.error, w.error * 255.0, w.where.c_str());
  };
  report("float vs Mesa (primary)", float_vs_mesa);
  report("Mesa vs double spec model (primary)", mesa_vs_spec);
  report("float vs double spec model (primary)", float_vs_spec);
  report("float vs spec model (secondary)", float_vs_spec_secondary);
  report("float vs spec model (known Mesa bugs)", bug_float_vs_spec);
  report("fixed vs float (primary)", fixed_vs_float);
  report("fixed vs float (secondary)", fixed_vs_float_secondary);
  for (const auto& [feature, count] : features) std::printf("  feature %-26s %d\n", feature.c_str(), count);

  EXPECT_GE(compared_with_mesa, 2000u);
  EXPECT_LE(float_vs_mesa.error, 1.0 / 255) << float_vs_mesa.where;
  EXPECT_LE(float_vs_spec.error, 1.0 / 255) << float_vs_spec.where;
  EXPECT_LE(float_vs_spec_secondary.error, 1.0 / 255) << float_vs_spec_secondary.where;
  EXPECT_LE(bug_float_vs_spec.error, 1.0 / 255) << bug_float_vs_spec.where;
  EXPECT_LE(fixed_vs_float.error, 2.0 / 255) << fixed_vs_float.where;
  EXPECT_LE(fixed_vs_float_secondary.error, 2.0 / 255) << fixed_vs_float_secondary.where;
  EXPECT_GT(bug_configs, 20u);
  for (const auto& [feature, count] : features) EXPECT_GE(count, 20) << feature;
}

}  // namespace
}  // namespace gazelight::lighting
