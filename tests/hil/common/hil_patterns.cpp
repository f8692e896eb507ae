#include "hil_patterns.hpp"

#include <array>
#include <regex>

#include "gazelight/hmd/sync_code.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "gazelight/raster/rasterizer.hpp"

namespace gazelight::hil {

raster::ColorBuffer test_card(int width, int height, int seed) {
  raster::ColorBuffer card(width, height, raster::PixelFormat::kRgba8888);
  const raster::ColorView view = card.view();
  const auto s = static_cast<unsigned>(seed);
  card.clear({static_cast<uint8_t>(20 + s * 37 % 60), static_cast<uint8_t>(30 + s * 53 % 60),
              static_cast<uint8_t>(40 + s * 71 % 60), 255});
  constexpr std::array<raster::Rgba8, 8> kBars{{{255, 255, 255, 255},
                                                {255, 255, 0, 255},
                                                {0, 255, 255, 255},
                                                {0, 255, 0, 255},
                                                {255, 0, 255, 255},
                                                {255, 0, 0, 255},
                                                {0, 0, 255, 255},
                                                {16, 16, 16, 255}}};
  for (int i = 0; i < 8; ++i) {
    const raster::Rgba8 bar = kBars[(static_cast<unsigned>(i) + s) % 8];
    platform::fill_rect(view, width * i / 8, 0, width * (i + 1) / 8 - width * i / 8, height / 3, bar);
  }
  // Three smooth-shaded triangles through the rasterizer: content no fill pattern could fake.
  raster::RenderState state;
  state.viewport = {0, 0, width, height};
  state.depth_test = false;
  std::array<raster::ClipVertex, 9> vertices{};
  for (int t = 0; t < 3; ++t) {
    const float shift = static_cast<float>((s + static_cast<unsigned>(t) * 3) % 7) * 0.08f - 0.25f;
    const float x0 = -0.9f + 0.6f * static_cast<float>(t) + shift;
    vertices[static_cast<size_t>(t) * 3 + 0].clip = {x0, -0.9f, 0.0f, 1.0f};
    vertices[static_cast<size_t>(t) * 3 + 1].clip = {x0 + 0.55f, -0.85f, 0.0f, 1.0f};
    vertices[static_cast<size_t>(t) * 3 + 2].clip = {x0 + 0.2f, 0.25f + shift, 0.0f, 1.0f};
    vertices[static_cast<size_t>(t) * 3 + 0].color = {1.0f, 0.2f, 0.1f, 1.0f};
    vertices[static_cast<size_t>(t) * 3 + 1].color = {0.1f, 1.0f, 0.3f, 1.0f};
    vertices[static_cast<size_t>(t) * 3 + 2].color = {0.2f, 0.3f, 1.0f, 1.0f};
  }
  raster::RenderTarget target;
  target.color = view;
  raster::draw_triangles(state, vertices, target);
  const raster::Rgba8 white{255, 255, 255, 255};
  platform::fill_rect(view, 0, 0, width, 1, white);
  platform::fill_rect(view, 0, height - 1, width, 1, white);
  platform::fill_rect(view, 0, 0, 1, height, white);
  platform::fill_rect(view, width - 1, 0, 1, height, white);
  return card;
}

raster::ColorBuffer eye_image(int width, int height, hmd::Eye eye) {
  return test_card(width, height, eye == hmd::Eye::kLeft ? 11 : 22);
}

raster::ColorBuffer side_by_side_frame(int eye_width, int eye_height) {
  raster::ColorBuffer frame(2 * eye_width, eye_height, raster::PixelFormat::kRgba8888);
  raster::ColorBuffer left = eye_image(eye_width, eye_height, hmd::Eye::kLeft);
  raster::ColorBuffer right = eye_image(eye_width, eye_height, hmd::Eye::kRight);
  platform::blit(left.view(), frame.view(), 0, 0);
  platform::blit(right.view(), frame.view(), eye_width, 0);
  return frame;
}

raster::ColorBuffer frame_sequential_frame(int width, int height, hmd::Eye eye) {
  raster::ColorBuffer frame = eye_image(width, height, eye);
  hmd::draw_sync_code(frame.view(), eye);
  return frame;
}

std::string kms_mode_dump(int width, int height) {
  return "kms-mode-" + std::to_string(width) + "x" + std::to_string(height);
}

std::string frame_sequential_dump(const std::string& backend, int frame, hmd::Eye eye) {
  return backend + "-fs-5dt-" + std::to_string(frame) + (eye == hmd::Eye::kLeft ? "-left" : "-right");
}

std::optional<raster::ColorBuffer> expected_dump(const std::string& name) {
  std::smatch match;
  static const std::regex mode(R"(kms-mode-(\d+)x(\d+))");
  static const std::regex sequential(R"((kms|fbdev)-fs-5dt-\d+-(left|right))");
  if (std::regex_match(name, match, mode)) {
    const int w = std::stoi(match[1]);
    const int h = std::stoi(match[2]);
    return test_card(w, h, w + h);
  }
  if (name == "kms-sbs-v8" || name == "fbdev-sbs-v8") return side_by_side_frame(640, 480);
  // Two heads: frame 0 has each eye on its own card, frame 1 the eyes swapped.
  if (name == "kms-2head-0-left" || name == "kms-2head-1-right") return eye_image(640, 480, hmd::Eye::kLeft);
  if (name == "kms-2head-0-right" || name == "kms-2head-1-left") return eye_image(640, 480, hmd::Eye::kRight);
  if (std::regex_match(name, match, sequential)) {
    return frame_sequential_frame(800, 600, match[2] == "left" ? hmd::Eye::kLeft : hmd::Eye::kRight);
  }
  return std::nullopt;
}

const std::vector<ModeCase>& kms_mode_cases() {
  static const std::vector<ModeCase> cases{{640, 480}, {800, 600}, {1280, 480}, {1600, 600}};
  return cases;
}

}  // namespace gazelight::hil
