#include "reference_scene.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace gazelight::bench {
namespace {

void add_sphere(ReferenceScene& scene, int slices, int stacks, float radius, const glm::vec3& centre) {
  const auto base = static_cast<uint32_t>(scene.positions.size());
  for (int stack = 0; stack <= stacks; ++stack) {
    const float phi = static_cast<float>(M_PI) * static_cast<float>(stack) / static_cast<float>(stacks);
    for (int slice = 0; slice <= slices; ++slice) {
      const float theta =
          2.0f * static_cast<float>(M_PI) * static_cast<float>(slice) / static_cast<float>(slices);
      const glm::vec3 n(std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta));
      scene.positions.push_back(centre + radius * n);
      scene.colors.emplace_back(0.5f + 0.5f * n.x, 0.5f + 0.5f * n.y, 0.5f + 0.5f * n.z, 1.0f);
    }
  }
  const auto row = static_cast<uint32_t>(slices + 1);
  for (uint32_t stack = 0; stack < static_cast<uint32_t>(stacks); ++stack) {
    for (uint32_t slice = 0; slice < static_cast<uint32_t>(slices); ++slice) {
      const uint32_t a = base + stack * row + slice;
      const uint32_t b = a + row;
      scene.indices.insert(scene.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  }
}

void add_grid(ReferenceScene& scene, int cells, float size, float height) {
  const auto base = static_cast<uint32_t>(scene.positions.size());
  for (int z = 0; z <= cells; ++z) {
    for (int x = 0; x <= cells; ++x) {
      const float u = static_cast<float>(x) / static_cast<float>(cells);
      const float v = static_cast<float>(z) / static_cast<float>(cells);
      scene.positions.emplace_back((u - 0.5f) * size, height, (v - 0.5f) * size);
      const float checker = ((x + z) % 2 == 0) ? 0.8f : 0.3f;
      scene.colors.emplace_back(checker * u, checker, checker * v, 1.0f);
    }
  }
  const auto row = static_cast<uint32_t>(cells + 1);
  for (uint32_t z = 0; z < static_cast<uint32_t>(cells); ++z) {
    for (uint32_t x = 0; x < static_cast<uint32_t>(cells); ++x) {
      const uint32_t a = base + z * row + x;
      const uint32_t b = a + row;
      scene.indices.insert(scene.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
}

}  // namespace

ReferenceScene make_reference_scene(int width, int height) {
  ReferenceScene scene;
  add_sphere(scene, 64, 32, 1.0f, {0.0f, 0.0f, 0.0f});
  add_grid(scene, 32, 8.0f, -1.0f);
  scene.view =
      glm::lookAt(glm::vec3(0.0f, 1.2f, 3.2f), glm::vec3(0.0f, -0.2f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  scene.projection = glm::perspective(glm::radians(45.0f),
                                      static_cast<float>(width) / static_cast<float>(height), 0.1f, 100.0f);
  return scene;
}

}  // namespace gazelight::bench
