#include "run_latency_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace gazelight::apps {
namespace {

constexpr int kWidth = 720;
constexpr int kHeight = 420;
constexpr int kScale = 2;  // font pixels per glyph pixel

struct Color {
  uint8_t r, g, b;
};
constexpr Color kBackground{18, 20, 28};
constexpr Color kText{220, 220, 220};
constexpr Color kP50{90, 170, 250};
constexpr Color kP99{250, 150, 60};
constexpr Color kAxis{110, 110, 120};

/// Rows of a 3×5 glyph, top to bottom, bit 2 = left column.
std::array<uint8_t, 5> glyph(char c) {
  switch (c) {
    case '0':
      return {7, 5, 5, 5, 7};
    case '1':
      return {2, 6, 2, 2, 7};
    case '2':
      return {7, 1, 7, 4, 7};
    case '3':
      return {7, 1, 7, 1, 7};
    case '4':
      return {5, 5, 7, 1, 1};
    case '5':
      return {7, 4, 7, 1, 7};
    case '6':
      return {7, 4, 7, 5, 7};
    case '7':
      return {7, 1, 1, 1, 1};
    case '8':
      return {7, 5, 7, 5, 7};
    case '9':
      return {7, 5, 7, 1, 7};
    case '.':
      return {0, 0, 0, 0, 2};
    case '-':
      return {0, 0, 7, 0, 0};
    case '/':
      return {1, 1, 2, 4, 4};
    case '(':
      return {1, 2, 2, 2, 1};
    case ')':
      return {4, 2, 2, 2, 4};
    case '=':
      return {0, 7, 0, 7, 0};
    case 'A':
      return {2, 5, 7, 5, 5};
    case 'B':
      return {6, 5, 6, 5, 6};
    case 'C':
      return {3, 4, 4, 4, 3};
    case 'D':
      return {6, 5, 5, 5, 6};
    case 'E':
      return {7, 4, 6, 4, 7};
    case 'F':
      return {7, 4, 6, 4, 4};
    case 'G':
      return {3, 4, 5, 5, 3};
    case 'H':
      return {5, 5, 7, 5, 5};
    case 'I':
      return {7, 2, 2, 2, 7};
    case 'J':
      return {1, 1, 1, 5, 2};
    case 'K':
      return {5, 5, 6, 5, 5};
    case 'L':
      return {4, 4, 4, 4, 7};
    case 'M':
      return {5, 7, 7, 5, 5};
    case 'N':
      return {6, 5, 5, 5, 5};
    case 'O':
      return {2, 5, 5, 5, 2};
    case 'P':
      return {6, 5, 6, 4, 4};
    case 'Q':
      return {2, 5, 5, 6, 3};
    case 'R':
      return {6, 5, 6, 5, 5};
    case 'S':
      return {3, 4, 2, 1, 6};
    case 'T':
      return {7, 2, 2, 2, 2};
    case 'U':
      return {5, 5, 5, 5, 7};
    case 'V':
      return {5, 5, 5, 5, 2};
    case 'W':
      return {5, 5, 7, 7, 5};
    case 'X':
      return {5, 5, 2, 5, 5};
    case 'Y':
      return {5, 5, 2, 2, 2};
    case 'Z':
      return {7, 1, 2, 4, 7};
    default:
      return {0, 0, 0, 0, 0};
  }
}

class Canvas {
 public:
  Canvas() : rgba_(static_cast<size_t>(kWidth) * kHeight * 4) { fill(0, 0, kWidth, kHeight, kBackground); }

  void fill(int x0, int y0, int w, int h, Color c) {
    for (int y = std::max(y0, 0); y < std::min(y0 + h, kHeight); ++y) {
      for (int x = std::max(x0, 0); x < std::min(x0 + w, kWidth); ++x) {
        uint8_t* p = &rgba_[(static_cast<size_t>(y) * kWidth + static_cast<size_t>(x)) * 4];
        p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
      }
    }
  }

  /// Upper-case text with its top-left at (x, y); returns the x after it.
  int text(int x, int y, std::string_view s, Color c) {
    for (const char raw : s) {
      const char ch = (raw >= 'a' && raw <= 'z') ? static_cast<char>(raw - 'a' + 'A') : raw;
      const std::array<uint8_t, 5> rows = glyph(ch);
      for (int row = 0; row < 5; ++row) {
        for (int col = 0; col < 3; ++col) {
          if ((rows[static_cast<size_t>(row)] >> (2 - col)) & 1) {
            fill(x + col * kScale, y + row * kScale, kScale, kScale, c);
          }
        }
      }
      x += 4 * kScale;
    }
    return x;
  }

  std::vector<uint8_t> take() { return std::move(rgba_); }

 private:
  std::vector<uint8_t> rgba_;
};

std::string_view format_ms(char* buffer, size_t size, double ms) {
  const int n = std::snprintf(buffer, size, ms < 10.0 ? "%.2f" : "%.1f", ms);
  return {buffer, n > 0 ? static_cast<size_t>(n) : 0};
}

}  // namespace

LatencyChart draw_latency_chart(std::span<const engine::FrameReport> frames) {
  Canvas canvas;
  char line[96];
  std::snprintf(line, sizeof line, "GAZELIGHT RUN - %zu FRAMES - LATENCY (MS)", frames.size());
  canvas.text(16, 12, line, kText);
  canvas.fill(16, 30, 12, 10, kP50);
  canvas.text(34, 30, "P50", kText);
  canvas.fill(80, 30, 12, 10, kP99);
  canvas.text(98, 30, "P99", kText);

  using Field = double engine::FrameReport::*;
  constexpr size_t kStages = 7;
  const std::pair<const char*, Field> stages[kStages] = {
      {"POSE", &engine::FrameReport::pose_ms},
      {"SCENE", &engine::FrameReport::scene_ms},
      {"CONTROLLERS", &engine::FrameReport::controllers_ms},
      {"LIGHTING", &engine::FrameReport::lighting_ms},
      {"RASTER", &engine::FrameReport::raster_ms},
      {"PRESENT", &engine::FrameReport::present_ms},
      {"MOTION-TO-PHOTON", &engine::FrameReport::motion_to_photon_ms},
  };
  std::array<engine::Percentiles, kStages> rows{};
  std::vector<double> values(frames.size());
  double scale_max = 0.0;
  for (size_t s = 0; s < kStages; ++s) {
    for (size_t i = 0; i < frames.size(); ++i) values[i] = frames[i].*stages[s].second;
    rows[s] = engine::percentiles(values);
    scale_max = std::max(scale_max, rows[s].p99);
  }
  if (!(scale_max > 0.0)) scale_max = 1.0;

  // Stage bars: p99 behind, p50 in front, both scaled to the largest p99.
  constexpr int kBarX = 160, kBarWidth = 400, kRowHeight = 24, kFirstRow = 52;
  for (size_t s = 0; s < kStages; ++s) {
    const int y = kFirstRow + static_cast<int>(s) * kRowHeight;
    canvas.text(16, y + 4, stages[s].first, kText);
    const auto length = [&](double ms) { return static_cast<int>(std::lround(ms / scale_max * kBarWidth)); };
    canvas.fill(kBarX, y, std::max(length(rows[s].p99), 1), 8, kP99);
    canvas.fill(kBarX, y + 9, std::max(length(rows[s].p50), 1), 8, kP50);
    char p50[24], p99[24];
    std::snprintf(line, sizeof line, "%s / %s", format_ms(p50, sizeof p50, rows[s].p50).data(),
                  format_ms(p99, sizeof p99, rows[s].p99).data());
    canvas.text(kBarX + kBarWidth + 10, y + 4, line, kText);
  }

  // Motion-to-photon histogram from 0 to 1.25 × its p99 (later frames pile into the last bin).
  constexpr int kHistX = 40, kHistY = 250, kHistWidth = 640, kHistHeight = 130;
  constexpr size_t kBins = 64;
  canvas.text(16, kHistY - 20, "MOTION-TO-PHOTON HISTOGRAM (FRAMES PER BIN)", kText);
  for (size_t i = 0; i < frames.size(); ++i) values[i] = frames[i].motion_to_photon_ms;
  const double range_ms = std::max(rows.back().p99 * 1.25, 1.0);
  const std::vector<uint32_t> counts = engine::histogram(values, range_ms, kBins);
  const uint32_t tallest = std::max<uint32_t>(1, *std::max_element(counts.begin(), counts.end()));
  const int bin_width = kHistWidth / static_cast<int>(kBins);
  for (size_t b = 0; b < kBins; ++b) {
    const int h = static_cast<int>(std::lround(static_cast<double>(counts[b]) / tallest * kHistHeight));
    canvas.fill(kHistX + static_cast<int>(b) * bin_width, kHistY + kHistHeight - h, bin_width - 1, h, kP50);
  }
  canvas.fill(kHistX, kHistY + kHistHeight, kHistWidth, 1, kAxis);
  canvas.text(kHistX, kHistY + kHistHeight + 6, "0", kText);
  char range[24];
  std::snprintf(line, sizeof line, "%s MS", format_ms(range, sizeof range, range_ms).data());
  canvas.text(kHistX + kHistWidth - 60, kHistY + kHistHeight + 6, line, kText);
  std::snprintf(line, sizeof line, "%u", tallest);
  canvas.text(4, kHistY, line, kText);

  return LatencyChart{kWidth, kHeight, canvas.take()};
}

}  // namespace gazelight::apps
