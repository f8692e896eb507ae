// The gazelight command line: the root app and every subcommand's options, declared into the
// subcommands' plain option structs. The only translation unit that includes CLI11 (its validators
// are defined in every TU that includes it), so each cmd_*.cpp compiles without it.
#include "cli_app.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cmd_bench.hpp"
#include "cmd_figure.hpp"
#include "cmd_hmd.hpp"
#include "cmd_light_eval.hpp"
#include "cmd_render.hpp"
#include "cmd_run.hpp"
#include "cmd_track.hpp"
#include "cmd_vdl_eval.hpp"
#include "cmd_video.hpp"
#include "gazelight/raster/fixed_point.hpp"
#include "gazelight/raster/tile_renderer.hpp"
#include "gazelight/scene/scene_loader.hpp"

namespace gazelight::apps {
namespace {

/// How every subcommand that takes a scene finds it (scene_lookup.hpp), for their --help footers.
constexpr const char* kSceneNameHelp =
    "A scene is a name or a file. An argument that names an existing file, contains a '/' or ends in\n"
    ".json is a scene file; otherwise it is a scene name (helicopter, tv-room, demo, lit-demo, ...),\n"
    "looked up as NAME.json in each folder of GAZELIGHT_SCENE_PATH (colon-separated), then in the\n"
    "installed scenes, <prefix>/share/gazelight/scenes beside <prefix>/bin/gazelight (for a binary in its\n"
    "build tree, the scenes/ link next to it). Asset paths inside a scene are relative to its file.\n";

/// A number option's value as the user wrote it, in messages (cut: the value may be any length).
std::string shown(const std::string& value) {
  return value.size() <= 40 ? value : value.substr(0, 40) + "...";
}

/// A whole number from `low` to `high`: "--frames: must be a whole number from 1 to 100000, got 0".
CLI::Validator whole_number(long long low, long long high) {
  const std::string range = std::to_string(low) + " to " + std::to_string(high);
  return CLI::Validator(
      [low, high, range](std::string& value) -> std::string {
        long long n = 0;
        size_t used = 0;
        try {
          n = std::stoll(value, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != value.size() || n < low || n > high) {
          return "must be a whole number from " + range + ", got " + shown(value);
        }
        return {};
      },
      range);
}

/// A finite number above zero (seconds, counts): "--timeout: must be a number above 0, got nan".
CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        double x = 0.0;
        size_t used = 0;
        try {
          x = std::stod(value, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != value.size() || !std::isfinite(x) || !(x > 0.0)) {
          return "must be a number above 0, got " + shown(value);
        }
        return {};
      },
      "> 0");
}

/// --max-scene-mb: the memory budget of the scene's meshes, primitives and textures
/// (scene::set_scene_memory_limit), for every subcommand that loads a scene.
void add_scene_memory_option(CLI::App* command) {
  command
      ->add_option_function<long long>(
          "--max-scene-mb",
          [](const long long& mb) { scene::set_scene_memory_limit(static_cast<std::uintmax_t>(mb) << 20); },
          "Memory the scene's meshes, primitives and textures may need, in MB, checked before they are "
          "built (default " +
              std::to_string(scene::kDefaultSceneMemoryBytes >> 20) + ")")
      ->check(whole_number(1, 1LL << 20));
}

/// --lod on|off: the scene's levels of detail ("lod" in the scene file), on unless turned off.
void add_level_of_detail_option(CLI::App* command, bool& enabled) {
  command
      ->add_option_function<std::string>(
          "--lod", [&enabled](const std::string& value) { enabled = value == "on"; },
          "Levels of detail of a scene with \"lod\": on (default) or off (every object at full detail)")
      ->check(CLI::IsMember({"on", "off"}));
}

void register_render_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand("render", "Render one frame of a scene to a PNG image");
  render->footer(
      std::string(kSceneNameHelp) +
      "The scene format is documented in docs/scene-format.md. The frame is drawn into a buffer of the "
      "chosen\n"
      "pixel format and converted to RGBA, so the PNG shows what that framebuffer would display.\n"
      "Exit codes: 0 written, 1 could not write the output, 2 bad input (scene, asset files, options, or\n"
      "an --out that is a directory or a file being read).\n"
      "On failure no output file is left behind.");
  render->add_option("scene", options->scene_path, "Scene name or file to render")->required();
  render
      ->add_option(
          "--out,-o", options->out_path,
          "PNG file to write: a file is replaced atomically (temporary file + rename), /dev/stdout or a "
          "FIFO written straight through; missing directories are created")
      ->required();
  render->add_option("--width", options->width, "Image width in pixels")
      ->check(whole_number(1, raster::kMaxTargetSize))
      ->capture_default_str();
  render->add_option("--height", options->height, "Image height in pixels")
      ->check(whole_number(1, raster::kMaxTargetSize))
      ->capture_default_str();
  render
      ->add_option("--lighting", options->lighting,
                   "Lighting implementation: float (vector lanes), float-scalar (the reference) or fixed")
      ->check(CLI::IsMember({"float", "float-scalar", "fixed"}))
      ->capture_default_str();
  render->add_option("--format", options->format, "Framebuffer pixel format: rgba8888, xrgb8888 or rgb565")
      ->check(CLI::IsMember({"rgba8888", "xrgb8888", "rgb565"}))
      ->capture_default_str();
  add_scene_memory_option(render);
  render->callback([options, &exit_code] { exit_code = run_render(*options); });
}

/// A command that reads one JSON document (--in FILE, else stdin) and prints its results as JSON.
template <typename Options>
void register_json_command(CLI::App& app, const char* name, const char* description,
                           int (*run)(const Options&), int& exit_code) {
  CLI::App* command = app.add_subcommand(name, description);
  auto options = std::make_shared<Options>();
  command->add_option("--in", options->input_file, "Read the JSON document from FILE instead of stdin");
  command->callback([options, run, &exit_code] { exit_code = run(*options); });
}

void register_light_eval_command(CLI::App& app, int& exit_code) {
  register_json_command<LightEvalOptions>(
      app, "light-eval",
      "Light vertices with the GL 1.x lighting model: one JSON document in (eye coordinates), "
      "per-vertex colours out",
      run_light_eval, exit_code);
}

void register_vdl_eval_command(CLI::App& app, int& exit_code) {
  register_json_command<VdlEvalOptions>(
      app, "vdl-eval",
      "Evaluate the view-dependent light controllers (gaze factor, beam lamp, luminous objects) for "
      "one camera: one JSON document in, intensities out",
      run_vdl_eval, exit_code);
}

void register_track_command(CLI::App& app, int& exit_code) {
  CLI::App* track = app.add_subcommand("track", "Head trackers: show live poses, record traces for replay");
  track->require_subcommand(1);
  const char* source_help =
      "fob:DEVICE[,baud=38400,hemisphere=forward,range=36|72|ert,mode=pos-angles|pos-quat|pos-matrix,birds=N,"
      "report=stream|point], usb:VID:PID|BUS-PORT[.PORT][,decoder=gazelight|wrap920,interface=N,stall_ms=N,"
      "gyro_dps=N] or replay:FILE[,speed=1|max]";

  auto show_options = std::make_shared<TrackShowOptions>();
  CLI::App* show =
      track->add_subcommand("show", "Print live poses, the rate and the age of the newest sample");
  show->add_option("SOURCE", show_options->source, source_help)->required();
  show->add_flag("--json", show_options->json,
                 "One JSON object a line: t, position, euler_deg, quaternion, faults");
  show->add_option("--count", show_options->count, "Print N samples and exit")
      ->check(whole_number(1, 1000000000));
  show->add_option("--timeout", show_options->timeout_s, "Fail after S seconds without a sample")
      ->check(positive_number());
  show->callback([show_options, &exit_code] { exit_code = run_track_show(*show_options); });

  auto record_options = std::make_shared<TrackRecordOptions>();
  CLI::App* record = track->add_subcommand("record", "Record a trace file (.csv or .jsonl) for replay:FILE");
  record->add_option("SOURCE", record_options->source, source_help)->required();
  record->add_option("--out", record_options->out, "Trace file to write (.csv or .jsonl)")->required();
  record->add_option("--format", record_options->format,
                     "csv or jsonl (default: from --out's extension; needed for /dev/stdout)");
  record->add_option("--count", record_options->count, "Record N samples")
      ->check(whole_number(1, 1000000000));
  record->add_option("--seconds", record_options->seconds, "Record S seconds")->check(positive_number());
  record->add_option("--timeout", record_options->timeout_s, "Fail after S seconds without a sample")
      ->check(positive_number());
  record->callback([record_options, &exit_code] { exit_code = run_track_record(*record_options); });
}

void register_hmd_command(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand("hmd", "HMD profiles and a display wiring check");
  command->require_subcommand(1);
  CLI::App* list = command->add_subcommand("list", "List the built-in HMD profiles");
  list->callback([&exit_code] { exit_code = run_hmd_list(); });

  CLI::App* show = command->add_subcommand("show", "Describe a profile (built-in NAME or a FILE.json)");
  auto show_options = std::make_shared<HmdShowOptions>();
  show->add_option("NAME", show_options->name, "Built-in profile name or user profile JSON file")->required();
  show->callback([show_options, &exit_code] { exit_code = run_hmd_show(*show_options); });

  CLI::App* pattern = command->add_subcommand(
      "test-pattern", "Show a card per eye (left: red, one bar; right: blue, two bars) to check the wiring");
  auto pattern_options = std::make_shared<HmdTestPatternOptions>();
  pattern->add_option("--hmd", pattern_options->hmd, "HMD profile name or FILE.json")->capture_default_str();
  pattern->add_option("--display", pattern_options->display, "kms[:DEV], fbdev[:DEV] or png:DIR[,every=N]")
      ->capture_default_str();
  pattern->add_option("--frames", pattern_options->frames, "Frames to show (Ctrl-C stops early)")
      ->capture_default_str()
      ->check(whole_number(1, 1000000));
  pattern->add_flag("--sync-code", pattern_options->sync_code,
                    "Frame-sequential: draw the white-line sync code");
  pattern->callback([pattern_options, &exit_code] { exit_code = run_hmd_test_pattern(*pattern_options); });
}

void register_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Play a view-dependent scene in stereo on an HMD display");
  run->footer(
      std::string(kSceneNameHelp) +
      "Each eye is rendered with its own camera (the stereo rig: IPD, the profile's FOV) from a head pose\n"
      "latched just before it and predicted to the refresh it goes out at (docs/tracking.md).\n"
      "Scene time advances with the display's refresh counter; the run ends after --frames N, else at the\n"
      "end of the scene's head path (or its \"duration\") or when the tracker's samples end; Ctrl-C and\n"
      "SIGTERM stop it cleanly.\n"
      "Writes DIR/latency.txt and DIR/latency.png (p50/p99/max of pose, scene, controllers, lighting,\n"
      "raster, present and motion-to-photon). The default display writes DIR/frame-NNNNNN.png.\n"
      "Exit codes: 0 ok, 1 runtime failure (output, device), 2 bad input (scene, --hmd, --display, "
      "--tracker).");
  run->add_option("scene", options->scene_path, "Scene name or file (docs/scene-format.md)")->required();
  run->add_option("--hmd", options->hmd, "HMD profile: v8, v8-1280, 5dt-800, z800, wide5 or FILE.json")
      ->capture_default_str();
  run->add_option(
      "--display", options->display,
      "png:DIR[,every=N] | fbdev[:/dev/fbN][,...] | kms[:/dev/dri/cardN][,connector=NAME] | window "
      "(default png:<out dir>; docs/hmd-setup.md)");
  run->add_option("--tracker", options->tracker,
                  "Head tracker instead of the scene's head path: fob:DEVICE[,...], usb:VID:PID[,...], "
                  "replay:FILE[,speed=S] or "
                  "window (mouse-look in --display window)");
  run->add_option("--stereo", options->stereo,
                  "Override the profile's stereo mode: side-by-side, frame-sequential or mono");
  run->add_flag("--sync-code", options->sync_code, "Frame-sequential: draw the white-line sync code");
  run->add_option("--frames", options->frames, "Stop after N presented frames (0: run to the end)")
      ->check(whole_number(0, 100000000))
      ->capture_default_str();
  run->add_option("--out,-o", options->out_dir,
                  "Report directory, and the default PNG display's (default out/<scene name>)");
  run->add_option(
      "--video", options->video,
      "V4L2 capture node shown live on the scene's \"v4l2:\" textures, else its first luminous screen");
  run->add_option("--threads", options->threads,
                  "Render threads (default: one per core): side-by-side eyes render at once with 2 or "
                  "more, tiles within an eye with 3 or more; output identical for any count")
      ->check(whole_number(1, 2LL * raster::kMaxRenderThreads))
      ->capture_default_str();
  run->add_flag("--standard-lighting", options->standard_lighting,
                "Turn the view-dependent controllers off (plain GL lighting)");
  add_level_of_detail_option(run, options->level_of_detail);
  run->add_option("--foveation", options->foveation,
                  "Foveated eyes: INSET_DEG[:DIVISOR[:SEAM_PX]], a full-resolution inset of that field "
                  "round the view axis in a periphery at 1/DIVISOR (2 or 4) per axis, e.g. 20 or 24:4; "
                  "default: the HMD profile's \"foveation\", if any; off: full resolution");
  add_scene_memory_option(run);
  run->callback([options, &exit_code] { exit_code = run_scene(*options); });
}

void register_figure_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<FigureOptions>();
  CLI::App* figure = app.add_subcommand(
      "figure", "Render the paper's Figure 3, 5 or 6, or the city's levels of detail (lod), as PNG panels");
  figure->footer(
      "3: helicopter lamp away / at the viewer with standard GL lighting / at the viewer amplified.\n"
      "5: TV room, standard lighting / with the negative head lamp.  6: helicopter and office building,\n"
      "beam on the viewer, standard / amplified. Panels are 320x240; DIR/figureN.png holds them side by "
      "side.\n"
      "lod: the city as the gaze sweeps, objects in their level's colour (figure_lod_levels.png), and a\n"
      "full-resolution frame next to a foveated one with the inset outlined (figure_lod_foveation.png).\n"
      "The helicopter, tv-room and city scenes are found by name as every subcommand finds a scene\n"
      "(GAZELIGHT_SCENE_PATH, then the installed scenes; `gazelight run --help`), or in --scenes DIR.");
  figure->add_option("figure", options->figure, "Figure: 3, 5, 6 or lod")
      ->required()
      ->check(CLI::IsMember({"3", "5", "6", "lod"}));
  figure->add_option("--out,-o", options->out_dir, "Output directory")->capture_default_str();
  figure->add_option(
      "--scenes", options->scenes_dir,
      "Directory holding helicopter.json, tv-room.json and city.json (default: find them by name)");
  add_scene_memory_option(figure);
  figure->callback([options, &exit_code] { exit_code = run_figure(*options); });
}

void register_video_command(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand("video", "V4L2 video devices (capture textures, v4l2out displays)");
  command->require_subcommand(1);
  CLI::App* probe = command->add_subcommand("probe", "List what a V4L2 device offers: formats, sizes, rates");
  auto options = std::make_shared<VideoProbeOptions>();
  probe->add_option("DEVICE", options->device, "The device node, e.g. /dev/video0")->required();
  probe->callback([options, &exit_code] { exit_code = run_video_probe(*options); });
}

void register_bench_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* bench =
      app.add_subcommand("bench", "Frame-latency harness: gazelight against Mesa on the same frames");
  bench->footer(
      std::string(kSceneNameHelp) +
      "Renders warm-up frames, then measured stereo frames of the scene over its head path at the HMD's\n"
      "per-eye size; prints p50/p99/max per stage (pose, controllers, lighting, raster, present) and heap\n"
      "allocations per frame (must be 0), then the same frames through Mesa (llvmpipe LP_NUM_THREADS=0 and\n"
      "=N, softpipe) in child processes, alternating with gazelight, with the ratio gazelight/Mesa.\n"
      "Pin with --cpu (children inherit it), e.g. --cpu 1 for single-thread rows.\n"
      "--latency (or --tracker SOURCE) adds tracker latency: frames paced at the HMD's refresh rate, each\n"
      "latching one pose from the source as `gazelight run` does; p50/p99/max of tracker read -> pose\n"
      "latched and pose latched -> present returned (docs/performance.md, Tracking latency).\n"
      "--video DEVICE adds a live video section first: DEVICE on the scene's screen texture as `gazelight\n"
      "run --video` binds it, --warmup + --frames frames paced at the HMD's refresh rate, each taking the\n"
      "newest camera frame into the texture; p50/p99/max of that update and of the shown frame's age\n"
      "(capture stamp -> present returned), new vs repeated frames (docs/video.md, Benchmark).\n"
      "Exit codes: 0 ok, 1 a measurement (a tracker source or the video device included) or output failed\n"
      "or the frame loop allocated, 2 bad input (a --video device that does not open included).");
  bench->add_option("--scene", options->scene, "Scene name or file")->capture_default_str();
  bench->add_option("--hmd", options->hmd, "HMD profile (v8, 5dt-800, z800, ... or a .json file)")
      ->capture_default_str();
  bench
      ->add_option("--threads", options->threads,
                   "Render threads of the second gazelight row: 2 renders the eyes at once, more also "
                   "splits each eye into tiles")
      ->check(whole_number(1, 2LL * raster::kMaxRenderThreads))
      ->capture_default_str();
  bench->add_option("--frames", options->frames, "Measured frames per renderer")
      ->check(whole_number(1, 100000))
      ->capture_default_str();
  bench
      ->add_option("--warmup", options->warmup,
                   "Warm-up frames per renderer (Mesa compiles shaders on first use)")
      ->check(whole_number(0, 100000))
      ->capture_default_str();
  bench->add_option("--rounds", options->rounds, "Alternating rounds (A B A B) the frames are split into")
      ->check(whole_number(1, 1000))
      ->capture_default_str();
  bench->add_option("--json", options->json_path, "Write the results as JSON to FILE");
  bench->add_option("--chart", options->chart_path,
                    "Write a PNG bar chart of the stereo-frame table to FILE");
  bench->add_option("--cpu", options->cpus, "Pin to these CPUs (e.g. 1 or 0,1), Mesa children included");
  bench->add_flag("--no-mesa", options->skip_mesa, "gazelight rows only");
  add_level_of_detail_option(bench, options->level_of_detail);
  bench->add_option(
      "--foveation", options->foveation,
      "gazelight's eyes foveated: INSET_DEG[:DIVISOR[:SEAM_PX]] or off, as for run (Mesa renders in full)");
  bench->add_flag("--latency", options->latency,
                  "Tracker latency section: the scene's head path replayed and the bird emulator on a pty");
  bench->add_option(
      "--tracker", options->trackers,
      "Tracker latency of this source instead (repeatable): fob:DEVICE[,...], usb:VID:PID[,...], "
      "replay:FILE[,speed=S] or bird-emulator");
  bench
      ->add_option("--video", options->video,
                   "Live video section: this V4L2 capture device on the scene's \"v4l2:\" textures or its "
                   "first luminous screen, as `gazelight run --video`")
      ->type_name("DEVICE");
  bench
      ->add_option("--soak", options->soak_s,
                   "Instead of the timed rows: run the frame loop for S seconds (two render threads, or "
                   "--threads N above 1; the head path looped; no output files) and report resident "
                   "memory, open files, threads and heap allocations at the start and the end")
      ->check(positive_number())
      ->type_name("S");
  bench->add_option("--latency-frames", options->latency_frames, "Measured frames per tracker source")
      ->check(whole_number(1, 100000))
      ->capture_default_str();
  bench->add_option("--image", options->image_path)->group("");  // the last frame as PNG (accuracy tests)
  bench->add_flag("--standard-lighting", options->standard_lighting)->group("");  // accuracy tests
  add_scene_memory_option(bench);
  bench->callback([options, &exit_code] { exit_code = run_bench(*options); });
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{
      "gazelight: a fixed-point software rasterizer for head-mounted displays, with "
      "view-dependent lighting"};
  app.require_subcommand(1);
  int exit_code = kExitOk;  // set by the chosen subcommand's callback, which runs inside parse()
  register_render_command(app, exit_code);
  register_light_eval_command(app, exit_code);
  register_vdl_eval_command(app, exit_code);
  register_track_command(app, exit_code);
  register_hmd_command(app, exit_code);
  register_run_command(app, exit_code);
  register_figure_command(app, exit_code);
  register_video_command(app, exit_code);
  register_bench_command(app, exit_code);
  // CLI11 calls a word that names no subcommand "A subcommand is required": name it instead.
  if (argc >= 2 && argv[1][0] != '-') {
    const std::vector<CLI::App*> commands = app.get_subcommands([](CLI::App*) { return true; });
    std::string names;
    bool known = false;
    for (const CLI::App* command : commands) {
      known = known || command->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + command->get_name();
    }
    if (!known) {
      std::fprintf(stderr,
                   "gazelight: unknown subcommand \"%s\" (expected one of %s)\nRun with --help for more "
                   "information.\n",
                   shown(argv[1]).c_str(), names.c_str());
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  return exit_code;
}

}  // namespace gazelight::apps
