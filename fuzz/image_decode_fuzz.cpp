// Texture files (PNG, JPEG, BMP, TGA): the header check in memory and the whole decode through
// load_image(), which reads a file (the input goes to a scratch file first).
#include "fuzz_target.hpp"
#include "gazelight/platform/image_io.hpp"

GAZELIGHT_FUZZ_TARGET(image_decode) {
  const std::string_view bytes = gazelight::fuzz::as_text(data, size);
  (void)gazelight::platform::image_info_from_memory(bytes, "fuzz-image");
  const std::filesystem::path path = gazelight::fuzz::scratch_dir() / "fuzz-image";
  gazelight::fuzz::write_scratch_file(path, bytes);
  (void)gazelight::platform::load_image(path.string());
  return 0;
}
