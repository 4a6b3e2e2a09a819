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
  /// Locks the folder `path`. Throws InputError naming `path` and `option` (e.g. "--out") when
  /// another process holds the lock. A folder that cannot be locked at all (one that cannot be opened
  /// for reading, a filesystem without flock) is not an error: writing there does not need the
  /// lock, so the caller goes on unlocked and whyUnlocked() says why.
  FolderLock(const std::string& path, const std::string& option);
  FolderLock(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  FolderLock& operator=(FolderLock&&) = delete;
  ~FolderLock();

  /// Empty when the lock is held; else what prevented it, for a warning.
  const std::string& whyUnlocked() const { return why_unlocked_; }

 private:
  int fd_ = -1;
  std::string why_unlocked_;
};

}  // namespace twin
