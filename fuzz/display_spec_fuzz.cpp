// `--display` specs (parse_display_spec(), nothing opened) and mode lines (parse_modeline()). A
// mode line that parses must come back unchanged from its own text (DisplayTiming::modeline()).
#include <cstdlib>

#include "fuzz_target.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_backends.hpp"

GAZELIGHT_FUZZ_TARGET(display_spec) {
  const std::string_view text = gazelight::fuzz::as_text(data, size);
  (void)gazelight::platform::parse_display_spec(text);
  auto timing = gazelight::platform::parse_modeline(text);
  if (timing) {
    (void)timing->refresh_hz();
    auto again = gazelight::platform::parse_modeline(timing->modeline());
    if (!again || !(*again == *timing)) std::abort();
  }
  return 0;
}
