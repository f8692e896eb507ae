#include "bench_mesa.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "bench_frames.hpp"
#include "gazelight/engine/effective_lights.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/lighting/gl_state.hpp"
#include "gazelight/platform/image_io.hpp"
#include "gazelight/scene/draw_order.hpp"
#include "gazelight/scene/mesh.hpp"
#include "gazelight/scene/object_draw.hpp"
#include "gazelight/scene/scene_file.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"

namespace gazelight::apps {

// libOSMesa keeps some state allocated after OSMesaDestroyContext (Mesa 22.3, Debian 12); in the
// sanitizer build LeakSanitizer would fail every Mesa child on it. Only libOSMesa's are suppressed.
// NOLINTNEXTLINE(bugprone-reserved-identifier,readability-identifier-naming): the sanitizer's hook
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace {

// GL 1.x guarantees 8 lights (GL_MAX_LIGHTS); Mesa has exactly 8.
constexpr size_t kMaxGlLights = 8;

/// One light as glLight receives it: position and direction in world space (loaded with the view
/// matrix current, so GL moves them to eye space as the engine does), colours already scaled.
struct GlLight {
  lighting::Light light;
  bool eye_space = false;  // the head lamp: given with an identity modelview
};

/// Everything one eye of one frame needs, computed before the clock starts.
struct EyeState {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 position{0.0f};
  std::vector<GlLight> lights;
  std::vector<glm::mat4> object_world;
  std::vector<float> brightness;  // per object (FrameLoop::object_brightness())
};

GLenum depth_func(raster::DepthFunc f) {
  switch (f) {
    case raster::DepthFunc::kNever:
      return GL_NEVER;
    case raster::DepthFunc::kLess:
      return GL_LESS;
    case raster::DepthFunc::kLequal:
      return GL_LEQUAL;
    case raster::DepthFunc::kEqual:
      return GL_EQUAL;
    case raster::DepthFunc::kGreater:
      return GL_GREATER;
    case raster::DepthFunc::kGequal:
      return GL_GEQUAL;
    case raster::DepthFunc::kNotequal:
      return GL_NOTEQUAL;
    case raster::DepthFunc::kAlways:
      break;
  }
  return GL_ALWAYS;
}

GLint tex_env(raster::TexEnv env) {
  switch (env) {
    case raster::TexEnv::kReplace:
      return GL_REPLACE;
    case raster::TexEnv::kDecal:
      return GL_DECAL;
    case raster::TexEnv::kAdd:
      return GL_ADD;
    case raster::TexEnv::kBlend:
      return GL_BLEND;
    case raster::TexEnv::kModulate:
      break;
  }
  return GL_MODULATE;
}

class MesaScene {
 public:
  MesaScene(engine::FrameLoop& loop, const scene::SceneGraphDesc& desc, int eye_width, int eye_height)
      : loop_(loop), eye_width_(eye_width), eye_height_(eye_height), draw_order_(loop.scene()) {
    const scene::Scene& s = loop.scene();
    if (desc.head_lamp) {
      has_head_lamp_ = true;
      head_lamp_ = engine::head_lamp_light(*desc.head_lamp);
    }
    size_t most_colors = 0;
    for (const scene::SceneObject& object : s.objects)
      most_colors = std::max(most_colors, object.vertex_colors.size());
    scaled_colors_.resize(most_colors);
  }

  size_t gl_light_count() const { return loop_.scene().lighting.lights.size() + (has_head_lamp_ ? 1 : 0); }

  /// Runs gazelight's controllers for this eye (on a 1×1 target: only their results are used)
  /// and records what GL needs.
  void capture(double t, const hmd::Camera& camera, EyeState& out) {
    loop_.update(t);
    loop_.render_eye(camera, probe_.target(), {0, 0, 1, 1});
    const scene::Scene& s = loop_.scene();
    out.view = camera.view_matrix();
    out.projection = camera.projection_matrix();
    out.position = camera.position;
    const glm::mat4 camera_world = glm::inverse(out.view);
    out.lights.clear();
    for (size_t i = 0; i < s.lighting.lights.size(); ++i) {
      GlLight l{engine::scaled_light(s.lighting.lights[i], loop_.light_intensity(i)), false};
      l.light.position = loop_.light_world_position(i, camera_world);
      l.light.spot_direction = loop_.light_world_direction(i, camera_world);
      out.lights.push_back(l);
    }
    if (has_head_lamp_)
      out.lights.push_back({engine::scaled_light(head_lamp_, -loop_.head_lamp_intensity()), true});
    out.object_world.clear();
    out.brightness.clear();
    for (uint32_t i = 0; i < s.objects.size(); ++i) {
      out.object_world.push_back(loop_.graph().world(i));
      out.brightness.push_back(loop_.object_brightness(i));
    }
  }

  void upload_textures() {
    const scene::Scene& s = loop_.scene();
    textures_.resize(s.textures.size());
    if (!textures_.empty()) glGenTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    for (size_t i = 0; i < s.textures.size(); ++i) {
      const raster::Texture& texture = s.textures[i];
      glBindTexture(GL_TEXTURE_2D, textures_[i]);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, texture.width(), texture.height(), 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, &texture.texel(0, 0));
    }
  }

  void set_global_state() {
    const scene::Scene& s = loop_.scene();
    const lighting::LightModel model = s.lighting.light_model.value_or(lighting::LightModel{});
    lighting::load_gl_light_model(model);
    glDisable(GL_DITHER);
    glShadeModel(GL_SMOOTH);
    glFrontFace(GL_CCW);
    glEnable(GL_SCISSOR_TEST);
    glEnableClientState(GL_VERTEX_ARRAY);
    const glm::vec4& bg = s.background;
    glClearColor(bg.r, bg.g, bg.b, bg.a);
  }

  /// Both eyes of one frame into the side-by-side buffer.
  void draw_frame(const EyeState* eyes) {
    for (int eye = 0; eye < 2; ++eye) draw_eye(eyes[eye], eye * eye_width_);
    glFinish();
  }

 private:
  void draw_eye(const EyeState& e, int x) {
    glViewport(x, 0, eye_width_, eye_height_);
    glScissor(x, 0, eye_width_, eye_height_);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(e.projection));
    glMatrixMode(GL_MODELVIEW);
    for (size_t i = 0; i < e.lights.size(); ++i) {
      glLoadMatrixf(glm::value_ptr(e.lights[i].eye_space ? glm::mat4(1.0f) : e.view));
      lighting::load_gl_light(GL_LIGHT0 + static_cast<GLenum>(i), e.lights[i].light);
    }
    // The frame loop's order, so both sides reject the same hidden pixels early.
    for (const scene::DrawItem& item : draw_order_.sort(e.position, e.object_world))
      draw_object(e, item.object);
  }

  void draw_object(const EyeState& e, uint32_t index) {
    const scene::Scene& s = loop_.scene();
    const scene::SceneObject& object = s.objects[index];
    const scene::Mesh& mesh = s.meshes[object.mesh];
    glLoadMatrixf(glm::value_ptr(e.view * e.object_world[index]));
    glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    // Each part of a mesh with several OBJ materials is a draw of its own, as in the frame loop.
    if (object.parts.empty()) {
      draw_part(e, index, object.material, object.texture, 0, mesh.indices.size());
    } else {
      for (const scene::ObjectPart& part : object.parts)
        draw_part(e, index, part.material, part.texture, part.range.first_index, part.range.index_count);
    }
  }

  void draw_part(const EyeState& e, uint32_t index, const std::optional<lighting::Material>& material,
                 const scene::TextureBinding& texture, size_t first_index, size_t index_count) {
    const scene::Scene& s = loop_.scene();
    const scene::SceneObject& object = s.objects[index];
    const scene::Mesh& mesh = s.meshes[object.mesh];
    const bool lit = material.has_value() && !loop_.is_luminous(index);
    if (lit) {
      glEnableClientState(GL_NORMAL_ARRAY);
      glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
      lighting::load_gl_lit_surface(*material, object.color_material, object.vertex_colors, object.color);
    } else {
      glDisable(GL_COLOR_MATERIAL);
      glDisable(GL_LIGHTING);
      glDisableClientState(GL_NORMAL_ARRAY);
      // The frame loop's unlit colours: a beam's scale by its lamp's intensity.
      const float brightness = e.brightness[index];
      if (!object.vertex_colors.empty()) {
        glEnableClientState(GL_COLOR_ARRAY);
        if (brightness == 1.0f) {
          glColorPointer(4, GL_FLOAT, 0, object.vertex_colors.data());
        } else {
          for (size_t i = 0; i < object.vertex_colors.size(); ++i)
            scaled_colors_[i] = scene::scaled_color(object.vertex_colors[i], brightness);
          glColorPointer(4, GL_FLOAT, 0, scaled_colors_.data());
        }
      } else {
        glDisableClientState(GL_COLOR_ARRAY);
        const glm::vec4 c = scene::scaled_color(object.color, brightness);
        glColor4f(c.r, c.g, c.b, c.a);
      }
    }
    if (texture.texture >= 0) {
      glEnable(GL_TEXTURE_2D);
      glBindTexture(GL_TEXTURE_2D, textures_[static_cast<size_t>(texture.texture)]);
      const raster::Sampler& sampler = texture.sampler;
      const GLint filter = sampler.filter == raster::TextureFilter::kBilinear ? GL_LINEAR : GL_NEAREST;
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S,
                      sampler.wrap_s == raster::TextureWrap::kRepeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T,
                      sampler.wrap_t == raster::TextureWrap::kRepeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, tex_env(texture.env));
      glMatrixMode(GL_TEXTURE);
      glLoadIdentity();
      glScalef(texture.uv_scale.x, texture.uv_scale.y, 1.0f);
      glMatrixMode(GL_MODELVIEW);
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      glTexCoordPointer(2, GL_FLOAT, 0, mesh.uvs.data());
    } else {
      glDisable(GL_TEXTURE_2D);
      glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    const scene::ObjectRenderState& r = object.render;
    if (r.cull == raster::CullMode::kNone) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
      glCullFace(r.cull == raster::CullMode::kBack ? GL_BACK : GL_FRONT);
    }
    if (r.blend == raster::BlendMode::kOff) {
      glDisable(GL_BLEND);
    } else {
      glEnable(GL_BLEND);
      if (r.blend == raster::BlendMode::kAlpha) {
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      } else {
        glBlendFunc(GL_ONE, GL_ONE);
      }
    }
    if (r.depth_test) {
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(depth_func(r.depth_func));
    } else {
      glDisable(GL_DEPTH_TEST);
    }
    glDepthMask(r.depth_write ? GL_TRUE : GL_FALSE);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count), GL_UNSIGNED_INT,
                   mesh.indices.data() + first_index);
  }

  engine::FrameLoop& loop_;
  int eye_width_;
  int eye_height_;
  struct Probe {
    Probe() : color(1, 1, raster::PixelFormat::kRgba8888), depth(1, 1) {}
    raster::RenderTarget target() { return {color.view(), depth.view()}; }
    raster::ColorBuffer color;
    raster::DepthBuffer depth;
  } probe_;
  bool has_head_lamp_ = false;
  lighting::Light head_lamp_;
  scene::DrawOrder draw_order_;
  std::vector<GLuint> textures_;
  std::vector<glm::vec4> scaled_colors_;  // vertex colours at an object's brightness
};

}  // namespace

Result<std::vector<double>> run_mesa_frames(const MesaRunRequest& request) {
  Result<scene::SceneFile> file = scene::load_scene_file(request.scene_path);
  if (!file.ok()) return file.error();
  Result<std::unique_ptr<engine::FrameLoop>> loaded =
      engine::FrameLoop::create(std::move(file.value().scene), file.value().graph);
  if (!loaded.ok()) return loaded.error();
  engine::FrameLoop& loop = *loaded.value();
  const int width = request.profile.eye_width;
  const int height = request.profile.eye_height;
  MesaScene scene(loop, file.value().graph, width, height);
  if (scene.gl_light_count() > kMaxGlLights) {
    return Error{request.scene_path + ": " + std::to_string(scene.gl_light_count()) +
                 " lights (with the head lamp); fixed-function GL draws at most 8"};
  }
  // Every frame's state first, so the clock measures GL only.
  const int total = request.warmup_frames + request.frames;
  std::vector<EyeState> states(static_cast<size_t>(total) * 2);
  for (int f = 0; f < total; ++f) {
    const int index = f < request.warmup_frames ? f : request.first_frame + (f - request.warmup_frames);
    const double t = bench_frame_time(loop, index);
    const StereoCameras eyes = bench_eye_cameras(loop, t, request.profile);
    scene.capture(t, eyes.left, states[static_cast<size_t>(f) * 2]);
    scene.capture(t, eyes.right, states[static_cast<size_t>(f) * 2 + 1]);
  }

  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_BGRA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr)
    return Error{"OSMesa: cannot create a compatibility context (is libosmesa6 installed?)"};
  std::vector<uint8_t> buffer(static_cast<size_t>(2 * width) * static_cast<size_t>(height) * 4);
  if (OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 2 * width, height) != GL_TRUE) {
    OSMesaDestroyContext(context);
    return Error{"OSMesa: OSMesaMakeCurrent failed for " + std::to_string(2 * width) + "x" +
                 std::to_string(height)};
  }
  scene.upload_textures();
  scene.set_global_state();
  using Clock = std::chrono::steady_clock;
  std::vector<double> times;
  times.reserve(static_cast<size_t>(request.frames));
  for (int f = 0; f < total; ++f) {
    const Clock::time_point start = Clock::now();
    scene.draw_frame(&states[static_cast<size_t>(f) * 2]);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (f >= request.warmup_frames) times.push_back(ms);
  }
  const GLenum error = glGetError();
  OSMesaDestroyContext(context);
  if (error != GL_NO_ERROR) {
    return Error{"OSMesa: GL error " + std::to_string(error) + " while drawing the scene"};
  }
  if (!request.png_path.empty()) {
    // BGRA rows bottom-up (GL) → RGBA rows top-down (PNG).
    const size_t row_bytes = static_cast<size_t>(2 * width) * 4;
    std::vector<uint8_t> rgba(buffer.size());
    for (int y = 0; y < height; ++y) {
      const uint8_t* src = buffer.data() + static_cast<size_t>(height - 1 - y) * row_bytes;
      uint8_t* dst = rgba.data() + static_cast<size_t>(y) * row_bytes;
      for (size_t x = 0; x < row_bytes; x += 4) {
        dst[x] = src[x + 2], dst[x + 1] = src[x + 1], dst[x + 2] = src[x], dst[x + 3] = 255;
      }
    }
    if (Status written = platform::write_png(request.png_path, 2 * width, height, rgba); !written.ok()) {
      return written.error();
    }
  }
  return times;
}

}  // namespace gazelight::apps
