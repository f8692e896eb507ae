#include "gazelight/engine/frame_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "gazelight/engine/effective_lights.hpp"
#include "gazelight/lighting/transform.hpp"
#include "gazelight/scene/mesh.hpp"
#include "gazelight/scene/scene_file.hpp"

namespace gazelight::engine {
namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

uint8_t to_byte(float channel) {
  return static_cast<uint8_t>(std::lround(std::clamp(channel, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

FrameLoop::FrameLoop(std::shared_ptr<scene::Scene> scene, SceneGraph graph, HeadPath head_path)
    : shared_scene_(std::move(scene)),
      scene_(*shared_scene_),
      graph_(std::move(graph)),
      head_path_(std::move(head_path)),
      draw_order_(scene_),
      drawer_(scene_, 1),  // room for a head lamp
      lod_{LodSelector(scene_), LodSelector(scene_)} {}

Result<std::unique_ptr<FrameLoop>> FrameLoop::load(const std::string& path) {
  Result<scene::SceneFile> file = scene::load_scene_file(path);
  if (!file.ok()) return file.error();
  return create(std::make_shared<scene::Scene>(std::move(file.value().scene)), file.value().graph);
}

Result<std::unique_ptr<FrameLoop>> FrameLoop::create(scene::Scene scene, const scene::SceneGraphDesc& desc) {
  return create(std::make_shared<scene::Scene>(std::move(scene)), desc);
}

Result<std::unique_ptr<FrameLoop>> FrameLoop::create(std::shared_ptr<scene::Scene> scene,
                                                     const scene::SceneGraphDesc& desc) {
  Result<SceneGraph> graph = SceneGraph::build(*scene, desc);
  if (!graph.ok()) return graph.error();
  Result<HeadPath> head = HeadPath::load(desc.head_path, scene->camera);
  if (!head.ok()) return Error{scene->source_path + ": /scene_graph/head_path: " + head.error().message};
  std::unique_ptr<FrameLoop> loop(
      new FrameLoop(std::move(scene), std::move(graph.value()), std::move(head.value())));
  if (Status status = loop->configure(desc); !status.ok()) return status.error();
  return loop;
}

Status FrameLoop::configure(const scene::SceneGraphDesc& desc) {
  const std::string& file = scene_.source_path;
  const size_t light_count = scene_.lighting.lights.size();
  const size_t object_count = scene_.objects.size();
  duration_s_ = desc.duration_s.value_or(
      head_path_.duration_s() > 0.0 ? static_cast<float>(head_path_.duration_s()) : 10.0f);
  light_parent_kind_.assign(light_count, LightParent::kWorld);
  light_parent_node_.assign(light_count, kWorldParent);
  gaze_slot_.assign(light_count, -1);
  beam_slot_.assign(light_count, -1);
  intensity_.assign(light_count, 1.0f);
  std::vector<bool> attached(light_count, false);
  for (const scene::LightAttachmentDesc& a : desc.lights) {
    if (a.light < 0 || static_cast<size_t>(a.light) >= light_count) {
      return Error{file + ": " + a.json_path + "/light: the scene has " + std::to_string(light_count) +
                   " lights, no light " + std::to_string(a.light)};
    }
    const auto light = static_cast<size_t>(a.light);
    if (attached[light])
      return Error{file + ": " + a.json_path + "/light: light " + std::to_string(light) +
                   " is attached twice"};
    attached[light] = true;
    if (a.parent == "head") {
      light_parent_kind_[light] = LightParent::kHead;
    } else if (a.parent != "world") {
      const int node = graph_.find(a.parent);
      if (node < 0) return Error{file + ": " + a.json_path + "/parent: unknown node \"" + a.parent + "\""};
      light_parent_kind_[light] = LightParent::kNode;
      light_parent_node_[light] = node;
    }
    const lighting::Light& base = scene_.lighting.lights[light];
    if (a.controller == scene::ControllerType::kGaze) {
      const lighting::GazeLightKind kind = base.position.w == 0.0f     ? lighting::GazeLightKind::kDirectional
                                           : base.spot_cutoff < 180.0f ? lighting::GazeLightKind::kSpot
                                                                       : lighting::GazeLightKind::kPoint;
      gaze_slot_[light] = static_cast<int>(gaze_.size());
      gaze_light_.push_back(static_cast<uint32_t>(light));
      gaze_.add(kind, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f), a.gain, a.dsc_min);
    } else if (a.controller == scene::ControllerType::kBeam) {
      beam_slot_[light] = static_cast<int>(beams_.size());
      beam_light_.push_back(static_cast<uint32_t>(light));
      beams_.add(glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f), a.dist_min, a.dist_max, a.c0, a.c1, a.c2);
    }
  }

  luminous_.assign(object_count, 0);
  for (const scene::LuminousDesc& l : desc.luminous) {
    const int node = graph_.find(l.object);
    if (node < 0 || static_cast<size_t>(node) >= object_count) {
      return Error{file + ": " + l.json_path + "/object: no object named \"" + l.object + "\""};
    }
    const scene::Bounds bounds =
        scene::compute_bounds(scene_.meshes[scene_.objects[static_cast<size_t>(node)].mesh]);
    if (bounds.max.y - bounds.min.y > 1e-6f || bounds.max.x - bounds.min.x <= 0.0f ||
        bounds.max.z - bounds.min.z <= 0.0f) {
      return Error{file + ": " + l.json_path + "/object: \"" + l.object +
                   "\" is not a flat rectangle in its xz plane (use a grid primitive)"};
    }
    luminous_[static_cast<size_t>(node)] = 1;
    luminous_object_.push_back(static_cast<uint32_t>(node));
    luminous_bounds_.push_back(bounds);
    luminous_set_.add(glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f), 1.0f, 1.0f, l.c1);
    luminous_c1_.push_back(l.c1);
  }
  if (desc.head_lamp) {
    has_head_lamp_ = true;
    head_lamp_base_ = head_lamp_light(*desc.head_lamp);
  }

  beam_of_object_.assign(object_count, -1);
  for (const scene::BeamVisualDesc& b : desc.beams) {
    const int node = graph_.find(b.object);
    if (node < 0 || static_cast<size_t>(node) >= object_count) {
      return Error{file + ": " + b.json_path + "/object: no object named \"" + b.object + "\""};
    }
    if (static_cast<size_t>(b.light) >= light_count) {
      return Error{file + ": " + b.json_path + "/light: no light " + std::to_string(b.light)};
    }
    beam_of_object_[static_cast<size_t>(node)] = b.light;
  }

  for (const scene::FlareDesc& f : desc.flares) {
    if (static_cast<size_t>(f.light) >= light_count) {
      return Error{file + ": " + f.json_path + "/light: no light " + std::to_string(f.light)};
    }
    if (scene_.lighting.lights[static_cast<size_t>(f.light)].position.w == 0.0f) {
      return Error{file + ": " + f.json_path + "/light: light " + std::to_string(f.light) +
                   " is directional; a flare needs a lamp with a position (w = 1)"};
    }
    flares_.emplace_back(f);
  }
  flare_strength_.assign(flares_.size(), 0.0f);
  if (Status status = set_render_threads(1); !status.ok()) return Error{file + ": " + status.error().message};

  eye_lights_.resize(light_count + (has_head_lamp_ ? 1 : 0));
  // Validate the lights once (prepare() reuses its buffers afterwards, so frames allocate nothing).
  lighting::SurfaceState surface;
  surface.model = scene_.lighting.light_model.value_or(lighting::LightModel{});
  for (size_t i = 0; i < light_count; ++i) eye_lights_[i] = scene_.lighting.lights[i];
  if (has_head_lamp_) eye_lights_[light_count] = head_lamp_base_;
  lighting::PreparedLighting validation;
  if (Status status = validation.prepare(surface, eye_lights_); !status.ok()) {
    return Error{file + ": lights: " + status.error().message};
  }
  update(0.0);
  return {};
}

Status FrameLoop::set_render_threads(int threads, int helpers, int tile_size) {
  raster::TileRendererOptions options;
  options.threads = threads;
  options.helpers = helpers;
  options.tile_size = tile_size;
  // Room for a whole frame's triangles (and each flare's), so a frame flushes once before the
  // flares and once after them; clipping can add fan triangles, which at worst flush early.
  size_t triangles = 0;
  for (const scene::SceneObject& object : scene_.objects)
    triangles += scene_.meshes[object.mesh].indices.size() / 3;
  for (const LampFlare& flare : flares_) triangles += flare.indices().size() / 3;
  options.triangle_capacity = std::clamp<size_t>(triangles + triangles / 4 + 64, 1024, 65536);
  options.draw_capacity = scene_.objects.size() + flares_.size() + 8;
  Result<std::unique_ptr<raster::TileRenderer>> renderer = raster::TileRenderer::create(options);
  if (!renderer.ok()) return renderer.error();
  tiles_ = std::move(renderer.value());
  return {};
}

int FrameLoop::render_threads() const {
  return tiles_ != nullptr ? tiles_->threads() : 1;
}

void FrameLoop::rasterize(const raster::RenderState& state, std::span<const raster::ClipVertex> vertices,
                          std::span<const uint32_t> indices, const raster::RenderTarget& target,
                          raster::DrawStats* stats) {
  if (tile_binning_) {
    tiles_->submit(state, vertices, indices, stats);
  } else {
    raster::draw_triangles(state, vertices, indices, target, stats);
  }
}

void FrameLoop::update(double t) {
  graph_.update(t);
}

void FrameLoop::set_luminous_brightness(uint32_t object, float brightness) {
  for (size_t k = 0; k < luminous_object_.size(); ++k) {
    if (luminous_object_[k] == object) luminous_set_.c1[k] = luminous_c1_[k] * brightness;
  }
}

const glm::mat4& FrameLoop::parent_world(size_t light, const glm::mat4& camera_world) const {
  static const glm::mat4 kIdentity(1.0f);
  switch (light_parent_kind_[light]) {
    case LightParent::kNode:
      return graph_.world(static_cast<size_t>(light_parent_node_[light]));
    case LightParent::kHead:
      return camera_world;
    case LightParent::kWorld:
      break;
  }
  return kIdentity;
}

glm::vec4 FrameLoop::light_world_position(size_t light, const glm::mat4& camera_world) const {
  return parent_world(light, camera_world) * scene_.lighting.lights[light].position;
}

glm::vec3 FrameLoop::light_world_direction(size_t light, const glm::mat4& camera_world) const {
  return glm::normalize(glm::mat3(parent_world(light, camera_world)) *
                        scene_.lighting.lights[light].spot_direction);
}

void FrameLoop::run_controllers(const hmd::Camera& camera, const glm::mat4& view) {
  const lighting::ViewerCamera viewer{camera.position, camera.direction(), view, camera.projection_matrix()};
  // Gather the controlled lights' world positions and directions from their parents.
  for (size_t k = 0; k < gaze_light_.size(); ++k) {
    const size_t light = gaze_light_[k];
    const glm::vec4 p = light_world_position(light, camera_world_);
    const glm::vec3 d = gaze_.kind[k] == lighting::GazeLightKind::kDirectional
                            ? glm::normalize(-glm::vec3(p))
                            : light_world_direction(light, camera_world_);
    gaze_.position_x[k] = p.x, gaze_.position_y[k] = p.y, gaze_.position_z[k] = p.z;
    gaze_.direction_x[k] = d.x, gaze_.direction_y[k] = d.y, gaze_.direction_z[k] = d.z;
  }
  for (size_t k = 0; k < beam_light_.size(); ++k) {
    const size_t light = beam_light_[k];
    const glm::vec4 p = light_world_position(light, camera_world_);
    const glm::vec3 d = light_world_direction(light, camera_world_);
    beams_.position_x[k] = p.x, beams_.position_y[k] = p.y, beams_.position_z[k] = p.z;
    beams_.direction_x[k] = d.x, beams_.direction_y[k] = d.y, beams_.direction_z[k] = d.z;
  }
  for (size_t k = 0; k < luminous_object_.size(); ++k) {
    const glm::mat4& model = graph_.world(luminous_object_[k]);
    const scene::Bounds& bounds = luminous_bounds_[k];
    const glm::vec3 centre(model * glm::vec4(bounds.centre(), 1.0f));
    const glm::vec3 normal = glm::normalize(scene::normal_matrix(model) * glm::vec3(0.0f, 1.0f, 0.0f));
    luminous_set_.center_x[k] = centre.x, luminous_set_.center_y[k] = centre.y,
    luminous_set_.center_z[k] = centre.z;
    luminous_set_.normal_x[k] = normal.x, luminous_set_.normal_y[k] = normal.y,
    luminous_set_.normal_z[k] = normal.z;
    luminous_set_.half_width[k] = 0.5f * glm::length(glm::vec3(model[0])) * (bounds.max.x - bounds.min.x);
    luminous_set_.half_height[k] = 0.5f * glm::length(glm::vec3(model[2])) * (bounds.max.z - bounds.min.z);
  }
  std::fill(intensity_.begin(), intensity_.end(), 1.0f);
  head_lamp_intensity_ = 0.0f;
  if (!view_dependent_) return;
  lighting::evaluate_gaze_lights(viewer, gaze_.inputs(), gaze_.results());
  lighting::evaluate_beam_lamps(viewer, beams_.inputs(), beams_.results());
  if (!luminous_object_.empty()) {
    head_lamp_intensity_ =
        lighting::evaluate_luminous_objects(viewer, luminous_set_.inputs(), luminous_set_.visible);
  }
  for (size_t k = 0; k < gaze_light_.size(); ++k) intensity_[gaze_light_[k]] = gaze_.intensity[k];
  for (size_t k = 0; k < beam_light_.size(); ++k) intensity_[beam_light_[k]] = beams_.intensity[k];
}

void FrameLoop::render_eye(const hmd::Camera& camera, const raster::RenderTarget& target,
                           const raster::PixelRect& viewport, FrameTimings* timings, raster::DrawStats* stats,
                           const EyePass& pass) {
  FrameTimings local;
  FrameTimings& t = timings != nullptr ? *timings : local;
  const glm::mat4 view = camera.view_matrix();
  const glm::mat4 projection = camera.projection_matrix();
  camera_world_ = glm::inverse(view);

  Clock::time_point start = Clock::now();
  run_controllers(camera, view);
  // Effective colours from the base ones every frame (nothing compounds), moved to eye space as
  // glLight does with each light's parent modelview current.
  const size_t light_count = scene_.lighting.lights.size();
  for (size_t i = 0; i < light_count; ++i) {
    const glm::mat4 modelview =
        light_parent_kind_[i] == LightParent::kHead ? glm::mat4(1.0f) : view * parent_world(i, camera_world_);
    eye_lights_[i] =
        lighting::light_to_eye(scaled_light(scene_.lighting.lights[i], intensity_[i]), modelview);
  }
  if (has_head_lamp_) eye_lights_[light_count] = scaled_light(head_lamp_base_, -head_lamp_intensity_);
  // Levels of detail for this eye: the gaze is its view axis; sizes in this viewport's pixels.
  const std::span<const glm::mat4> object_worlds = graph_.worlds().first(scene_.objects.size());
  const auto selection = static_cast<size_t>(std::clamp(pass.lod_selection, 0, 1));
  lod_counts_[selection] = lod_[selection].select(
      view, projection[1][1] * static_cast<float>(viewport.height) * 0.5f, object_worlds);
  if (cull_outside_view_) lod_[selection].cull_outside_view(projection, lod_counts_[selection]);
  lod_pass_ = selection;
  const raster::PixelRect area =
      pass.scissor != nullptr ? raster::intersect(*pass.scissor, viewport) : viewport;
  t.controllers_ms += elapsed_ms(start);

  start = Clock::now();
  const glm::vec4& bg = scene_.background;
  const raster::Rgba8 background{to_byte(bg.r), to_byte(bg.g), to_byte(bg.b), to_byte(bg.a)};
  if (tile_binning_) {
    // Binned, each tile is cleared just before its triangles are drawn, while it is in cache.
    tiles_->begin(target);
    tiles_->clear(background, 1.0, area);
  } else {
    raster::clear_color(target, background, &area);
    if (target.depth.values != nullptr) raster::clear_depth(target, 1.0, &area);
  }
  const std::span<const scene::DrawItem> order = draw_order_.sort(camera.position, object_worlds);
  t.raster_ms += elapsed_ms(start);
  for (const scene::DrawItem& item : order) {
    if (cull_outside_view_ && lod_[selection].outside_view(item.object)) continue;
    if (pass.draw_within_tan_squared > 0.0f &&
        lod_[selection].beyond(item.object, pass.draw_within_tan_squared)) {
      continue;
    }
    draw_object(item.object, view, projection, target, viewport, area, t, stats);
  }
  // Glare is in the eye, over everything: last, once the depth buffer can tell whether the lamp
  // is hidden (so the binned triangles are filled first).
  start = Clock::now();
  if (tile_binning_) tiles_->flush(stats);
  draw_flares(camera, view, projection, target, viewport, area, pass.keep_flare_strengths, stats);
  if (tile_binning_) tiles_->flush(stats);
  t.raster_ms += elapsed_ms(start);
}

void FrameLoop::draw_flares(const hmd::Camera& camera, const glm::mat4& view, const glm::mat4& projection,
                            const raster::RenderTarget& target, const raster::PixelRect& viewport,
                            const raster::PixelRect& scissor, bool keep_strengths, raster::DrawStats* stats) {
  for (size_t f = 0; f < flares_.size(); ++f) {
    LampFlare& flare = flares_[f];
    const auto light = static_cast<size_t>(flare.desc().light);
    const glm::vec3 lamp(light_world_position(light, camera_world_));
    const glm::vec3 eye(view * glm::vec4(lamp, 1.0f));
    float facing = 1.0f;
    if (scene_.lighting.lights[light].spot_cutoff < 180.0f) {
      const glm::vec3 to_eye = camera.position - lamp;
      const float cosine = glm::length(to_eye) > 0.0f
                               ? glm::dot(light_world_direction(light, camera_world_), glm::normalize(to_eye))
                               : 1.0f;
      facing = std::pow(std::clamp(cosine, 0.0f, 1.0f), flare.desc().facing_exponent);
    }
    const float strength =
        keep_strengths ? flare_strength_[f]
                       : intensity_[light] * facing *
                             lamp_visibility(target.depth, viewport, projection * glm::vec4(eye, 1.0f));
    flare_strength_[f] = 0.0f;
    if (!flare.build(eye, strength, projection)) continue;
    flare_strength_[f] = strength;
    raster::RenderState state;
    state.viewport = viewport;
    state.scissor_enabled = true;
    state.scissor = scissor;
    state.cull = raster::CullMode::kNone;
    state.blend = raster::BlendMode::kAdditive;
    state.depth_test = false;
    state.depth_write = false;
    rasterize(state, flare.vertices(), flare.indices(), target, stats);
  }
}

const glm::vec4& FrameLoop::level_colour(int level) {
  static const glm::vec4 kColours[5] = {{0.35f, 0.35f, 0.38f, 1.0f},
                                        {0.25f, 0.8f, 0.3f, 1.0f},
                                        {0.95f, 0.85f, 0.2f, 1.0f},
                                        {0.95f, 0.5f, 0.15f, 1.0f},
                                        {0.85f, 0.15f, 0.15f, 1.0f}};
  return kColours[std::clamp(level, -1, 3) + 1];
}

void FrameLoop::draw_object(uint32_t index, const glm::mat4& view, const glm::mat4& projection,
                            const raster::RenderTarget& target, const raster::PixelRect& viewport,
                            const raster::PixelRect& scissor, FrameTimings& timings,
                            raster::DrawStats* stats) {
  scene::ObjectDrawOptions options;
  // Luminous objects are exempt from lighting (they are light sources, drawn as decals).
  options.lighting = luminous_[index] == 0;
  options.brightness = object_brightness(index);  // a visible beam follows its lamp
  options.level = lod_[lod_pass_].level(index);
  if (level_colours_) {
    options.lighting = false;
    const bool has_levels = !scene_.meshes[scene_.objects[index].mesh].levels.empty();
    options.flat_color = &level_colour(has_levels ? options.level : -1);
  }
  options.scissor = &scissor;
  const glm::mat4 modelview = view * graph_.world(index);

  Clock::time_point start = Clock::now();
  drawer_.light(index, modelview, eye_lights_, options);
  timings.lighting_ms += elapsed_ms(start);

  start = Clock::now();
  const scene::ObjectDraw draw = drawer_.draw(index, modelview, projection, viewport, options);
  // Binned, the triangles are set up now, so the drawer's vertices are free for the next object.
  for (const scene::DrawCall& call : draw.calls)
    rasterize(call.state, draw.vertices, call.indices, target, stats);
  timings.raster_ms += elapsed_ms(start);
}

}  // namespace gazelight::engine
