// Wavefront OBJ meshes and their MTL materials, read with tinyobjloader after a line-by-line check
// of our own.
//
// tinyobjloader is lenient: it reads "v 1 x 2" as (1, 0, 2) and reports out-of-range face indices
// only as a warning naming the last line. So every line of the OBJ file and of the MTL files it
// names is checked first, and errors name the file, the line and what was wrong.
#pragma once

#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/lighting/types.hpp"
#include "gazelight/scene/mesh.hpp"

namespace gazelight::scene {

/// Loads the faces of every object and group in the OBJ file at `path` into one mesh (each polygon
/// as a fan of triangles from its first vertex: linear time, exact for convex polygons). Vertices are shared
/// where position, texture coordinate and normal indices agree. Missing normals are computed
/// (compute_smooth_normals); missing texture coordinates are (0, 0). Vertex colours (`v x y z r g b`, every
/// vertex or none) go to Mesh::colors. Materials (mtllib, usemtl) are ignored: no parts. Errors:
/// "<path>:<line>: <what>" or "<path>: <what>".
Result<Mesh> load_obj(const std::string& path);

/// The same for OBJ text already in memory; `name` stands for the file in messages.
Result<Mesh> parse_obj(const std::string& text, const std::string& name);

/// A material of an MTL file as GL material values: Ka → ambient, Kd → diffuse (its alpha from
/// `d`, or 1 − `Tr`), Ks → specular, Ke → emission, Ns → shininess (clamped to GL's 128); a key the
/// material leaves out keeps GL's default.
struct ObjMaterial {
  std::string name;
  lighting::MaterialFace face;
  /// map_Kd: the diffuse texture's image file (resolved against the MTL file's folder), or empty.
  std::string diffuse_map;
  /// Where map_Kd was given ("<mtl file>:<line>"), for messages about the image.
  std::string diffuse_map_origin;
};

/// An OBJ file with the materials of its MTL libraries.
struct ObjModel {
  /// With parts (Mesh::parts, vertices not shared between them) when the faces use more than one
  /// material; each part's `material` indexes `materials`.
  Mesh mesh;
  std::vector<ObjMaterial> materials;
  /// The material every face uses when there is one (no parts), else −1.
  int single_material = -1;
};

/// load_obj() that also reads the MTL files named by `mtllib` (relative to the OBJ file) and
/// splits the mesh by `usemtl`. A missing MTL file, an unknown material name or a malformed MTL
/// line is an error naming the file and line.
Result<ObjModel> load_obj_model(const std::string& path);

}  // namespace gazelight::scene
