#pragma once
// One writer per output folder. Two `twin run`s into the same --out (or --dump) wrote one
// trace.csv.tmp between them: the first to finish renamed a trace holding rows of both trials into
// place beside its own summary and reported success. A writer now holds an advisory lock
// (flock(2)) on the folder itself for as long as it writes there; a second writer is refused
// before it writes anything. The lock goes with the process, so a crash or a kill leaves none behind.
#include <string>

namespace twin {

class FolderLock {
 public:
  /// Locks the existing folder `path`. Throws InputError naming `path` and `option` (e.g. "--out")
  /// when another process holds it, or when it cannot be opened.
  FolderLock(const std::string& path, const std::string& option);
  FolderLock(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  FolderLock& operator=(FolderLock&&) = delete;
  ~FolderLock();

 private:
  int fd_ = -1;
};

}  // namespace twin
