// `gazelight vdl-eval` end to end: the built binary, JSON in, JSON out, exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

using gazelight::test::CliRun;

CliRun run_vdl_eval(const std::string& input) {
  return gazelight::test::run_shell(std::string(GAZELIGHT_CLI) + " vdl-eval",
                                    gazelight::test::per_test_dir("vdl-eval-cli"), input);
}

TEST(VdlEvalCli, EvaluatesEveryControllerKind) {
  const CliRun run = run_vdl_eval(R"({
    "camera": {"position": [0, 1.7, 0], "direction": [0, 0, -2], "up": [0, 1, 0], "fov_y": 40, "aspect": 1.333},
    "lights": [
      {"kind": "directional", "direction": [0, 0, 1], "controller": {"type": "gaze", "gain": 3}},
      {"kind": "point", "position": [10, 1.7, -10]},
      {"kind": "spot", "position": [0, 1.7, -30], "direction": [0, 0, 1],
       "controller": {"type": "beam", "dist_min": 1, "dist_max": 10, "c0": 5, "c1": 5, "c2": 6}}],
    "luminous": [{"center": [0, 1.7, -4], "normal": [0, 0, 1], "half_size": [0.6, 0.4], "c1": 5},
                 {"center": [0, 1.7, 4], "normal": [0, 0, -1]}]})");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  ASSERT_EQ(out["lights"].size(), 3u);
  EXPECT_NEAR(out["lights"][0]["factor"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(out["lights"][0]["intensity"].get<double>(), 4.0, 1e-6);
  // 45° off axis: dsc = 1, factor = tan 7.5°.
  EXPECT_NEAR(out["lights"][1]["factor"].get<double>(), std::tan(7.5 * M_PI / 180.0), 1e-5);
  EXPECT_NEAR(out["lights"][2]["D"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(out["lights"][2]["A"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(out["lights"][2]["intensity"].get<double>(), 16.0, 1e-5);
  // The screen behind the viewer is invisible: only the one in front counts.
  EXPECT_NEAR(out["head_lamp"].get<double>(), 5.0, 1e-5);
}

TEST(VdlEvalCli, DefaultsFillMissingKeys) {
  const CliRun run = run_vdl_eval(R"({"lights": [{"position": [0, 0, -3]}]})");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_NEAR(out["lights"][0]["intensity"].get<double>(), 2.0, 1e-6);  // default gain 1, on axis
  EXPECT_NEAR(out["head_lamp"].get<double>(), 0.0, 0.0);
}

// Lights are read one at a time as the text is parsed; many of them give one result each, in order.
TEST(VdlEvalCli, ManyLightsGiveOneResultEachInOrder) {
  constexpr int kLights = 30000;
  std::string input = R"({"camera": {"position": [0, 0, 0]}, "lights": [)";
  for (int i = 0; i < kLights; ++i) {
    if (i > 0) input += ",";
    input += i % 2 == 0 ? R"({"kind": "point", "position": [0, 0, -)" + std::to_string(i + 1) + "]}"
                        : R"({"kind": "spot", "position": [0, 0, -50], "direction": [0, 0, 1],
                             "controller": {"type": "beam", "dist_min": 1, "dist_max": 10, "c0": 5, "c1": 5, "c2": 6}})";
  }
  input += "]}";
  const CliRun run = run_vdl_eval(input);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  ASSERT_EQ(out["lights"].size(), static_cast<size_t>(kLights));
  for (int i = 0; i < kLights; i += 997) {
    const nlohmann::json& light = out["lights"][static_cast<size_t>(i)];
    if (i % 2 == 0) {
      // On the axis: factor 1, intensity 1 + gain (1) · factor.
      EXPECT_NEAR(light["intensity"].get<double>(), 2.0, 1e-6) << i;
    } else {
      // The beam's ray passes through the viewer (D = 1), who looks straight into it (A = 1).
      EXPECT_NEAR(light["D"].get<double>(), 1.0, 1e-6) << i;
      EXPECT_NEAR(light["A"].get<double>(), 1.0, 1e-6) << i;
      EXPECT_NEAR(light["intensity"].get<double>(), 16.0, 1e-5) << i;
    }
  }
}

// A file and standard input give the same output.
TEST(VdlEvalCli, FileInputGivesTheSameOutputAsStandardInput) {
  std::string input = R"({"lights": [)";
  for (int i = 0; i < 2000; ++i) {
    input += (i > 0 ? "," : "") + std::string(R"({"kind": "spot", "position": [)") + std::to_string(i % 17) +
             ".5, 1, -" + std::to_string(i) + R"(], "direction": [0, 0.5, 1]})";
  }
  input += "]}";
  const std::filesystem::path file = gazelight::test::per_test_dir("vdl-eval-cli") / "request.json";
  std::ofstream(file) << input;
  const CliRun from_stdin = run_vdl_eval(input);
  const CliRun from_file =
      gazelight::test::run_shell(std::string(GAZELIGHT_CLI) + " vdl-eval --in '" + file.string() + "'",
                                 gazelight::test::per_test_dir("vdl-eval-cli"));
  ASSERT_EQ(from_stdin.exit_code, 0) << from_stdin.err;
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_EQ(from_file.out, from_stdin.out);
  EXPECT_EQ(nlohmann::json::parse(from_file.out)["lights"].size(), 2000u);
}

TEST(VdlEvalCli, BadInputExitsTwoNamingThePlace) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"camera": {"direction": [0, 0, 0]}})", "/camera/direction"},
      {R"({"lights": [{"kind": "laser"}]})", "/lights/0/kind"},
      {R"({"lights": [{"controller": {"type": "beam", "dist_min": 4, "dist_max": 2}}]})",
       "/lights/0/controller/dist_max"},
      {R"({"luminous": [{"normal": [0, 0, 0]}]})", "/luminous/0/normal"},
      {R"({"luminous": [{"half_size": [0, 1]}]})", "/luminous/0/half_size"},
      {R"({"lightz": []})", "lightz"},
      {R"({"lights": [)", "<stdin>"},
      {R"({"lights": 3})", "/lights: expected an array"},
      {R"({"lights": [4]})", "/lights/0"},
      {R"({"lights": [{"kind": "point", "kind": "spot"}]})",
       "/lights/0/kind: key given twice in the same object"},
      {R"({"camera": {}, "lights": [], "camera": {}})", "/camera: key given twice in the same object"},
      {R"({"lights": [{"controller": {"gain": 1, "gain": 2}}]})",
       "/lights/0/controller/gain: key given twice"},
      {R"({"lights": [{"position": [1e999, 0, 0]}]})", "<stdin>:1:"},
      {"{\n  \"lights\": [{\"position\": [1, 2, }]}", "<stdin>:2:"},
      {R"({"lights": [{}, {"position": [NaN, 0, 0]}]})",
       "<stdin>:1:31: /lights/1/position/0: malformed JSON"},
      {R"({"lights": [{}, {"position": [-inf, 0, 0]}]})", "/lights/1/position/0: malformed JSON"},
      {R"({"lights": [{"position": [1e999, 0, 0]}]})",
       "/lights/0/position/0: the number 1e999 is out of range"},
      {R"({"lights": [{"controller": {"gain": +2}}]})", "/lights/0/controller/gain: malformed JSON"},
  };
  for (const auto& [input, expected] : cases) {
    const CliRun run = run_vdl_eval(input);
    EXPECT_EQ(run.exit_code, 2) << input;
    EXPECT_NE(run.err.find(expected), std::string::npos) << input << " → " << run.err;
    EXPECT_TRUE(run.out.empty()) << input;
  }
}

}  // namespace
