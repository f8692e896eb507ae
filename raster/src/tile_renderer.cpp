// Recording, binning and the tile-by-tile fill of TileRenderer (tile_renderer.hpp).
//
// Submitted triangles are set up at once (triangle_stream.hpp) into a fixed array; each becomes a
// bin item with its draw's index and the range of tiles its box touches. flush() sorts the items
// into per-tile lists by counting (two passes over the items, in submission order, so each list
// keeps that order), then the pool's threads take tiles from an atomic counter and fill each one's
// list with the draw's rectangle cut to the tile. Tiles are disjoint, so threads never write the
// same pixel, and which thread fills a tile does not change its bits. Helper threads from outside
// (help_fill()) take tiles from the same counter while the flush is open to them: one atomic word
// holds the open bit and how many helpers are inside, so that closing it and waiting for the last
// helper to leave needs no lock.
#include "gazelight/raster/tile_renderer.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <string>
#include <thread>

#include "fill.hpp"
#include "flush_denormals.hpp"
#include "tile_cut.hpp"
#include "tile_worker_pool.hpp"
#include "triangle_stream.hpp"

namespace gazelight::raster {

using detail::ClipRect;
using detail::TriangleSetup;

int available_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    const int count = CPU_COUNT(&set);
    if (count > 0) return count;
  }
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware > 0 ? static_cast<int>(hardware) : 1;
}

namespace {

// A recorded draw call or clear.
struct DrawRecord {
  bool is_clear = false;
  RenderState state;
  /// Where the draw writes (or the clear's rectangle), within the target.
  ClipRect rect;
  bool clear_color = false;
  bool clear_depth = false;
  Rgba8 color;
  double depth = 1.0;
};

// One binned thing: a set-up triangle, or a clear (triangle == kNoTriangle), and the inclusive
// range of tiles it touches.
struct BinItem {
  uint32_t triangle;
  uint32_t draw;
  uint16_t tile_x0, tile_y0, tile_x1, tile_y1;
};

constexpr uint32_t kNoTriangle = 0xFFFFFFFFu;

// Per-thread fragment counts, a cache line each (threads add to them in every fill), and the tiles
// a helper filled.
struct alignas(64) ThreadStats {
  DrawStats stats;
  uint64_t tiles = 0;
};

// helper_state_: the flush is open to helpers, and (the low bits) how many are inside it.
constexpr uint32_t kOpenToHelpers = 0x80000000u;

}  // namespace

class TileRendererImpl {
 public:
  static Result<std::unique_ptr<TileRendererImpl>> create(const TileRendererOptions& options);

  int threads() const { return pool_ != nullptr ? pool_->threads() : 1; }
  int tile_size() const { return tile_size_; }
  uint64_t early_flushes() const { return early_flushes_; }
  uint64_t helped_tiles() const { return helped_tiles_; }
  int helpers() const { return options_.helpers; }
  void set_publish_signal(std::atomic<uint32_t>* signal) { publish_signal_ = signal; }
  void set_fill_by_helpers_only(bool enabled) { fill_by_helpers_only_ = enabled; }
  int help_fill(int helper);

  void begin(const RenderTarget& target);
  void clear(std::optional<Rgba8> color, std::optional<double> depth, const PixelRect& rect);
  template <typename Draw>
  void submit(const RenderState& state, DrawStats* stats, const Draw& draw);
  void flush(DrawStats* stats);

  // The sink of triangle_stream.hpp.
  TriangleSetup& slot();
  void ready(const TriangleSetup& setup);

 private:
  TileRendererImpl() = default;
  // Makes room for one more draw record and one more item (flushing early when full).
  void reserve_draw_and_item();
  void add_item(uint32_t triangle, const ClipRect& box);
  void flush_early();
  void fill_recorded();
  void bin();
  void fill_tiles(int thread_index);
  int fill_unclaimed_tiles(DrawStats& stats);
  void fill_tile(int tile, DrawStats& stats);
  void open_to_helpers();
  void wait_until_helpers_claimed_every_tile();
  void close_to_helpers();

  TileRendererOptions options_;
  int tile_size_ = 64;
  size_t entry_capacity_ = 0;
  size_t item_capacity_ = 0;
  std::unique_ptr<TriangleSetup[]> setups_;
  std::unique_ptr<DrawRecord[]> draws_;
  std::unique_ptr<BinItem[]> items_;
  std::unique_ptr<uint32_t[]> tile_start_;  // per tile, where its list starts in entries_ (+1 end)
  std::unique_ptr<uint32_t[]> tile_cursor_;
  std::unique_ptr<uint32_t[]> entries_;  // item indices, grouped by tile
  std::unique_ptr<ThreadStats[]> thread_stats_;
  std::unique_ptr<detail::TileWorkerPool> pool_;

  size_t triangle_count_ = 0;
  size_t draw_count_ = 0;
  size_t item_count_ = 0;
  size_t entry_count_ = 0;
  // The draw record submit() is streaming into (−1 outside submit()).
  int64_t current_draw_ = -1;

  RenderTarget target_;
  bool target_valid_ = false;
  int tiles_x_ = 0;
  int tiles_y_ = 0;
  std::atomic<int> next_tile_{0};
  DrawStats fill_stats_;
  uint64_t early_flushes_ = 0;

  // Helpers (help_fill()): its own cache line, since helpers and the owner all write it.
  alignas(64) std::atomic<uint32_t> helper_state_{0};
  std::atomic<uint32_t>* publish_signal_ = nullptr;
  bool fill_by_helpers_only_ = false;
  uint64_t helped_tiles_ = 0;
};

namespace {

// Forwards the stream's calls to the renderer (the stream keeps a reference to its sink).
struct BinningSink {
  TileRendererImpl& impl;
  TriangleSetup& slot() { return impl.slot(); }
  void ready(const TriangleSetup& setup) { impl.ready(setup); }
};

}  // namespace

Result<std::unique_ptr<TileRendererImpl>> TileRendererImpl::create(const TileRendererOptions& options) {
  if (options.threads < 1 || options.threads > kMaxRenderThreads) {
    return Error{"tile renderer: threads = " + std::to_string(options.threads) + "; must be 1.." +
                 std::to_string(kMaxRenderThreads)};
  }
  if (options.tile_size < 16 || options.tile_size > 512 || options.tile_size % 8 != 0) {
    return Error{"tile renderer: tile_size = " + std::to_string(options.tile_size) +
                 "; must be a multiple of 8 in 16..512"};
  }
  if (options.triangle_capacity < 1 || options.triangle_capacity > (size_t{1} << 24)) {
    return Error{"tile renderer: triangle_capacity = " + std::to_string(options.triangle_capacity) +
                 "; must be 1..16777216"};
  }
  if (options.draw_capacity < 1 || options.draw_capacity > (size_t{1} << 20)) {
    return Error{"tile renderer: draw_capacity = " + std::to_string(options.draw_capacity) +
                 "; must be 1..1048576"};
  }
  if (options.helpers < 0 || options.helpers > kMaxRenderThreads) {
    return Error{"tile renderer: helpers = " + std::to_string(options.helpers) + "; must be 0.." +
                 std::to_string(kMaxRenderThreads)};
  }
  std::unique_ptr<TileRendererImpl> impl(new TileRendererImpl());
  impl->options_ = options;
  impl->tile_size_ = options.tile_size;
  const size_t tiles_per_side = (kMaxTargetSize + options.tile_size - 1) / options.tile_size;
  const size_t max_tiles = tiles_per_side * tiles_per_side;
  // Any single item fits (it touches at most every tile); small triangles touch one to four.
  impl->entry_capacity_ = std::max(4 * options.triangle_capacity, max_tiles);
  impl->item_capacity_ = options.triangle_capacity + options.draw_capacity;
  impl->setups_ = std::make_unique<TriangleSetup[]>(options.triangle_capacity);
  impl->draws_ = std::make_unique<DrawRecord[]>(options.draw_capacity);
  impl->items_ = std::make_unique<BinItem[]>(impl->item_capacity_);
  impl->tile_start_ = std::make_unique<uint32_t[]>(max_tiles + 1);
  impl->tile_cursor_ = std::make_unique<uint32_t[]>(max_tiles);
  impl->entries_ = std::make_unique<uint32_t[]>(impl->entry_capacity_);
  // The renderer's threads first, then one slot per helper.
  impl->thread_stats_ = std::make_unique<ThreadStats[]>(static_cast<size_t>(options.threads) +
                                                        static_cast<size_t>(options.helpers));
  if (options.threads > 1) {
    Result<std::unique_ptr<detail::TileWorkerPool>> pool = detail::TileWorkerPool::create(options.threads);
    if (!pool.ok()) return Error{"tile renderer: " + pool.error().message};
    impl->pool_ = std::move(pool.value());
  }
  return impl;
}

void TileRendererImpl::begin(const RenderTarget& target) {
  fill_recorded();
  target_ = target;
  // validate_target() checks a state's viewport too; a 1×1 one checks the target alone.
  RenderState probe;
  probe.viewport = {0, 0, 1, 1};
  target_valid_ = validate_target(probe, target);
  tiles_x_ = target_valid_ ? (target.color.width + tile_size_ - 1) / tile_size_ : 0;
  tiles_y_ = target_valid_ ? (target.color.height + tile_size_ - 1) / tile_size_ : 0;
}

void TileRendererImpl::reserve_draw_and_item() {
  if (draw_count_ == options_.draw_capacity || item_count_ == item_capacity_) flush_early();
}

void TileRendererImpl::add_item(uint32_t triangle, const ClipRect& box) {
  const auto tile_x0 = static_cast<uint16_t>(box.x0 / tile_size_);
  const auto tile_y0 = static_cast<uint16_t>(box.y0 / tile_size_);
  const auto tile_x1 = static_cast<uint16_t>((box.x1 - 1) / tile_size_);
  const auto tile_y1 = static_cast<uint16_t>((box.y1 - 1) / tile_size_);
  items_[item_count_++] =
      BinItem{triangle, static_cast<uint32_t>(current_draw_), tile_x0, tile_y0, tile_x1, tile_y1};
  entry_count_ += size_t{tile_x1 - tile_x0 + 1u} * (tile_y1 - tile_y0 + 1u);
}

void TileRendererImpl::clear(std::optional<Rgba8> color, std::optional<double> depth, const PixelRect& rect) {
  if (!target_valid_ || (!color && !depth)) return;
  const ClipRect cut = detail::intersect(ClipRect{0, 0, target_.color.width, target_.color.height}, rect);
  if (detail::is_empty(cut)) return;
  reserve_draw_and_item();
  // A whole-target clear touches every tile: make room for that many entries.
  if (entry_count_ + static_cast<size_t>(tiles_x_) * tiles_y_ > entry_capacity_) flush_early();
  DrawRecord& record = draws_[draw_count_];
  record = DrawRecord{};
  record.is_clear = true;
  record.rect = cut;
  record.clear_color = color.has_value();
  record.clear_depth = depth.has_value() && target_.depth.values != nullptr;
  record.color = color.value_or(Rgba8{});
  record.depth = depth.value_or(1.0);
  current_draw_ = static_cast<int64_t>(draw_count_++);
  add_item(kNoTriangle, cut);
  current_draw_ = -1;
}

template <typename Draw>
void TileRendererImpl::submit(const RenderState& state, DrawStats* stats, const Draw& draw) {
  DrawStats local;
  DrawStats& counters = stats != nullptr ? *stats : local;
  if (!target_valid_ || !validate_target(state, target_)) return;
  const ClipRect rect = detail::writable_rect(state, target_);
  if (detail::is_empty(rect)) return;
  if (draw_count_ == options_.draw_capacity) flush_early();
  DrawRecord& record = draws_[draw_count_];
  record = DrawRecord{};
  record.state = state;
  record.rect = rect;
  current_draw_ = static_cast<int64_t>(draw_count_++);
  BinningSink sink{*this};
  detail::TriangleStream<BinningSink> stream(state, rect, counters, sink);
  draw(stream);
  current_draw_ = -1;
}

TriangleSetup& TileRendererImpl::slot() {
  if (triangle_count_ == options_.triangle_capacity || item_count_ == item_capacity_) flush_early();
  return setups_[triangle_count_];
}

void TileRendererImpl::ready(const TriangleSetup& setup) {
  const ClipRect box{setup.x, setup.y, setup.x + setup.width, setup.y + setup.height};
  const size_t entries = size_t{(box.x1 - 1) / tile_size_ - box.x0 / tile_size_ + 1u} *
                         ((box.y1 - 1) / tile_size_ - box.y0 / tile_size_ + 1u);
  if (entry_count_ + entries > entry_capacity_) {
    // The triangle is in the slot the flush frees: keep it and put it first afterwards.
    const TriangleSetup kept = setup;
    flush_early();
    setups_[0] = kept;
  }
  add_item(static_cast<uint32_t>(triangle_count_), box);
  ++triangle_count_;
}

void TileRendererImpl::flush_early() {
  ++early_flushes_;
  const int64_t current = current_draw_;
  fill_recorded();
  // The draw being recorded continues after the flush as the first record.
  if (current >= 0) {
    draws_[0] = draws_[static_cast<size_t>(current)];
    draw_count_ = 1;
    current_draw_ = 0;
  }
}

void TileRendererImpl::bin() {
  const auto tile_count = static_cast<size_t>(tiles_x_) * tiles_y_;
  std::fill(tile_start_.get(), tile_start_.get() + tile_count + 1, 0u);
  for (size_t i = 0; i < item_count_; ++i) {
    const BinItem& item = items_[i];
    for (uint32_t ty = item.tile_y0; ty <= item.tile_y1; ++ty) {
      for (uint32_t tx = item.tile_x0; tx <= item.tile_x1; ++tx) ++tile_start_[ty * tiles_x_ + tx + 1];
    }
  }
  for (size_t tile = 0; tile < tile_count; ++tile) {
    tile_start_[tile + 1] += tile_start_[tile];
    tile_cursor_[tile] = tile_start_[tile];
  }
  for (size_t i = 0; i < item_count_; ++i) {
    const BinItem& item = items_[i];
    for (uint32_t ty = item.tile_y0; ty <= item.tile_y1; ++ty) {
      for (uint32_t tx = item.tile_x0; tx <= item.tile_x1; ++tx)
        entries_[tile_cursor_[ty * tiles_x_ + tx]++] = static_cast<uint32_t>(i);
    }
  }
}

void TileRendererImpl::fill_recorded() {
  if (item_count_ > 0 && target_valid_) {
    bin();
    next_tile_.store(0, std::memory_order_relaxed);
    open_to_helpers();
    auto task = [](void* context, int thread_index) {
      static_cast<TileRendererImpl*>(context)->fill_tiles(thread_index);
    };
    // The pool's hand-offs order the binning above before the workers read it.
    if (fill_by_helpers_only_) {
      wait_until_helpers_claimed_every_tile();
    } else if (pool_ != nullptr) {
      pool_->run(task, this);
    } else {
      task(this, 0);
    }
    close_to_helpers();
    for (int i = 0; i < threads() + options_.helpers; ++i) {
      ThreadStats& slot = thread_stats_[static_cast<size_t>(i)];
      fill_stats_.fragments_written += slot.stats.fragments_written;
      helped_tiles_ += slot.tiles;
      slot = ThreadStats{};
    }
  }
  triangle_count_ = 0;
  draw_count_ = 0;
  item_count_ = 0;
  entry_count_ = 0;
  current_draw_ = -1;
}

void TileRendererImpl::fill_tiles(int thread_index) {
  fill_unclaimed_tiles(thread_stats_[static_cast<size_t>(thread_index)].stats);
}

int TileRendererImpl::fill_unclaimed_tiles(DrawStats& stats) {
  const int tile_count = tiles_x_ * tiles_y_;
  int filled = 0;
  const detail::FlushDenormals flush_denormals;
  for (int tile = next_tile_.fetch_add(1, std::memory_order_relaxed); tile < tile_count;
       tile = next_tile_.fetch_add(1, std::memory_order_relaxed)) {
    fill_tile(tile, stats);
    ++filled;
  }
  return filled;
}

void TileRendererImpl::open_to_helpers() {
  if (options_.helpers == 0) return;
  // Release: a helper that enters (acquire) sees the bins, the target and the reset counter.
  helper_state_.fetch_or(kOpenToHelpers, std::memory_order_release);
  if (publish_signal_ != nullptr) {
    publish_signal_->fetch_add(1, std::memory_order_release);
    publish_signal_->notify_all();
  }
}

void TileRendererImpl::wait_until_helpers_claimed_every_tile() {
  // The counter only grows while the flush is open (helper_state_ could return to a value it had,
  // and a wait on it would miss the change); a helper notifies it after exhausting it.
  const int tile_count = tiles_x_ * tiles_y_;
  for (int claimed = next_tile_.load(std::memory_order_relaxed); claimed < tile_count;
       claimed = next_tile_.load(std::memory_order_relaxed)) {
    next_tile_.wait(claimed, std::memory_order_relaxed);
  }
}

void TileRendererImpl::close_to_helpers() {
  if (options_.helpers == 0) return;
  // Every tile is claimed by now; a helper entering after this finds the flush closed. The ones
  // inside finish their last tile: wait for them (acquire: their pixels before our return).
  helper_state_.fetch_and(~kOpenToHelpers, std::memory_order_acq_rel);
  for (uint32_t state = helper_state_.load(std::memory_order_acquire); state != 0;
       state = helper_state_.load(std::memory_order_acquire)) {
    helper_state_.wait(state, std::memory_order_acquire);
  }
}

int TileRendererImpl::help_fill(int helper) {
  if (helper < 0 || helper >= options_.helpers) return 0;
  uint32_t state = helper_state_.load(std::memory_order_relaxed);
  do {
    if ((state & kOpenToHelpers) == 0) return 0;
  } while (!helper_state_.compare_exchange_weak(state, state + 1, std::memory_order_acquire,
                                                std::memory_order_relaxed));
  ThreadStats& slot = thread_stats_[static_cast<size_t>(threads()) + static_cast<size_t>(helper)];
  const int filled = fill_unclaimed_tiles(slot.stats);
  next_tile_.notify_all();  // for wait_until_helpers_claimed_every_tile()
  slot.tiles += static_cast<uint64_t>(filled);
  // Release: our pixels and counters before the owner's acquire in close_to_helpers().
  // Once closed the state only falls, so close_to_helpers()' wait on it cannot miss a change.
  helper_state_.fetch_sub(1, std::memory_order_release);
  helper_state_.notify_all();
  return filled;
}

void TileRendererImpl::fill_tile(int tile, DrawStats& stats) {
  const int x0 = (tile % tiles_x_) * tile_size_;
  const int y0 = (tile / tiles_x_) * tile_size_;
  const ClipRect tile_rect{x0, y0, std::min(x0 + tile_size_, target_.color.width),
                           std::min(y0 + tile_size_, target_.color.height)};
  TriangleSetup cut;
  for (uint32_t e = tile_start_[tile]; e < tile_start_[tile + 1]; ++e) {
    const BinItem& item = items_[entries_[e]];
    const DrawRecord& draw = draws_[item.draw];
    const ClipRect rect = detail::intersect(draw.rect, tile_rect);
    if (detail::is_empty(rect)) continue;
    if (draw.is_clear) {
      const PixelRect pixels{rect.x0, rect.y0, rect.x1 - rect.x0, rect.y1 - rect.y0};
      if (draw.clear_color) clear_color(target_, draw.color, &pixels);
      if (draw.clear_depth) clear_depth(target_, draw.depth, &pixels);
      continue;
    }
    const TriangleSetup& setup = setups_[item.triangle];
    if (detail::box_inside(setup, rect)) {
      detail::fill_triangle(draw.state, setup, rect, target_, stats);
    } else if (detail::cut_to_rect(setup, rect, cut)) {
      detail::fill_triangle(draw.state, cut, rect, target_, stats);
    }
  }
}

void TileRendererImpl::flush(DrawStats* stats) {
  fill_recorded();
  if (stats != nullptr) stats->fragments_written += fill_stats_.fragments_written;
  fill_stats_ = DrawStats{};
}

// The public face.

Result<std::unique_ptr<TileRenderer>> TileRenderer::create(const TileRendererOptions& options) {
  Result<std::unique_ptr<TileRendererImpl>> impl = TileRendererImpl::create(options);
  if (!impl.ok()) return impl.error();
  return std::unique_ptr<TileRenderer>(new TileRenderer(std::move(impl.value())));
}

TileRenderer::TileRenderer(std::unique_ptr<TileRendererImpl> impl) : impl_(std::move(impl)) {}
TileRenderer::~TileRenderer() = default;

int TileRenderer::threads() const {
  return impl_->threads();
}
int TileRenderer::tile_size() const {
  return impl_->tile_size();
}
uint64_t TileRenderer::early_flushes() const {
  return impl_->early_flushes();
}
uint64_t TileRenderer::helped_tiles() const {
  return impl_->helped_tiles();
}

int TileRenderer::help_fill(int helper) {
  return impl_->help_fill(helper);
}

void TileRenderer::set_publish_signal(std::atomic<uint32_t>* signal) {
  impl_->set_publish_signal(signal);
}

Status TileRenderer::set_fill_by_helpers_only(bool enabled) {
  if (enabled && impl_->helpers() == 0)
    return Error{"tile renderer: fill by helpers only needs helpers > 0 (TileRendererOptions::helpers)"};
  impl_->set_fill_by_helpers_only(enabled);
  return {};
}

void TileRenderer::begin(const RenderTarget& target) {
  impl_->begin(target);
}

void TileRenderer::clear(std::optional<Rgba8> color, std::optional<double> depth, const PixelRect& rect) {
  impl_->clear(color, depth, rect);
}

void TileRenderer::submit(const RenderState& state, std::span<const ClipVertex> vertices,
                          std::span<const uint32_t> indices, DrawStats* stats) {
  impl_->submit(state, stats, [&](auto& stream) { stream.draw(vertices, indices); });
}

void TileRenderer::submit(const RenderState& state, std::span<const ClipVertex> vertices, DrawStats* stats) {
  impl_->submit(state, stats, [&](auto& stream) { stream.draw(vertices); });
}

void TileRenderer::flush(DrawStats* stats) {
  impl_->flush(stats);
}

}  // namespace gazelight::raster
