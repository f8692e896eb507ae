// Display timing helpers, descriptions and the `--display` spec parser.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_backends.hpp"
#include "gazelight/platform/v4l2_output.hpp"

namespace gazelight::platform {

double DisplayTiming::refresh_hz() const {
  if (htotal <= 0 || vtotal <= 0) return 0.0;
  return pixel_clock_khz * 1000.0 / (static_cast<double>(htotal) * vtotal);
}

bool DisplayTiming::valid() const {
  return pixel_clock_khz > 0 && hdisplay > 0 && hdisplay <= hsync_start && hsync_start < hsync_end &&
         hsync_end <= htotal && vdisplay > 0 && vdisplay <= vsync_start && vsync_start < vsync_end &&
         vsync_end <= vtotal;
}

std::string DisplayTiming::modeline() const {
  char text[160];
  std::snprintf(text, sizeof text, "%.3f %d %d %d %d %d %d %d %d %chsync %cvsync", pixel_clock_khz / 1000.0,
                hdisplay, hsync_start, hsync_end, htotal, vdisplay, vsync_start, vsync_end, vtotal,
                hsync_positive ? '+' : '-', vsync_positive ? '+' : '-');
  return text;
}

namespace {

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = text.find(separator, start);
    const size_t stop = end == std::string_view::npos ? text.size() : end;
    if (stop > start) parts.push_back(text.substr(start, stop - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return parts;
}

bool parse_int(std::string_view text, int& out) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

Result<DisplayTiming> parse_modeline(std::string_view text) {
  std::vector<std::string_view> words = split(text, ' ');
  const std::string quoted = "modeline \"" + std::string(text) + "\": ";
  if (words.size() != 9 && words.size() != 11) {
    return Error{quoted +
                 "expected 9 numbers (MHz, 4 horizontal, 4 vertical) and optional +/-hsync +/-vsync"};
  }
  DisplayTiming t;
  double mhz = 0.0;
  const std::string clock(words[0]);
  char* end = nullptr;
  mhz = std::strtod(clock.c_str(), &end);
  if (end == clock.c_str() || *end != '\0' || !(mhz > 0.0) || mhz > 2000.0) {
    return Error{quoted + "pixel clock '" + clock + "' is not a number of MHz in (0, 2000]"};
  }
  t.pixel_clock_khz = static_cast<int>(std::lround(mhz * 1000.0));
  int* fields[] = {&t.hdisplay, &t.hsync_start, &t.hsync_end, &t.htotal,
                   &t.vdisplay, &t.vsync_start, &t.vsync_end, &t.vtotal};
  for (size_t i = 0; i < 8; ++i) {
    if (!parse_int(words[i + 1], *fields[i]) || *fields[i] <= 0 || *fields[i] > 16384) {
      return Error{quoted + "value '" + std::string(words[i + 1]) + "' is not a pixel count in [1, 16384]"};
    }
  }
  if (words.size() == 11) {
    const auto flag = [&](std::string_view word, std::string_view name, bool& positive) -> bool {
      if (word.size() != name.size() + 1 || word.substr(1) != name || (word[0] != '+' && word[0] != '-')) {
        return false;
      }
      positive = word[0] == '+';
      return true;
    };
    if (!flag(words[9], "hsync", t.hsync_positive) || !flag(words[10], "vsync", t.vsync_positive)) {
      return Error{quoted + "sync flags must be '+hsync' or '-hsync' then '+vsync' or '-vsync'"};
    }
  }
  if (!t.valid()) {
    return Error{quoted + "timings must satisfy display <= sync start < sync end <= total"};
  }
  return t;
}

std::string_view buffering_name(Buffering buffering) {
  switch (buffering) {
    case Buffering::kPageFlip:
      return "page flips between two framebuffers";
    case Buffering::kPanDouble:
      return "pan between halves of a double-height buffer";
    case Buffering::kSingleCopy:
      return "single buffer, frames copied in";
    case Buffering::kOffscreen:
      return "off-screen";
  }
  return "?";
}

std::string_view vsync_source_name(VsyncSource source) {
  switch (source) {
    case VsyncSource::kFlipEvent:
      return "page-flip events";
    case VsyncSource::kWaitForVsync:
      return "FBIO_WAITFORVSYNC";
    case VsyncSource::kTimerPacer:
      return "CLOCK_MONOTONIC timer pacer";
    case VsyncSource::kNone:
      return "none (as fast as frames are made)";
  }
  return "?";
}

std::string describe(const DisplayInfo& info) {
  char mode[96];
  std::snprintf(mode, sizeof mode, "%dx%d @ %.2f Hz, %s", info.width, info.height, info.refresh_hz,
                std::string(raster::pixel_format_name(info.format)).c_str());
  std::string text = "display: " + info.backend + " " + info.device;
  if (!info.driver.empty()) text += " (" + info.driver + ")";
  text += "\nmode: " + std::string(mode);
  text += "\nbuffering: " + std::string(buffering_name(info.buffering));
  text += "\nvsync: " + std::string(vsync_source_name(info.vsync));
  for (const std::string& note : info.notes) text += "\nnote: " + note;
  return text;
}

Result<DisplaySpec> parse_display_spec(std::string_view spec) {
  const std::string quoted = "--display '" + std::string(spec) + "': ";
  const size_t colon = spec.find(':');
  const size_t comma = spec.find(',');
  const size_t kind_end = std::min(colon, comma);
  const std::string_view kind = spec.substr(0, kind_end);
  std::string_view target;
  std::vector<std::string_view> options;
  if (kind_end != std::string_view::npos) {
    std::string_view rest = spec.substr(kind_end);
    if (rest.front() == ':') {
      rest.remove_prefix(1);
      const size_t option_start = rest.find(',');
      target = rest.substr(0, option_start);
      rest = option_start == std::string_view::npos ? std::string_view{} : rest.substr(option_start);
    }
    options = split(rest, ',');
  }
  DisplaySpec parsed;
  if (kind == "png") {
    parsed.kind = DisplaySpec::Kind::kPng;
    PngSinkOptions& png = parsed.png;
    png.directory = std::string(target);
    if (png.directory.empty()) return Error{quoted + "png needs a directory: png:DIR[,every=N]"};
    for (std::string_view option : options) {
      if (option.substr(0, 6) == "every=" && parse_int(option.substr(6), png.every) && png.every >= 1)
        continue;
      return Error{quoted + "unknown or bad png option '" + std::string(option) + "' (every=N, N >= 1)"};
    }
    return parsed;
  }
  if (kind == "fbdev") {
    if (target.find('+') != std::string_view::npos) {
      return Error{quoted + "fbdev drives one framebuffer; for one output per eye use kms:CARD+CARD"};
    }
    parsed.kind = DisplaySpec::Kind::kFbdev;
    FbdevOptions& fbdev = parsed.fbdev;
    if (!target.empty()) fbdev.device = std::string(target);
    for (std::string_view option : options) {
      if (option == "set-mode") {
        fbdev.set_mode = true;
      } else if (option == "single-buffer") {
        fbdev.pan = FbdevOptions::Pan::kOff;
      } else if (option == "pan") {
        fbdev.pan = FbdevOptions::Pan::kForce;
      } else {
        return Error{quoted + "unknown fbdev option '" + std::string(option) +
                     "' (set-mode, pan, single-buffer)"};
      }
    }
    return parsed;
  }
  if (kind == "kms") {
    parsed.kind = DisplaySpec::Kind::kKms;
    KmsOptions& kms = parsed.kms;
    if (!target.empty()) kms.device = std::string(target);
    for (std::string_view option : options) {
      if (option.substr(0, 10) == "connector=" && option.size() > 10) {
        kms.connector = std::string(option.substr(10));
      } else {
        return Error{quoted + "unknown kms option '" + std::string(option) + "' (connector=NAME)"};
      }
    }
    // "A+B" in the device or the connector: two heads, one output per eye, left first.
    const size_t device_plus = kms.device.find('+');
    const size_t connector_plus = kms.connector.find('+');
    if (device_plus != std::string::npos || connector_plus != std::string::npos) {
      KmsOptions left = kms;
      KmsOptions right = kms;
      if (device_plus != std::string::npos) {
        left.device = kms.device.substr(0, device_plus);
        right.device = kms.device.substr(device_plus + 1);
      }
      if (connector_plus != std::string::npos) {
        left.connector = kms.connector.substr(0, connector_plus);
        right.connector = kms.connector.substr(connector_plus + 1);
      }
      if (left.device.empty() || right.device.empty() || right.device.find('+') != std::string::npos ||
          right.connector.find('+') != std::string::npos) {
        return Error{quoted +
                     "two heads are LEFT+RIGHT: kms:/dev/dri/card0+/dev/dri/card1 or "
                     "kms:/dev/dri/card0,connector=HDMI-A-1+HDMI-A-2"};
      }
      parsed.kind = DisplaySpec::Kind::kKmsPair;
      parsed.kms = std::move(left);
      parsed.kms_right = std::move(right);
    }
    return parsed;
  }
  if (kind == "v4l2out") {
    Result<V4l2OutputOptions> v4l2out = parse_v4l2_output_options(target, options);
    if (!v4l2out) return v4l2out.error();
    parsed.kind = DisplaySpec::Kind::kV4l2Out;
    parsed.v4l2out = std::move(v4l2out).value();
    return parsed;
  }
  return Error{quoted + "unknown display kind '" + std::string(kind) +
               "'; use kms[:/dev/dri/cardN], fbdev[:/dev/fbN] or png:DIR"};
}

Result<std::unique_ptr<DisplayBackend>> open_display(std::string_view spec, const DisplayRequest& request) {
  Result<DisplaySpec> parsed = parse_display_spec(spec);
  if (!parsed) return parsed.error();
  switch (parsed->kind) {
    case DisplaySpec::Kind::kPng:
      return open_png_sink(parsed->png, request);
    case DisplaySpec::Kind::kFbdev:
      return open_fbdev_display(parsed->fbdev, request);
    case DisplaySpec::Kind::kKms:
      return open_kms_display(parsed->kms, request);
    case DisplaySpec::Kind::kKmsPair:
      return open_kms_pair(parsed->kms, parsed->kms_right, request);
    case DisplaySpec::Kind::kV4l2Out:
      return open_v4l2_output_display(parsed->v4l2out, request);
  }
  return Error{"--display '" + std::string(spec) + "': unknown display kind"};
}

}  // namespace gazelight::platform
