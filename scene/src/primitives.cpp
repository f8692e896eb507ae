#include "gazelight/scene/primitives.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace gazelight::scene {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

void add_vertex(Mesh& mesh, const glm::vec3& position, const glm::vec3& normal, const glm::vec2& uv) {
  mesh.positions.push_back(position);
  mesh.normals.push_back(normal);
  mesh.uvs.push_back(uv);
}

void add_triangle(Mesh& mesh, size_t a, size_t b, size_t c) {
  mesh.indices.push_back(static_cast<uint32_t>(a));
  mesh.indices.push_back(static_cast<uint32_t>(b));
  mesh.indices.push_back(static_cast<uint32_t>(c));
}

/// Unit direction around the y axis: angle 0 is +z, a quarter turn is +x, so that increasing angle
/// runs left to right seen from outside (texture s increases the same way).
glm::vec3 around_y(float angle) {
  return {std::sin(angle), 0.0f, std::cos(angle)};
}

/// A flat disc cap at height y, facing +y (up) or −y, mapped as seen from outside.
void add_cap(Mesh& mesh, float radius, float y, int segments, bool up) {
  const glm::vec3 normal(0.0f, up ? 1.0f : -1.0f, 0.0f);
  const size_t centre = mesh.positions.size();
  add_vertex(mesh, {0.0f, y, 0.0f}, normal, {0.5f, 0.5f});
  for (int j = 0; j < segments; ++j) {
    const glm::vec3 d = around_y(kTwoPi * static_cast<float>(j) / static_cast<float>(segments));
    // From above, s runs with +x and t with −z; from below, t runs with +z.
    const glm::vec2 uv(0.5f + 0.5f * d.x, up ? 0.5f - 0.5f * d.z : 0.5f + 0.5f * d.z);
    add_vertex(mesh, d * radius + glm::vec3(0.0f, y, 0.0f), normal, uv);
  }
  for (int j = 0; j < segments; ++j) {
    const size_t current = centre + 1 + static_cast<size_t>(j);
    const size_t next = centre + 1 + static_cast<size_t>((j + 1) % segments);
    if (up) {
      add_triangle(mesh, centre, current, next);
    } else {
      add_triangle(mesh, centre, next, current);
    }
  }
}

}  // namespace

Mesh make_box(const BoxParams& params) {
  const glm::vec3 half = params.size * 0.5f;
  struct Face {
    glm::vec3 normal, s_axis, t_axis;  // s_axis × t_axis = normal, so corners run counter-clockwise
  };
  static constexpr std::array<Face, 6> kFaces{{
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  }};
  static constexpr std::array<glm::vec2, 4> kCorners{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  Mesh mesh;
  for (const Face& face : kFaces) {
    const size_t first = mesh.positions.size();
    for (const glm::vec2& corner : kCorners) {
      const glm::vec3 position =
          (face.normal + face.s_axis * (corner.x * 2.0f - 1.0f) + face.t_axis * (corner.y * 2.0f - 1.0f)) *
          half;
      add_vertex(mesh, position, face.normal, corner);
    }
    add_triangle(mesh, first, first + 1, first + 2);
    add_triangle(mesh, first, first + 2, first + 3);
  }
  return mesh;
}

Mesh make_sphere(const SphereParams& params) {
  const int segments = params.segments;
  const int rings = params.rings;
  const size_t row = static_cast<size_t>(segments) + 1;
  Mesh mesh;
  for (int i = 0; i <= rings; ++i) {
    const float polar = std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(rings);
    const float y = -std::cos(polar);
    const float ring_radius = std::sin(polar);
    const bool pole = i == 0 || i == rings;
    for (int j = 0; j <= segments; ++j) {
      // Pole vertices sit at the middle of their segment so the texture is not sheared there.
      // (The last pole vertex is unused; clamping keeps its s in range.)
      const float s =
          std::min((static_cast<float>(j) + (pole ? 0.5f : 0.0f)) / static_cast<float>(segments), 1.0f);
      const glm::vec3 normal =
          pole ? glm::vec3(0.0f, y, 0.0f) : around_y(kTwoPi * s) * ring_radius + glm::vec3(0.0f, y, 0.0f);
      add_vertex(mesh, normal * params.radius, normal,
                 {s, static_cast<float>(i) / static_cast<float>(rings)});
    }
  }
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const size_t a = static_cast<size_t>(i) * row + static_cast<size_t>(j);  // lower left
      const size_t b = a + 1;                                                  // lower right
      const size_t c = b + row;                                                // upper right
      const size_t d = a + row;                                                // upper left
      if (i != 0) {
        add_triangle(mesh, a, b, c);  // degenerate at the south pole, where a and b coincide
      }
      if (i != rings - 1) {
        add_triangle(mesh, a, c, d);  // degenerate at the north pole, where c and d coincide
      }
    }
  }
  return mesh;
}

Mesh make_cylinder(const CylinderParams& params) {
  const int segments = params.segments;
  const float half_height = params.height * 0.5f;
  Mesh mesh;
  for (int j = 0; j <= segments; ++j) {
    const float s = static_cast<float>(j) / static_cast<float>(segments);
    const glm::vec3 d = around_y(kTwoPi * s);
    add_vertex(mesh, d * params.radius + glm::vec3(0.0f, -half_height, 0.0f), d, {s, 0.0f});
    add_vertex(mesh, d * params.radius + glm::vec3(0.0f, half_height, 0.0f), d, {s, 1.0f});
  }
  for (int j = 0; j < segments; ++j) {
    const size_t bottom = static_cast<size_t>(j) * 2;
    add_triangle(mesh, bottom, bottom + 2, bottom + 3);
    add_triangle(mesh, bottom, bottom + 3, bottom + 1);
  }
  if (params.caps) {
    add_cap(mesh, params.radius, half_height, segments, true);
    add_cap(mesh, params.radius, -half_height, segments, false);
  }
  return mesh;
}

Mesh make_cone(const ConeParams& params) {
  const int segments = params.segments;
  const float half_height = params.height * 0.5f;
  // Outward normal of the slanted side at angle a: (h·sin a, r, h·cos a), normalised.
  auto side_normal = [&](float angle) {
    return glm::normalize(around_y(angle) * params.height + glm::vec3(0.0f, params.radius, 0.0f));
  };
  Mesh mesh;
  for (int j = 0; j <= segments; ++j) {
    const float s = static_cast<float>(j) / static_cast<float>(segments);
    add_vertex(mesh, around_y(kTwoPi * s) * params.radius + glm::vec3(0.0f, -half_height, 0.0f),
               side_normal(kTwoPi * s), {s, 0.0f});
  }
  const size_t first_apex = mesh.positions.size();
  for (int j = 0; j < segments; ++j) {
    const float s = (static_cast<float>(j) + 0.5f) / static_cast<float>(segments);
    add_vertex(mesh, {0.0f, half_height, 0.0f}, side_normal(kTwoPi * s), {s, 1.0f});
  }
  for (int j = 0; j < segments; ++j) {
    add_triangle(mesh, static_cast<size_t>(j), static_cast<size_t>(j) + 1,
                 first_apex + static_cast<size_t>(j));
  }
  if (params.cap) {
    add_cap(mesh, params.radius, -half_height, segments, false);
  }
  return mesh;
}

Mesh make_grid(const GridParams& params) {
  const int nx = params.segments.x;
  const int nz = params.segments.y;
  const size_t row = static_cast<size_t>(nx) + 1;
  Mesh mesh;
  for (int iz = 0; iz <= nz; ++iz) {
    const float fz = static_cast<float>(iz) / static_cast<float>(nz);
    for (int ix = 0; ix <= nx; ++ix) {
      const float fx = static_cast<float>(ix) / static_cast<float>(nx);
      add_vertex(mesh, {(fx - 0.5f) * params.size.x, 0.0f, (fz - 0.5f) * params.size.y}, {0.0f, 1.0f, 0.0f},
                 {fx, 1.0f - fz});
    }
  }
  for (int iz = 0; iz < nz; ++iz) {
    for (int ix = 0; ix < nx; ++ix) {
      const size_t p00 = static_cast<size_t>(iz) * row + static_cast<size_t>(ix);  // −x, −z corner
      const size_t p10 = p00 + 1;                                                  // +x
      const size_t p01 = p00 + row;                                                // +z
      const size_t p11 = p01 + 1;
      add_triangle(mesh, p00, p01, p10);
      add_triangle(mesh, p10, p01, p11);
    }
  }
  return mesh;
}

}  // namespace gazelight::scene
