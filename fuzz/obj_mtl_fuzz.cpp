// Wavefront OBJ meshes and their MTL materials. The input is an OBJ text, optionally followed by a
// line "#%mtl" and the text of the MTL file it may name as "mtllib fuzz.mtl". The OBJ text goes
// through parse_obj() in memory, and both files through load_obj_model() from a scratch folder.
#include "fuzz_target.hpp"
#include "gazelight/scene/obj_loader.hpp"

GAZELIGHT_FUZZ_TARGET(obj_mtl) {
  const std::string_view input = gazelight::fuzz::as_text(data, size);
  constexpr std::string_view kSeparator = "\n#%mtl\n";
  const size_t split = input.find(kSeparator);
  const std::string_view obj = input.substr(0, split);
  const std::string_view mtl =
      split == std::string_view::npos ? std::string_view{} : input.substr(split + kSeparator.size());

  (void)gazelight::scene::parse_obj(std::string(obj), "fuzz.obj");

  const std::filesystem::path& dir = gazelight::fuzz::scratch_dir();
  gazelight::fuzz::write_scratch_file(dir / "fuzz.obj", obj);
  gazelight::fuzz::write_scratch_file(dir / "fuzz.mtl", mtl);
  (void)gazelight::scene::load_obj_model((dir / "fuzz.obj").string());
  return 0;
}
