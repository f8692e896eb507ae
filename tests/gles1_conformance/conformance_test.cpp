// OpenGL ES 1.1 conformance: each program of this directory (conformance_program.hpp) built against
// Mesa (<name>_mesa, llvmpipe without a window system) and, once gazelight's GLES 1.1 library is
// built, against it (<name>_gazelight). Both run as separate processes; their exit codes, their
// glGetError lines and their images must agree: identical stdout, and at least 99 % of pixels within
// 2/255 in every channel, alpha included. Without the gazelight build, the Mesa build is compared
// with a second run of itself. Mesa's softpipe rasterizer must pass the same comparison, as a
// calibration of the programs (check_program()). Every run must also make sense on its own: the GL
// errors the spec requires (the errors program), the state values it gives (state_queries), no
// error from a valid call, and an image that is not just the clear colour.
//
// What gazelight refuses by design (docs/gles1.md, "What is implemented") is held to exactly that
// (Kind): each refused call's error line is listed with the error gazelight gives, next to Mesa's
// GL_NO_ERROR, and gazelight's image must be Mesa's without the refused calls; the state queries that differ
// by design are listed with the reason. What gazelight does differently and does not document is listed as a
// known bug, held to what it does, so that a change shows. The images are written as PNG into
// build/test-output/gles1-conformance/<test>/.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "cli_run.hpp"
#include "gazelight/platform/image_io.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kTolerance = 2;                // per channel, of 255
constexpr double kMinFractionWithin = 0.99;  // of all pixels
constexpr double kMinFractionDrawn = 0.05;   // pixels away from the clear colour, drawing programs

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // top row first
};

struct Run {
  std::string label;  // "mesa", "mesa-again", "gazelight": the PNG's name and the messages'
  gazelight::test::CliRun process;
  std::optional<Image> image;
  std::string image_error;
};

/// `text` in single quotes for the shell (no quote inside: the paths and options used here).
std::string shell_quoted(const std::string& text) {
  std::string out;
  out += '\'';
  out += text;
  out += '\'';
  return out;
}

/// Reads the PAM file a program writes (conformance_program.hpp): RGB_ALPHA, MAXVAL 255.
std::optional<Image> read_pam(const fs::path& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "no image file " + path.string();
    return std::nullopt;
  }
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string end_marker = "ENDHDR\n";
  const size_t end = bytes.find(end_marker);
  if (bytes.rfind("P7\n", 0) != 0 || end == std::string::npos) {
    error = path.string() + " is not a PAM file";
    return std::nullopt;
  }
  Image image;
  int depth = 0;
  int maxval = 0;
  std::istringstream header(bytes.substr(3, end - 3));
  for (std::string key; header >> key;) {
    if (key == "WIDTH") header >> image.width;
    if (key == "HEIGHT") header >> image.height;
    if (key == "DEPTH") header >> depth;
    if (key == "MAXVAL") header >> maxval;
  }
  const size_t size = static_cast<size_t>(std::max(image.width, 0)) * std::max(image.height, 0) * 4;
  const size_t data = end + end_marker.size();
  if (image.width <= 0 || image.height <= 0 || depth != 4 || maxval != 255 || bytes.size() - data != size) {
    error = path.string() + ": not a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
            " RGBA image of 8-bit channels";
    return std::nullopt;
  }
  image.rgba.assign(bytes.begin() + static_cast<std::ptrdiff_t>(data), bytes.end());
  return image;
}

/// Runs `program` headless and reads its image. The environment is empty but for what Mesa needs
/// to render without a window system: EGL's surfaceless platform (EGL_PLATFORM; without it Mesa
/// 22.3 tries X11 and eglInitialize fails with EGL_NOT_INITIALIZED), the software rasterizer
/// llvmpipe even where a GPU render node exists (LIBGL_ALWAYS_SOFTWARE), and no shader cache
/// written into the home directory; `extra_environment` ("NAME=value ...") after that. The
/// sanitizer build's options are passed on, with leak checks
/// off for Mesa's programs: Mesa 22.3 leaves allocations of its DRI driver at exit, which
/// LeakSanitizer reports from "<unknown module>" (the driver is unloaded by then), so no
/// suppression by library name can match them.
Run run_program(const fs::path& program, const std::string& label, const fs::path& dir,
                const std::string& extra_environment, bool check_leaks) {
  std::string command =
      "env -i PATH=/usr/bin:/bin EGL_PLATFORM=surfaceless LIBGL_ALWAYS_SOFTWARE=1 "
      "MESA_SHADER_CACHE_DISABLE=true";
  for (const char* name : {"ASAN_OPTIONS", "UBSAN_OPTIONS", "LSAN_OPTIONS"}) {
    const char* inherited = std::getenv(name);
    std::string value = inherited != nullptr ? inherited : "";
    if (!check_leaks && std::string_view(name) == "ASAN_OPTIONS")
      value += value.empty() ? "detect_leaks=0" : ":detect_leaks=0";
    if (!value.empty()) command += std::string(" ") + name + "=" + shell_quoted(value);
  }
  if (!extra_environment.empty()) command += " " + extra_environment;
  const fs::path image_path = dir / (label + ".pam");
  fs::remove(image_path);
  command += " " + shell_quoted(program.string()) + " " + shell_quoted(image_path.string());
  const fs::path run_dir = dir / label;
  fs::create_directories(run_dir);
  Run run;
  run.label = label;
  run.process = gazelight::test::run_shell(command, run_dir);
  run.image = read_pam(image_path, run.image_error);
  return run;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Stdout without what may legitimately differ between implementations: the `extension` lines and
/// the checks whose result depends on one (`(valid with NAME)`, checked against the spec per run).
std::string comparable_stdout(const std::string& out) {
  std::string kept;
  for (const std::string& line : lines_of(out)) {
    if (line.rfind("extension ", 0) == 0 || line.find("(valid with ") != std::string::npos) continue;
    kept += line + "\n";
  }
  return kept;
}

/// The glGetError lines and facts the errors program must print by the OpenGL ES 1.1
/// specification: GL_INVALID_ENUM 0x0500, GL_INVALID_VALUE 0x0501, GL_INVALID_OPERATION 0x0502,
/// GL_STACK_OVERFLOW 0x0503, GL_STACK_UNDERFLOW 0x0504. GL_UNSIGNED_INT indices are valid only with
/// GL_OES_element_index_uint.
std::string spec_errors_output(bool element_index_uint) {
  struct Check {
    const char* what;
    unsigned code;
  };
  const Check before[] = {
      {"glClear", 0x0000},
      {"glEnable GL_LINE_STIPPLE", 0x0500},
      {"glDisable GL_TEXTURE_1D", 0x0500},
      {"glEnableClientState GL_LIGHTING", 0x0500},
      {"glMatrixMode GL_COLOR", 0x0500},
      {"glTexEnvf GL_TEXTURE_ENV_MODE GL_LINEAR", 0x0500},
      {"glTexEnvf target GL_TEXTURE_2D", 0x0500},
      {"glTexEnvf pname GL_FOG_DENSITY", 0x0500},
      {"glTexParameteri GL_TEXTURE_MIN_FILTER GL_CLAMP_TO_EDGE", 0x0500},
      {"glTexParameteri GL_TEXTURE_MAG_FILTER GL_LINEAR_MIPMAP_LINEAR", 0x0500},
      {"glLightModelf GL_LIGHT_MODEL_LOCAL_VIEWER", 0x0500},
      {"glGetIntegerv GL_MAX_LIGHTS", 0x0000},
      {"glLightfv GL_LIGHT0 + GL_MAX_LIGHTS", 0x0500},
      {"glLightf pname GL_SHININESS", 0x0500},
      {"glMaterialf GL_COLOR_INDEXES", 0x0500},
      {"glMaterialfv face GL_FRONT", 0x0500},
      {"glDrawArrays GL_QUADS", 0x0500},
      {"glDepthFunc GL_FRONT", 0x0500},
      {"glCullFace GL_LESS", 0x0500},
      {"glFrontFace GL_FRONT", 0x0500},
      {"glBlendFunc dfactor GL_LESS", 0x0500},
      {"glAlphaFunc GL_ONE", 0x0500},
      {"glShadeModel GL_FLAT + 2", 0x0500},
      {"glHint mode GL_FRONT", 0x0500},
      {"glHint target GL_FRONT_LEFT", 0x0500},
      {"glFogf GL_FOG_MODE GL_NEAREST", 0x0500},
      {"glGetIntegerv GL_STEREO", 0x0500},
      {"glVertexPointer type GL_UNSIGNED_BYTE", 0x0500},
      {"glNormalPointer type GL_UNSIGNED_BYTE", 0x0500},
      {"glColorPointer type GL_SHORT", 0x0500},
      {"glTexCoordPointer type GL_UNSIGNED_BYTE", 0x0500},
      {"glVertexPointer and glEnableClientState GL_VERTEX_ARRAY", 0x0000},
  };
  const Check after[] = {
      {"glDrawElements type GL_FLOAT", 0x0500},
      {"glDrawArrays count -1", 0x0501},
      {"glDrawElements count -3", 0x0501},
      {"glVertexPointer size 1", 0x0501},
      {"glVertexPointer stride -4", 0x0501},
      {"glColorPointer size 3", 0x0501},
      {"glTexCoordPointer size 1", 0x0501},
      {"glTexImage2D width -1", 0x0501},
      {"glTexImage2D level -1", 0x0501},
      {"glTexImage2D border 1", 0x0501},
      {"glViewport width -1", 0x0501},
      {"glScissor height -1", 0x0501},
      {"glPointSize -1", 0x0501},
      {"glLineWidth 0", 0x0501},
      {"glLightf GL_SPOT_CUTOFF 120", 0x0501},
      {"glLightf GL_SPOT_EXPONENT 129", 0x0501},
      {"glLightf GL_CONSTANT_ATTENUATION -1", 0x0501},
      {"glMaterialf GL_SHININESS 200", 0x0501},
      {"glFogf GL_FOG_DENSITY -1", 0x0501},
      {"glFrustumf near 0", 0x0501},
      {"glFrustumf left == right", 0x0501},
      {"glOrthof bottom == top", 0x0501},
      {"glGenTextures n -1", 0x0501},
      {"glDeleteTextures n -1", 0x0501},
      {"glClear bit 0x1", 0x0501},
      {"glTexImage2D internalformat GL_RGB format GL_RGBA", 0x0502},
      {"glTexImage2D 4x4 GL_RGBA", 0x0000},
      {"glTexSubImage2D past the edge", 0x0501},
      {"glPopMatrix on the modelview stack of depth 1", 0x0504},
      {"glPopMatrix on the projection stack of depth 1", 0x0504},
      {"glGetIntegerv GL_MAX_PROJECTION_STACK_DEPTH", 0x0000},
      {"glPushMatrix up to GL_MAX_PROJECTION_STACK_DEPTH", 0x0000},
      {"glPushMatrix past GL_MAX_PROJECTION_STACK_DEPTH", 0x0503},
  };
  const Check last[] = {
      {"glPopMatrix back to depth 1", 0x0000},
      {"glEnable GL_LINE_STIPPLE twice", 0x0500},
      {"nothing after the first glGetError", 0x0000},
      {"glClear with an extra bit 0x1", 0x0501},
      {"glScissor width -5", 0x0501},
      {"glClear in the unchanged scissor box", 0x0000},
      {"glReadPixels", 0x0000},
  };
  std::string out;
  const auto add = [&out](const Check& check) {
    char code[8];
    std::snprintf(code, sizeof code, "0x%04X", check.code);
    out += std::string("error after ") + check.what + ": " + code + "\n";
  };
  for (const Check& check : before) add(check);
  out += std::string("extension GL_OES_element_index_uint: ") + (element_index_uint ? "yes" : "no") + "\n";
  add({"glDrawElements GL_UNSIGNED_INT (valid with GL_OES_element_index_uint)",
       element_index_uint ? 0x0000u : 0x0500u});
  for (const Check& check : after) add(check);
  out += "projection stack full: yes\n";  // the overflowing glPushMatrix was ignored
  for (const Check& check : last) add(check);
  return out;
}

/// What the state_queries program must print by the OpenGL ES 1.1 specification: the initial
/// values of its state tables, values set and read back (light positions, spot directions and clip
/// planes in eye coordinates, and the state of what gazelight refuses to enable), and its minimum
/// limits. Checked line by line against the spec.
const char* const kSpecStateQueries = R"spec(error after glClear: 0x0000
get GL_VERSION starts with "OpenGL ES-CM 1.1": yes
get GL_VENDOR, GL_RENDERER and GL_EXTENSIONS are strings: yes
get GL_MAX_LIGHTS: at least 8
get GL_MAX_CLIP_PLANES: at least 1
get GL_MAX_TEXTURE_UNITS: at least 2
get GL_MAX_MODELVIEW_STACK_DEPTH: at least 16
get GL_MAX_PROJECTION_STACK_DEPTH: at least 2
get GL_MAX_TEXTURE_STACK_DEPTH: at least 2
get GL_MAX_TEXTURE_SIZE: at least 64
get GL_DEPTH_BITS: at least 16
get GL_RED_BITS: 8
get GL_GREEN_BITS: 8
get GL_BLUE_BITS: 8
get GL_ALPHA_BITS: 8
get GL_ALIASED_POINT_SIZE_RANGE includes 1: yes
get GL_ALIASED_LINE_WIDTH_RANGE includes 1: yes
error after the limits: 0x0000
get GL_MATRIX_MODE: 0x1700
get GL_VIEWPORT: 0 0 128 96
get GL_SCISSOR_BOX: 0 0 128 96
get GL_DEPTH_RANGE: 0.0000 1.0000
get GL_MODELVIEW_MATRIX: 1.0000 0.0000 0.0000 0.0000 0.0000 1.0000 0.0000 0.0000 0.0000 0.0000 1.0000 0.0000 0.0000 0.0000 0.0000 1.0000
get GL_DEPTH_FUNC: 0x0201
get GL_CULL_FACE_MODE: 0x0405
get GL_FRONT_FACE: 0x0901
get GL_SHADE_MODEL: 0x1D01
get GL_BLEND_SRC: 0x0001
get GL_BLEND_DST: 0x0000
get GL_ALPHA_TEST_FUNC: 0x0207
get GL_FOG_MODE: 0x0800
get GL_FOG_DENSITY: 1.0000
get GL_FOG_END: 1.0000
get GL_LIGHT_MODEL_AMBIENT: 0.2000 0.2000 0.2000 1.0000
get GL_CURRENT_COLOR: 1.0000 1.0000 1.0000 1.0000
get GL_CURRENT_NORMAL: 0.0000 0.0000 1.0000
get GL_CURRENT_TEXTURE_COORDS: 0.0000 0.0000 0.0000 1.0000
get GL_POINT_SIZE: 1.0000
get GL_LINE_WIDTH: 1.0000
get GL_POINT_SIZE_MIN: 0.0000
get GL_POINT_FADE_THRESHOLD_SIZE: 1.0000
get GL_POINT_DISTANCE_ATTENUATION: 1.0000 0.0000 0.0000
get GL_SAMPLE_BUFFERS: 0
get GL_SAMPLES: 0
get GL_POINT_SIZE_ARRAY_TYPE_OES: 0x1406
get GL_ACTIVE_TEXTURE: 0x84C0
get GL_CLIENT_ACTIVE_TEXTURE: 0x84C0
get glIsEnabled GL_DITHER: yes
get glIsEnabled GL_MULTISAMPLE: yes
get glIsEnabled GL_DEPTH_TEST: no
get glIsEnabled GL_LIGHTING: no
get glIsEnabled GL_VERTEX_ARRAY: no
get GL_DEPTH_WRITEMASK: yes
get GL_LIGHT0 GL_DIFFUSE: 1.0000 1.0000 1.0000 1.0000
get GL_LIGHT1 GL_DIFFUSE: 0.0000 0.0000 0.0000 1.0000
get GL_LIGHT1 GL_POSITION: 0.0000 0.0000 1.0000 0.0000
get GL_LIGHT1 GL_SPOT_CUTOFF: 180.0000
get GL_FRONT GL_AMBIENT: 0.2000 0.2000 0.2000 1.0000
get GL_BACK GL_DIFFUSE: 0.8000 0.8000 0.8000 1.0000
get GL_TEXTURE_ENV_MODE: 0x2100
get GL_TEXTURE_MIN_FILTER: 0x2702
get GL_TEXTURE_WRAP_T: 0x2901
error after the initial state: 0x0000
get GL_COLOR_CLEAR_VALUE after glClearColor(0.1, 0.9, 0.5, 0.25): 0.1000 0.9000 0.5000 0.2500
get GL_DEPTH_CLEAR_VALUE: 0.2500
get GL_DEPTH_RANGE after glDepthRangef(0.25, 0.75): 0.2500 0.7500
get GL_CURRENT_COLOR as fixed point: 32768 16384 65536 49152
error after glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE): 0x0000
get GL_COLOR_WRITEMASK: 1 0 1 0
get GL_BLEND_SRC after glBlendFunc: 0x0302
get GL_BLEND_DST after glBlendFunc: 0x0303
get glIsEnabled GL_DEPTH_TEST after glEnable: yes
get glIsEnabled GL_DITHER after glDisable: no
get GL_POINT_SIZE after glPointSize(3.5): 3.5000
get GL_FOG_MODE after glFogf: 0x2601
error after glActiveTexture(GL_TEXTURE1): 0x0000
get GL_ACTIVE_TEXTURE after glActiveTexture(GL_TEXTURE1): 0x84C1
error after values set and read back: 0x0000
get GL_MODELVIEW_MATRIX after glTranslatef(1, 2, 3) and glScalef(2, 0.5, 4): 2.0000 0.0000 0.0000 0.0000 0.0000 0.5000 0.0000 0.0000 0.0000 0.0000 4.0000 0.0000 1.0000 2.0000 3.0000 1.0000
get GL_MODELVIEW_STACK_DEPTH after glPushMatrix: 2
get GL_LIGHT1 GL_POSITION set at the origin: 1.0000 2.0000 3.0000 1.0000
get GL_LIGHT1 GL_SPOT_DIRECTION set to (0, -1, 0): 0.0000 -0.5000 0.0000
get GL_CLIP_PLANE0 set to (1, 0, 0, -1): 0.5000 0.0000 0.0000 -1.5000
get GL_PROJECTION_MATRIX after glOrthof(0, 128, 0, 96, -1, 1): 0.0156 0.0000 0.0000 0.0000 0.0000 0.0208 0.0000 0.0000 0.0000 0.0000 -1.0000 0.0000 -1.0000 -1.0000 0.0000 1.0000
error after matrices: 0x0000
get GL_VERTEX_ARRAY_SIZE: 3
get GL_VERTEX_ARRAY_TYPE: 0x1402
get GL_VERTEX_ARRAY_STRIDE: 8
get GL_VERTEX_ARRAY_POINTER is the pointer given: yes
get glIsTexture before glBindTexture: no
get glIsTexture after glBindTexture: yes
get GL_TEXTURE_BINDING_2D is the name bound: yes
get GL_TEXTURE_WRAP_S after glTexParameteri: 0x812F
get GL_TEXTURE_BINDING_2D after glDeleteTextures: 0
error after arrays and textures: 0x0000
get glIsEnabled GL_ALPHA_TEST: no
get glIsEnabled GL_FOG: no
get glIsEnabled GL_STENCIL_TEST: no
get glIsEnabled GL_COLOR_LOGIC_OP: no
get glIsEnabled GL_POLYGON_OFFSET_FILL: no
get glIsEnabled GL_CLIP_PLANE0: no
get glIsEnabled GL_POINT_SMOOTH: no
get glIsEnabled GL_LINE_SMOOTH: no
get glIsEnabled GL_SAMPLE_COVERAGE: no
get glIsEnabled GL_SAMPLE_ALPHA_TO_COVERAGE: no
error after glIsEnabled of the capabilities gazelight refuses: 0x0000
get GL_ALPHA_TEST_FUNC after glAlphaFunc(GL_GEQUAL, 0.25): 0x0206
get GL_ALPHA_TEST_REF: 0.2500
error after the alpha test's state: 0x0000
get GL_FOG_START after glFogf(GL_FOG_START, 2): 2.0000
get GL_FOG_END after glFogf(GL_FOG_END, 8): 8.0000
get GL_FOG_COLOR after glFogfv(GL_FOG_COLOR, (0.25, 0.5, 0.75, 1)): 0.2500 0.5000 0.7500 1.0000
error after fog's state: 0x0000
error after glStencilFunc, glStencilOp, glStencilMask and glClearStencil: 0x0000
get GL_STENCIL_FUNC after glStencilFunc(GL_NOTEQUAL, 0, 0x0F): 0x0205
get GL_STENCIL_VALUE_MASK: 15
get GL_STENCIL_FAIL after glStencilOp(GL_KEEP, GL_INCR, GL_ZERO): 0x1E00
get GL_STENCIL_PASS_DEPTH_FAIL: 0x1E02
get GL_STENCIL_PASS_DEPTH_PASS: 0x0000
get GL_STENCIL_WRITEMASK after glStencilMask(0x33): 51
get GL_STENCIL_CLEAR_VALUE after glClearStencil(5): 5
error after the stencil state: 0x0000
error after glLogicOp(GL_XOR): 0x0000
get GL_LOGIC_OP_MODE after glLogicOp(GL_XOR): 0x1506
error after the logic op's state: 0x0000
get GL_POLYGON_OFFSET_FACTOR after glPolygonOffset(1.5, -2): 1.5000
get GL_POLYGON_OFFSET_UNITS: -2.0000
error after the polygon offset's state: 0x0000
error after glSampleCoverage(0.5, GL_TRUE): 0x0000
get GL_SAMPLE_COVERAGE_VALUE after glSampleCoverage(0.5, GL_TRUE): 0.5000
get GL_SAMPLE_COVERAGE_INVERT: yes
error after the sample coverage state: 0x0000
get GL_TEXTURE_ENV_COLOR after glTexEnvfv(1, 0, 0.5, 0.25): 1.0000 0.0000 0.5000 0.2500
error after glGetTexEnvfv GL_TEXTURE_ENV_COLOR: 0x0000
get GL_TEXTURE_ENV_COLOR by glGetTexEnviv, over 2^31 - 1: 1.0000 0.0000 0.5000 0.2500
error after glGetTexEnviv GL_TEXTURE_ENV_COLOR: 0x0000
error after glReadPixels: 0x0000
)spec";

constexpr unsigned kNoError = 0x0000;
constexpr unsigned kInvalidEnum = 0x0500;
constexpr unsigned kInvalidOperation = 0x0502;

/// `error after <what>: 0x....`, as conformance::check_error() prints it.
std::string error_line(const std::string& what, unsigned code) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%04X", code);
  return "error after " + what + ": " + text;
}

/// A whole line of a program's stdout that gazelight prints differently from Mesa and the spec.
struct LineChange {
  std::string mesa;       // as the spec has it and Mesa prints it
  std::string gazelight;  // what gazelight must print instead
  std::string why;
};

/// The `error after <what>` line that is GL_NO_ERROR in Mesa and `gazelight_error` in gazelight: a
/// call made through conformance::refused(), or a query gazelight does not answer.
LineChange error_change(const std::string& what, unsigned gazelight_error, const std::string& why) {
  return {error_line(what, kNoError), error_line(what, gazelight_error), why};
}

/// `text` with each change's line replaced. A change whose line `text` does not hold exactly once
/// is a failure: the expectation no longer fits the program.
std::string with_changes(const std::string& text, const std::vector<LineChange>& changes) {
  std::vector<std::string> lines = lines_of(text);
  for (const LineChange& change : changes) {
    EXPECT_EQ(std::count(lines.begin(), lines.end(), change.mesa), 1)
        << "the expected difference \"" << change.mesa << "\" -> \"" << change.gazelight << "\" ("
        << change.why << ") does not match one line of the output";
    std::replace(lines.begin(), lines.end(), change.mesa, change.gazelight);
  }
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

/// What a program's runs are checked against.
enum class Kind {
  kDraws,    // no GL error from any call and an image mostly of other colours than the clear
             // colour; gazelight prints Mesa's lines and draws Mesa's image
  kRefused,  // Mesa as kDraws; gazelight prints Mesa's lines with the program's changes (its
             // refusals) and draws what Mesa draws without the refused calls
  kHalves,   // Mesa as kDraws, each band's left half beyond the tolerance from its right half;
             // gazelight prints Mesa's lines, draws each band's left half as its right half
             // exactly, and its right halves as Mesa's (mipmaps)
  kErrors,   // spec_errors_output() and the clear colour only; gazelight as Mesa
  kQueries,  // kSpecStateQueries and the clear colour only; gazelight with the program's changes
};

/// Rows of a kHalves image, from the top: image rows first … last, one case each.
struct Band {
  const char* what;
  int first;
  int last;
};

/// What the test knows of each program beyond its output.
struct Program {
  const char* name;
  std::array<double, 4> clear;  // as given to glClearColor (the last call for kErrors)
  Kind kind;
  // Lines gazelight prints differently by design (docs/gles1.md, "What is implemented").
  std::vector<LineChange> by_design = {};
  // Lines gazelight prints differently that are not in docs/gles1.md's list of what it refuses or
  // leaves out: gazelight bugs, held to what it prints, so that a change to any shows.
  std::vector<LineChange> bugs = {};
  std::vector<Band> bands = {};  // kHalves
};

/// How many pixels are within one rounding step of `colour` (0..1 per channel) in every channel.
int64_t pixels_near(const Image& image, const std::array<double, 4>& colour, int tolerance) {
  int64_t count = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    bool near = true;
    for (size_t c = 0; c < 4; ++c) {
      near = near && std::abs(image.rgba[i + c] - std::lround(colour[c] * 255.0)) <= tolerance;
    }
    count += near ? 1 : 0;
  }
  return count;
}

/// Whether the run exited with 0, wrote its image and printed something.
bool completed(const Run& run) {
  return run.process.exit_code == 0 && run.image.has_value() && !run.process.out.empty();
}

/// Reports why a run did not complete; returns completed(run).
bool expect_completed(const Program& program, const Run& run) {
  EXPECT_EQ(run.process.exit_code, 0) << program.name << " (" << run.label << ") failed; stderr:\n"
                                      << run.process.err;
  EXPECT_TRUE(run.image.has_value()) << run.label << ": " << run.image_error;
  EXPECT_FALSE(run.process.out.empty()) << run.label << ": no glGetError lines on stdout";
  return completed(run);
}

/// The checks that one run of Mesa (or of gazelight, for kDraws and kErrors) must pass by itself.
void check_run_alone(const Program& program, const Run& run) {
  SCOPED_TRACE(run.label);
  if (!expect_completed(program, run)) return;
  const int64_t total = static_cast<int64_t>(run.image->width) * run.image->height;
  if (program.kind == Kind::kErrors || program.kind == Kind::kQueries) {
    if (program.kind == Kind::kErrors) {
      const bool element_index_uint =
          run.process.out.find("extension GL_OES_element_index_uint: yes\n") != std::string::npos;
      EXPECT_EQ(run.process.out, spec_errors_output(element_index_uint));
    } else {
      EXPECT_EQ(run.process.out, kSpecStateQueries);
    }
    EXPECT_EQ(pixels_near(*run.image, program.clear, 1), total)
        << "the image is not the last clear colour everywhere (an invalid call changed state?)";
    return;
  }
  for (const std::string& line : lines_of(run.process.out)) {
    EXPECT_TRUE(line.rfind("error after ", 0) == 0 && line.ends_with(": 0x0000"))
        << "a valid call raised a GL error, or an unexpected line: " << line;
  }
  const int64_t drawn = total - pixels_near(*run.image, program.clear, 1);
  EXPECT_GE(static_cast<double>(drawn), kMinFractionDrawn * static_cast<double>(total))
      << "only " << drawn << " of " << total << " pixels differ from the clear colour: nothing drawn?";
}

/// A rectangle of an image, in pixels from the top left.
struct Rect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

struct Difference {
  int64_t pixels = 0;     // compared
  int64_t differing = 0;  // pixels with any channel different
  int64_t within = 0;     // pixels with every channel within kTolerance
  int max = 0;            // largest channel difference
  int first_x = -1;       // the first pixel beyond kTolerance, in reading order, in `a`
  int first_y = -1;       // from the top
};

/// Compares the pixels of `a` in `rect` with those of `b` `b_dx` pixels to their right.
Difference compare(const Image& a, const Image& b, Rect rect, int b_dx = 0) {
  Difference d;
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    for (int x = rect.x; x < rect.x + rect.width; ++x) {
      const size_t i = (static_cast<size_t>(y) * a.width + x) * 4;
      const size_t j = (static_cast<size_t>(y) * b.width + x + b_dx) * 4;
      int pixel_max = 0;
      for (size_t c = 0; c < 4; ++c) pixel_max = std::max(pixel_max, std::abs(a.rgba[i + c] - b.rgba[j + c]));
      ++d.pixels;
      d.differing += pixel_max > 0 ? 1 : 0;
      if (pixel_max > kTolerance && d.first_x < 0) {
        d.first_x = x;
        d.first_y = y;
      }
      d.within += pixel_max <= kTolerance ? 1 : 0;
      d.max = std::max(d.max, pixel_max);
    }
  }
  return d;
}

Rect whole(const Image& image) {
  return {0, 0, image.width, image.height};
}

/// "N of T pixels differ, K by more than 2/255, largest difference M/255".
std::string describe(const Difference& d) {
  std::ostringstream out;
  out << d.differing << " of " << d.pixels << " pixels differ, " << d.pixels - d.within << " by more than "
      << kTolerance << "/255, largest difference " << d.max << "/255";
  return out.str();
}

/// Red where the images differ by more than the tolerance, orange within it, grey (dimmed) where
/// they are equal.
std::vector<uint8_t> difference_image(const Image& a, const Image& b) {
  std::vector<uint8_t> out(a.rgba.size());
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int pixel_max = 0;
    for (size_t c = 0; c < 4; ++c) pixel_max = std::max(pixel_max, std::abs(a.rgba[i + c] - b.rgba[i + c]));
    const auto grey = static_cast<uint8_t>((a.rgba[i] + a.rgba[i + 1] + a.rgba[i + 2]) / 12);
    const uint8_t r = pixel_max == 0 ? grey : 255;
    const uint8_t g = pixel_max == 0 ? grey : (pixel_max <= kTolerance ? 140 : 0);
    out[i] = r;
    out[i + 1] = g;
    out[i + 2] = pixel_max == 0 ? grey : 0;
    out[i + 3] = 255;
  }
  return out;
}

void write_png(const fs::path& path, const Image& image, const std::vector<uint8_t>& rgba) {
  const gazelight::Status status =
      gazelight::platform::write_png(path.string(), image.width, image.height, rgba);
  EXPECT_TRUE(status.ok()) << status.error().message;
}

fs::path program_path(const std::string& name, const char* variant) {
  return fs::path(GLES1_CONFORMANCE_BIN_DIR) / (name + "_" + variant);
}

/// Asserts that `other`'s image agrees with `reference`'s in `rect` within the tolerance: at least
/// 99 % of the pixels within 2/255 in every channel. Prints the difference, and writes a difference
/// image when some pixel is beyond the tolerance.
void expect_images_agree(const Program& program, const Run& reference, const Run& other, const fs::path& dir,
                         std::optional<Rect> region = std::nullopt, const std::string& region_name = "") {
  const std::string vs = other.label + " vs " + reference.label + region_name;
  SCOPED_TRACE(vs);
  if (!reference.image || !other.image) return;  // reported by completed()
  ASSERT_EQ(other.image->width, reference.image->width);
  ASSERT_EQ(other.image->height, reference.image->height);
  const Difference d = compare(*reference.image, *other.image, region.value_or(whole(*reference.image)));
  std::cout << program.name << ": " << vs << ": " << describe(d) << "\n";
  const bool close = static_cast<double>(d.within) >= kMinFractionWithin * static_cast<double>(d.pixels);
  std::string diff_note;
  if (!close || d.max > kTolerance) {
    const fs::path diff_path =
        dir / (std::string(program.name) + "_" + other.label + "_vs_" + reference.label + "_diff.png");
    write_png(diff_path, *reference.image, difference_image(*reference.image, *other.image));
    diff_note = "; difference image " + diff_path.string();
  }
  EXPECT_TRUE(close) << vs << ": " << d.pixels - d.within << " of " << d.pixels
                     << " pixels differ by more than " << kTolerance << "/255 in some channel (at most "
                     << std::lround((1.0 - kMinFractionWithin) * 100.0) << " % may); " << d.differing
                     << " differ at all, the largest channel difference is " << d.max
                     << "/255, the first pixel beyond the tolerance is (" << d.first_x << ", " << d.first_y
                     << ") from the top left" << diff_note << "; images in " << dir.string();
}

/// Asserts that `other` prints `expected` (but for what depends on extensions).
void expect_lines(const Run& other, const std::string& expected, const std::string& of_what) {
  EXPECT_EQ(comparable_stdout(other.process.out), comparable_stdout(expected))
      << "the lines of " << other.label << " differ from " << of_what;
}

/// Prints each of gazelight's known bugs that the program holds it to.
void report_bugs(const Program& program) {
  for (const LineChange& bug : program.bugs) {
    std::cout << program.name << ": known gazelight bug, held as it is: " << bug.why << ": \""
              << bug.gazelight << "\" where Mesa prints \"" << bug.mesa << "\"\n";
  }
}

std::vector<LineChange> all_changes(const Program& program) {
  std::vector<LineChange> changes = program.by_design;
  changes.insert(changes.end(), program.bugs.begin(), program.bugs.end());
  return changes;
}

/// gazelight's run of a kRefused program: Mesa's lines with the refusals, and the image Mesa draws
/// without the refused calls — which must differ from Mesa's image with them, or the program would
/// not show what it refuses.
void check_refused(const Program& program, const Run& mesa, const Run& gazelight, const Run& without,
                   const fs::path& dir) {
  check_run_alone(program, without);
  if (!completed(mesa) || !completed(without) || !expect_completed(program, gazelight)) return;
  expect_lines(without, mesa.process.out, "Mesa's with the refused calls");
  report_bugs(program);
  expect_lines(gazelight, with_changes(mesa.process.out, all_changes(program)),
               "Mesa's with the refusals gazelight documents");
  expect_images_agree(program, without, gazelight, dir);
  const Difference shown = compare(*mesa.image, *without.image, whole(*mesa.image));
  std::cout << program.name << ": mesa vs mesa-without-refused: " << describe(shown) << "\n";
  EXPECT_GT(shown.pixels - shown.within, 0) << "the refused calls change nothing Mesa draws";
}

/// gazelight's run of a kHalves program (mipmaps): each band's left half drawn as its right half,
/// exactly, and the right halves as Mesa's — while Mesa's left halves differ from its right halves.
void check_halves(const Program& program, const Run& mesa, const Run& gazelight, const fs::path& dir) {
  if (!completed(mesa) || !expect_completed(program, gazelight)) return;
  expect_lines(gazelight, mesa.process.out, "Mesa's");
  const int half = mesa.image->width / 2;
  for (const Band& band : program.bands) {
    SCOPED_TRACE(band.what);
    const Rect left{0, band.first, half, band.last - band.first + 1};
    const Difference mesa_halves = compare(*mesa.image, *mesa.image, left, half);
    const Difference gazelight_halves = compare(*gazelight.image, *gazelight.image, left, half);
    const Difference bug = compare(*mesa.image, *gazelight.image, left);
    std::cout << program.name << ": " << band.what << ": mesa's halves: " << describe(mesa_halves)
              << "; known gazelight bug, gazelight vs mesa on the left half: " << describe(bug) << "\n";
    EXPECT_GT(mesa_halves.pixels - mesa_halves.within, 0)
        << "Mesa draws both halves alike: the band tests nothing";
    EXPECT_EQ(gazelight_halves.differing, 0)
        << "gazelight no longer draws the left half as the right half (" << describe(gazelight_halves)
        << "): compare it with Mesa's instead";
    expect_images_agree(program, mesa, gazelight, dir,
                        Rect{half, band.first, half, band.last - band.first + 1},
                        std::string(" (") + band.what + ", right half)");
  }
}

/// Runs the program's Mesa build (llvmpipe, the reference), its gazelight build or else the Mesa
/// build again, the Mesa build on softpipe, Mesa's other software rasterizer, and for kRefused the
/// Mesa build without the refused calls. Softpipe is a calibration: an independent implementation
/// that must pass the same comparison, which keeps the programs clear of what rasterizers may
/// legitimately do differently (llvmpipe and softpipe differ by more than 2/255 on at most 1 of a
/// program's 12,288 pixels in Mesa 22.3).
void check_program(const Program& program) {
  const fs::path dir = gazelight::test::per_test_dir("gles1-conformance");
  const fs::path mesa_program = program_path(program.name, "mesa");
  const bool gazelight_built = GLES1_CONFORMANCE_HAVE_GAZELIGHT;
  const Run reference = run_program(mesa_program, "mesa", dir, "", false);
  const Run other = gazelight_built
                        ? run_program(program_path(program.name, "gazelight"), "gazelight", dir, "", true)
                        : run_program(mesa_program, "mesa-again", dir, "", false);
  const Run softpipe = run_program(mesa_program, "softpipe", dir, "GALLIUM_DRIVER=softpipe", false);
  std::optional<Run> without;
  if (gazelight_built && program.kind == Kind::kRefused) {
    without =
        run_program(mesa_program, "mesa-without-refused", dir, "GLES1_CONFORMANCE_WITHOUT_REFUSED=1", false);
  }
  const Run* const wrote[] = {&reference, &other, &softpipe, without ? &*without : nullptr};
  for (const Run* run : wrote) {
    if (run != nullptr && run->image)
      write_png(dir / (std::string(program.name) + "_" + run->label + ".png"), *run->image, run->image->rgba);
  }
  // The reference must be Mesa's llvmpipe, not a GPU driver or a library of the same name from the
  // build tree; the calibration must be softpipe.
  EXPECT_NE(reference.process.err.find("Mesa"), std::string::npos) << reference.process.err;
  EXPECT_NE(reference.process.err.find("llvmpipe"), std::string::npos) << reference.process.err;
  EXPECT_NE(softpipe.process.err.find("softpipe"), std::string::npos) << softpipe.process.err;
  for (const Run* run : {&reference, &softpipe}) check_run_alone(program, *run);
  if (completed(reference) && completed(softpipe)) {
    expect_lines(softpipe, reference.process.out, "Mesa's on llvmpipe");
  }
  expect_images_agree(program, reference, softpipe, dir);
  if (program.kind == Kind::kHalves && reference.image) {
    for (const Band& band : program.bands) {  // the calibration of the right halves, too
      const int half = reference.image->width / 2;
      expect_images_agree(program, reference, softpipe, dir,
                          Rect{half, band.first, half, band.last - band.first + 1},
                          std::string(" (") + band.what + ", right half)");
    }
  }
  if (!gazelight_built || program.kind == Kind::kDraws || program.kind == Kind::kErrors) {
    check_run_alone(program, other);
    if (completed(reference) && completed(other)) expect_lines(other, reference.process.out, "Mesa's");
    expect_images_agree(program, reference, other, dir);
    return;
  }
  SCOPED_TRACE("gazelight");
  switch (program.kind) {
    case Kind::kRefused:
      check_refused(program, reference, other, *without, dir);
      break;
    case Kind::kHalves:
      check_halves(program, reference, other, dir);
      break;
    case Kind::kQueries:
      if (!expect_completed(program, other)) break;
      report_bugs(program);
      EXPECT_EQ(other.process.out, with_changes(kSpecStateQueries, all_changes(program)));
      EXPECT_EQ(pixels_near(*other.image, program.clear, 1),
                static_cast<int64_t>(other.image->width) * other.image->height)
          << "the image is not the last clear colour everywhere";
      break;
    default:
      break;
  }
}

TEST(Gles1Conformance, LitSpheres) {
  check_program({"lit_spheres", {0.05, 0.07, 0.12, 1.0}, Kind::kDraws});
}

TEST(Gles1Conformance, ColorMaterial) {
  check_program({"color_material", {0.3, 0.3, 0.32, 1.0}, Kind::kDraws});
}

TEST(Gles1Conformance, TexturedQuads) {
  check_program({"textured_quads", {0.1, 0.1, 0.15, 1.0}, Kind::kDraws});
}

TEST(Gles1Conformance, BlendDepth) {
  check_program({"blend_depth", {0.15, 0.15, 0.2, 1.0}, Kind::kDraws});
}

TEST(Gles1Conformance, FixedPoint) {
  check_program({"fixed_point", {0.08, 0.1, 0.09, 1.0}, Kind::kDraws});
}

TEST(Gles1Conformance, FogAlphaFlat) {
  check_program({"fog_alpha_flat", {0.12, 0.14, 0.25, 1.0}, Kind::kDraws});
}

TEST(Gles1Conformance, MultitextureCombine) {
  const char* const one_unit = "one texture unit";
  const char* const no_combine = "no GL_COMBINE environment";
  check_program(
      {"multitexture_combine",
       {0.2, 0.2, 0.2, 1.0},
       Kind::kRefused,
       {error_change("glActiveTexture GL_TEXTURE1", kInvalidEnum, one_unit),
        error_change("glClientActiveTexture GL_TEXTURE1 to give its array", kInvalidEnum, one_unit),
        error_change("glClientActiveTexture GL_TEXTURE1 to disable its array", kInvalidEnum, one_unit),
        error_change("GL_COMBINE GL_ADD_SIGNED", kInvalidEnum, no_combine),
        error_change("glTexEnvf GL_RGB_SCALE 2", kInvalidEnum, no_combine),
        error_change("glTexEnvf GL_RGB_SCALE 1", kInvalidEnum, no_combine),
        error_change("GL_COMBINE GL_INTERPOLATE", kInvalidEnum, no_combine),
        error_change("GL_COMBINE GL_DOT3_RGB", kInvalidEnum, no_combine),
        error_change("GL_COMBINE GL_SUBTRACT", kInvalidEnum, no_combine),
        error_change("GL_COMBINE GL_MODULATE", kInvalidEnum, no_combine)}});
}

TEST(Gles1Conformance, RefusedFeatures) {
  const char* const enable = "a capability gazelight does not implement";
  check_program(
      {"refused_features",
       {0.12, 0.12, 0.16, 1.0},
       Kind::kRefused,
       {error_change("glCompressedTexImage2D GL_PALETTE4_RGB8_OES", kInvalidEnum, "no compressed textures"),
        error_change("glEnable GL_POINT_SMOOTH", kInvalidEnum, enable),
        error_change("glEnable GL_LINE_SMOOTH", kInvalidEnum, enable)}});
}

TEST(Gles1Conformance, PointsLines) {
  check_program({"points_lines", {0.05, 0.05, 0.08, 1.0}, Kind::kDraws});
}

// gazelight samples level 0 only (as docs/gles1.md says, though not among what it refuses) and with
// its magnification filter whatever the minification filter, and takes a texture whose levels are
// given one by one, under a mipmapped filter, for an incomplete one (drawn untextured). Held to what
// it draws, so that a change shows.
TEST(Gles1Conformance, MipmapsKnownGazelightBugs) {
  check_program({"mipmaps",
                 {0.2, 0.2, 0.25, 1.0},
                 Kind::kHalves,
                 {},
                 {},
                 {{"GL_GENERATE_MIPMAP and GL_LINEAR_MIPMAP_LINEAR, as GL_LINEAR on level 0", 0, 32},
                  {"levels by glTexImage2D and GL_NEAREST_MIPMAP_NEAREST, as GL_NEAREST on level 0", 33, 66},
                  {"GL_NEAREST minification under GL_LINEAR magnification, as GL_LINEAR", 67, 95}}});
}

TEST(Gles1Conformance, StateQueries) {
  check_program(
      {"state_queries",
       {0.25, 0.3, 0.35, 1.0},
       Kind::kQueries,
       {{"get GL_MAX_TEXTURE_UNITS: at least 2", "get GL_MAX_TEXTURE_UNITS: 1, less than 2",
         "one texture unit"},
        error_change("glActiveTexture(GL_TEXTURE1)", kInvalidEnum, "one texture unit"),
        {"get GL_ACTIVE_TEXTURE after glActiveTexture(GL_TEXTURE1): 0x84C1",
         "get GL_ACTIVE_TEXTURE after glActiveTexture(GL_TEXTURE1): 0x84C0", "unit 0 stays active"}},
       {}});
}

// The last glClearColor of the errors program, after the calls that must change no state.
TEST(Gles1Conformance, Errors) {
  check_program({"errors", {0.6, 0.5, 0.1, 1.0}, Kind::kErrors});
}

}  // namespace
