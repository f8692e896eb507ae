// Generates the textures the demo scenes use (scenes/textures/*.png), deterministically, so the
// project ships no downloaded assets. Usage: gazelight_make_textures OUTPUT_DIR
// A test regenerates them and compares with the committed files.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "gazelight/platform/image_io.hpp"

namespace {

using glm::vec3;

struct Image {
  int width;
  int height;
  std::vector<uint8_t> rgba;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 255) {}
  void set(int x, int y, vec3 c, float alpha = 1.0f) {
    uint8_t* p = &rgba[(static_cast<size_t>(y) * width + x) * 4];
    const vec3 clamped = glm::clamp(c, 0.0f, 1.0f);
    p[0] = static_cast<uint8_t>(std::lround(clamped.r * 255.0f));
    p[1] = static_cast<uint8_t>(std::lround(clamped.g * 255.0f));
    p[2] = static_cast<uint8_t>(std::lround(clamped.b * 255.0f));
    p[3] = static_cast<uint8_t>(std::lround(std::clamp(alpha, 0.0f, 1.0f) * 255.0f));
  }
};

// Deterministic value noise in [0, 1] on an integer lattice, smoothly interpolated.
float lattice(int x, int y, uint32_t seed) {
  uint32_t h =
      static_cast<uint32_t>(x) * 374761393u + static_cast<uint32_t>(y) * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return static_cast<float>((h ^ (h >> 16)) & 0xFFFF) / 65535.0f;
}

float value_noise(float x, float y, uint32_t seed) {
  const int x0 = static_cast<int>(std::floor(x));
  const int y0 = static_cast<int>(std::floor(y));
  const float fx = x - static_cast<float>(x0);
  const float fy = y - static_cast<float>(y0);
  const float sx = fx * fx * (3.0f - 2.0f * fx);
  const float sy = fy * fy * (3.0f - 2.0f * fy);
  const float top = glm::mix(lattice(x0, y0, seed), lattice(x0 + 1, y0, seed), sx);
  const float bottom = glm::mix(lattice(x0, y0 + 1, seed), lattice(x0 + 1, y0 + 1, seed), sx);
  return glm::mix(top, bottom, sy);
}

float fractal_noise(float x, float y, uint32_t seed, int octaves = 4) {
  float sum = 0.0f;
  float amplitude = 0.5f;
  for (int i = 0; i < octaves; ++i) {
    sum += amplitude * value_noise(x, y, seed + static_cast<uint32_t>(i));
    x *= 2.0f;
    y *= 2.0f;
    amplitude *= 0.5f;
  }
  return sum;
}

// An office facade at night: concrete bands and a grid of windows, some lit warm, most dark.
Image office_facade() {
  Image img(256, 512);
  constexpr int kColumns = 6;
  constexpr int kFloors = 12;
  const int cell_w = img.width / kColumns;
  const int cell_h = img.height / kFloors;
  std::mt19937 rng(1999);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> lit(kColumns * kFloors);
  for (float& l : lit) l = unit(rng) < 0.38f ? 0.6f + 0.4f * unit(rng) : 0.0f;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const int column = x / cell_w;
      const int floor = y / cell_h;
      const int lx = x % cell_w;
      const int ly = y % cell_h;
      const float grain = fractal_noise(static_cast<float>(x) * 0.15f, static_cast<float>(y) * 0.15f, 5);
      vec3 c = vec3(0.16f, 0.16f, 0.18f) * (0.8f + 0.4f * grain);
      const bool glass = lx >= 5 && lx < cell_w - 5 && ly >= 8 && ly < cell_h - 6;
      if (glass) {
        const float brightness = lit[static_cast<size_t>(floor * kColumns + column)];
        if (brightness > 0.0f) {
          // Warm ceiling light, brighter towards the top of the window, a frame bar in the middle.
          const float vertical = 1.0f - 0.35f * static_cast<float>(ly - 8) / static_cast<float>(cell_h - 14);
          c = vec3(1.0f, 0.86f, 0.55f) * brightness * vertical;
          if (lx == cell_w / 2) c *= 0.3f;
        } else {
          c = vec3(0.05f, 0.07f, 0.11f) + vec3(0.03f) * grain;
        }
      }
      img.set(x, y, c);
    }
  }
  return img;
}

// A bright desert under the sun, for the TV screen (a luminous object, drawn in DECAL mode).
Image desert_sun() {
  Image img(256, 192);
  const vec3 sun_centre(180.0f, 48.0f, 0.0f);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const float fx = static_cast<float>(x);
      const float fy = static_cast<float>(y);
      const float horizon = 112.0f + 10.0f * std::sin(fx * 0.03f) + 6.0f * std::sin(fx * 0.071f + 1.0f);
      vec3 c;
      if (fy < horizon) {
        const float t = fy / horizon;
        c = glm::mix(vec3(0.35f, 0.6f, 0.95f), vec3(0.95f, 0.93f, 0.85f), t * t);
        const float d = glm::length(vec3(fx, fy, 0.0f) - sun_centre);
        c += vec3(1.0f, 0.95f, 0.8f) * (d < 16.0f ? 1.0f : std::exp(-(d - 16.0f) * 0.06f) * 0.8f);
      } else {
        const float dune = std::sin(fx * 0.05f + fy * 0.2f) * 0.5f + 0.5f;
        const float grain = fractal_noise(fx * 0.2f, fy * 0.4f, 11, 3);
        c = glm::mix(vec3(0.85f, 0.6f, 0.3f), vec3(1.0f, 0.82f, 0.5f), dune) * (0.85f + 0.3f * grain);
      }
      img.set(x, y, c);
    }
  }
  return img;
}

// Daylight through a round window: sky and clouds, fully transparent outside the circle.
Image round_window() {
  Image img(256, 256);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const float dx = (static_cast<float>(x) - 127.5f) / 127.5f;
      const float dy = (static_cast<float>(y) - 127.5f) / 127.5f;
      const float r = std::sqrt(dx * dx + dy * dy);
      const float cloud = fractal_noise(static_cast<float>(x) * 0.03f, static_cast<float>(y) * 0.05f, 23);
      vec3 c = glm::mix(vec3(0.55f, 0.78f, 1.0f), vec3(1.0f), std::clamp((cloud - 0.45f) * 3.0f, 0.0f, 1.0f));
      if (r > 0.92f) c = vec3(0.85f, 0.85f, 0.8f);  // the frame
      img.set(x, y, c, r <= 1.0f ? 1.0f : 0.0f);
    }
  }
  return img;
}

// Dark asphalt and grass for the ground around the building.
Image night_ground() {
  Image img(256, 256);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const float n = fractal_noise(static_cast<float>(x) * 0.08f, static_cast<float>(y) * 0.08f, 31);
      const bool path = (x / 64 + y / 64) % 3 == 0;
      const vec3 c =
          path ? vec3(0.22f, 0.22f, 0.24f) * (0.8f + 0.4f * n) : vec3(0.12f, 0.2f, 0.1f) * (0.7f + 0.6f * n);
      img.set(x, y, c);
    }
  }
  return img;
}

// Wood floor planks for the TV room.
Image wood_floor() {
  Image img(256, 256);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const int plank = y / 32;
      const float offset = static_cast<float>((plank * 97) % 256);
      const float grain =
          fractal_noise((static_cast<float>(x) + offset) * 0.02f, static_cast<float>(y) * 0.3f, 41, 3);
      vec3 c = glm::mix(vec3(0.45f, 0.28f, 0.15f), vec3(0.65f, 0.45f, 0.25f), grain);
      if (y % 32 == 0 || (x + plank * 80) % 256 == 0) c *= 0.5f;
      img.set(x, y, c);
    }
  }
  return img;
}

// Patterned wallpaper for the TV room.
Image wallpaper() {
  Image img(128, 128);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const float stripe = 0.5f + 0.5f * std::cos(static_cast<float>(x) * 2.0f * 3.14159265f / 32.0f);
      const float n = fractal_noise(static_cast<float>(x) * 0.1f, static_cast<float>(y) * 0.1f, 53, 2);
      const vec3 c =
          glm::mix(vec3(0.75f, 0.72f, 0.62f), vec3(0.62f, 0.66f, 0.58f), stripe) * (0.92f + 0.16f * n);
      img.set(x, y, c);
    }
  }
  return img;
}

// Checkerboard for tests and the unlit demo.
Image checker() {
  Image img(64, 64);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      img.set(x, y, ((x / 8 + y / 8) % 2 == 0) ? vec3(0.9f) : vec3(0.25f, 0.3f, 0.4f));
    }
  }
  return img;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const std::pair<const char*, std::function<Image()>> textures[] = {{"office_facade", office_facade},
                                                                     {"desert_sun", desert_sun},
                                                                     {"round_window", round_window},
                                                                     {"night_ground", night_ground},
                                                                     {"wood_floor", wood_floor},
                                                                     {"wallpaper", wallpaper},
                                                                     {"checker", checker}};
  for (const auto& [name, make] : textures) {
    const Image image = make();
    const std::string path = dir + "/" + name + ".png";
    const gazelight::Status written =
        gazelight::platform::write_png(path, image.width, image.height, image.rgba);
    if (!written) {
      std::fprintf(stderr, "gazelight_make_textures: %s\n", written.error().message.c_str());
      return 1;
    }
    std::printf("%s\n", path.c_str());
  }
  return 0;
}
