#pragma once
// Output files that appear whole or not at all. The bytes go to a temporary file in the target's
// folder (same file system, so the final rename is atomic) and are renamed over the target only
// when everything was written: a run stopped halfway, a full disk or a crash never leaves a
// truncated atlas, report or PLY where a user or a pipeline would take it for a result.

#include <cstdio>
#include <string>
#include <string_view>

namespace fa {

class AtomicOutputFile {
 public:
  //! Opens a fresh temporary file beside `path` (whose folder must exist).
  //! \throw InputError naming `path` when the file cannot be made.
  explicit AtomicOutputFile(std::string path, bool binary = false);
  //! Removes the temporary file unless commit() renamed it.
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::FILE* file() { return file_; }
  //! Flushes, closes and renames the temporary file to the target.
  //! \throw InputError naming the target on any write, close or rename error.
  void commit();

 private:
  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
};

//! AtomicOutputFile with `contents` as the whole file.
void write_file_atomically(const std::string& path, std::string_view contents);

//! For a process about to end at once (a stopping signal): removes every temporary file not yet
//! committed, and holds the lock that commit() takes, so that no output appears after it.
//! Meant to be followed by _exit(); never returns the lock.
void remove_pending_outputs_for_exit();

}  // namespace fa
