// The folders `twin run` writes into (apps/run_folders.h): which of them a run makes and may take
// away again, and where a path with ".." or a symbolic link really leads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apps/run_folders.h"
#include "core/error.h"

using namespace twin;
namespace fs = std::filesystem;

namespace {
fs::path freshDir(const char* name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return fs::canonical(d);
}
}  // namespace

// "L/../x" is the x beside L's target, as the system resolves it, not the x beside L: written as
// text it was (a run wrote another folder's summary.json). Without "..", a path stays as written.
TEST(RunFolders, DotDotAfterASymbolicLinkLeadsWhereTheSystemGoes) {
  const fs::path d = freshDir("twin_run_folders_link");
  fs::create_directories(d / "deep" / "a" / "b");
  fs::create_directory_symlink(d / "deep" / "a" / "b", d / "L");
  EXPECT_EQ(folderAsPath((d / "L" / ".." / "x").string()), (d / "deep" / "a" / "x").string());
  EXPECT_EQ(folderAsPath((d / "o" / "y" / ".." / "z").string()), (d / "o" / "z").string());
  EXPECT_EQ(folderAsPath("out/./default"), "out/default");
  fs::remove_all(d);
}

TEST(RunFolders, ALinkToNothingIsAnErrorNamingTheOption) {
  const fs::path d = freshDir("twin_run_folders_dangling");
  fs::create_directory_symlink(d / "gone", d / "L");
  try {
    checkNotDangling((d / "L").string() + "/", "--dump");
    ADD_FAILURE() << "a dangling link was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("command line: field '--dump': "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("which does not exist"), std::string::npos) << e.what();
  }
  try {
    checkNotDangling((d / "L" / "x" / "y").string(), "--out");  // a link to nothing on the way
    ADD_FAILURE() << "a dangling link on the way was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(on the way to '" + (d / "L" / "x" / "y").string() + "')"), std::string::npos)
        << e.what();
  }
  fs::create_directories(d / "gone");
  EXPECT_NO_THROW(checkNotDangling((d / "L").string(), "--dump"));
  EXPECT_NO_THROW(checkNotDangling((d / "L" / "x" / "y").string(), "--out"));
  EXPECT_NO_THROW(checkNotDangling((d / "new").string(), "--out"));
  fs::remove_all(d);
}

// A run takes away only what it made and left empty, from the folder up to the first parent that
// was there; a folder that existed before (even empty) is never its to remove.
TEST(RunFolders, ARunRemovesOnlyTheEmptyFoldersItMade) {
  const fs::path d = freshDir("twin_run_folders_made");
  const FolderToMake made = folderToMake((d / "a" / "b" / "c").string());
  EXPECT_EQ(made.leaf, d / "a" / "b" / "c");
  EXPECT_EQ(made.top, d / "a");
  fs::create_directories(d / "a" / "b" / "c");
  std::ofstream(d / "a" / "b" / "keep.txt") << "written meanwhile";
  removeIfLeftEmpty(made);
  EXPECT_FALSE(fs::exists(d / "a" / "b" / "c"));
  EXPECT_TRUE(fs::exists(d / "a" / "b" / "keep.txt")) << "not empty: kept, and its parents with it";
  fs::create_directories(d / "empty");
  EXPECT_TRUE(folderToMake((d / "empty").string()).empty()) << "there before the run";
  EXPECT_TRUE(folderToMake((d / "empty").string() + "/").empty());
  fs::remove_all(d);
}
