#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>

#include "core/errors.hpp"

namespace fa {
namespace {

// The temporary files not yet committed, so that a stopping process can take them away.
struct PendingOutputs {
  std::mutex mutex;
  std::set<std::string> paths;
};

PendingOutputs& pending() {
  static PendingOutputs* outputs = new PendingOutputs;  // never destroyed: a watcher may use it at exit
  return *outputs;
}

}  // namespace

AtomicOutputFile::AtomicOutputFile(std::string path, bool binary) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  const fs::path target(path_);
  static std::atomic<unsigned> counter{0};
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // A hidden name of this process and a counter: O_EXCL makes it ours alone; 0666 lets the umask
  // give the final file the permissions any other new file would have.
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temporary_ = (folder / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                            std::to_string(counter++)))
                     .string();
    const std::lock_guard<std::mutex> lock(pending().mutex);
    fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) pending().paths.insert(temporary_);
    else if (errno != EEXIST) break;
  }
  if (fd < 0) throw InputError(path_ + ": cannot open for writing (" + std::strerror(errno) + ")");
  file_ = ::fdopen(fd, binary ? "wb" : "w");
  if (!file_) {
    ::close(fd);
    throw InputError(path_ + ": cannot open for writing");
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (file_) std::fclose(file_);
  if (temporary_.empty()) return;
  const std::lock_guard<std::mutex> lock(pending().mutex);
  if (pending().paths.erase(temporary_) > 0) ::unlink(temporary_.c_str());
}

void AtomicOutputFile::commit() {
  const bool write_failed = std::ferror(file_) != 0 || std::fflush(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (write_failed || close_failed) throw InputError(path_ + ": write error (" + std::strerror(errno) + ")");
  const std::lock_guard<std::mutex> lock(pending().mutex);
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
    throw InputError(path_ + ": cannot move the written file into place (" + std::strerror(errno) + ")");
  pending().paths.erase(temporary_);
  temporary_.clear();
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  AtomicOutputFile out(path, true);
  std::fwrite(contents.data(), 1, contents.size(), out.file());
  out.commit();
}

void remove_pending_outputs_for_exit() {
  pending().mutex.lock();  // held until the process ends
  for (const std::string& path : pending().paths) ::unlink(path.c_str());
  pending().paths.clear();
}

}  // namespace fa
