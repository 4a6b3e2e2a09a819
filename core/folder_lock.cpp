#include "core/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.h"

namespace twin {

FolderLock::FolderLock(const std::string& path, const std::string& option) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) {
    why_unlocked_ = path + ": cannot open the " + option + " folder to lock it (" + std::strerror(errno) + ")";
    return;
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int err = errno;
  ::close(fd_);
  fd_ = -1;
  if (err == EWOULDBLOCK)
    throw InputError(path, "",
                     "another twin run is writing to this folder; wait for it to end or choose another " + option +
                         " (nothing was written)");
  why_unlocked_ = path + ": cannot lock the " + option + " folder (" + std::strerror(err) + ")";
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(other.fd_), why_unlocked_(std::move(other.why_unlocked_)) {
  other.fd_ = -1;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the lock
}

}  // namespace twin
