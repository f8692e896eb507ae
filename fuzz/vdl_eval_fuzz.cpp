// The `gazelight vdl-eval` request (docs/view-dependent-lighting.md): camera, lights with
// view-dependent controllers and luminous objects.
#include "fuzz_target.hpp"
#include "gazelight/scene/vdl_request.hpp"

GAZELIGHT_FUZZ_TARGET(vdl_eval) {
  (void)gazelight::scene::parse_vdl_request(std::string(gazelight::fuzz::as_text(data, size)), "fuzz.json");
  return 0;
}
