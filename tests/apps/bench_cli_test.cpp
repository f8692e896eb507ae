// `gazelight bench` end to end: the built binary on a small HMD, its JSON, chart and exit codes.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

using gazelight::test::CliRun;

std::string test_dir() {
  return gazelight::test::per_test_dir("bench-cli").string();
}

/// A 160×120-per-eye side-by-side HMD, so that softpipe's rows take seconds, not minutes.
std::string small_hmd(const std::string& dir) {
  std::string path = dir + "/small-hmd.json";
  std::ofstream(path) << R"({"name": "small", "eye_width": 160, "eye_height": 120, "fov_diagonal_deg": 40,
                             "stereo": "side-by-side"})";
  return path;
}

/// The file at `path` starts with the PNG signature (the chart `--chart` writes).
void expect_png_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::array<char, 8> signature{};
  file.read(signature.data(), signature.size());
  EXPECT_EQ(std::string(signature.data(), 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
}

CliRun run_bench(const std::string& dir, const std::string& arguments) {
  return gazelight::test::run_shell(std::string(GAZELIGHT_CLI) + " bench " + arguments, dir);
}

/// `gazelight bench` of the helicopter on the small HMD with one and two threads and every Mesa row
/// asked for, writing dir/bench.json and dir/bench.png.
CliRun bench_helicopter_with_mesa_rows(const std::string& dir) {
  return run_bench(dir, "--scene " + std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/helicopter.json --hmd " +
                            small_hmd(dir) + " --threads 2 --frames 4 --warmup 2 --rounds 2 --json " + dir +
                            "/bench.json --chart " + dir + "/bench.png");
}

/// The JSON report at `path`, or a discarded value (not an object) if it is missing or invalid.
nlohmann::json read_report(const std::string& path) {
  std::ifstream file(path);
  if (!file.good()) return nlohmann::json(nlohmann::json::value_t::discarded);
  return nlohmann::json::parse(file, nullptr, false);
}

/// What both builds report the same way: the run succeeded, the JSON header, the per-stage split
/// of both gazelight configurations, their two renderer rows, and the chart.
void expect_gazelight_measured(const CliRun& run, const nlohmann::json& report, const std::string& dir) {
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  ASSERT_TRUE(report.is_object()) << "no valid JSON in " << dir << "/bench.json";
  EXPECT_EQ(report["eye_width"], 160);
  EXPECT_EQ(report["frames"], 4);
  EXPECT_EQ(report["rounds"], 2);
  // The steady-state frame loop allocates nothing: counted in every build but the sanitizer ones.
  ASSERT_EQ(report["allocations_counted"].get<bool>(), GAZELIGHT_BENCH_COUNTS_ALLOCATIONS != 0);
  if (GAZELIGHT_BENCH_COUNTS_ALLOCATIONS != 0) {
    EXPECT_EQ(report["allocations_per_frame"].get<double>(), 0.0);
  }
  ASSERT_EQ(report["gazelight_stages"].size(), 2u);
  for (const nlohmann::json& configuration : report["gazelight_stages"]) {
    const nlohmann::json& stages = configuration["stages"];
    for (const char* stage : {"pose (head path, scene graph)", "controllers", "lighting", "raster",
                              "present (side-by-side copy)", "stereo frame (wall)"}) {
      ASSERT_TRUE(stages.contains(stage)) << stage;
      EXPECT_EQ(stages[stage]["frames"], 4) << stage;
      EXPECT_LE(stages[stage]["p50_ms"].get<double>(), stages[stage]["p99_ms"].get<double>()) << stage;
      EXPECT_LE(stages[stage]["p99_ms"].get<double>(), stages[stage]["max_ms"].get<double>()) << stage;
    }
    EXPECT_GT(stages["raster"]["p50_ms"].get<double>(), 0.0);
  }
  const nlohmann::json& renderers = report["renderers"];
  ASSERT_EQ(renderers.size(), 5u) << "two gazelight rows and three Mesa rows, measured or not";
  EXPECT_EQ(renderers[0]["name"], "gazelight, 1 thread");
  EXPECT_EQ(renderers[1]["name"], "gazelight, 2 threads");
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(renderers[i]["gazelight"].get<bool>());
    ASSERT_FALSE(renderers[i].contains("failure")) << renderers[i]["failure"];
    EXPECT_GT(renderers[i]["frame"]["p50_ms"].get<double>(), 0.0);
    EXPECT_EQ(renderers[i]["frame"]["frames"], 4);
  }
  EXPECT_EQ(renderers[2]["name"], "Mesa llvmpipe LP_NUM_THREADS=0");
  EXPECT_EQ(renderers[3]["name"], "Mesa llvmpipe LP_NUM_THREADS=2");
  EXPECT_EQ(renderers[4]["name"], "Mesa softpipe");
  expect_png_file(dir + "/bench.png");
}

// GAZELIGHT_BENCH_HAS_OSMESA (tests/apps/CMakeLists.txt) follows GAZELIGHT_WITH_OSMESA: the x86
// builds have OSMesa (tools/install-deps.sh installs it; if it is missing this test fails saying
// "built without OSMesa"), the ARM cross builds do not (llvmpipe's LLVM JIT under qemu-user).
#if GAZELIGHT_BENCH_HAS_OSMESA
TEST(BenchCli, MeasuresGazelightAndEveryMesaRowAndWritesJsonAndChart) {
  const std::string dir = test_dir();
  const CliRun run = bench_helicopter_with_mesa_rows(dir);
  const nlohmann::json report = read_report(dir + "/bench.json");
  ASSERT_NO_FATAL_FAILURE(expect_gazelight_measured(run, report, dir));
  const nlohmann::json& renderers = report["renderers"];
  for (int i = 2; i < 5; ++i) {
    const std::string name = renderers[i]["name"].get<std::string>();
    ASSERT_FALSE(renderers[i].contains("failure")) << name << ": " << renderers[i]["failure"];
    EXPECT_FALSE(renderers[i]["gazelight"].get<bool>()) << name;
    EXPECT_GT(renderers[i]["frame"]["p50_ms"].get<double>(), 0.0) << name;
    EXPECT_EQ(renderers[i]["frame"]["frames"], 4) << name;
    EXPECT_GT(renderers[i]["gazelight_over_mesa"].get<double>(), 0.0) << name;
  }
  EXPECT_EQ(renderers[2]["compared_with"], "gazelight, 1 thread");
  EXPECT_EQ(renderers[3]["compared_with"], "gazelight, 2 threads");
  EXPECT_EQ(renderers[4]["compared_with"], "gazelight, 1 thread");
  // Each ratio is the ratio of the two medians it names (the table rounds it; the JSON does not).
  for (int i = 2; i < 5; ++i) {
    const double gazelight_p50 =
        renderers[renderers[i]["compared_with"] == "gazelight, 2 threads" ? 1 : 0]["frame"]["p50_ms"]
            .get<double>();
    const double mesa_p50 = renderers[i]["frame"]["p50_ms"].get<double>();
    EXPECT_NEAR(renderers[i]["gazelight_over_mesa"].get<double>(), gazelight_p50 / mesa_p50,
                1e-9 + 1e-6 * gazelight_p50 / mesa_p50)
        << renderers[i]["name"];
    EXPECT_LE(renderers[i]["frame"]["p50_ms"].get<double>(), renderers[i]["frame"]["p99_ms"].get<double>());
    EXPECT_LE(renderers[i]["frame"]["p99_ms"].get<double>(), renderers[i]["frame"]["max_ms"].get<double>());
  }
  // The table on stdout.
  EXPECT_NE(run.out.find("gazelight/Mesa"), std::string::npos) << run.out;
}
#else
// Built without OSMesa, `gazelight bench` still measures gazelight and succeeds; each Mesa row is
// in the table and the JSON as not measured, saying why, with no times and no ratio.
TEST(BenchCli, WithoutOsmesaMeasuresGazelightAndReportsEachMesaRowNotMeasured) {
  const std::string dir = test_dir();
  const CliRun run = bench_helicopter_with_mesa_rows(dir);
  const nlohmann::json report = read_report(dir + "/bench.json");
  ASSERT_NO_FATAL_FAILURE(expect_gazelight_measured(run, report, dir));
  const nlohmann::json& renderers = report["renderers"];
  for (int i = 2; i < 5; ++i) {
    const std::string name = renderers[i]["name"].get<std::string>();
    EXPECT_FALSE(renderers[i]["gazelight"].get<bool>()) << name;
    ASSERT_TRUE(renderers[i].contains("failure")) << name << " was measured in a build without OSMesa";
    EXPECT_NE(renderers[i]["failure"].get<std::string>().find("built without OSMesa"), std::string::npos)
        << name << ": " << renderers[i]["failure"];
    EXPECT_FALSE(renderers[i].contains("frame")) << name;
    EXPECT_FALSE(renderers[i].contains("gazelight_over_mesa")) << name;
  }
  EXPECT_NE(run.out.find("not measured: built without OSMesa"), std::string::npos) << run.out;
}
#endif

TEST(BenchCli, SceneByNameWithoutMesaRows) {
  const std::string dir = test_dir();
  const std::string json_path = dir + "/bench.json";
  const CliRun run = run_bench(dir, "--scene tv-room --hmd " + small_hmd(dir) +
                                        " --frames 3 --warmup 1 --no-mesa --json " + json_path);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(json_path));
  EXPECT_EQ(report["scene"], "tv-room.json");
  ASSERT_EQ(report["renderers"].size(), 1u);
  EXPECT_EQ(report["renderers"][0]["frame"]["frames"], 3);
}

// The work section: what the frames drew, its parts adding up; with --foveation, the foveated eyes
// against full-resolution renders of the same frames (the inset's interior identical).
TEST(BenchCli, ReportsTheWorkPerFrameAndChecksTheFoveatedInset) {
  const std::string dir = test_dir();
  const std::string full_path = dir + "/full.json";
  const std::string foveated_path = dir + "/foveated.json";
  const std::string common =
      "--scene city --hmd " + small_hmd(dir) + " --frames 2 --warmup 1 --no-mesa --json ";
  const CliRun full = run_bench(dir, common + full_path);
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const CliRun foveated = run_bench(dir, common + foveated_path + " --foveation 20:4:2");
  ASSERT_EQ(foveated.exit_code, 0) << foveated.err;
  EXPECT_NE(foveated.out.find("against full resolution (3 frames, both eyes): 0 of"), std::string::npos)
      << foveated.out;
  const nlohmann::json a = nlohmann::json::parse(std::ifstream(full_path))["work_per_stereo_frame"];
  const nlohmann::json b = nlohmann::json::parse(std::ifstream(foveated_path))["work_per_stereo_frame"];
  EXPECT_EQ(a["level_of_detail"], "on");
  EXPECT_EQ(a["foveation"], "");
  EXPECT_EQ(b["foveation"], "20:4:2");
  EXPECT_EQ(a["objects"].get<double>(), 2.0 * 334);
  EXPECT_GT(a["objects_outside_view"].get<double>(), 0.0);
  const double submitted = a["triangles_submitted"].get<double>();
  const double dropped = a["triangles_culled"].get<double>() + a["triangles_degenerate"].get<double>() +
                         a["triangles_clipped_away"].get<double>() + a["triangles_empty"].get<double>();
  EXPECT_GT(a["triangles_rasterized"].get<double>(), 0.0);
  EXPECT_LE(dropped, submitted);
  EXPECT_GT(a["fragments_written"].get<double>(), 0.0);
  // The periphery at a quarter of the resolution writes far fewer fragments.
  EXPECT_LT(b["fragments_written"].get<double>(), 0.5 * a["fragments_written"].get<double>());
  const nlohmann::json& check = b["against_full_resolution"];
  EXPECT_EQ(check["frames"], 3);
  EXPECT_GT(check["inset_pixels"].get<double>(), 100.0);
  EXPECT_EQ(check["inset_differing"], 0);
  EXPECT_GT(check["periphery_psnr_db"].get<double>(), 15.0);
  EXPECT_FALSE(a.contains("against_full_resolution"));
}

// A short soak: the report's rows are there, and open files, threads and heap allocations stay put.
// (Resident memory is reported but not held here: under qemu-user it includes the emulator's own
// code cache, which grows as it translates.)
TEST(BenchCli, SoakReportsUsageAtStartAndEnd) {
  const std::string dir = test_dir();
  const CliRun run = run_bench(dir, "--scene helicopter --hmd " + small_hmd(dir) + " --soak 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* row : {"resident memory (kB)", "open files", "threads", "heap allocations"}) {
    EXPECT_NE(run.out.find(row), std::string::npos) << row << "\n" << run.out;
  }
  auto numbers = [&](const std::string& row) {
    // The row's line, not the title line (which also says "threads").
    const size_t at = run.out.find("\n" + row);
    if (at == std::string::npos) return std::array<long, 3>{-1, -1, -1};
    std::istringstream line(run.out.substr(at + 1 + row.size()));
    long start = -1, end = -1, largest = -1;
    line >> start >> end >> largest;
    return std::array<long, 3>{start, end, largest};
  };
  const auto files = numbers("open files");
  EXPECT_GT(files[0], 2);
  EXPECT_EQ(files[0], files[1]) << run.out;
  EXPECT_EQ(files[1], files[2]) << run.out;
  const auto threads = numbers("threads");
  EXPECT_GE(threads[0], 2) << "two render threads";
  EXPECT_EQ(threads[0], threads[1]) << run.out;
  if (run.out.find("not counted") == std::string::npos) {
    EXPECT_NE(run.out.find("heap allocations after the first frame: 0\n"), std::string::npos) << run.out;
  }
}

TEST(BenchCli, SoakNeedsAPositiveDuration) {
  const std::string dir = test_dir();
  const CliRun run = run_bench(dir, "--soak nan");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--soak: must be a number above 0, got nan"), std::string::npos) << run.err;
}

TEST(BenchCli, UnknownSceneIsBadInputNamingIt) {
  const std::string dir = test_dir();
  const CliRun run = run_bench(dir, "--scene no-such-scene --no-mesa");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("no-such-scene"), std::string::npos) << run.err;
}

TEST(BenchCli, UnknownHmdIsBadInput) {
  const std::string dir = test_dir();
  const CliRun run = run_bench(dir, "--hmd v9 --no-mesa");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("v9"), std::string::npos) << run.err;
}

TEST(BenchCli, BadCpuListIsBadInput) {
  const std::string dir = test_dir();
  const CliRun run = run_bench(dir, "--cpu 1,x --no-mesa");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--cpu 1,x"), std::string::npos) << run.err;
}

TEST(BenchCli, MoreThreadsThanTheEyeWorkersTakeIsRejected) {
  const std::string dir = test_dir();
  const CliRun run = run_bench(dir, "--threads 1000 --no-mesa");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("threads"), std::string::npos) << run.err;
}

// Tracker latency: the scene's head path replayed and the bird emulator on a pty, each
// through the frame loop's late latch; JSON rows, the text table and the chart.
TEST(BenchCli, TrackerLatencyOfTheReplayedHeadPathAndTheEmulatedBird) {
  const std::string dir = test_dir();
  const std::string json_path = dir + "/bench.json";
  const std::string chart_path = dir + "/bench.png";
  const CliRun run =
      run_bench(dir, "--scene helicopter --hmd " + small_hmd(dir) +
                         " --frames 1 --warmup 0 --no-mesa --latency --latency-frames 8 --json " + json_path +
                         " --chart " + chart_path);
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(json_path));
  ASSERT_TRUE(report.contains("tracker_latency")) << report.dump(2);
  const nlohmann::json& rows = report["tracker_latency"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["source"].get<std::string>().rfind("replay:", 0), 0u) << rows[0]["source"];
  EXPECT_NE(rows[0]["source"].get<std::string>().find("office_lookaround.csv"), std::string::npos);
  EXPECT_EQ(rows[1]["source"].get<std::string>().rfind("fob:/dev/pts/", 0), 0u) << rows[1]["source"];
  for (const nlohmann::json& row : rows) {
    ASSERT_FALSE(row.contains("failure")) << row["source"] << ": " << row["failure"];
    for (const char* interval : {"sample_to_latch", "latch_to_present", "sample_to_present"}) {
      EXPECT_EQ(row[interval]["frames"], 8) << interval;
      // A sample is stamped before a frame can take it; percentiles are ordered.
      EXPECT_GE(row[interval]["p50_ms"].get<double>(), 0.0) << interval;
      EXPECT_LE(row[interval]["p50_ms"].get<double>(), row[interval]["p99_ms"].get<double>()) << interval;
      EXPECT_LE(row[interval]["p99_ms"].get<double>(), row[interval]["max_ms"].get<double>()) << interval;
    }
    // Rendering takes time: present follows the latch, and the whole is at least the part.
    EXPECT_GT(row["latch_to_present"]["p50_ms"].get<double>(), 0.0);
    EXPECT_GE(row["sample_to_present"]["max_ms"].get<double>(),
              row["latch_to_present"]["max_ms"].get<double>());
    EXPECT_TRUE(row["faults"].is_number_unsigned());  // a stall on a loaded machine is a fault, so not 0
  }
  EXPECT_NE(run.out.find("tracker read -> pose latched"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("pose latched -> present returned"), std::string::npos) << run.out;
  expect_png_file(chart_path);
}

TEST(BenchCli, TrackerThatCannotOpenFailsNamingIt) {
  const std::string dir = test_dir();
  const CliRun run =
      run_bench(dir, "--hmd " + small_hmd(dir) + " --frames 1 --warmup 0 --no-mesa --tracker replay:" + dir +
                         "/no-such-trace.csv");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("no-such-trace.csv"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("not measured"), std::string::npos) << run.out;
}

// Live video: the host has no capture device, so here --video must name the device that
// does not open (or the scene that has no screen for it) and exit 2 before anything is measured or
// written. The measurement itself runs against vivid in the HIL guest (hil_video_guest, VividBench).
TEST(BenchCli, VideoDeviceThatDoesNotOpenIsBadInputNamingIt) {
  const std::string dir = test_dir();
  const std::string json_path = dir + "/bench.json";
  for (const std::string& device : {dir + "/no-such-video", std::string("/dev/null")}) {
    const CliRun run =
        run_bench(dir, "--scene tv-room --hmd " + small_hmd(dir) +
                           " --frames 2 --warmup 0 --no-mesa --video " + device + " --json " + json_path);
    EXPECT_EQ(run.exit_code, 2) << device << ": " << run.err;
    EXPECT_NE(run.err.find("--video: video texture: " + device), std::string::npos) << run.err;
    EXPECT_FALSE(std::ifstream(json_path).good()) << "nothing written for " << device;
    EXPECT_EQ(run.out.find("stereo frame"), std::string::npos) << "nothing measured: " << run.out;
  }
}

TEST(BenchCli, VideoOnASceneWithoutAScreenIsBadInputNamingTheDevice) {
  const std::string dir = test_dir();
  const CliRun run = run_bench(
      dir, "--scene helicopter --hmd " + small_hmd(dir) + " --frames 2 --no-mesa --video /dev/video0");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("--video /dev/video0"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("no luminous screen"), std::string::npos) << run.err;
}

}  // namespace
