// Parsing the scene file's "scene_graph" section (scene_graph_desc.hpp).
#include "gazelight/scene/scene_graph_desc.hpp"
#include "json_reader.hpp"
#include "scene_parsers.hpp"

namespace gazelight::scene {
namespace {

using detail::ObjectReader;
using nlohmann::json;

class SceneGraphParser {
 public:
  explicit SceneGraphParser(const std::string& path) : reader_(path), path_(path) {}

  SceneGraphDesc parse(const json& root) {
    SceneGraphDesc desc;
    if (!root.is_object() || !root.contains("scene_graph")) return desc;
    const ObjectReader top(
        reader_, root["scene_graph"], "/scene_graph",
        {"nodes", "lights", "luminous", "head_lamp", "beams", "flares", "head_path", "duration"});
    for_each(top, "nodes", [&](const json& v, const std::string& p) { desc.nodes.push_back(node(v, p)); });
    for_each(top, "lights", [&](const json& v, const std::string& p) { desc.lights.push_back(light(v, p)); });
    for_each(top, "luminous", [&](const json& v, const std::string& p) {
      const ObjectReader o(reader_, v, p, {"object", "c1"});
      desc.luminous.push_back({name(o, "object"), o.number_or("c1", 5.0f, detail::kAnyCoordinate), p});
    });
    for_each(top, "beams", [&](const json& v, const std::string& p) {
      const ObjectReader o(reader_, v, p, {"object", "light"});
      desc.beams.push_back(
          {name(o, "object"), reader_.integer(o.require("light"), o.path_of("light"), 0, 7), p});
    });
    for_each(top, "flares", [&](const json& v, const std::string& p) { desc.flares.push_back(flare(v, p)); });
    if (const json* lamp = top.find("head_lamp")) {
      const ObjectReader o(reader_, *lamp, top.path_of("head_lamp"),
                           {"diffuse", "ambient", "spot_cutoff", "spot_exponent"});
      HeadLampDesc h;
      if (const json* c = o.find("diffuse")) h.diffuse = reader_.color(*c, o.path_of("diffuse"));
      if (const json* c = o.find("ambient")) h.ambient = reader_.color(*c, o.path_of("ambient"));
      h.spot_cutoff_deg = o.number_or("spot_cutoff", 90.0f, {0.0, 90.0});
      h.spot_exponent = o.number_or("spot_exponent", 0.0f, {0.0, 128.0});
      desc.head_lamp = h;
    }
    if (const json* head = top.find("head_path")) {
      const std::string file = reader_.string(*head, top.path_of("head_path"));
      if (file.empty()) reader_.fail(top.path_of("head_path"), "expected a file name, got an empty string");
      desc.head_path = (std::filesystem::path(path_).parent_path() / file).string();
    }
    if (const json* duration = top.find("duration")) {
      desc.duration_s = reader_.number(*duration, top.path_of("duration"), detail::kPositive);
    }
    return desc;
  }

 private:
  template <typename Fn>
  void for_each(const ObjectReader& top, std::string_view key, Fn&& fn) {
    const json* array = top.find(key);
    if (array == nullptr) return;
    if (!array->is_array()) {
      reader_.fail(top.path_of(key), "expected an array, got " + detail::describe(*array));
    }
    for (size_t i = 0; i < array->size(); ++i) fn((*array)[i], detail::child_path(top.path_of(key), i));
  }

  std::string name(const ObjectReader& o, std::string_view key) {
    std::string value = reader_.string(o.require(key), o.path_of(key));
    if (value.empty()) reader_.fail(o.path_of(key), "expected a non-empty name");
    return value;
  }

  NodeDesc node(const json& value, const std::string& path) {
    const ObjectReader o(reader_, value, path, {"name", "parent", "transform", "orbit", "spin", "swing"});
    NodeDesc n;
    n.json_path = path;
    n.name = name(o, "name");
    if (o.has("parent")) n.parent = name(o, "parent");
    if (const json* t = o.find("transform")) {
      const ObjectReader tr(reader_, *t, o.path_of("transform"), {"translate", "rotate_deg", "scale"});
      if (const json* v = tr.find("translate"))
        n.transform.translate = reader_.vec3(*v, tr.path_of("translate"), detail::kAnyCoordinate);
      if (const json* v = tr.find("rotate_deg"))
        n.transform.rotate_deg = reader_.vec3(*v, tr.path_of("rotate_deg"), detail::kAnyCoordinate);
      if (const json* v = tr.find("scale"))
        n.transform.scale = reader_.vec3(*v, tr.path_of("scale"), detail::kPositive);
    }
    if (const json* orbit = o.find("orbit")) {
      const ObjectReader a(reader_, *orbit, o.path_of("orbit"),
                           {"centre", "radius", "period", "height", "phase"});
      OrbitAnimation anim;
      if (const json* c = a.find("centre"))
        anim.centre = reader_.vec3(*c, a.path_of("centre"), detail::kAnyCoordinate);
      anim.radius = a.number_or("radius", 1.0f, {0.0, 1e6});
      anim.period_s = a.number_or("period", 10.0f, {-1e6, 1e6});
      // Negative: clockwise seen from above.
      if (anim.period_s == 0.0f) reader_.fail(a.path_of("period"), "expected a non-zero period");
      anim.height = a.number_or("height", 0.0f, detail::kAnyCoordinate);
      anim.phase_deg = a.number_or("phase", 0.0f, detail::kAnyCoordinate);
      n.orbit = anim;
    }
    if (const json* spin = o.find("spin")) {
      const ObjectReader a(reader_, *spin, o.path_of("spin"), {"axis", "period", "phase"});
      SpinAnimation anim;
      if (const json* c = a.find("axis"))
        anim.axis = reader_.vec3(*c, a.path_of("axis"), detail::kAnyCoordinate);
      if (anim.axis == glm::vec3(0.0f)) reader_.fail(a.path_of("axis"), "expected a non-zero axis");
      anim.period_s = a.number_or("period", 10.0f, {-1e6, 1e6});
      if (anim.period_s == 0.0f) reader_.fail(a.path_of("period"), "expected a non-zero period");
      anim.phase_deg = a.number_or("phase", 0.0f, detail::kAnyCoordinate);
      n.spin = anim;
    }
    if (const json* swing = o.find("swing")) {
      const ObjectReader a(reader_, *swing, o.path_of("swing"), {"axis", "amplitude", "period", "phase"});
      SwingAnimation anim;
      if (const json* c = a.find("axis"))
        anim.axis = reader_.vec3(*c, a.path_of("axis"), detail::kAnyCoordinate);
      if (anim.axis == glm::vec3(0.0f)) reader_.fail(a.path_of("axis"), "expected a non-zero axis");
      anim.amplitude_deg = a.number_or("amplitude", 0.0f, {-360.0, 360.0});
      anim.period_s = a.number_or("period", 10.0f, detail::kPositive);
      anim.phase_deg = a.number_or("phase", 0.0f, detail::kAnyCoordinate);
      n.swing = anim;
    }
    return n;
  }

  FlareDesc flare(const json& value, const std::string& path) {
    const ObjectReader o(
        reader_, value, path,
        {"light", "color", "gain", "core_deg", "radius_deg", "facing_exponent", "rays", "ray_length_deg"});
    FlareDesc f;
    f.json_path = path;
    f.light = reader_.integer(o.require("light"), o.path_of("light"), 0, 7);
    if (const json* c = o.find("color")) f.color = glm::vec3(reader_.color(*c, o.path_of("color")));
    f.gain = o.number_or("gain", 1.0f, {0.0, 1e3});
    f.radius_deg = o.number_or("radius_deg", 30.0f, {0.0, 80.0, true, false});
    f.core_deg = o.number_or("core_deg", 1.0f, {0.0, 80.0, true, false});
    if (f.core_deg >= f.radius_deg) reader_.fail(o.path_of("core_deg"), "must be smaller than radius_deg");
    f.facing_exponent = o.number_or("facing_exponent", 4.0f, {0.0, 128.0});
    f.rays = o.integer_or("rays", 0, 0, 16);
    f.ray_length_deg = o.number_or("ray_length_deg", 6.0f, {0.0, 80.0});
    return f;
  }

  LightAttachmentDesc light(const json& value, const std::string& path) {
    const ObjectReader o(reader_, value, path, {"light", "parent", "controller"});
    LightAttachmentDesc l;
    l.json_path = path;
    l.light = reader_.integer(o.require("light"), o.path_of("light"), 0, 7);
    if (o.has("parent")) l.parent = name(o, "parent");
    if (const json* c = o.find("controller")) {
      const std::string cpath = o.path_of("controller");
      if (!c->is_object() || !c->contains("type")) reader_.fail(cpath, "expected an object with a \"type\"");
      const std::string type = reader_.string((*c)["type"], detail::child_path(cpath, "type"));
      if (type == "gaze") {
        const ObjectReader g(reader_, *c, cpath, {"type", "gain", "dsc_min"});
        l.controller = ControllerType::kGaze;
        l.gain = g.number_or("gain", 1.0f, detail::kAnyCoordinate);
        l.dsc_min = g.number_or("dsc_min", 0.13165249758739583f, detail::kPositive);
      } else if (type == "beam") {
        const ObjectReader b(reader_, *c, cpath, {"type", "dist_min", "dist_max", "c0", "c1", "c2"});
        l.controller = ControllerType::kBeam;
        l.dist_min = b.number_or("dist_min", 1.0f, {0.0, 1e6});
        l.dist_max = b.number_or("dist_max", 10.0f, {0.0, 1e6});
        if (l.dist_max < l.dist_min) reader_.fail(cpath, "dist_max is smaller than dist_min");
        l.c0 = b.number_or("c0", 5.0f, detail::kAnyCoordinate);
        l.c1 = b.number_or("c1", 5.0f, detail::kAnyCoordinate);
        l.c2 = b.number_or("c2", 6.0f, detail::kAnyCoordinate);
      } else {
        reader_.fail(detail::child_path(cpath, "type"),
                     "expected \"gaze\" or \"beam\", got \"" + type + "\"");
      }
    }
    return l;
  }

  detail::JsonReader reader_;
  std::string path_;
};

}  // namespace

SceneGraphDesc detail::parse_scene_graph_root(const json& root, const std::string& path) {
  return SceneGraphParser(path).parse(root);
}

Result<SceneGraphDesc> parse_scene_graph(const std::string& text, const std::string& path) {
  return detail::catch_load_errors(path, "load scene graph", [&] {
    return detail::parse_scene_graph_root(detail::parse_json_text(text, path), path);
  });
}

Result<SceneGraphDesc> load_scene_graph(const std::string& path) {
  Result<std::string> text = detail::read_scene_text(path);
  if (!text.ok()) return text.error();
  return parse_scene_graph(text.value(), path);
}

}  // namespace gazelight::scene
