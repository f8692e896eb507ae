// Deferred, tile-binned rasterization of one frame, optionally on several threads.
//
// A frame's draw calls are recorded, not drawn: each triangle goes through the vertex stage,
// clipping and triangle setup once, when it is submitted, and is binned to the screen tiles its
// bounding box touches. flush() then fills tile by tile, each tile's triangles in submission order
// with the writable rectangle cut to the tile, so a tile's colour and depth stay in cache while its
// triangles are drawn, and disjoint tiles can be filled by different threads at the same time.
//
// The output is bit-identical to draw_triangles() for any tile size and thread count: fill results
// per pixel do not depend on the rectangle they are cut to (planes are anchored at the triangle's
// first vertex, edge functions are exact integers), and every pixel sees its triangles in the order
// they were submitted (tests/raster/tile_renderer_test.cpp).
//
// All storage is allocated by create() (fixed capacity; when it is full, the recorded work is
// flushed early, which keeps every tile's order). Recording and flushing allocate nothing and
// throw nothing. The vertex and index spans passed to submit() are read during the call only; the
// texture a RenderState points to must stay valid until flush().
//
// Helpers: threads outside the renderer (e.g. the other eye's thread once its own eye is done) can
// join a flush with help_fill() and take tiles from the same atomic counter as the renderer's own
// threads. A flush publishes its bins with a release before the first tile is handed out and, before
// it returns, waits (blocking, not spinning) until every helper inside it has left, acquiring their
// pixels; so the target is complete when flush() returns, whoever filled which tile.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "gazelight/core/result.hpp"
#include "gazelight/raster/pixel_format.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/raster/vertex.hpp"

namespace gazelight::raster {

/// The most threads one TileRenderer fills with (the calling thread included).
inline constexpr int kMaxRenderThreads = 64;

struct TileRendererOptions {
  /// Threads that fill tiles, the calling thread included: 1 fills on the calling thread only,
  /// N starts N − 1 persistent workers. 1 .. kMaxRenderThreads.
  int threads = 1;
  /// Tile edge in pixels, a multiple of 8 in [16, 512] (whole 4×2 blocks of the block fill).
  int tile_size = 64;
  /// Set-up triangles held before an early flush (each costs about 250 bytes).
  size_t triangle_capacity = 8192;
  /// Draw calls and clears held before an early flush.
  size_t draw_capacity = 512;
  /// Threads outside the renderer that may call help_fill() at the same time, 0 .. kMaxRenderThreads
  /// (each needs its own fragment counters). 0: flushes are never opened to helpers.
  int helpers = 0;
};

/// The number of CPUs this process may run on (at least 1): the default thread count.
int available_cpus();

class TileRendererImpl;

class TileRenderer {
 public:
  /// Allocates every buffer and starts the workers. Fails, naming the option, on an invalid
  /// option or when a thread cannot be started.
  static Result<std::unique_ptr<TileRenderer>> create(const TileRendererOptions& options = {});
  /// Stops and joins the workers (recorded, unflushed work is dropped).
  ~TileRenderer();
  TileRenderer(const TileRenderer&) = delete;
  TileRenderer& operator=(const TileRenderer&) = delete;

  int threads() const;
  int tile_size() const;

  /// Starts recording for `target` (flushing first whatever was recorded for another target).
  /// A target that fails validate_target()'s size limits records nothing until the next begin().
  void begin(const RenderTarget& target);

  /// Records clear_color() (when `color` is set) and clear_depth() (when `depth` is set) of `rect`,
  /// in order with the draws around it.
  void clear(std::optional<Rgba8> color, std::optional<double> depth, const PixelRect& rect);

  /// Records draw_triangles(state, vertices, indices, target, stats): the setup counters are added
  /// to `stats` now, the fragments written when the triangles are filled (see flush()).
  void submit(const RenderState& state, std::span<const ClipVertex> vertices,
              std::span<const uint32_t> indices, DrawStats* stats = nullptr);
  /// Records the non-indexed draw_triangles(state, vertices, target, stats).
  void submit(const RenderState& state, std::span<const ClipVertex> vertices, DrawStats* stats = nullptr);

  /// Fills everything recorded since begin() or the last flush(); returns when the target holds the
  /// result. Adds the fragments written since the last flush() (early flushes included) to `stats`.
  void flush(DrawStats* stats = nullptr);

  /// Early flushes so far (capacity reached), for tests and tuning.
  uint64_t early_flushes() const;

  /// For a helper thread: fills unclaimed tiles of the flush in progress, if there is one, and
  /// returns how many it filled (0 when no flush is open or its tiles are all taken). Never blocks
  /// and may be called at any time, concurrently with anything the owning thread does; `helper`
  /// (0 .. helpers − 1) is the caller's own counter slot: two concurrent callers use two slots.
  int help_fill(int helper);
  /// `signal` (or nullptr) is incremented (release) and notified every time a flush opens its tiles
  /// to helpers, so that a helper can std::atomic::wait() on it instead of polling. Not during a flush.
  void set_publish_signal(std::atomic<uint32_t>* signal);
  /// Tiles filled by helpers so far (summed when each flush ends).
  uint64_t helped_tiles() const;
  /// Test hook: when on, the renderer's own threads fill no tile and flush() waits until helpers have
  /// filled them all, so a test can check that stolen tiles give the same bits. Needs helpers > 0 (an
  /// error otherwise) and a helper that does come, or flush() waits for ever.
  Status set_fill_by_helpers_only(bool enabled);

 private:
  explicit TileRenderer(std::unique_ptr<TileRendererImpl> impl);
  std::unique_ptr<TileRendererImpl> impl_;
};

}  // namespace gazelight::raster
