// FolderLock (core/folder_lock.h): a second writer of a folder is refused while the first holds it,
// the lock goes with its holder (moved or destroyed), and a folder that cannot be locked at all is
// a warning for the caller, not an error.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/folder_lock.h"

namespace fs = std::filesystem;

namespace {
fs::path freshFolder() {
  const fs::path dir = fs::temp_directory_path() / ("twin_folder_lock_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
}  // namespace

TEST(FolderLock, ASecondWriterIsRefusedUntilTheFirstLetsGo) {
  const fs::path dir = freshFolder();
  {
    const twin::FolderLock first(dir.string(), "--out");
    EXPECT_EQ(first.whyUnlocked(), "");
    try {
      const twin::FolderLock second(dir.string(), "--out");
      ADD_FAILURE() << "a second lock of a held folder was granted";
    } catch (const twin::InputError& e) {
      EXPECT_EQ(e.file(), dir.string());
      EXPECT_NE(std::string(e.what()).find("another twin run is writing to this folder"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("choose another --out"), std::string::npos) << e.what();
    }
  }
  // Released with its holder, and held by whoever it is moved to.
  twin::FolderLock again(dir.string(), "--dump");
  EXPECT_EQ(again.whyUnlocked(), "");
  const twin::FolderLock moved(std::move(again));
  EXPECT_THROW(twin::FolderLock(dir.string(), "--dump"), twin::InputError);
  fs::remove_all(dir);
}

TEST(FolderLock, AFolderThatCannotBeLockedIsAWarningNotAnError) {
  const fs::path missing = freshFolder() / "not_there";
  const twin::FolderLock lock(missing.string(), "--out");
  EXPECT_NE(lock.whyUnlocked().find(missing.string() + ": cannot open the --out folder to lock it"), std::string::npos)
      << lock.whyUnlocked();
  fs::remove_all(missing.parent_path());
}
