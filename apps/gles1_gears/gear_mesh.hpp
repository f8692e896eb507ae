// The gears of gazelight-gears as triangle lists with per-vertex normals (flat per face), shared
// by the demo and the benchmark that draws the same frames through gazelight's own API.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace gazelight::gears {

inline constexpr float kPi = 3.14159265358979f;

/// One gear as triangles with per-vertex normals (flat per face), built once.
struct GearMesh {
  std::vector<float> positions;
  std::vector<float> normals;

  void vertex(float x, float y, float z, float nx, float ny, float nz) {
    positions.insert(positions.end(), {x, y, z});
    normals.insert(normals.end(), {nx, ny, nz});
  }
  /// Quad a b c d (counter-clockwise seen from where `n` points) as two triangles.
  void quad(const float* a, const float* b, const float* c, const float* d, const float* n) {
    for (const float* p : {a, b, c, a, c, d}) vertex(p[0], p[1], p[2], n[0], n[1], n[2]);
  }
  int count() const { return static_cast<int>(positions.size() / 3); }
};

inline GearMesh make_gear(float inner_radius, float outer_radius, float width, int teeth, float tooth_depth) {
  GearMesh g;
  const float r0 = inner_radius;
  const float r1 = outer_radius - tooth_depth / 2.0f;
  const float r2 = outer_radius + tooth_depth / 2.0f;
  const float da = 2.0f * kPi / static_cast<float>(teeth) / 4.0f;
  const float hw = width * 0.5f;
  const auto at = [](float r, float angle, float z, float* out) {
    out[0] = r * std::cos(angle), out[1] = r * std::sin(angle), out[2] = z;
  };
  for (int i = 0; i < teeth; ++i) {
    const float a = static_cast<float>(i) * 2.0f * kPi / static_cast<float>(teeth);
    float p[16][3];
    // Front (z = +hw) and back ring between the hole and the tooth roots, and the tooth faces.
    for (int side = 0; side < 2; ++side) {
      const float z = side == 0 ? hw : -hw;
      const float n[3] = {0.0f, 0.0f, side == 0 ? 1.0f : -1.0f};
      at(r0, a, z, p[0]), at(r1, a, z, p[1]), at(r1, a + 4 * da, z, p[2]), at(r0, a + 4 * da, z, p[3]);
      at(r1, a, z, p[4]), at(r2, a + da, z, p[5]), at(r2, a + 2 * da, z, p[6]), at(r1, a + 3 * da, z, p[7]);
      if (side == 0) {
        g.quad(p[0], p[1], p[2], p[3], n);
        g.quad(p[4], p[5], p[6], p[7], n);
      } else {
        g.quad(p[3], p[2], p[1], p[0], n);
        g.quad(p[7], p[6], p[5], p[4], n);
      }
    }
    // The outside: four segments per tooth, each extruded across the width, normals outwards.
    const float angles[5] = {a, a + da, a + 2 * da, a + 3 * da, a + 4 * da};
    const float radii[5] = {r1, r2, r2, r1, r1};
    for (int s = 0; s < 4; ++s) {
      float f0[3], f1[3], b0[3], b1[3];
      at(radii[s], angles[s], hw, f0), at(radii[s + 1], angles[s + 1], hw, f1);
      at(radii[s], angles[s], -hw, b0), at(radii[s + 1], angles[s + 1], -hw, b1);
      const float ux = f1[0] - f0[0], uy = f1[1] - f0[1];
      const float len = std::sqrt(ux * ux + uy * uy);
      const float n[3] = {uy / len, -ux / len, 0.0f};
      g.quad(b0, b1, f1, f0, n);
    }
    // The hole, normals inwards.
    float h0[3], h1[3], k0[3], k1[3];
    at(r0, a, hw, h0), at(r0, a + 4 * da, hw, h1), at(r0, a, -hw, k0), at(r0, a + 4 * da, -hw, k1);
    const float mid = a + 2 * da;
    const float n[3] = {-std::cos(mid), -std::sin(mid), 0.0f};
    g.quad(h0, h1, k1, k0, n);
  }
  return g;
}

/// A gear of the scene: its mesh, colour and place, turning at `speed` times the frame's angle.
struct Gear {
  GearMesh mesh;
  std::array<float, 4> color;
  float x, y, speed, phase_deg;
};

/// The three meshing gears.
inline std::vector<Gear> make_gears() {
  return {{make_gear(1.0f, 4.0f, 1.0f, 20, 0.7f), {0.8f, 0.1f, 0.0f, 1.0f}, -3.0f, -2.0f, 1.0f, 0.0f},
          {make_gear(0.5f, 2.0f, 2.0f, 10, 0.7f), {0.0f, 0.8f, 0.2f, 1.0f}, 3.1f, -2.0f, -2.0f, -9.0f},
          {make_gear(1.3f, 2.0f, 0.5f, 10, 0.7f), {0.2f, 0.2f, 1.0f, 1.0f}, -3.1f, 4.2f, -2.0f, -25.0f}};
}

/// Head → gear: the scene 28 units ahead, tilted, and the gear turned by `angle_deg` × its speed.
inline glm::mat4 gear_model(const Gear& gear, float angle_deg) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(2.0f, 0.0f, -28.0f));
  m = glm::rotate(m, glm::radians(20.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  m = glm::rotate(m, glm::radians(30.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  m = glm::translate(m, glm::vec3(gear.x, gear.y, 0.0f));
  return glm::rotate(m, glm::radians(gear.speed * angle_deg + gear.phase_deg), glm::vec3(0.0f, 0.0f, 1.0f));
}

/// The light, fixed to the head: directional from up, right and behind.
inline constexpr std::array<float, 4> kLightPosition = {5.0f, 5.0f, 10.0f, 0.0f};

}  // namespace gazelight::gears
