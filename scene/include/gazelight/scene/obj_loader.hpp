// Wavefront OBJ meshes, read with tinyobjloader after a line-by-line check of our own.
//
// tinyobjloader is lenient: it reads "v 1 x 2" as (1, 0, 2) and reports out-of-range face indices
// only as a warning naming the last line. So every line is checked first, and errors name the file,
// the line and what was wrong.
#pragma once

#include <string>

#include "gazelight/core/result.hpp"
#include "gazelight/scene/mesh.hpp"

namespace gazelight::scene {

/// Loads the faces of every object and group in the OBJ file at `path` into one mesh (polygons are
/// triangulated). Vertices are shared where position, texture coordinate and normal indices agree.
/// Missing normals are computed (compute_smooth_normals); missing texture coordinates are (0, 0).
/// Materials (mtllib, usemtl) are ignored. Errors: "<path>:<line>: <what>" or "<path>: <what>".
Result<Mesh> load_obj(const std::string& path);

/// The same for OBJ text already in memory; `name` stands for the file in messages.
Result<Mesh> parse_obj(const std::string& text, const std::string& name);

}  // namespace gazelight::scene
