#include "hooke/output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace hooke::output {
namespace {

// A stream can fail without a system call failing (the writer may set failbit itself), and
// strerror(0) would then tell the user "Success".
std::string reason(int error) {
  return error != 0 ? std::strerror(error) : std::string("the output stream reported an error");
}

// Callers copy errno before building `step`, whose allocations may change it.
[[noreturn]] void failWriting(const std::string& path, const std::string& step, int error) {
  throw std::runtime_error("cannot write '" + path + "': " + step + ": " + reason(error));
}

// Owns the temporary until it has been renamed into place, so that every early exit, including
// an exception from the caller's writer, removes it.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::string path) : path_(std::move(path)) {}
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (!path_.empty()) {
      ::unlink(path_.c_str());
    }
  }

  const std::string& path() const { return path_; }
  void release() { path_.clear(); }

 private:
  std::string path_;
};

// std::ofstream gives no access to its descriptor, so the closed temporary is reopened just to
// fsync it; without this a crash shortly after the rename can leave an empty file behind.
void syncToDisk(const std::string& tempPath, const std::string& path) {
  const int fd = ::open(tempPath.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    failWriting(path, "reopening temporary file '" + tempPath + "' to sync it", error);
  }
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    failWriting(path, "syncing to disk", error);
  }
  if (::close(fd) != 0) {
    failWriting(path, "syncing to disk", errno);
  }
}

}  // namespace

void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& writer) {
  // The same folder keeps the rename on one file system, where it is atomic; the pid keeps
  // concurrent runs writing to the same place from sharing a temporary.
  TemporaryFile temp(path + ".tmp." + std::to_string(::getpid()));
  {
    errno = 0;
    std::ofstream out(temp.path(), std::ios::binary | std::ios::trunc);
    if (!out) {
      const int error = errno;
      failWriting(path, "creating temporary file '" + temp.path() + "'", error);
    }
    // Cleared before the writer, not before the flush, so that a write() that failed inside the
    // writer still explains the failure.
    errno = 0;
    writer(out);
    out.flush();
    if (!out) {
      failWriting(path, "writing", errno);
    }
    out.close();
    if (out.fail()) {
      failWriting(path, "closing", errno);
    }
  }
  syncToDisk(temp.path(), path);
  if (std::rename(temp.path().c_str(), path.c_str()) != 0) {
    const int error = errno;
    failWriting(path, "renaming '" + temp.path() + "' into place", error);
  }
  temp.release();
}

void ensureDirectory(const std::string& dir) {
  const std::filesystem::path folder = dir.empty() ? std::string(".") : dir;
  const std::string name = "'" + folder.string() + "'";

  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    throw std::runtime_error("cannot create output folder " + name + ": " + ec.message());
  }
  if (!std::filesystem::is_directory(folder, ec)) {
    throw std::runtime_error("output folder " + name + " exists but is not a folder");
  }

  // Permission bits, read-only mounts, ACLs and quotas all decide writability; only creating a
  // file answers for all of them.
  const std::string probe = (folder / (".hooke-probe." + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) {
    const int error = errno;
    throw std::runtime_error("output folder " + name + " is not writable: " + std::strerror(error));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace hooke::output
