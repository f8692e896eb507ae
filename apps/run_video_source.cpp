// `gazelight run`'s live video textures: which scene texture each device feeds, the captures, and
// the per-frame update (see run_video_source.hpp).
#include "run_video_source.hpp"

#include <cstdio>
#include <utility>

#include "gazelight/platform/v4l2_device.hpp"
#include "gazelight/scene/scene.hpp"

namespace gazelight::apps {
namespace {

/// What one device feeds: its scene textures and the capture size asked for.
struct VideoBinding {
  std::string device;
  std::vector<uint32_t> textures;
  int width = 640;
  int height = 480;
};

/// The frame rate asked of a device (S_PARM); the display's refresh decides how many are shown.
constexpr double kCaptureRateHz = 30.0;

Result<std::vector<VideoBinding>> plan_bindings(const engine::FrameLoop& frames,
                                                const std::string& override_device) {
  const std::vector<scene::VideoTextureSource>& sources = frames.scene().video_textures;
  std::vector<VideoBinding> bindings;
  if (override_device.empty()) {
    for (const scene::VideoTextureSource& source : sources) {
      bindings.push_back({source.device, {source.texture}, source.width, source.height});
    }
    return bindings;
  }
  VideoBinding binding{override_device, {}, 640, 480};
  if (!sources.empty()) {
    binding.width = sources.front().width;
    binding.height = sources.front().height;
    for (const scene::VideoTextureSource& source : sources) binding.textures.push_back(source.texture);
  } else {
    const int screen = first_luminous_screen_texture(frames);
    if (screen < 0) {
      return Error{"--video " + override_device + ": " + frames.scene().source_path +
                   " has no \"v4l2:\" texture and no luminous screen (a textured luminous object with "
                   "blend off) to show it on"};
    }
    binding.textures.push_back(static_cast<uint32_t>(screen));
  }
  bindings.push_back(std::move(binding));
  return bindings;
}

}  // namespace

int first_luminous_screen_texture(const engine::FrameLoop& frames) {
  const std::vector<scene::SceneObject>& objects = frames.scene().objects;
  for (uint32_t object = 0; object < objects.size(); ++object) {
    const scene::SceneObject& o = objects[object];
    if (frames.is_luminous(object) && o.texture.texture >= 0 && o.render.blend == raster::BlendMode::kOff) {
      return o.texture.texture;
    }
  }
  return -1;
}

Result<std::unique_ptr<RunVideoSources>> RunVideoSources::open(std::span<engine::FrameLoop* const> loops,
                                                               const std::string& override_device) {
  std::unique_ptr<RunVideoSources> sources(new RunVideoSources());
  if (loops.empty()) return sources;
  Result<std::vector<VideoBinding>> bindings = plan_bindings(*loops.front(), override_device);
  if (!bindings) return bindings.error();
  for (const VideoBinding& binding : *bindings) {
    platform::CaptureRequest request;
    request.device = binding.device;
    request.width = binding.width;
    request.height = binding.height;
    request.frame_rate_hz = kCaptureRateHz;
    Result<std::unique_ptr<platform::V4l2Capture>> capture = platform::V4l2Capture::open(request);
    if (!capture) return Error{"video texture: " + capture.error().message};
    const platform::CaptureStats stats = (*capture)->stats();
    Result<std::unique_ptr<engine::VideoTexture>> texture =
        engine::VideoTexture::create(**capture, loops, binding.textures, stats.width, stats.height);
    if (!texture) return texture.error();
    std::fprintf(stderr,
                 "video: %s (%s %dx%d) on %zu texture(s), %zu luminous object(s) follow its brightness\n",
                 binding.device.c_str(), platform::fourcc_name(stats.fourcc).c_str(), stats.width,
                 stats.height, binding.textures.size(), (*texture)->luminous_objects().size());
    sources->captures_.push_back(std::move(capture.value()));
    sources->textures_.push_back(std::move(texture.value()));
  }
  return sources;
}

size_t RunVideoSources::update() {
  size_t shown = 0;
  for (const std::unique_ptr<engine::VideoTexture>& texture : textures_) shown += texture->update() ? 1 : 0;
  return shown;
}

std::string RunVideoSources::summary() const {
  std::string text;
  for (size_t i = 0; i < textures_.size(); ++i) {
    const platform::CaptureStats stats = captures_[i]->stats();
    char line[256];
    std::snprintf(
        line, sizeof line,
        "video %s: %llu frames shown of %llu captured, brightness %.3f, %llu corrupt, %llu faults, "
        "%llu recoveries\n",
        textures_[i]->source_name().c_str(), static_cast<unsigned long long>(textures_[i]->frames_shown()),
        static_cast<unsigned long long>(stats.frames), textures_[i]->brightness(),
        static_cast<unsigned long long>(stats.corrupt_frames), static_cast<unsigned long long>(stats.faults),
        static_cast<unsigned long long>(stats.recoveries));
    text += line;
  }
  return text;
}

}  // namespace gazelight::apps
