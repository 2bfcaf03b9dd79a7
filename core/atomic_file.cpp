#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/errors.hpp"

namespace trussmorph::core {

namespace {

[[noreturn]] void fail(const std::string& target, const std::string& what, int error) {
  throw OutputError("cannot write '" + target + "': " + what + ": " + std::strerror(error));
}

void writeAll(int fd, const std::string& content, const std::string& target) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) fail(target, "write failed", written < 0 ? errno : EIO);
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

// A temporary file beside the target, removed on destruction unless it was renamed into place.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& target) : target_(target) {
    static std::atomic<unsigned long> counter{0};
    path_ = target + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) fail("cannot create a temporary file beside it", errno);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(path_.c_str());
  }

  void write(const std::string& content) { writeAll(fd_, content, target_); }

  void commit() {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("write failed", errno);
    if (std::rename(path_.c_str(), target_.c_str()) != 0) fail("cannot rename the temporary file over it", errno);
    committed_ = true;
  }

 private:
  [[noreturn]] void fail(const std::string& what, int error) const { core::fail(target_, what, error); }

  std::string target_;
  std::string path_;
  int fd_ = -1;
  bool committed_ = false;
};

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
  // A symbolic link stays: its target is replaced. A device or FIFO is written through.
  std::error_code error;
  const bool link = std::filesystem::is_symlink(std::filesystem::symlink_status(path, error));
  const std::filesystem::path target = link ? std::filesystem::weakly_canonical(path, error) : std::filesystem::path(path);
  if (link && error) fail(path, "cannot resolve the symbolic link", error.value());
  struct stat status {};
  if (::stat(target.c_str(), &status) == 0 && !S_ISREG(status.st_mode)) {
    if (S_ISDIR(status.st_mode)) fail(path, "is a directory", EISDIR);
    const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) fail(path, "cannot open", errno);
    try {
      writeAll(fd, content, path);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) fail(path, "write failed", errno);
    return;
  }
  TemporaryFile file(target.string());
  file.write(content);
  file.commit();
}

}  // namespace trussmorph::core
