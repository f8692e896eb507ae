#include "gazelight/platform/file_output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "gazelight/platform/file_input.hpp"

namespace gazelight::platform {
namespace {

std::string system_reason(int error) {
  if (error == ELOOP) return "a symbolic link loop (too many levels of symbolic links)";
  return std::strerror(error);
}

/// Writes all of `bytes` to `fd`; false with errno set on failure.
bool write_all(int fd, std::span<const uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

/// Opens an existing character device, FIFO or linked file for writing, without creating it (a
/// linked regular file is truncated; a device or FIFO is not affected by O_TRUNC).
Result<int> open_stream(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY | O_TRUNC);
  if (fd < 0) return Error{path + ": cannot open for writing: " + system_reason(errno)};
  return fd;
}

}  // namespace

Result<OutputTarget> check_output_path(const std::string& path) {
  if (path.empty()) return Error{"the output path is empty"};
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) return Error{path + ": cannot write: " + system_reason(errno)};
    struct stat link {};
    if (::lstat(path.c_str(), &link) == 0) {
      return Error{path + ": cannot write: a symbolic link to a missing file"};
    }
    return OutputTarget::kAbsent;
  }
  if (S_ISDIR(st.st_mode)) return Error{path + " is a directory; give a file name"};
  if (S_ISREG(st.st_mode)) {
    if (const std::string role = input_file_role(path); !role.empty()) {
      return Error{path + " is the " + role + " being read"};
    }
    // A symbolic link (/dev/stdout redirected to a file, a link the user made) is written through:
    // renaming over it would replace the link, and for /dev/stdout lose the output.
    struct stat link {};
    if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) return OutputTarget::kStream;
    return OutputTarget::kRegular;
  }
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return OutputTarget::kStream;
  return Error{path + " is " + (S_ISSOCK(st.st_mode) ? "a socket" : "a block device") +
               "; give a file, a FIFO or a character device such as /dev/stdout"};
}

Status write_output_file(const std::string& path, std::span<const uint8_t> contents) {
  Result<OutputTarget> target = check_output_path(path);
  if (!target) return target.error();
  if (*target == OutputTarget::kStream) {
    Result<int> fd = open_stream(path);
    if (!fd) return fd.error();
    const bool written = write_all(*fd, contents);
    const std::string reason = written ? std::string() : std::strerror(errno);
    const bool closed = ::close(*fd) == 0;
    if (!written || !closed)
      return Error{path + ": cannot write: " + (written ? std::strerror(errno) : reason)};
    return {};
  }
  // Same directory as the target so that rename() is atomic (one file system).
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd < 0) return Error{path + ": cannot create file: " + system_reason(errno)};
  const bool written = write_all(fd, contents);
  std::string reason = written ? std::string() : std::strerror(errno);
  if (::close(fd) != 0 && written) reason = std::strerror(errno);
  if (!reason.empty()) {
    ::unlink(temporary.c_str());
    return Error{path + ": cannot write file: " + reason};
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    reason = std::strerror(errno);
    ::unlink(temporary.c_str());
    return Error{path + ": cannot rename temporary file into place: " + reason};
  }
  return {};
}

Status write_output_text(const std::string& path, std::string_view text) {
  return write_output_file(path, {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

OutputFile::OutputFile(std::FILE* file, std::string path, std::string written_path, bool stream,
                       bool keep_partial)
    : file_(file),
      path_(std::move(path)),
      written_path_(std::move(written_path)),
      stream_(stream),
      keep_partial_(keep_partial) {}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)),
      path_(std::move(other.path_)),
      written_path_(std::move(other.written_path_)),
      stream_(other.stream_),
      keep_partial_(other.keep_partial_) {}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    drop();
    file_ = std::exchange(other.file_, nullptr);
    path_ = std::move(other.path_);
    written_path_ = std::move(other.written_path_);
    stream_ = other.stream_;
    keep_partial_ = other.keep_partial_;
  }
  return *this;
}

OutputFile::~OutputFile() {
  drop();
}

void OutputFile::drop() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  file_ = nullptr;
  if (!stream_ && !keep_partial_) ::unlink(written_path_.c_str());
}

Result<OutputFile> OutputFile::open(const std::string& path, bool keep_partial) {
  Result<OutputTarget> target = check_output_path(path);
  if (!target) return target.error();
  if (*target == OutputTarget::kStream) {
    Result<int> fd = open_stream(path);
    if (!fd) return fd.error();
    std::FILE* file = ::fdopen(*fd, "wb");
    if (file == nullptr) {
      const std::string reason = std::strerror(errno);
      ::close(*fd);
      return Error{path + ": cannot open for writing: " + reason};
    }
    return OutputFile(file, path, path, /*stream=*/true, keep_partial);
  }
  const std::string partial = path + ".partial";
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd < 0) return Error{partial + ": cannot create file: " + system_reason(errno)};
  std::FILE* file = ::fdopen(fd, "wb");
  if (file == nullptr) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    ::unlink(partial.c_str());
    return Error{partial + ": cannot create file: " + reason};
  }
  return OutputFile(file, path, partial, /*stream=*/false, keep_partial);
}

Status OutputFile::write(std::span<const uint8_t> bytes) {
  if (file_ == nullptr) return Error{path_ + ": the output is closed"};
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    return Error{written_path_ + ": write failed: " + std::strerror(errno)};
  }
  return {};
}

Status OutputFile::commit() {
  if (file_ == nullptr) return Error{path_ + ": the output is closed"};
  const bool flushed = std::fflush(file_) == 0;
  const std::string reason = flushed ? std::string() : std::strerror(errno);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    if (!stream_ && !keep_partial_) ::unlink(written_path_.c_str());
    return Error{written_path_ + ": write failed: " + (flushed ? std::strerror(errno) : reason)};
  }
  if (stream_) return {};
  // The target may have become an input or a directory meanwhile; check again before replacing.
  if (Result<OutputTarget> target = check_output_path(path_); !target) {
    if (!keep_partial_) ::unlink(written_path_.c_str());
    return target.error();
  }
  if (::rename(written_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    if (!keep_partial_) ::unlink(written_path_.c_str());
    return Error{path_ + ": cannot move " + written_path_ + " into place: " + why};
  }
  return {};
}

Result<OutputDirectory> OutputDirectory::create(const std::filesystem::path& dir) {
  OutputDirectory result;
  if (dir.empty()) return result;
  // The outermost missing directory: everything create_directories() makes is inside it.
  std::filesystem::path outermost;
  std::error_code ec;
  for (std::filesystem::path p = dir.lexically_normal(); !p.empty(); p = p.parent_path()) {
    const std::filesystem::file_status status = std::filesystem::status(p, ec);
    if (std::filesystem::exists(status)) {
      if (!std::filesystem::is_directory(status)) {
        return Error{p.string() + " exists and is not a directory"};
      }
      break;
    }
    outermost = p;
    if (p == p.parent_path() || !p.has_relative_path()) break;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create directory: " + ec.message()};
  result.created_ = outermost;
  return result;
}

OutputDirectory::OutputDirectory(OutputDirectory&& other) noexcept
    : created_(std::exchange(other.created_, {})) {}

OutputDirectory& OutputDirectory::operator=(OutputDirectory&& other) noexcept {
  if (this != &other) {
    std::filesystem::path old = std::exchange(created_, std::exchange(other.created_, {}));
    if (!old.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(old, ec);
    }
  }
  return *this;
}

OutputDirectory::~OutputDirectory() {
  if (!created_.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(created_, ec);
  }
}

Result<OutputDirectory> create_parent_directories(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return OutputDirectory{};
  return OutputDirectory::create(parent);
}

}  // namespace gazelight::platform
