// Built-in primitive meshes. Each is centred on the origin of its local space, wound counter-
// clockwise seen from outside, with unit outward normals and texture coordinates in [0, 1].
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gazelight/scene/mesh.hpp"

namespace gazelight::scene {

/// Parameter limits the scene loader enforces (they keep meshes within a few million vertices).
inline constexpr int kMinRoundSegments = 3;
inline constexpr int kMaxRoundSegments = 1024;
inline constexpr int kMinSphereRings = 2;
inline constexpr int kMaxSphereRings = 512;
inline constexpr int kMinGridSegments = 1;
inline constexpr int kMaxGridSegments = 1024;

/// A box of `size` (full edge lengths). 24 vertices (4 per face, flat normals), 12 triangles; each
/// face's texture covers [0, 1]², upright when seen from outside with +y (or −z for top and bottom)
/// up.
struct BoxParams {
  glm::vec3 size{1.0f};
};
Mesh make_box(const BoxParams& params);

/// A UV sphere around the y axis: `segments` slices around, `rings` stacks from pole to pole.
/// s runs once around (a seam of duplicated vertices at s = 0 and 1), t from 0 (south, −y) to 1
/// (north). The pole rows have one vertex per segment so no triangle is degenerate.
/// (segments + 1)·(rings + 1) vertices, 2·segments·(rings − 1) triangles.
struct SphereParams {
  float radius = 0.5f;
  int segments = 32;
  int rings = 16;
};
Mesh make_sphere(const SphereParams& params);

/// A cylinder around the y axis from y = −height/2 to +height/2. The side has smooth normals,
/// s around and t from bottom (0) to top (1); the caps have flat normals and a planar map.
struct CylinderParams {
  float radius = 0.5f;
  float height = 1.0f;
  int segments = 32;
  bool caps = true;
};
Mesh make_cylinder(const CylinderParams& params);

/// A cone around the y axis with its base at y = −height/2 and its apex at +height/2. The side has
/// smooth normals (one apex vertex per segment, with the normal halfway round it); the base cap is
/// flat with a planar map.
struct ConeParams {
  float radius = 0.5f;
  float height = 1.0f;
  int segments = 32;
  bool cap = true;
};
Mesh make_cone(const ConeParams& params);

/// A flat grid in the xz plane facing +y: size.x along x, size.y along z, divided into
/// segments.x × segments.y quads. s runs with +x, t with −z (a map seen from above, north = −z).
struct GridParams {
  glm::vec2 size{1.0f};
  glm::ivec2 segments{1, 1};
};
Mesh make_grid(const GridParams& params);

}  // namespace gazelight::scene
