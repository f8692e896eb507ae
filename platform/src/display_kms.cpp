// DRM/KMS backend through libdrm: dumb buffers, a mode set on one CRTC, page flips with events.
// Follows the sequence of dvdhrm's drm-howto (modeset-vsync.c), written afresh. Each display is
// one head (display_kms_head.hpp); open_kms_pair() drives two of them.
#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <utility>

#include "display_kms_head.hpp"
#include "errno_message.hpp"
#include "gazelight/platform/display_backends.hpp"
#include "gazelight/platform/display_console.hpp"
#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/platform/display_restore.hpp"

namespace gazelight::platform {
namespace {

std::string connector_type_name(uint32_t type) {
  switch (type) {
    case DRM_MODE_CONNECTOR_VGA:
      return "VGA";
    case DRM_MODE_CONNECTOR_DVII:
      return "DVI-I";
    case DRM_MODE_CONNECTOR_DVID:
      return "DVI-D";
    case DRM_MODE_CONNECTOR_DVIA:
      return "DVI-A";
    case DRM_MODE_CONNECTOR_Composite:
      return "Composite";
    case DRM_MODE_CONNECTOR_LVDS:
      return "LVDS";
    case DRM_MODE_CONNECTOR_DisplayPort:
      return "DP";
    case DRM_MODE_CONNECTOR_HDMIA:
      return "HDMI-A";
    case DRM_MODE_CONNECTOR_HDMIB:
      return "HDMI-B";
    case DRM_MODE_CONNECTOR_eDP:
      return "eDP";
    case DRM_MODE_CONNECTOR_VIRTUAL:
      return "Virtual";
    case DRM_MODE_CONNECTOR_DSI:
      return "DSI";
    case DRM_MODE_CONNECTOR_DPI:
      return "DPI";
    default:
      return "Unknown";
  }
}

std::string connector_name(const drmModeConnector& connector) {
  return connector_type_name(connector.connector_type) + "-" + std::to_string(connector.connector_type_id);
}

std::string mode_text(const drmModeModeInfo& mode) {
  char text[64];
  std::snprintf(text, sizeof text, "%ux%u@%u", mode.hdisplay, mode.vdisplay, mode.vrefresh);
  return text;
}

std::string list_cards() {
  std::string list;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/dri", ec)) {
    if (entry.path().filename().string().rfind("card", 0) != 0) continue;
    if (!list.empty()) list += ", ";
    list += entry.path().string();
  }
  return list.empty() ? "none (no DRM driver loaded)" : list;
}

drmModeModeInfo mode_from_timing(const DisplayTiming& t) {
  drmModeModeInfo mode{};
  mode.clock = static_cast<uint32_t>(t.pixel_clock_khz);
  mode.hdisplay = static_cast<uint16_t>(t.hdisplay);
  mode.hsync_start = static_cast<uint16_t>(t.hsync_start);
  mode.hsync_end = static_cast<uint16_t>(t.hsync_end);
  mode.htotal = static_cast<uint16_t>(t.htotal);
  mode.vdisplay = static_cast<uint16_t>(t.vdisplay);
  mode.vsync_start = static_cast<uint16_t>(t.vsync_start);
  mode.vsync_end = static_cast<uint16_t>(t.vsync_end);
  mode.vtotal = static_cast<uint16_t>(t.vtotal);
  mode.vrefresh = static_cast<uint32_t>(std::lround(t.refresh_hz()));
  mode.flags = (t.hsync_positive ? DRM_MODE_FLAG_PHSYNC : DRM_MODE_FLAG_NHSYNC) |
               (t.vsync_positive ? DRM_MODE_FLAG_PVSYNC : DRM_MODE_FLAG_NVSYNC);
  mode.type = DRM_MODE_TYPE_USERDEF;
  std::snprintf(mode.name, sizeof mode.name, "%dx%d", t.hdisplay, t.vdisplay);
  return mode;
}

double mode_refresh(const drmModeModeInfo& mode) {
  if (mode.htotal == 0 || mode.vtotal == 0) return mode.vrefresh;
  return mode.clock * 1000.0 / (static_cast<double>(mode.htotal) * mode.vtotal);
}

struct DumbBuffer {
  uint32_t handle = 0;
  uint32_t pitch = 0;
  size_t size = 0;  // the kernel's 64-bit size, checked to fit mmap's size_t (32 bits on armhf)
  uint32_t framebuffer = 0;
  uint8_t* pixels = nullptr;
};

class KmsDisplay final : public detail::KmsHead {
 public:
  explicit KmsDisplay(const detail::KmsHeadRole& role) : role_(role) {}

  ~KmsDisplay() override {
    unregister_restore(restore_slot_);
    if (fd_ < 0) return;
    if (saved_crtc_ != nullptr) {
      // Back to the console's framebuffer and mode (a null mode when the CRTC was off).
      drmModeSetCrtc(fd_, saved_crtc_->crtc_id, saved_crtc_->buffer_id, saved_crtc_->x, saved_crtc_->y,
                     &connector_id_, saved_crtc_->mode_valid ? 1 : 0,
                     saved_crtc_->mode_valid ? &saved_crtc_->mode : nullptr);
      drmModeFreeCrtc(saved_crtc_);
    }
    for (DumbBuffer& buffer : buffers_) {
      if (buffer.pixels != nullptr) munmap(buffer.pixels, buffer.size);
      if (buffer.framebuffer != 0) drmModeRmFB(fd_, buffer.framebuffer);
      if (buffer.handle != 0) {
        drm_mode_destroy_dumb destroy{};
        destroy.handle = buffer.handle;
        drmIoctl(fd_, DRM_IOCTL_MODE_DESTROY_DUMB, &destroy);
      }
    }
    console_.reset();
    // A head sharing the other head's file must not drop that head's master status.
    if (role_.same_card == nullptr) drmDropMaster(fd_);
    close(fd_);
  }

  Status open_device(const KmsOptions& options, const DisplayRequest& request) {
    info_.backend = "kms";
    info_.device = options.device;
    fd_ = role_.same_card != nullptr ? fcntl(role_.same_card->drm_fd(), F_DUPFD_CLOEXEC, 0)
                                     : open(options.device.c_str(), O_RDWR | O_CLOEXEC);
    if (fd_ < 0) {
      const int error = errno;
      if (error == EACCES || error == EPERM) {
        return Error{"cannot open " + options.device + ": " + std::strerror(error) +
                     " (add the user to group 'video', see docs/hmd-setup.md)"};
      }
      return Error{"cannot open " + options.device + ": " + std::strerror(error) +
                   "; DRM devices present: " + list_cards()};
    }
    uint64_t has_dumb = 0;
    if (drmGetCap(fd_, DRM_CAP_DUMB_BUFFER, &has_dumb) != 0 || has_dumb == 0) {
      return Error{options.device +
                   " is not a KMS device with dumb buffers (a render node or a GPU without display?)"};
    }
    if (role_.same_card == nullptr && drmSetMaster(fd_) != 0 && errno != EINVAL) {
      // EINVAL: already master (first opener). Anything else: a compositor or X holds the display.
      return Error{
          options.device + ": cannot become DRM master (" + errno_message() +
          "): another program (X, a Wayland compositor) drives the display; stop it or use its session"};
    }
    if (drmVersionPtr version = drmGetVersion(fd_); version != nullptr) {
      info_.driver = version->name;
      drmFreeVersion(version);
    }
    if (Status s = choose_output(options, request); !s) return s;
    const raster::PixelFormat format = request.format.value_or(raster::PixelFormat::kXrgb8888);
    if (format == raster::PixelFormat::kRgba8888) {
      return Error{options.device + ": scan-out formats are xrgb8888 and rgb565, not rgba8888"};
    }
    info_.format = format;
    for (DumbBuffer& buffer : buffers_) {
      if (Status s = create_buffer(buffer, format); !s) return s;
    }
    saved_crtc_ = drmModeGetCrtc(fd_, crtc_id_);
    if (saved_crtc_ != nullptr) {
      saved_args_.crtc_id = saved_crtc_->crtc_id;
      saved_args_.fb_id = saved_crtc_->buffer_id;
      saved_args_.x = saved_crtc_->x;
      saved_args_.y = saved_crtc_->y;
      saved_args_.mode_valid = static_cast<uint32_t>(saved_crtc_->mode_valid);
      std::memcpy(&saved_args_.mode, &saved_crtc_->mode, sizeof saved_args_.mode);
      saved_args_.count_connectors = 1;
      saved_args_.set_connectors_ptr = reinterpret_cast<uint64_t>(&connector_id_);
      restore_slot_ = register_restore(RestoreKind::kKmsCrtc, fd_, &saved_args_);
      install_display_signal_handlers();
    }
    if (drmModeSetCrtc(fd_, crtc_id_, buffers_[0].framebuffer, 0, 0, &connector_id_, 1, &mode_) != 0) {
      return Error{options.device + ": setting mode " + mode_text(mode_) + " on " + info_.driver +
                   " failed (" + errno_message() + "); the connector lists: " + modes_offered_};
    }
    front_ = 0;
    if (role_.owns_console) {
      console_.emplace();
      info_.notes.push_back(console_->note());
    }
    info_.buffering = Buffering::kPageFlip;
    info_.vsync = VsyncSource::kFlipEvent;
    pacer_refresh_ = info_.refresh_hz;
    probe_vblank();
    return {};
  }

  const DisplayInfo& info() const override { return info_; }

  raster::ColorView back_buffer() override {
    const DumbBuffer& buffer = buffers_[front_ ^ 1];
    raster::ColorView view;
    view.pixels = buffer.pixels;
    view.width = info_.width;
    view.height = info_.height;
    view.stride_bytes = static_cast<int>(buffer.pitch);
    view.format = info_.format;
    return view;
  }

  Result<PresentResult> present() override { return present_at_parity(-1); }

  Result<PresentResult> present_at_parity(int parity) override {
    const std::optional<PacerTick> tick = pace(parity);
    if (Status queued = queue_flip(); !queued) return queued.error();
    return complete_flip(tick);
  }

  std::optional<PacerTick> pace(int parity) override {
    if (!pacer_) return std::nullopt;
    return pacer_->wait(parity < 0 ? -1
                                   : static_cast<int>((static_cast<uint64_t>(parity) + pacer_base_) % 2));
  }

  Status queue_flip() override {
    const int back = front_ ^ 1;
    flip_pending_ = true;
    if (drmModePageFlip(fd_, crtc_id_, buffers_[back].framebuffer, DRM_MODE_PAGE_FLIP_EVENT, this) != 0) {
      flip_pending_ = false;
      return Error{info_.device + " " + connector_name_ + ": page flip failed: " + errno_message()};
    }
    return {};
  }

  Result<PresentResult> complete_flip(std::optional<PacerTick> tick) override {
    const int back = front_ ^ 1;
    drmEventContext context{};
    context.version = 2;
    context.page_flip_handler = &KmsDisplay::on_page_flip;
    while (flip_pending_) {
      pollfd waiter{fd_, POLLIN, 0};
      const int ready = poll(&waiter, 1, 1000);
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) return Error{info_.device + " " + connector_name_ + ": no page-flip event within 1 s"};
      if (drmHandleEvent(fd_, &context) != 0) return Error{info_.device + ": reading DRM events failed"};
    }
    front_ = back;
    PresentResult result;
    // The event's vblank sequence is the hardware refresh counter; drivers without vblank
    // interrupts (virtual GPUs) leave it still, and then every flip counts as one refresh.
    if (flips_ == 0) first_sequence_ = last_sequence_;
    if (last_sequence_ != first_sequence_) sequence_runs_ = true;
    if (sequence_runs_) {
      result.refresh_index = last_sequence_ - first_sequence_;
    } else if (tick) {
      result.refresh_index = pacer_base_ + tick->index;
    } else {
      result.refresh_index = flips_;
    }
    result.time_ns = tick ? tick->deadline_ns : monotonic_ns();
    ++flips_;
    check_flip_sequence();
    return result;
  }

  int drm_fd() const override { return fd_; }
  uint32_t connector_id() const override { return connector_id_; }
  uint32_t crtc_id() const override { return crtc_id_; }

 private:
  static void on_page_flip(int /*fd*/, unsigned int sequence, unsigned int /*sec*/, unsigned int /*usec*/,
                           void* user_data) {
    auto* self = static_cast<KmsDisplay*>(user_data);
    self->last_sequence_ = sequence;
    self->flip_pending_ = false;
  }

  /// A driver without vblank interrupts (bochs, other virtual GPUs) completes flips at once and
  /// cannot say when a refresh happens: the timer pacer stands in for it.
  void probe_vblank() {
    drmVBlank query{};
    query.request.type = static_cast<drmVBlankSeqType>(
        DRM_VBLANK_RELATIVE | ((crtc_index_ << DRM_VBLANK_HIGH_CRTC_SHIFT) & DRM_VBLANK_HIGH_CRTC_MASK));
    query.request.sequence = 0;
    if (drmWaitVBlank(fd_, &query) == 0) return;
    use_pacer("no vblank counter on " + info_.driver + " (drmWaitVBlank: " + errno_message() + ")");
  }

  /// Flip events whose vblank sequence never moves carry no refresh count either.
  void check_flip_sequence() {
    if (pacer_ || sequence_runs_ || flips_ < 3) return;
    use_pacer("page-flip events on " + info_.driver + " carry no refresh count");
  }

  void use_pacer(const std::string& reason) {
    pacer_.emplace(pacer_refresh_);
    pacer_base_ = flips_;  // the pacer's tick 0 is the next flip
    info_.vsync = VsyncSource::kTimerPacer;
    char rate[48];
    std::snprintf(rate, sizeof rate, ": pacing with CLOCK_MONOTONIC at %.2f Hz", pacer_refresh_);
    info_.notes.push_back(reason + rate);
  }

  Status choose_output(const KmsOptions& options, const DisplayRequest& request) {
    drmModeRes* resources = drmModeGetResources(fd_);
    if (resources == nullptr)
      return Error{options.device + ": drmModeGetResources failed: " + errno_message()};
    std::string connectors_seen;
    Status status =
        Error{options.device + (options.connector.empty() ? std::string(": no connected connector")
                                                          : ": no connector " + options.connector)};
    for (int i = 0; i < resources->count_connectors; ++i) {
      drmModeConnector* connector = drmModeGetConnector(fd_, resources->connectors[i]);
      if (connector == nullptr) continue;
      const std::string name = connector_name(*connector);
      const bool connected = connector->connection == DRM_MODE_CONNECTED && connector->count_modes > 0;
      connectors_seen += (connectors_seen.empty() ? "" : ", ") + name + (connected ? "" : " (disconnected)");
      // The other head's connector, on a shared card, is not a candidate for "the first connected".
      const bool taken =
          role_.same_card != nullptr && role_.same_card->connector_id() == connector->connector_id;
      const bool wanted = options.connector.empty() ? connected && !taken : name == options.connector;
      if (wanted) {
        status = use_connector(*resources, *connector, options, request);
        drmModeFreeConnector(connector);
        break;
      }
      drmModeFreeConnector(connector);
    }
    drmModeFreeResources(resources);
    if (!status && crtc_id_ == 0 && connector_id_ == 0) {
      return Error{status.error().message +
                   "; connectors: " + (connectors_seen.empty() ? "none" : connectors_seen)};
    }
    return status;
  }

  Status use_connector(const drmModeRes& resources, const drmModeConnector& connector,
                       const KmsOptions& options, const DisplayRequest& request) {
    const std::string name = connector_name(connector);
    if (connector.connection != DRM_MODE_CONNECTED)
      return Error{options.device + ": connector " + name + " is not connected"};
    const drmModeModeInfo* best = nullptr;
    for (int i = 0; i < connector.count_modes; ++i) {
      const drmModeModeInfo& mode = connector.modes[i];
      modes_offered_ += (modes_offered_.empty() ? "" : ", ") + mode_text(mode);
      if (mode.hdisplay != request.width || mode.vdisplay != request.height) continue;
      if (best == nullptr || std::abs(mode_refresh(mode) - request.refresh_hz) <
                                 std::abs(mode_refresh(*best) - request.refresh_hz)) {
        best = &mode;
      }
    }
    const bool refresh_close = best != nullptr && std::abs(mode_refresh(*best) - request.refresh_hz) < 1.0;
    const bool have_timing = request.timing && request.timing->hdisplay == request.width &&
                             request.timing->vdisplay == request.height && request.timing->valid();
    if (refresh_close || (best != nullptr && !have_timing)) {
      mode_ = *best;
      if (!refresh_close) {
        info_.notes.push_back("listed mode " + mode_text(mode_) +
                              " used; no timing given for the requested refresh");
      }
    } else if (have_timing) {
      mode_ = mode_from_timing(*request.timing);
      info_.notes.push_back("custom mode " + request.timing->modeline() + " (not listed by " + name + ")");
    } else {
      return Error{options.device + ": connector " + name + " does not list " +
                   std::to_string(request.width) + "x" + std::to_string(request.height) +
                   " and no timing was given; it lists: " + modes_offered_};
    }
    if (role_.same_card != nullptr && role_.same_card->connector_id() == connector.connector_id)
      return Error{options.device + ": connector " + name + " already shows the other eye"};
    connector_id_ = connector.connector_id;
    connector_name_ = name;
    info_.driver += " " + name;
    info_.width = mode_.hdisplay;
    info_.height = mode_.vdisplay;
    info_.refresh_hz = mode_refresh(mode_);
    // The CRTC already driving the connector, else the first one an encoder can use (on a
    // shared card, not the other head's).
    const uint32_t busy_crtc = role_.same_card != nullptr ? role_.same_card->crtc_id() : 0;
    if (drmModeEncoder* encoder =
            connector.encoder_id ? drmModeGetEncoder(fd_, connector.encoder_id) : nullptr) {
      if (encoder->crtc_id != busy_crtc) crtc_id_ = encoder->crtc_id;
      drmModeFreeEncoder(encoder);
    }
    for (int e = 0; crtc_id_ == 0 && e < connector.count_encoders; ++e) {
      drmModeEncoder* encoder = drmModeGetEncoder(fd_, connector.encoders[e]);
      if (encoder == nullptr) continue;
      for (int c = 0; c < resources.count_crtcs; ++c) {
        if ((encoder->possible_crtcs & (1u << c)) != 0 && resources.crtcs[c] != busy_crtc) {
          crtc_id_ = resources.crtcs[c];
          break;
        }
      }
      drmModeFreeEncoder(encoder);
    }
    if (crtc_id_ == 0) return Error{options.device + ": no CRTC can drive connector " + name};
    for (int c = 0; c < resources.count_crtcs; ++c) {
      if (resources.crtcs[c] == crtc_id_) crtc_index_ = static_cast<uint32_t>(c);
    }
    return {};
  }

  Status create_buffer(DumbBuffer& buffer, raster::PixelFormat format) {
    const bool rgb565 = format == raster::PixelFormat::kRgb565;
    drm_mode_create_dumb create{};
    create.width = static_cast<uint32_t>(info_.width);
    create.height = static_cast<uint32_t>(info_.height);
    create.bpp = rgb565 ? 16 : 32;
    if (drmIoctl(fd_, DRM_IOCTL_MODE_CREATE_DUMB, &create) != 0) {
      return Error{info_.device + ": cannot create a " + std::to_string(info_.width) + "x" +
                   std::to_string(info_.height) + " dumb buffer: " + errno_message()};
    }
    buffer.handle = create.handle;
    buffer.pitch = create.pitch;
    if (!std::in_range<size_t>(create.size)) {
      return Error{info_.device + ": dumb buffer of " + std::to_string(create.size) +
                   " bytes does not fit this process's address space"};
    }
    buffer.size = static_cast<size_t>(create.size);
    if (drmModeAddFB(fd_, create.width, create.height, rgb565 ? 16 : 24, static_cast<uint8_t>(create.bpp),
                     create.pitch, create.handle, &buffer.framebuffer) != 0) {
      return Error{info_.device + ": " + info_.driver + " does not scan out " +
                   std::string(raster::pixel_format_name(format)) + " (drmModeAddFB: " + errno_message() +
                   ")"};
    }
    drm_mode_map_dumb map{};
    map.handle = create.handle;
    if (drmIoctl(fd_, DRM_IOCTL_MODE_MAP_DUMB, &map) != 0)
      return Error{info_.device + ": MAP_DUMB failed: " + errno_message()};
    void* memory =
        mmap(nullptr, buffer.size, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, static_cast<off_t>(map.offset));
    if (memory == MAP_FAILED)
      return Error{info_.device + ": mmap of a dumb buffer failed: " + errno_message()};
    buffer.pixels = static_cast<uint8_t*>(memory);
    std::memset(buffer.pixels, 0, buffer.size);
    return {};
  }

  detail::KmsHeadRole role_;
  DisplayInfo info_;
  std::string connector_name_;
  int fd_ = -1;
  uint32_t connector_id_ = 0;
  uint32_t crtc_id_ = 0;
  drmModeModeInfo mode_{};
  std::string modes_offered_;
  std::array<DumbBuffer, 2> buffers_{};
  int front_ = 0;
  drmModeCrtc* saved_crtc_ = nullptr;
  drm_mode_crtc saved_args_{};
  int restore_slot_ = -1;
  std::optional<ConsoleGraphicsMode> console_;
  bool flip_pending_ = false;
  unsigned int last_sequence_ = 0;
  unsigned int first_sequence_ = 0;
  bool sequence_runs_ = false;
  uint64_t flips_ = 0;
  uint32_t crtc_index_ = 0;
  uint64_t pacer_base_ = 0;
  double pacer_refresh_ = 60.0;
  std::optional<RefreshPacer> pacer_;
};

}  // namespace

Result<std::unique_ptr<DisplayBackend>> open_kms_display(const KmsOptions& options,
                                                         const DisplayRequest& request) {
  Result<std::unique_ptr<detail::KmsHead>> head = detail::open_kms_head(options, request, {});
  if (!head) return head.error();
  return std::unique_ptr<DisplayBackend>(std::move(*head));
}

namespace detail {
Result<std::unique_ptr<KmsHead>> open_kms_head(const KmsOptions& options, const DisplayRequest& request,
                                               const KmsHeadRole& role) {
  auto display = std::make_unique<KmsDisplay>(role);
  if (Status s = display->open_device(options, request); !s) return s.error();
  return std::unique_ptr<KmsHead>(std::move(display));
}
}  // namespace detail

}  // namespace gazelight::platform
