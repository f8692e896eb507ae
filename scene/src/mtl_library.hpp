// The MTL material libraries an OBJ file names (internal to the scene module): every line checked,
// then the values read with tinyobjloader and mapped to GL materials (obj_loader.hpp, ObjMaterial).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/scene/obj_loader.hpp"

namespace gazelight::scene::detail {

/// The materials of every MTL file read for one OBJ file, with their indices by name.
struct MtlLibrary {
  std::vector<ObjMaterial> materials;
  std::map<std::string, int> index_of;
  /// Where each material was defined ("<file>:<line>"), for messages about a name given twice.
  std::vector<std::string> origin;
};

/// Reads the MTL file `path` and appends its materials to `library`. Errors: "<path>:<line>: <what>"
/// (a malformed line, a value out of range, a material defined twice) or "<path>: <what>".
Status read_mtl_file(const std::string& path, MtlLibrary& library);

}  // namespace gazelight::scene::detail
