// `gazelight light-eval`: exact per-vertex lighting results, JSON in (stdin or --in FILE), JSON out.
// Everything is in eye coordinates (the modelview is the identity). See docs/lighting.md.
#include <charconv>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cmd_light_eval.hpp"
#include "gazelight/lighting/batch.hpp"
#include "gazelight/platform/json_text.hpp"
#include "gazelight/scene/lighting_json.hpp"
#include "text_input.hpp"

namespace gazelight::apps {
namespace {

using nlohmann::json;

struct Request {
  lighting::Path path = lighting::Path::kFloat;
  lighting::SurfaceState surface;
  lighting::NormalMode normal_mode = lighting::NormalMode::kAsIs;
  std::vector<lighting::Light> lights;
  // Structure of arrays, as the batch API takes them.
  std::vector<float> x, y, z, nx, ny, nz, r, g, b, a;
  std::vector<uint8_t> back_facing;
};

Status read_vertex(const json& node, const std::string& path, Request& request) {
  if (!node.is_object()) return Error{path + ": expected an object, got " + std::string(node.type_name())};
  float position[3] = {0.0f, 0.0f, 0.0f};
  float normal[3] = {0.0f, 0.0f, 1.0f};       // GL's current normal
  float color[4] = {1.0f, 1.0f, 1.0f, 1.0f};  // GL's current colour
  bool front_facing = true;
  for (const auto& item : node.items()) {
    const std::string& key = item.key();
    const json& value = item.value();
    const std::string here = path + "/" + key;
    float* target = key == "position" ? position
                    : key == "normal" ? normal
                    : key == "color"  ? color
                                      : nullptr;
    if (key == "front_facing") {
      if (!value.is_boolean()) return Error{here + ": expected true or false"};
      front_facing = value.get<bool>();
      continue;
    }
    if (target == nullptr) {
      return Error{path + ": unknown key \"" + key + "\" (expected position, normal, color, front_facing)"};
    }
    const size_t size = key == "color" ? 4 : 3;
    if (!value.is_array() || value.size() != size) {
      return Error{here + ": expected an array of " + std::to_string(size) + " numbers"};
    }
    for (size_t i = 0; i < size; ++i) {
      if (!value[i].is_number()) return Error{here + "/" + std::to_string(i) + ": expected a number"};
      target[i] = static_cast<float>(value[i].get<double>());
      if (!std::isfinite(target[i])) return Error{here + "/" + std::to_string(i) + ": not a finite float"};
    }
  }
  request.x.push_back(position[0]);
  request.y.push_back(position[1]);
  request.z.push_back(position[2]);
  request.nx.push_back(normal[0]);
  request.ny.push_back(normal[1]);
  request.nz.push_back(normal[2]);
  request.r.push_back(color[0]);
  request.g.push_back(color[1]);
  request.b.push_back(color[2]);
  request.a.push_back(color[3]);
  request.back_facing.push_back(front_facing ? 0 : 1);
  return {};
}

Result<Request> parse_request(const json& document) {
  if (!document.is_object()) return Error{"/: expected an object, got " + std::string(document.type_name())};
  Request request;
  for (const auto& item : document.items()) {
    const std::string& key = item.key();
    const json& value = item.value();
    const std::string path = "/" + key;
    if (key == "path") {
      if (value == "float") {
        request.path = lighting::Path::kFloat;
      } else if (value == "float-scalar") {
        request.path = lighting::Path::kFloatScalar;
      } else if (value == "fixed") {
        request.path = lighting::Path::kFixed;
      } else {
        return Error{"/path: expected \"float\", \"float-scalar\" or \"fixed\", got " + value.dump()};
      }
    } else if (key == "light_model") {
      Result<lighting::LightModel> model = scene::parse_light_model(value, path);
      if (!model) return model.error();
      request.surface.model = *model;
    } else if (key == "material" || key == "back_material") {
      Result<lighting::MaterialFace> face = scene::parse_material_face(value, path);
      if (!face) return face.error();
      (key == "material" ? request.surface.material.front : request.surface.material.back) = *face;
    } else if (key == "color_material") {
      Result<lighting::ColorMaterial> cm = scene::parse_color_material(value, path);
      if (!cm) return cm.error();
      request.surface.color_material = *cm;
    } else if (key == "normalize") {
      if (!value.is_boolean()) return Error{"/normalize: expected true or false"};
      request.normal_mode =
          value.get<bool>() ? lighting::NormalMode::kNormalize : lighting::NormalMode::kAsIs;
    } else if (key == "lights") {
      if (!value.is_array()) return Error{"/lights: expected an array"};
      for (size_t i = 0; i < value.size(); ++i) {
        Result<lighting::Light> light = scene::parse_light(value[i], "/lights/" + std::to_string(i), i == 0);
        if (!light) return light.error();
        request.lights.push_back(*light);
      }
    } else if (key == "vertices") {
      if (!value.is_array()) return Error{"/vertices: expected an array"};
      for (size_t i = 0; i < value.size(); ++i) {
        if (Status s = read_vertex(value[i], "/vertices/" + std::to_string(i), request); !s) return s.error();
      }
    } else {
      return Error{
          "/: unknown key \"" + key +
          "\" (expected path, light_model, material, back_material, lights, vertices, color_material, "
          "normalize)"};
    }
  }
  return request;
}

void append_float(std::string& out, float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest round trip
  out.append(buffer, result.ptr);
}

std::string format_output(const std::vector<float>* primary, const std::vector<float>* secondary, size_t n) {
  std::string out = "{\"colors\": [";
  for (size_t i = 0; i < n; ++i) {
    out += i == 0 ? "[" : ", [";
    for (int c = 0; c < 4; ++c) {
      if (c > 0) out += ", ";
      append_float(out, primary[c][i]);
    }
    out += "]";
  }
  out += "], \"secondary\": [";
  for (size_t i = 0; i < n; ++i) {
    out += i == 0 ? "[" : ", [";
    for (int c = 0; c < 3; ++c) {
      if (c > 0) out += ", ";
      append_float(out, secondary[c][i]);
    }
    out += "]";
  }
  out += "]}\n";
  return out;
}

}  // namespace

int run_light_eval(const LightEvalOptions& options) {
  const std::string source = input_name(options.input_file);
  const Result<std::string> text = read_text_input(options.input_file);
  if (!text) {
    std::cerr << "light-eval: " << text.error().message << "\n";
    return kExitBadInput;
  }
  Result<json> parsed = platform::parse_json_text(*text, source);
  if (!parsed) {
    std::cerr << "light-eval: " << parsed.error().message << "\n";
    return kExitBadInput;
  }
  const json document = std::move(parsed).value();
  Result<Request> request = parse_request(document);
  if (!request) {
    std::cerr << "light-eval: " << source << ": " << request.error().message << "\n";
    return kExitBadInput;
  }
  lighting::PreparedLighting prepared;
  if (Status s = prepared.prepare(request->surface, request->lights); !s) {
    std::cerr << "light-eval: " << source << ": " << s.error().message << "\n";
    return kExitBadInput;
  }
  const size_t n = request->x.size();
  std::vector<float> primary[4], secondary[3];
  for (auto& channel : primary) channel.resize(n);
  for (auto& channel : secondary) channel.resize(n);
  const lighting::VertexBatch in{request->x,  request->y,  request->z,          request->nx,
                                 request->ny, request->nz, request->r,          request->g,
                                 request->b,  request->a,  request->back_facing};
  const lighting::LitBatch out{primary[0],   primary[1],   primary[2],  primary[3],
                               secondary[0], secondary[1], secondary[2]};
  const lighting::NormalTransform normals =
      lighting::NormalTransform::from_modelview(glm::mat4(1.0f), request->normal_mode);
  if (!lighting::light_vertices(prepared, request->path, normals, in, out)) {
    std::cerr << "light-eval: internal error: mismatched vertex arrays\n";
    return kExitFailure;
  }
  const std::string output = format_output(primary, secondary, n);
  std::fwrite(output.data(), 1, output.size(), stdout);
  std::fflush(stdout);
  return kExitOk;
}

}  // namespace gazelight::apps
