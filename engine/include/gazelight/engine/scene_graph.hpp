// The scene graph: every scene object is a node (node i = object i), followed by the group nodes
// the "scene_graph" section adds. Each node has a local transform, an optional animation and a
// parent (another node or the world). update(t) evaluates every world matrix from t alone, parents
// before children, so nothing compounds across frames.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gazelight/core/result.hpp"
#include "gazelight/scene/scene.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"

namespace gazelight::engine {

/// Parent index of a node attached directly to the world.
inline constexpr int kWorldParent = -1;

/// The node's local matrix at time t:
/// T(orbit position) · base · R(spin angle about the node's own axis) · R(swing angle about its axis).
glm::mat4 animated_local_matrix(const glm::mat4& base, const std::optional<scene::OrbitAnimation>& orbit,
                                const std::optional<scene::SpinAnimation>& spin, double t,
                                const std::optional<scene::SwingAnimation>& swing = std::nullopt);

class SceneGraph {
 public:
  /// Builds the graph; fails naming the file and JSON path for an unknown parent, a node name
  /// given twice, a group node with no name, or a cycle of parents.
  static Result<SceneGraph> build(const scene::Scene& scene, const scene::SceneGraphDesc& desc);

  /// Evaluates every node's world matrix at time t (seconds). Allocates nothing.
  void update(double t);

  size_t size() const { return parent_.size(); }
  const glm::mat4& world(size_t node) const { return world_[node]; }
  /// Every node's world matrix; the scene's objects are nodes 0 … object count − 1.
  std::span<const glm::mat4> worlds() const { return world_; }
  int parent(size_t node) const { return parent_[node]; }
  /// The node of a name (an object's or a group node's), or −1.
  int find(const std::string& name) const;

 private:
  std::vector<int> parent_;
  std::vector<glm::mat4> base_local_;
  std::vector<std::optional<scene::OrbitAnimation>> orbit_;
  std::vector<std::optional<scene::SpinAnimation>> spin_;
  std::vector<std::optional<scene::SwingAnimation>> swing_;
  /// Parents before children.
  std::vector<uint32_t> order_;
  std::vector<glm::mat4> world_;
  std::map<std::string, int> node_of_name_;
};

}  // namespace gazelight::engine
