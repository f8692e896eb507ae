#include "gazelight/engine/scene_graph.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace gazelight::engine {
namespace {

// Angle in degrees of a periodic motion at time t; fmod keeps it small so long runs stay exact.
double periodic_angle_deg(double t, double period_s, double phase_deg) {
  return phase_deg + 360.0 * std::fmod(t / period_s, 1.0);
}

}  // namespace

glm::mat4 animated_local_matrix(const glm::mat4& base, const std::optional<scene::OrbitAnimation>& orbit,
                                const std::optional<scene::SpinAnimation>& spin, double t,
                                const std::optional<scene::SwingAnimation>& swing) {
  glm::mat4 local = base;
  if (spin) {
    const double angle = periodic_angle_deg(t, spin->period_s, spin->phase_deg);
    // Spins in place: about the node's own axis, inside its base transform.
    local = local *
            glm::rotate(glm::mat4(1.0f), static_cast<float>(glm::radians(angle)), glm::normalize(spin->axis));
  }
  if (swing) {
    const double phase = glm::radians(periodic_angle_deg(t, swing->period_s, swing->phase_deg));
    const double angle = swing->amplitude_deg * std::sin(phase);
    local = local * glm::rotate(glm::mat4(1.0f), static_cast<float>(glm::radians(angle)),
                                glm::normalize(swing->axis));
  }
  if (orbit) {
    const double angle = glm::radians(periodic_angle_deg(t, orbit->period_s, orbit->phase_deg));
    // Counter-clockwise seen from above (+y): +x towards −z.
    const glm::vec3 offset{orbit->radius * static_cast<float>(std::cos(angle)), orbit->height,
                           -orbit->radius * static_cast<float>(std::sin(angle))};
    local = glm::translate(glm::mat4(1.0f), orbit->centre + offset) * local;
  }
  return local;
}

Result<SceneGraph> SceneGraph::build(const scene::Scene& scene, const scene::SceneGraphDesc& desc) {
  SceneGraph graph;
  const std::string& file = scene.source_path;
  const size_t objects = scene.objects.size();
  for (size_t i = 0; i < objects; ++i) {
    const scene::SceneObject& object = scene.objects[i];
    graph.parent_.push_back(kWorldParent);
    graph.base_local_.push_back(object.transform.matrix());
    graph.orbit_.emplace_back();
    graph.spin_.emplace_back();
    graph.swing_.emplace_back();
    if (!object.name.empty()) graph.node_of_name_.emplace(object.name, static_cast<int>(i));
  }
  // Group nodes first get their index, so parents may be named before they are defined.
  std::vector<int> node_of_desc;
  for (const scene::NodeDesc& node : desc.nodes) {
    if (node.name == "world" || node.name == "head") {
      return Error{file + ": " + node.json_path + "/name: \"" + node.name + "\" is reserved"};
    }
    const int existing = graph.find(node.name);
    if (existing >= static_cast<int>(objects)) {
      return Error{file + ": " + node.json_path + "/name: node \"" + node.name + "\" is defined twice"};
    }
    if (existing >= 0) {
      node_of_desc.push_back(existing);
      continue;
    }
    const int index = static_cast<int>(graph.parent_.size());
    graph.parent_.push_back(kWorldParent);
    graph.base_local_.push_back(node.transform.matrix());
    graph.orbit_.emplace_back();
    graph.spin_.emplace_back();
    graph.swing_.emplace_back();
    graph.node_of_name_.emplace(node.name, index);
    node_of_desc.push_back(index);
  }
  std::vector<bool> configured(graph.parent_.size(), false);
  for (size_t d = 0; d < desc.nodes.size(); ++d) {
    const scene::NodeDesc& node = desc.nodes[d];
    const auto index = static_cast<size_t>(node_of_desc[d]);
    if (configured[index]) {
      return Error{file + ": " + node.json_path + "/name: node \"" + node.name + "\" is defined twice"};
    }
    configured[index] = true;
    if (node.parent != "world") {
      const int parent = graph.find(node.parent);
      if (parent < 0) {
        return Error{file + ": " + node.json_path + "/parent: unknown node \"" + node.parent +
                     "\" (expected \"world\", an object name or a node name)"};
      }
      graph.parent_[index] = parent;
    }
    graph.orbit_[index] = node.orbit;
    graph.spin_[index] = node.spin;
    graph.swing_[index] = node.swing;
  }
  // Depth-first order with cycle detection: 0 unvisited, 1 on the current chain, 2 done.
  std::vector<uint8_t> state(graph.parent_.size(), 0);
  std::vector<uint32_t> chain;
  for (size_t start = 0; start < graph.parent_.size(); ++start) {
    chain.clear();
    int node = static_cast<int>(start);
    while (node != kWorldParent && state[static_cast<size_t>(node)] == 0) {
      state[static_cast<size_t>(node)] = 1;
      chain.push_back(static_cast<uint32_t>(node));
      node = graph.parent_[static_cast<size_t>(node)];
    }
    if (node != kWorldParent && state[static_cast<size_t>(node)] == 1) {
      std::string names;
      for (const auto& [name, index] : graph.node_of_name_) {
        if (state[static_cast<size_t>(index)] != 1) continue;
        names += names.empty() ? "\"" : ", \"";
        names += name;
        names += '"';
      }
      return Error{file + ": /scene_graph/nodes: the parents of " + names + " form a cycle"};
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      state[*it] = 2;
      graph.order_.push_back(*it);
    }
  }
  graph.world_.assign(graph.parent_.size(), glm::mat4(1.0f));
  graph.update(0.0);
  return graph;
}

void SceneGraph::update(double t) {
  for (const uint32_t node : order_) {
    const glm::mat4 local =
        animated_local_matrix(base_local_[node], orbit_[node], spin_[node], t, swing_[node]);
    const int parent = parent_[node];
    world_[node] = parent == kWorldParent ? local : world_[static_cast<size_t>(parent)] * local;
  }
}

int SceneGraph::find(const std::string& name) const {
  const auto it = node_of_name_.find(name);
  return it == node_of_name_.end() ? -1 : it->second;
}

}  // namespace gazelight::engine
