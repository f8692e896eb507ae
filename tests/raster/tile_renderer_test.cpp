// The tile renderer gives draw_triangles()' bits for every tile size and thread count: random
// triangles under every render state, 10,000 small and large random triangles (loose and indexed)
// under the states each fill kernel handles, early flushes, clears between draws, and the counters;
// also when a helper thread from outside steals tiles (help_fill()), or is made to fill them all.
// A failure prints both frames' hashes and the first differing pixel.
#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "frame_compare.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/tile_renderer.hpp"

namespace gazelight::raster {
namespace {

struct Frame {
  Frame(int width, int height, PixelFormat format) : color(width, height, format), depth(width, height) {
    color.clear({30, 60, 90, 200});
    depth.clear(0.75);
  }
  RenderTarget target() { return {color.view(), depth.view()}; }
  ColorBuffer color;
  DepthBuffer depth;
};

// One draw call of a recorded sequence.
struct Draw {
  RenderState state;
  std::vector<ClipVertex> vertices;
  std::vector<uint32_t> indices;  // empty: non-indexed
};

void expect_identical(const Frame& reference, const Frame& candidate, const std::string& what) {
  gazelight::test::expect_identical_frames(reference.color, reference.depth, candidate.color, candidate.depth,
                                           what, "immediate", "binned");
}

void expect_same_counters(const DrawStats& a, const DrawStats& b, const std::string& what) {
  EXPECT_EQ(a.triangles_submitted, b.triangles_submitted) << what;
  EXPECT_EQ(a.triangles_clipped_away, b.triangles_clipped_away) << what;
  EXPECT_EQ(a.triangles_culled, b.triangles_culled) << what;
  EXPECT_EQ(a.triangles_degenerate, b.triangles_degenerate) << what;
  EXPECT_EQ(a.triangles_rasterized, b.triangles_rasterized) << what;
  EXPECT_EQ(a.fragments_written, b.fragments_written) << what;
}

Frame render_immediate(const std::vector<Draw>& draws, PixelFormat format, int width, int height,
                       DrawStats& stats) {
  Frame frame(width, height, format);
  for (const Draw& d : draws) {
    if (d.indices.empty()) {
      draw_triangles(d.state, d.vertices, frame.target(), &stats);
    } else {
      draw_triangles(d.state, d.vertices, d.indices, frame.target(), &stats);
    }
  }
  return frame;
}

Frame render_binned(TileRenderer& tiles, const std::vector<Draw>& draws, PixelFormat format, int width,
                    int height, DrawStats& stats) {
  Frame frame(width, height, format);
  tiles.begin(frame.target());
  for (const Draw& d : draws) {
    if (d.indices.empty()) {
      tiles.submit(d.state, d.vertices, &stats);
    } else {
      tiles.submit(d.state, d.vertices, d.indices, &stats);
    }
  }
  tiles.flush(&stats);
  return frame;
}

std::unique_ptr<TileRenderer> make_renderer(int threads, int tile_size, size_t triangles = 8192,
                                            size_t draws = 512, int helpers = 0) {
  TileRendererOptions options;
  options.threads = threads;
  options.tile_size = tile_size;
  options.triangle_capacity = triangles;
  options.draw_capacity = draws;
  options.helpers = helpers;
  Result<std::unique_ptr<TileRenderer>> renderer = TileRenderer::create(options);
  EXPECT_TRUE(renderer.ok()) << renderer.error().message;
  return renderer.ok() ? std::move(renderer.value()) : nullptr;
}

// Every render state combination of the equivalence test, small random batches, through a small
// target with an offset viewport and a scissor: binned on one and three threads with 16-pixel tiles.
TEST(TileRenderer, RandomTrianglesUnderEveryStateMatchImmediate) {
  std::mt19937 rng(20261213);
  const Texture texture = gazelight::test::checker_texture();
  constexpr int kWidth = 67;
  constexpr int kHeight = 45;
  std::unique_ptr<TileRenderer> one = make_renderer(1, 16);
  std::unique_ptr<TileRenderer> three = make_renderer(3, 16);
  ASSERT_TRUE(one && three);
  int combinations = 0;
  for (PixelFormat format : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    for (int func = 0; func < 8; ++func) {
      for (int variant = 0; variant < 6; ++variant) {
        Draw draw;
        RenderState& state = draw.state;
        state = gazelight::test::combination_state(func, variant, kWidth, kHeight);
        state.texture = variant >= 3 ? &texture : nullptr;
        state.fill_path = func == 7 ? FillPath::kScalar : FillPath::kVector;
        draw.vertices = gazelight::test::random_clip_triangles(rng, 40, variant == 2 ? 6.0f : 1.3f);
        const std::vector<Draw> draws{draw};
        DrawStats reference_stats;
        const Frame reference = render_immediate(draws, format, kWidth, kHeight, reference_stats);
        for (TileRenderer* tiles : {one.get(), three.get()}) {
          DrawStats stats;
          const Frame binned = render_binned(*tiles, draws, format, kWidth, kHeight, stats);
          const std::string what = std::string(pixel_format_name(format)) + " func " + std::to_string(func) +
                                   " variant " + std::to_string(variant) + ", " +
                                   std::to_string(tiles->threads()) + " threads";
          expect_identical(reference, binned, what);
          expect_same_counters(reference_stats, stats, what);
        }
        ++combinations;
      }
    }
  }
  EXPECT_EQ(combinations, 3 * 8 * 6);
}

// The equivalence test's 10,000 triangles (9,900 small, 100 far into and beyond the guard band, and
// 1,000 repeated at equal depths) under untextured and textured states, loose and indexed (in
// reverse order), on 1..4 threads and two tile sizes.
TEST(TileRenderer, TenThousandTrianglesOnOneToFourThreadsMatchImmediate) {
  std::mt19937 rng(7);
  std::vector<ClipVertex> vertices = gazelight::test::random_clip_triangles(rng, 9900, 1.1f);
  const std::vector<ClipVertex> large = gazelight::test::random_clip_triangles(rng, 100, 40.0f);
  vertices.insert(vertices.end(), large.begin(), large.end());
  for (size_t i = 0; i < 3000; ++i) {
    ClipVertex again = vertices[i];
    again.color = {again.color.b, again.color.r, again.color.g, again.color.a};
    vertices.push_back(again);
  }
  std::vector<uint32_t> reversed(vertices.size());
  for (size_t i = 0; i < reversed.size(); ++i) reversed[i] = static_cast<uint32_t>(reversed.size() - 1 - i);
  const Texture texture = gazelight::test::checker_texture();

  RenderState base;
  base.viewport = {0, 0, 320, 240};
  // Each draw is one case (the whole set per draw keeps the test to a few seconds in sanitizer builds).
  struct Case {
    RenderState state;
    PixelFormat format;
    bool indexed;
  };
  std::vector<Case> cases;
  {
    Case c{base, PixelFormat::kXrgb8888, false};  // the reference scene's state, secondary colour
    c.state.cull = CullMode::kBack;
    c.state.secondary_color = true;
    cases.push_back(c);
  }
  {
    Case c{base, PixelFormat::kRgb565, true};  // textured, alpha-blended, scissored, into RGB565
    c.state.texture = &texture;
    c.state.sampler.filter = TextureFilter::kBilinear;
    c.state.blend = BlendMode::kAlpha;
    c.state.depth_func = DepthFunc::kLequal;
    c.state.scissor_enabled = true;
    c.state.scissor = {13, 7, 281, 219};
    cases.push_back(c);
  }
  struct Config {
    int threads, tile_size;
  };
  const Config configs[] = {{1, 64}, {2, 64}, {3, 64}, {4, 64}, {3, 16}};
  std::vector<std::unique_ptr<TileRenderer>> renderers;
  for (const Config& config : configs) {
    renderers.push_back(make_renderer(config.threads, config.tile_size, 16384));
    ASSERT_NE(renderers.back(), nullptr);
  }
  int index = 0;
  for (const Case& c : cases) {
    const std::vector<Draw> draws{{c.state, vertices, c.indexed ? reversed : std::vector<uint32_t>{}}};
    DrawStats reference_stats;
    const Frame reference = render_immediate(draws, c.format, 320, 240, reference_stats);
    EXPECT_GT(reference_stats.fragments_written, 50000u) << "the frame must actually draw";
    // The untextured case on every thread count, the textured one on the smallest tiles (sanitizer
    // builds take seconds per frame of these).
    for (size_t r = index == 0 ? 0 : renderers.size() - 1; r < renderers.size(); ++r) {
      TileRenderer* tiles = renderers[r].get();
      DrawStats stats;
      const Frame binned = render_binned(*tiles, draws, c.format, 320, 240, stats);
      const std::string what = "10,000 triangles, case " + std::to_string(index) + ", " +
                               std::to_string(tiles->threads()) + " threads, " +
                               std::to_string(tiles->tile_size()) + "-pixel tiles";
      expect_identical(reference, binned, what);
      expect_same_counters(reference_stats, stats, what);
    }
    ++index;
  }
}

// Tiny capacities force early flushes in the middle of draws, between draws and before clears; each
// tile's order is kept, so the frame is still the immediate one. A clear between draws is ordered.
TEST(TileRenderer, EarlyFlushesAndClearsKeepTheOrder) {
  std::mt19937 rng(3);
  std::vector<Draw> draws;
  for (int i = 0; i < 6; ++i) {
    Draw d;
    d.state.viewport = {0, 0, 100, 80};
    d.state.blend = static_cast<BlendMode>(i % 3);
    d.state.depth_func = i % 2 == 0 ? DepthFunc::kLequal : DepthFunc::kLess;
    d.vertices = gazelight::test::random_clip_triangles(rng, 50, 1.2f);
    draws.push_back(d);
  }
  auto immediate = [&]() {
    Frame frame(100, 80, PixelFormat::kRgba8888);
    for (size_t i = 0; i < draws.size(); ++i) {
      draw_triangles(draws[i].state, draws[i].vertices, frame.target());
      if (i == 2) {
        const PixelRect rect{10, 5, 60, 50};
        clear_color(frame.target(), {1, 2, 3, 4}, &rect);
        clear_depth(frame.target(), 0.5, &rect);
      }
    }
    return frame;
  };
  const Frame reference = immediate();
  for (int threads : {1, 3}) {
    for (auto [triangles, draw_capacity] : {std::pair<size_t, size_t>{7, 2}, {1, 1}, {64, 3}}) {
      std::unique_ptr<TileRenderer> tiles = make_renderer(threads, 16, triangles, draw_capacity);
      ASSERT_NE(tiles, nullptr);
      Frame frame(100, 80, PixelFormat::kRgba8888);
      tiles->begin(frame.target());
      for (size_t i = 0; i < draws.size(); ++i) {
        tiles->submit(draws[i].state, draws[i].vertices);
        if (i == 2) tiles->clear(Rgba8{1, 2, 3, 4}, 0.5, PixelRect{10, 5, 60, 50});
      }
      tiles->flush();
      const std::string what = std::to_string(threads) + " threads, capacity " + std::to_string(triangles) +
                               " triangles, " + std::to_string(draw_capacity) + " draws";
      expect_identical(reference, frame, what);
      EXPECT_GT(tiles->early_flushes(), 0u) << what;
    }
  }
}

// A thread outside the renderer that fills its open flushes until destroyed, as the other eye's
// thread does in engine::EyeWorkers: it waits on the publish signal while no flush is open.
class HelperThread {
 public:
  explicit HelperThread(TileRenderer& tiles) : tiles_(tiles) {
    tiles_.set_publish_signal(&wake_);
    thread_ = std::thread([this] { run(); });
  }
  ~HelperThread() {
    stopping_.store(true, std::memory_order_release);
    wake_.fetch_add(1, std::memory_order_release);
    wake_.notify_all();
    thread_.join();
    tiles_.set_publish_signal(nullptr);
  }
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

 private:
  void run() {
    for (;;) {
      const uint32_t seen = wake_.load(std::memory_order_acquire);
      if (stopping_.load(std::memory_order_acquire)) return;
      tiles_.help_fill(0);
      wake_.wait(seen, std::memory_order_acquire);
    }
  }
  TileRenderer& tiles_;
  std::atomic<uint32_t> wake_{0};
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

std::unique_ptr<TileRenderer> make_helped_renderer(int threads, int tile_size, size_t triangles = 16384,
                                                   size_t draws = 512) {
  return make_renderer(threads, tile_size, triangles, draws, 1);
}

// Stolen tiles: with the owner filling none (the test hook), the helper fills every tile of every
// flush; with the owner filling too, they race for the counter. Either way the immediate bits and
// counters, on one and two owner threads, 16- and 64-pixel tiles, with early flushes and a clear.
TEST(TileRenderer, TilesFilledByAHelperThreadMatchImmediate) {
  std::mt19937 rng(11);
  std::vector<ClipVertex> vertices = gazelight::test::random_clip_triangles(rng, 3000, 1.1f);
  const std::vector<ClipVertex> large = gazelight::test::random_clip_triangles(rng, 30, 40.0f);
  vertices.insert(vertices.end(), large.begin(), large.end());
  RenderState state;
  state.viewport = {0, 0, 320, 240};
  state.cull = CullMode::kBack;
  state.secondary_color = true;
  const std::vector<Draw> draws{{state, vertices, {}}};
  DrawStats reference_stats;
  const Frame reference = render_immediate(draws, PixelFormat::kXrgb8888, 320, 240, reference_stats);
  EXPECT_GT(reference_stats.fragments_written, 30000u) << "the frame must actually draw";
  struct Config {
    int threads, tile_size;
    bool helpers_only;
  };
  for (const Config config :
       {Config{1, 16, true}, Config{2, 64, true}, Config{1, 64, false}, Config{2, 16, false}}) {
    std::unique_ptr<TileRenderer> tiles = make_helped_renderer(config.threads, config.tile_size);
    ASSERT_NE(tiles, nullptr);
    ASSERT_TRUE(tiles->set_fill_by_helpers_only(config.helpers_only).ok());
    const HelperThread helper(*tiles);
    const std::string what = std::to_string(config.threads) + " owner threads, " +
                             std::to_string(config.tile_size) + "-pixel tiles, " +
                             (config.helpers_only ? "every tile stolen" : "racing for tiles");
    const uint64_t helped_before = tiles->helped_tiles();
    const uint64_t early_before = tiles->early_flushes();
    DrawStats stats;
    const Frame binned = render_binned(*tiles, draws, PixelFormat::kXrgb8888, 320, 240, stats);
    expect_identical(reference, binned, what);
    expect_same_counters(reference_stats, stats, what);
    const int tile_count =
        ((320 + config.tile_size - 1) / config.tile_size) * ((240 + config.tile_size - 1) / config.tile_size);
    // Every tile of every flush (the guard-band triangles fill the bins: early flushes too).
    const uint64_t flushes = tiles->early_flushes() - early_before + 1;
    if (config.helpers_only) {
      EXPECT_EQ(tiles->helped_tiles() - helped_before, flushes * uint64_t(tile_count)) << what;
    }
  }
  // Early flushes (tiny capacities) open one flush after another; the helper takes all of each.
  std::unique_ptr<TileRenderer> tiles = make_helped_renderer(1, 16, 500, 4);
  ASSERT_NE(tiles, nullptr);
  ASSERT_TRUE(tiles->set_fill_by_helpers_only(true).ok());
  const HelperThread helper(*tiles);
  DrawStats stats;
  const Frame binned = render_binned(*tiles, draws, PixelFormat::kXrgb8888, 320, 240, stats);
  expect_identical(reference, binned, "every tile stolen, early flushes");
  EXPECT_GE(tiles->early_flushes(), 4u);
  EXPECT_EQ(tiles->helped_tiles(), (tiles->early_flushes() + 1) * 300u);
}

TEST(TileRenderer, InvalidOptionsAndTargetsAreReportedNotDrawn) {
  TileRendererOptions options;
  options.threads = 0;
  Result<std::unique_ptr<TileRenderer>> bad = TileRenderer::create(options);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("threads = 0"), std::string::npos) << bad.error().message;
  options.threads = 2;
  options.tile_size = 20;
  bad = TileRenderer::create(options);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("tile_size = 20"), std::string::npos) << bad.error().message;
  options.tile_size = 64;
  options.helpers = -1;
  bad = TileRenderer::create(options);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("helpers = -1"), std::string::npos) << bad.error().message;

  // A target without pixels records nothing and flushes nothing; a valid one afterwards draws.
  std::unique_ptr<TileRenderer> tiles = make_renderer(2, 64);
  ASSERT_NE(tiles, nullptr);
  // Filling by helpers only without any would wait for ever: refused.
  const Status no_helpers = tiles->set_fill_by_helpers_only(true);
  ASSERT_FALSE(no_helpers.ok());
  EXPECT_NE(no_helpers.error().message.find("helpers > 0"), std::string::npos) << no_helpers.error().message;
  std::mt19937 rng(5);
  Draw d;
  d.state.viewport = {0, 0, 40, 30};
  d.vertices = gazelight::test::random_clip_triangles(rng, 20, 1.0f);
  tiles->begin(RenderTarget{});
  DrawStats nothing;
  tiles->submit(d.state, d.vertices, &nothing);
  tiles->flush(&nothing);
  EXPECT_EQ(nothing.triangles_submitted, 0u);
  EXPECT_EQ(nothing.fragments_written, 0u);
  DrawStats reference_stats, stats;
  const Frame reference = render_immediate({d}, PixelFormat::kXrgb8888, 40, 30, reference_stats);
  const Frame binned = render_binned(*tiles, {d}, PixelFormat::kXrgb8888, 40, 30, stats);
  expect_identical(reference, binned, "after an invalid target");
  EXPECT_GT(stats.fragments_written, 0u);
}

}  // namespace
}  // namespace gazelight::raster
