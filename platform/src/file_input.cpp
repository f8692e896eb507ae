#include "gazelight/platform/file_input.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <vector>

namespace gazelight::platform {
namespace {

struct InputRecord {
  dev_t device = 0;
  ino_t inode = 0;
  std::string what;
};

std::mutex& inputs_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<InputRecord>& inputs() {
  static std::vector<InputRecord> records;
  return records;
}

void remember(const struct stat& st, std::string_view what) {
  const std::lock_guard<std::mutex> lock(inputs_mutex());
  for (const InputRecord& record : inputs()) {
    if (record.device == st.st_dev && record.inode == st.st_ino) return;
  }
  inputs().push_back({st.st_dev, st.st_ino, std::string(what)});
}

std::string open_reason(int error) {
  if (error == ELOOP) return "a symbolic link loop (too many levels of symbolic links)";
  return std::strerror(error);
}

/// "a directory", "a character device", ... for a file that is not a regular one.
std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

std::string too_large(const std::string& name, std::string_view what, std::uintmax_t size,
                      std::size_t max_bytes) {
  return name + ": the " + std::string(what) + " is " + format_bytes(size) + "; the largest accepted is " +
         format_bytes(max_bytes);
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

/// Opens and checks `path`; the descriptor is blocking again on success.
Result<int> open_checked(const std::string& path, std::string_view what, std::size_t max_bytes,
                         struct stat& st) {
  // O_NONBLOCK: opening a FIFO without a writer must not hang; it is refused below anyway.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    return Error{path + ": cannot open " + std::string(what) + ": " + open_reason(errno)};
  }
  if (::fstat(fd, &st) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    return Error{path + ": cannot open " + std::string(what) + ": " + reason};
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return Error{path + ": cannot open " + std::string(what) + ": it is " + kind_of(st.st_mode) +
                 ", not a regular file"};
  }
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    ::close(fd);
    return Error{too_large(path, what, static_cast<std::uintmax_t>(st.st_size), max_bytes)};
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  remember(st, what);
  return fd;
}

/// Room for `bytes` in `text`, before anything is written to it. A large buffer is backed by huge
/// pages where the kernel offers them (transparent huge pages on request): writing 128 MB into fresh
/// 4 KB pages took 0.6 s on this machine, into 2 MB pages 0.05 s.
void reserve_text(std::string& text, std::size_t bytes) {
  text.reserve(bytes);
#ifdef MADV_HUGEPAGE
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  if (bytes < 4 * kHugePage) return;
  // The whole huge pages inside the buffer.
  char* data = text.data();
  const std::size_t head = (kHugePage - reinterpret_cast<std::uintptr_t>(data) % kHugePage) % kHugePage;
  if (text.capacity() <= head) return;
  const std::size_t length = (text.capacity() - head) / kHugePage * kHugePage;
  // Only advice: without huge pages the text is read all the same.
  if (length > 0) (void)::madvise(data + head, length, MADV_HUGEPAGE);
#endif
}

}  // namespace

std::string format_bytes(std::uintmax_t bytes) {
  constexpr std::uintmax_t kKiB = 1024;
  auto scaled = [](std::uintmax_t value, std::uintmax_t unit, const char* name) {
    char text[48];
    if (value % unit == 0) {
      std::snprintf(text, sizeof text, "%ju %s", value / unit, name);
    } else {
      std::snprintf(text, sizeof text, "%.1f %s", static_cast<double>(value) / static_cast<double>(unit),
                    name);
    }
    return std::string(text);
  };
  if (bytes >= kKiB * kKiB * kKiB) return scaled(bytes, kKiB * kKiB * kKiB, "GB");
  if (bytes >= kKiB * kKiB) return scaled(bytes, kKiB * kKiB, "MB");
  if (bytes >= kKiB) return scaled(bytes, kKiB, "KB");
  return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

Result<std::uintmax_t> check_input_file(const std::string& path, std::string_view what,
                                        std::size_t max_bytes) {
  struct stat st {};
  Result<int> fd = open_checked(path, what, max_bytes, st);
  if (!fd) return fd.error();
  ::close(*fd);
  return static_cast<std::uintmax_t>(st.st_size);
}

Result<std::string> read_file(const std::string& path, std::string_view what, std::size_t max_bytes) {
  struct stat st {};
  Result<int> opened = open_checked(path, what, max_bytes, st);
  if (!opened) return opened.error();
  const Descriptor fd(*opened);
  std::string contents;
  // One byte more than the size, so that the end of the file is seen without growing the buffer
  // (a copy of the whole text: a 128 MB request would take 256 MB for a moment).
  reserve_text(contents, static_cast<std::size_t>(st.st_size) + 1);
  contents.resize(static_cast<std::size_t>(st.st_size) + 1);
  std::size_t size = 0;
  for (;;) {
    if (size == contents.size()) {
      // The file may have grown since fstat(): read on, in steps, up to one byte past the limit.
      if (size > max_bytes) {
        return Error{too_large(path, what, size, max_bytes)};
      }
      contents.resize(std::min<std::size_t>(max_bytes + 1, size + 65536));
    }
    const ssize_t got = ::read(fd.get(), contents.data() + size, contents.size() - size);
    if (got < 0) {
      if (errno == EINTR) continue;
      return Error{path + ": cannot read " + std::string(what) + ": " + std::strerror(errno)};
    }
    if (got == 0) break;
    size += static_cast<std::size_t>(got);
  }
  if (size > max_bytes) return Error{too_large(path, what, size, max_bytes)};
  contents.resize(size);
  return contents;
}

Result<std::string> read_stream(std::FILE* stream, const std::string& name, std::string_view what,
                                std::size_t max_bytes) {
  std::string contents;
  // Redirected from a file: its size is known, and the text is read without growing the buffer
  // step by step (each step a copy of all read so far).
  struct stat st {};
  if (::fstat(::fileno(stream), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    reserve_text(contents, std::min<std::size_t>(static_cast<std::size_t>(st.st_size), max_bytes) + 1);
  }
  char buffer[65536];
  for (;;) {
    const std::size_t got = std::fread(buffer, 1, sizeof buffer, stream);
    if (got > 0) {
      if (contents.size() + got > max_bytes) {
        return Error{name + ": the " + std::string(what) + " is larger than " + format_bytes(max_bytes) +
                     ", the largest accepted"};
      }
      if (contents.size() + got > contents.capacity()) reserve_text(contents, 2 * (contents.size() + got));
      contents.append(buffer, got);
    }
    if (got < sizeof buffer) {
      if (std::ferror(stream) != 0) {
        return Error{name + ": cannot read " + std::string(what) + ": " + std::strerror(errno)};
      }
      if (std::feof(stream) != 0) break;
    }
  }
  return contents;
}

void note_input_file(const std::string& path, std::string_view what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) remember(st, what);
}

std::string input_file_role(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  const std::lock_guard<std::mutex> lock(inputs_mutex());
  for (const InputRecord& record : inputs()) {
    if (record.device == st.st_dev && record.inode == st.st_ino) return record.what;
  }
  return {};
}

}  // namespace gazelight::platform
