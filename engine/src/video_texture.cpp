// A live video texture: the newest frame into a scene texture, its luminance into the luminous
// objects (see video_texture.hpp).
#include "gazelight/engine/video_texture.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "gazelight/platform/video_convert.hpp"
#include "gazelight/scene/scene.hpp"

namespace gazelight::engine {
namespace {

constexpr int kMaxVideoSide = 8192;

}  // namespace

float placeholder_brightness() {
  const raster::Rgba8 grey = scene::kVideoPlaceholderTexel;
  // The RGB luminance video_frame_mean_luminance() uses, for one texel.
  return static_cast<float>((299.0 * grey.r + 587.0 * grey.g + 114.0 * grey.b) / 255000.0);
}

VideoTexture::VideoTexture(platform::VideoFrameSource& source, std::vector<FrameLoop*> loops,
                           std::function<void(const std::string&)> report)
    : source_(source), loops_(std::move(loops)), report_(std::move(report)) {}

Result<std::unique_ptr<VideoTexture>> VideoTexture::create(platform::VideoFrameSource& source,
                                                           std::span<FrameLoop* const> loops,
                                                           std::span<const uint32_t> textures, int width,
                                                           int height,
                                                           std::function<void(const std::string&)> report) {
  if (loops.empty() || std::find(loops.begin(), loops.end(), nullptr) != loops.end() || textures.empty()) {
    return Error{source.name() +
                 ": a video texture needs the scene's frame loops and a texture to show it on"};
  }
  if (width < 2 || height < 2 || width > kMaxVideoSide || height > kMaxVideoSide) {
    return Error{source.name() + ": video texture size " + std::to_string(width) + "x" +
                 std::to_string(height) + " is outside 2..8192"};
  }
  for (FrameLoop* loop : loops) {
    for (uint32_t texture : textures) {
      if (texture >= loop->scene().textures.size()) {
        return Error{source.name() + ": " + loop->scene().source_path + " has no texture " +
                     std::to_string(texture)};
      }
    }
  }
  std::unique_ptr<VideoTexture> video(
      new VideoTexture(source, std::vector<FrameLoop*>(loops.begin(), loops.end()), std::move(report)));
  const size_t texel_count = static_cast<size_t>(width) * static_cast<size_t>(height);
  for (FrameLoop* loop : video->loops_) {
    for (uint32_t texture : textures) {
      // Setup only: the frame loop later rewrites these texels in place, never reallocates them.
      raster::Texture& target = loop->texture_for_update(texture);
      target = raster::Texture(width, height,
                               std::vector<raster::Rgba8>(texel_count, scene::kVideoPlaceholderTexel));
      if (std::find(video->targets_.begin(), video->targets_.end(), &target) == video->targets_.end()) {
        video->targets_.push_back(&target);
      }
    }
  }
  const FrameLoop& first = *video->loops_.front();
  const std::vector<scene::SceneObject>& objects = first.scene().objects;
  for (uint32_t object = 0; object < objects.size(); ++object) {
    const int texture = objects[object].texture.texture;
    const bool shows_video =
        std::find(textures.begin(), textures.end(), static_cast<uint32_t>(texture)) != textures.end();
    if (texture >= 0 && shows_video && first.is_luminous(object)) video->luminous_objects_.push_back(object);
  }
  video->set_brightness(placeholder_brightness());
  return video;
}

bool VideoTexture::update() {
  const platform::VideoFrame* frame = source_.take_newest();
  if (frame == nullptr) return false;  // nothing new, or the device is lost: keep the last good frame
  raster::Texture& first = *targets_.front();
  if (frame->width != first.width() || frame->height != first.height()) {
    if (frames_refused_++ == 0) {
      const std::string message = source_.name() + ": a " + std::to_string(frame->width) + "x" +
                                  std::to_string(frame->height) + " frame does not fit the " +
                                  std::to_string(first.width()) + "x" + std::to_string(first.height()) +
                                  " texture; such frames are dropped, keeping the last good frame";
      if (report_) {
        report_(message);
      } else {
        std::fprintf(stderr, "gazelight: %s\n", message.c_str());
      }
    }
    return false;
  }
  const std::span<raster::Rgba8> converted = first.texels_for_update();
  platform::video_frame_to_rgba_bottom_up(*frame, converted);
  for (size_t i = 1; i < targets_.size(); ++i) {
    std::copy(converted.begin(), converted.end(), targets_[i]->texels_for_update().begin());
  }
  set_brightness(platform::video_frame_mean_luminance(*frame));
  ++frames_shown_;
  shown_timestamp_ns_ = frame->timestamp_ns;
  shown_index_ = frame->index;
  return true;
}

void VideoTexture::set_brightness(float brightness) {
  brightness_ = brightness;
  for (FrameLoop* loop : loops_) {
    for (uint32_t object : luminous_objects_) loop->set_luminous_brightness(object, brightness);
  }
}

}  // namespace gazelight::engine
