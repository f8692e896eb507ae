// Child processes of the HIL guest tests: a program (the real `gazelight` CLI in the initramfs)
// run in the background with its output in a log file, and reading such files back. Shared by
// every guest test binary.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace gazelight::hil {

/// `argv[0]` started with `argv` in a child process, stdout and stderr in `log_path`. The
/// destructor kills (SIGKILL) and reaps it if it is still running, so a failed assertion never
/// leaves a process behind to hold the display or the video device.
class ChildProcess {
 public:
  ChildProcess(std::vector<std::string> argv, std::string log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// False when fork() failed.
  bool started() const { return pid_ > 0; }
  /// Whether it still runs; reaps it (keeping the wait status) once it has exited.
  bool running();
  void signal(int number) const;
  /// Its output so far.
  std::string log() const;
  /// Waits for it to exit: its wait status, or −1 when it had to be killed after `limit`.
  int wait_exit(std::chrono::milliseconds limit);

 private:
  std::string log_path_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

/// The whole text of `path` ("" when it cannot be read).
std::string read_text_file(const std::string& path);

}  // namespace gazelight::hil
