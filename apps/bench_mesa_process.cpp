#include "bench_mesa_process.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "gazelight/platform/companion_file.hpp"
#include "gazelight/scene/scene_loader.hpp"

extern char** environ;

namespace gazelight::apps {
namespace {

/// This process's environment without the variables the row sets, then the row's.
std::vector<std::string> row_environment(const MesaProgramRun& run) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (entry.starts_with("GALLIUM_DRIVER=") || entry.starts_with("LP_NUM_THREADS=") ||
        entry.starts_with("MALLOC_TRIM_THRESHOLD_=")) {
      continue;
    }
    env.push_back(entry);
  }
  env.push_back("GALLIUM_DRIVER=" + run.driver);
  if (run.lp_threads >= 0) env.push_back("LP_NUM_THREADS=" + std::to_string(run.lp_threads));
  // Mesa's best setting: no glibc heap trimming after each of llvmpipe's draws, which would otherwise
  // dominate its frame time (docs/performance.md, "How to measure").
  env.push_back("MALLOC_TRIM_THRESHOLD_=268435456");
  return env;
}

/// Starts `program` with its standard output on a pipe and returns everything it wrote there.
Result<std::string> run_and_read(const std::filesystem::path& program, const MesaProgramRun& run,
                                 std::vector<std::string> args, std::vector<std::string> env) {
  std::vector<char*> argv, envp;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string path = program.string();

  int fds[2];
  if (pipe(fds) != 0)
    return Error{std::string("cannot create a pipe to ") + kMesaProgramFile + ": " + std::strerror(errno)};
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return Error{"cannot start " + path + ": " + std::strerror(errno)};
  }
  if (pid == 0) {  // only async-signal-safe calls until exec
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    close(fds[1]);
    execve(path.c_str(), argv.data(), envp.data());
    _exit(127);
  }
  close(fds[1]);
  std::string output;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n > 0) {
      output.append(buffer, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return Error{
        "the Mesa child (" + run.row_name + ", " + path + ") failed" +
        (WIFEXITED(status) ? " with exit code " + std::to_string(WEXITSTATUS(status)) : " on a signal")};
  }
  return output;
}

}  // namespace

Result<std::filesystem::path> find_mesa_program() {
#if GAZELIGHT_HAS_OSMESA
  const platform::CompanionSearch search = platform::find_companion_file(kMesaProgramFile, {"."});
  if (!search.found.empty()) return search.found;
  return Error{std::string(kMesaProgramFile) + " not found (looked for " + platform::describe_tried(search) +
               "): the Mesa rows need it next to gazelight; cmake --install installs both (building it "
               "needs libosmesa6-dev, tools/install-deps.sh)"};
#else
  return Error{"built without OSMesa (tools/install-deps.sh installs libosmesa6-dev)"};
#endif
}

Result<std::vector<double>> run_mesa_program(const std::filesystem::path& program,
                                             const MesaProgramRun& run) {
  std::vector<std::string> args{kMesaProgramFile,
                                "--scene",
                                run.scene_path,
                                "--hmd",
                                run.hmd,
                                "--warmup",
                                std::to_string(run.warmup_frames),
                                "--frames",
                                std::to_string(run.frames),
                                "--first-frame",
                                std::to_string(run.first_frame),
                                "--driver",
                                run.driver,
                                "--max-scene-mb",
                                std::to_string(scene::scene_memory_limit() >> 20)};
  Result<std::string> output = run_and_read(program, run, std::move(args), row_environment(run));
  if (!output.ok()) return output.error();
  std::vector<double> times;
  const char* p = output.value().c_str();
  char* end = nullptr;
  for (double v = std::strtod(p, &end); end != p; v = std::strtod(p, &end)) {
    times.push_back(v);
    p = end;
  }
  if (times.size() != static_cast<size_t>(run.frames)) {
    return Error{"the Mesa child (" + run.row_name + ") reported " + std::to_string(times.size()) +
                 " frames, not " + std::to_string(run.frames)};
  }
  return times;
}

}  // namespace gazelight::apps
