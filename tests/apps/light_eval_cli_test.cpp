// Runs the built `gazelight light-eval` binary with valid and invalid documents and checks exit codes,
// messages and output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using RunResult = gazelight::test::CliRun;

fs::path work_dir() {
  return gazelight::test::per_test_dir("light-eval-cli");
}

// Runs `gazelight light-eval <args>` with `input` on stdin.
RunResult run(const std::string& input, const std::string& args = "") {
  return gazelight::test::run_shell(std::string("'") + GAZELIGHT_CLI + "' light-eval " + args, work_dir(),
                                    input);
}

constexpr const char* kLitDocument = R"({
  "light_model": {"separate_specular": true},
  "material": {"specular": [1, 0.5, 0.25, 1], "shininess": 20},
  "lights": [{}],
  "vertices": [{"position": [0, 0, -1], "normal": [0, 0, 1]},
               {"position": [0, 0, -1], "normal": [0, 0, -1]},
               {"normal": [0, 0, -1], "front_facing": false}]
})";

TEST(LightEvalCli, LightsVerticesWithGLDefaults) {
  const RunResult r = run(kLitDocument);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json out = json::parse(r.out);
  ASSERT_EQ(out["colors"].size(), 3u);
  ASSERT_EQ(out["secondary"].size(), 3u);
  // Light 0's defaults: white, from +z. Vertex 0 faces it: 0.2·0.2 + 0.8; specular separate.
  EXPECT_NEAR(out["colors"][0][0].get<double>(), 0.84, 1e-6);
  EXPECT_NEAR(out["colors"][0][3].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(out["secondary"][0][0].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(out["secondary"][0][1].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(out["secondary"][0][2].get<double>(), 0.25, 1e-6);
  // Vertex 1 faces away: ambient only. Vertex 2 is back-facing but two_side is off: the same.
  for (int v : {1, 2}) {
    EXPECT_NEAR(out["colors"][v][0].get<double>(), 0.04, 1e-6) << v;
    EXPECT_EQ(out["secondary"][v][0].get<double>(), 0.0) << v;
  }
}

TEST(LightEvalCli, FixedPathFromAFileAgreesWithFloat) {
  const fs::path file = work_dir() / "document.json";
  json document = json::parse(kLitDocument);
  document["light_model"]["two_side"] = true;
  document["back_material"] = {{"diffuse", {0.25, 0.5, 1.0, 0.5}}};
  std::ofstream(file) << document.dump();
  const RunResult float_run = run("", "--in '" + file.string() + "'");
  document["path"] = "fixed";
  std::ofstream(file) << document.dump();
  const RunResult fixed_run = run("", "--in '" + file.string() + "'");
  ASSERT_EQ(float_run.exit_code, 0) << float_run.err;
  ASSERT_EQ(fixed_run.exit_code, 0) << fixed_run.err;
  const json f = json::parse(float_run.out), x = json::parse(fixed_run.out);
  // Two-sided: vertex 2 is back-facing, lit through −n with the back material.
  EXPECT_NEAR(f["colors"][2][2].get<double>(), 1.0, 1e-6);  // 0.04 + 1.0, clamped
  EXPECT_NEAR(f["colors"][2][0].get<double>(), 0.2 * 0.2 + 0.25, 1e-6);
  EXPECT_NEAR(f["colors"][2][3].get<double>(), 0.5, 1e-6);
  for (size_t v = 0; v < 3; ++v) {
    for (size_t c = 0; c < 4; ++c) {
      EXPECT_NEAR(x["colors"][v][c].get<double>(), f["colors"][v][c].get<double>(), 2.0 / 255)
          << v << " " << c;
    }
  }
}

TEST(LightEvalCli, EmptyDocumentGivesEmptyArrays) {
  const RunResult r = run("{}");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json out = json::parse(r.out);
  EXPECT_TRUE(out["colors"].is_array() && out["colors"].empty());
  EXPECT_TRUE(out["secondary"].is_array() && out["secondary"].empty());
}

TEST(LightEvalCli, InvalidInputExitsWithTwoAndSaysWhy) {
  struct Case {
    const char* input;
    const char* message;
  } cases[] = {
      {"{\"lights\": [", "<stdin>:1:13: malformed JSON"},
      {R"({"lights": [{}, {"name": "rim", "spot_cutoff": 120}]})",
       "/lights/1 (\"rim\"): spot_cutoff is 120, must be in [0, 90] or exactly 180"},
      {R"({"material": {"shininess": -1}})", "/material: shininess is -1, must be in [0, 128]"},
      {R"({"back_material": {"shininess": 129}})", "/back_material: shininess is 129"},
      {R"({"lights": [{"spot_exponent": 130}]})", "/lights/0: spot_exponent is 130"},
      {R"({"path": "double"})", "/path: expected \"float\", \"float-scalar\" or \"fixed\""},
      {R"({"vertices": [{"normal": [0, 1]}]})", "/vertices/0/normal: expected an array of 3 numbers"},
      {R"({"vertices": [{"position": [0, 0, 1e39]}]})", "/vertices/0/position/2: not a finite float"},
      {R"({"light": []})", "unknown key \"light\""},
      {"[1, 2]", "/: expected an object"},
  };
  for (const Case& c : cases) {
    const RunResult r = run(c.input);
    EXPECT_EQ(r.exit_code, 2) << c.input;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.input << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.input;
  }
  const RunResult missing = run("", "--in /nonexistent/gazelight.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/gazelight.json: cannot open"), std::string::npos) << missing.err;
}

}  // namespace
