// Watertightness: random triangulations drawn with a coverage count per pixel. Pixels inside the
// mesh's union must be filled exactly once, pixels outside never, boundary pixels at most once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

constexpr int kWatertightSize = 128;

struct Mesh {
  std::vector<glm::dvec2> points;  // window coordinates, pixels, top-down
  std::vector<uint32_t> indices;
};

// Edges used by exactly one triangle: the outline of the union.
std::vector<std::pair<glm::dvec2, glm::dvec2>> boundary_edges(const Mesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      uint32_t a = mesh.indices[t + e];
      uint32_t b = mesh.indices[t + (e + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::vector<std::pair<glm::dvec2, glm::dvec2>> out;
  for (const auto& [edge, count] : uses) {
    EXPECT_LE(count, 2) << "generator produced a non-manifold edge";
    if (count == 1) {
      out.emplace_back(mesh.points[edge.first], mesh.points[edge.second]);
    }
  }
  return out;
}

double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// Smallest altitude of the triangle, in pixels.
double min_altitude(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return longest > 0.0 ? std::abs(signed_area_y_up(a, b, c)) / longest : 0.0;
}

// Snapping moves each vertex by up to 1/512 pixel per axis, which can flip a sliver thinner than
// that; a flipped sliver overlaps its neighbours legitimately (as on any GPU), so the generators
// keep every altitude above this.
constexpr double kMinAltitude = 0.02;

bool well_conditioned(const Mesh& mesh) {
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    if (min_altitude(mesh.points[mesh.indices[t]], mesh.points[mesh.indices[t + 1]],
                     mesh.points[mesh.indices[t + 2]]) < kMinAltitude) {
      return false;
    }
  }
  return !mesh.indices.empty();
}

enum class Expect : uint8_t { kZero, kOne, kZeroOrOne };

// Classifies every pixel centre against the union of the mesh; centres closer than `margin` pixels
// to the outline may go either way (snapping moves vertices by up to 1/512 pixel).
std::vector<Expect> classify(const Mesh& mesh, double margin) {
  const auto edges = boundary_edges(mesh);
  std::vector<Expect> expect(static_cast<size_t>(kWatertightSize) * kWatertightSize, Expect::kZero);
  for (int y = 0; y < kWatertightSize; ++y) {
    const double cy = y + 0.5;
    std::vector<double> crossings;
    for (const auto& [a, b] : edges) {
      if ((a.y <= cy) != (b.y <= cy)) {
        crossings.push_back(a.x + (cy - a.y) * (b.x - a.x) / (b.y - a.y));
      }
    }
    std::sort(crossings.begin(), crossings.end());
    for (size_t i = 0; i + 1 < crossings.size(); i += 2) {
      for (int x = std::max(0, static_cast<int>(std::ceil(crossings[i] - 0.5)));
           x < kWatertightSize && x + 0.5 < crossings[i + 1]; ++x) {
        expect[static_cast<size_t>(y) * kWatertightSize + x] = Expect::kOne;
      }
    }
  }
  for (const auto& [a, b] : edges) {
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - margin - 1)));
    const int x1 =
        std::min(kWatertightSize - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + margin + 1)));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - margin - 1)));
    const int y1 =
        std::min(kWatertightSize - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + margin + 1)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (distance_to_segment({x + 0.5, y + 0.5}, a, b) < margin) {
          expect[static_cast<size_t>(y) * kWatertightSize + x] = Expect::kZeroOrOne;
        }
      }
    }
  }
  return expect;
}

// --- Mesh generators (all produce consistently oriented, non-overlapping triangles) ---------------

Mesh fan(std::mt19937& rng, double radius) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> spokes(3, 40);
  const int n = spokes(rng);
  // Sorted random angles with gaps below π keep every fan triangle non-degenerate and CCW.
  std::vector<double> angles;
  while (true) {
    angles.clear();
    for (int i = 0; i < n; ++i) {
      angles.push_back(unit(rng) * 2.0 * std::numbers::pi);
    }
    std::sort(angles.begin(), angles.end());
    bool ok = true;
    for (int i = 0; i < n; ++i) {
      const double next = i + 1 < n ? angles[i + 1] : angles[0] + 2.0 * std::numbers::pi;
      ok = ok && next - angles[i] < 0.9 * std::numbers::pi && next - angles[i] > 0.02;
    }
    if (ok) {
      break;
    }
  }
  Mesh mesh;
  mesh.points.push_back({0.0, 0.0});
  for (double a : angles) {
    const double r = radius * (0.4 + 0.6 * unit(rng));
    mesh.points.push_back({r * std::cos(a), r * std::sin(a)});
  }
  for (int i = 0; i < n; ++i) {
    mesh.indices.insert(mesh.indices.end(),
                        {0u, static_cast<uint32_t>(1 + i), static_cast<uint32_t>(1 + (i + 1) % n)});
  }
  return mesh;
}

Mesh jittered_grid(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> cells(2, 16);
  const int nx = cells(rng);
  const int ny = cells(rng);
  const double spacing = (4.0 + 8.0 * unit(rng));
  Mesh mesh;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      // Jitter of at most 0.2 spacing keeps every quad convex, so either diagonal splits it.
      mesh.points.push_back({(i - nx / 2.0 + 0.4 * (unit(rng) - 0.5)) * spacing,
                             (j - ny / 2.0 + 0.4 * (unit(rng) - 0.5)) * spacing});
    }
  }
  const auto at = [nx](int i, int j) { return static_cast<uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (unit(rng) < 0.5) {
        mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      } else {
        mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
        mesh.indices.insert(mesh.indices.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
  return mesh;
}

// Random points inserted into a triangle one by one, each splitting the triangle that contains it
// into three: no Delaunay flips, so slivers and high-valence vertices are common.
Mesh random_insertion(std::mt19937& rng, double radius) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(1, 120);
  Mesh mesh;
  for (int i = 0; i < 3; ++i) {
    const double a = (i + 0.3 * unit(rng)) * 2.0 * std::numbers::pi / 3.0;
    mesh.points.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  mesh.indices = {0, 1, 2};
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    const size_t t = std::uniform_int_distribution<size_t>(0, mesh.indices.size() / 3 - 1)(rng) * 3;
    double u = unit(rng);
    double v = unit(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const uint32_t a = mesh.indices[t];
    const uint32_t b = mesh.indices[t + 1];
    const uint32_t c = mesh.indices[t + 2];
    const glm::dvec2 p =
        mesh.points[a] + u * (mesh.points[b] - mesh.points[a]) + v * (mesh.points[c] - mesh.points[a]);
    if (std::min({min_altitude(mesh.points[a], mesh.points[b], p),
                  min_altitude(mesh.points[b], mesh.points[c], p),
                  min_altitude(mesh.points[c], mesh.points[a], p)}) < 2.0 * kMinAltitude) {
      continue;
    }
    const auto id = static_cast<uint32_t>(mesh.points.size());
    mesh.points.push_back(p);
    mesh.indices[t + 2] = id;  // (a, b, p)
    mesh.indices.insert(mesh.indices.end(), {b, c, id, c, a, id});
  }
  return mesh;
}

// Random points on a convex polygon's outline, fanned from one of them.
Mesh convex_polygon_fan(std::mt19937& rng, double radius) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = std::uniform_int_distribution<int>(3, 30)(rng);
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) {
    angles.push_back(unit(rng) * 2.0 * std::numbers::pi);
  }
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end(), [](double a, double b) { return b - a < 1e-3; }),
               angles.end());
  Mesh mesh;
  for (double a : angles) {
    mesh.points.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  for (uint32_t i = 1; i + 1 < mesh.points.size(); ++i) {
    if (std::abs(signed_area_y_up(mesh.points[0], mesh.points[i], mesh.points[i + 1])) > 1e-6) {
      mesh.indices.insert(mesh.indices.end(), {0u, i, i + 1});
    }
  }
  return mesh;
}

// Moves the mesh to a random place, orientation and subpixel offset.
void place(Mesh& mesh, std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double angle = unit(rng) * 2.0 * std::numbers::pi;
  const glm::dvec2 centre{kWatertightSize / 2.0 + (unit(rng) - 0.5) * spread,
                          kWatertightSize / 2.0 + (unit(rng) - 0.5) * spread};
  for (glm::dvec2& p : mesh.points) {
    p = centre + glm::dvec2{std::cos(angle) * p.x - std::sin(angle) * p.y,
                            std::sin(angle) * p.x + std::cos(angle) * p.y};
  }
}

// The triangles that fill pixel (x, y) when drawn alone, for failure messages: window coordinates
// as the test computed them, clip coordinates as drawn, and whether the centre is inside in exact
// (double) arithmetic.
std::string triangles_filling(const Mesh& mesh, const std::vector<uint32_t>& indices,
                              const std::vector<ClipVertex>& vertices, size_t x, size_t y) {
  std::string out;
  const glm::dvec2 centre{static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5};
  for (size_t t = 0; t < indices.size(); t += 3) {
    Canvas canvas(kWatertightSize, kWatertightSize, PixelFormat::kRgba8888, false);
    const ClipVertex tri[3] = {vertices[indices[t]], vertices[indices[t + 1]], vertices[indices[t + 2]]};
    draw_triangles(coverage_state(kWatertightSize, kWatertightSize), tri, canvas.target());
    if (canvas.pixel(static_cast<int>(x), static_cast<int>(y)).r == 0) {
      continue;
    }
    const glm::dvec2 p0 = mesh.points[indices[t]], p1 = mesh.points[indices[t + 1]],
                     p2 = mesh.points[indices[t + 2]];
    const double area = signed_area_y_up(p0, p1, p2);
    const double l0 = signed_area_y_up(centre, p1, p2) / area;
    const double l1 = signed_area_y_up(p0, centre, p2) / area;
    const double l2 = 1.0 - l0 - l1;
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "  triangle %zu fills it; exact barycentrics (%.6f, %.6f, %.6f):\n",
                  t / 3, l0, l1, l2);
    out += buffer;
    for (const ClipVertex& v : tri) {
      std::snprintf(buffer, sizeof buffer, "    clip (%.9g, %.9g, %.9g, %.9g)\n", v.clip.x, v.clip.y,
                    v.clip.z, v.clip.w);
      out += buffer;
    }
  }
  return out;
}

struct Outcome {
  int failures = 0;
  int64_t interior_pixels_checked = 0;
  std::string first_failure;
};

// Draws `mesh` with random winding per triangle and random w per vertex and checks the coverage.
// `z_slope` (per pixel, along x) adds an NDC depth ramp; pixels beyond near/far must stay empty.
void check_mesh(const Mesh& mesh, std::mt19937& rng, const std::string& label, bool indexed, double z_slope,
                Outcome& outcome) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ClipVertex> vertices;
  const double z_origin = kWatertightSize / 2.0;
  for (const glm::dvec2& p : mesh.points) {
    const double w = std::exp2(unit(rng) * 5.0 - 2.0);  // 0.25 .. 8
    const double z_ndc = z_slope != 0.0 ? (p.x - z_origin) * z_slope : (unit(rng) - 0.5) * 1.8;
    vertices.push_back(window_vertex(p.x, p.y, kWatertightSize, kWatertightSize, coverage_color(), z_ndc, w));
  }
  std::vector<uint32_t> indices = mesh.indices;
  for (size_t t = 0; t < indices.size(); t += 3) {
    if (unit(rng) < 0.5) {
      std::swap(indices[t + 1], indices[t + 2]);
    }
  }
  Canvas canvas(kWatertightSize, kWatertightSize, PixelFormat::kRgba8888, false);
  Canvas vector_canvas(kWatertightSize, kWatertightSize, PixelFormat::kRgba8888, false);
  RenderState state = coverage_state(kWatertightSize, kWatertightSize);
  RenderState vector_state = state;
  vector_state.fill_path = FillPath::kVector;
  if (indexed) {
    draw_triangles(state, vertices, indices, canvas.target());
    draw_triangles(vector_state, vertices, indices, vector_canvas.target());
  } else {
    std::vector<ClipVertex> soup;
    for (uint32_t i : indices) {
      soup.push_back(vertices[i]);
    }
    draw_triangles(state, soup, canvas.target());
    draw_triangles(vector_state, soup, vector_canvas.target());
  }
  if (vector_canvas.red_channel() != canvas.red_channel()) {
    if (outcome.failures++ == 0) {
      outcome.first_failure = label + ": the vector fill path covers different pixels than the scalar one\n" +
                              ascii_map(vector_canvas.red_channel(), kWatertightSize, kWatertightSize);
    }
  }
  const double margin = 0.02;
  std::vector<Expect> expect = classify(mesh, margin);
  if (z_slope != 0.0) {
    for (int y = 0; y < kWatertightSize; ++y) {
      for (int x = 0; x < kWatertightSize; ++x) {
        const double z = (x + 0.5 - z_origin) * z_slope;
        Expect& e = expect[static_cast<size_t>(y) * kWatertightSize + x];
        if (std::abs(std::abs(z) - 1.0) < margin * std::abs(z_slope)) {
          e = Expect::kZeroOrOne;
        } else if (std::abs(z) > 1.0) {
          e = Expect::kZero;
        }
      }
    }
  }
  const std::vector<int> counts = canvas.red_channel();
  for (size_t i = 0; i < counts.size(); ++i) {
    outcome.interior_pixels_checked += expect[i] == Expect::kOne ? 1 : 0;
    const bool ok = expect[i] == Expect::kOne    ? counts[i] == 1
                    : expect[i] == Expect::kZero ? counts[i] == 0
                                                 : counts[i] <= 1;
    if (!ok) {
      if (outcome.failures++ == 0) {
        outcome.first_failure =
            label + ": pixel (" + std::to_string(i % kWatertightSize) + ", " +
            std::to_string(i / kWatertightSize) + ") filled " + std::to_string(counts[i]) +
            " times, expected " +
            (expect[i] == Expect::kOne    ? "1"
             : expect[i] == Expect::kZero ? "0"
                                          : "0 or 1") +
            "\n" + triangles_filling(mesh, indices, vertices, i % kWatertightSize, i / kWatertightSize);
      }
    }
  }
  if (!canvas.guards_intact()) {
    ++outcome.failures;
    outcome.first_failure += label + ": wrote outside the target\n";
  }
}

// Sanitizer builds run a quarter of the seeds: the same code paths, in a tenth of the time.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSeedDivisor = 4;
#else
constexpr int kSeedDivisor = 1;
#endif

template <typename Generator>
void run_seeds(const char* name, int all_seeds, double spread, Generator generate,
               double z_slope_scale = 0.0) {
  const int seeds = all_seeds / kSeedDivisor;
  Outcome outcome;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937 rng(static_cast<uint32_t>(seed * 7919 + 17));
    Mesh mesh = generate(rng);
    for (int attempt = 0; attempt < 1000 && !well_conditioned(mesh); ++attempt) {
      mesh = generate(rng);
    }
    ASSERT_TRUE(well_conditioned(mesh)) << name << " seed " << seed << ": no well-conditioned mesh generated";
    place(mesh, rng, spread);
    const double z_slope = z_slope_scale * (std::uniform_real_distribution<double>(0.5, 1.5)(rng)) *
                           (seed % 2 == 0 ? 1.0 : -1.0);
    check_mesh(mesh, rng, std::string(name) + " seed " + std::to_string(seed), seed % 3 != 0, z_slope,
               outcome);
  }
  EXPECT_EQ(outcome.failures, 0) << outcome.first_failure;
  // The meshes must be big enough for the check to mean something.
  EXPECT_GT(outcome.interior_pixels_checked, int64_t{20} * seeds) << name;
}

TEST(Watertight, FansAroundACentre) {
  run_seeds("fan", 300, 40.0, [](std::mt19937& rng) {
    return fan(rng, std::uniform_real_distribution<double>(3.0, 60.0)(rng));
  });
}

TEST(Watertight, JitteredGridsSplitEitherWay) {
  run_seeds("grid", 300, 40.0, [](std::mt19937& rng) { return jittered_grid(rng); });
}

TEST(Watertight, RandomPointInsertionTriangulations) {
  run_seeds("insertion", 300, 40.0, [](std::mt19937& rng) {
    return random_insertion(rng, std::uniform_real_distribution<double>(10.0, 70.0)(rng));
  });
}

TEST(Watertight, ConvexPolygonFans) {
  run_seeds("convex", 300, 40.0, [](std::mt19937& rng) {
    return convex_polygon_fan(rng, std::uniform_real_distribution<double>(5.0, 70.0)(rng));
  });
}

TEST(Watertight, TinyTrianglesBelowOnePixel) {
  run_seeds("tiny grid", 100, 20.0, [](std::mt19937& rng) {
    Mesh mesh = jittered_grid(rng);
    const double scale = std::uniform_real_distribution<double>(0.05, 0.3)(rng);
    for (glm::dvec2& p : mesh.points) {
      p *= scale;
    }
    return mesh;
  });
}

TEST(Watertight, MeshesPartlyOutsideTheTarget) {
  run_seeds("off-target", 100, 220.0, [](std::mt19937& rng) {
    return random_insertion(rng, std::uniform_real_distribution<double>(30.0, 90.0)(rng));
  });
}

// Vertices far outside the guard band: the clipped polygons are fanned again, and the visible part
// (the whole target) must still be filled exactly once.
TEST(Watertight, FansReachingBeyondTheGuardBand) {
  run_seeds("guard band fan", 60, 10.0, [](std::mt19937& rng) {
    Mesh mesh = fan(rng, 1.0);
    const double radius = std::uniform_real_distribution<double>(600.0, 20000.0)(rng);
    for (glm::dvec2& p : mesh.points) {
      p *= radius / 0.4;  // the closest spoke still reaches past the target's corners
    }
    return mesh;
  });
}

// An NDC depth ramp across the mesh: near and far clipping cut it along straight lines, and the cut
// shared edges must still meet.
TEST(Watertight, MeshesCutByNearAndFarPlanes) {
  run_seeds(
      "near/far cut", 120, 20.0,
      [](std::mt19937& rng) {
        return random_insertion(rng, std::uniform_real_distribution<double>(40.0, 80.0)(rng));
      },
      1.0 / 40.0);
}

}  // namespace
}  // namespace gazelight::raster::testing
