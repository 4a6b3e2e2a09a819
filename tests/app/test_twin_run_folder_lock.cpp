// One `twin run` per output folder at a time (core/folder_lock.h): a run into a folder that another
// process is writing to is refused before it writes anything, for --out and --dump alike; a run
// whose --dump is its --out does not lock itself out.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/app/twin_cli_fixture.h"

using namespace twin_cli_test;

namespace {

/// Holds the lock a twin run takes on `folder`, as a second run would, for this object's lifetime.
class HeldFolder {
 public:
  explicit HeldFolder(const fs::path& folder) : fd_(::open(folder.c_str(), O_RDONLY | O_DIRECTORY)) {
    locked_ = fd_ >= 0 && ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~HeldFolder() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool locked() const { return locked_; }

 private:
  int fd_;
  bool locked_ = false;
};

std::string shortClosedLoop(const fs::path& out, const std::string& extra = "") {
  return shortClosedLoopRun(defaultScenario(), out, 0.05, extra);
}

}  // namespace

TEST(TwinRunFolderLock, AFolderAnotherRunIsWritingIsRefusedAndKeepsItsFiles) {
  const fs::path dir = freshDir("twin_run_lock");
  seedEarlierOutputs(dir / "o");
  std::string out;
  {
    const HeldFolder other(dir / "o");
    ASSERT_TRUE(other.locked());
    EXPECT_EQ(runTwin(shortClosedLoop(dir / "o"), &out), 2) << out;
    EXPECT_NE(out.find((dir / "o").string() + ": another twin run is writing to this folder"), std::string::npos) << out;
    EXPECT_NE(out.find("choose another --out"), std::string::npos) << out;
  }
  EXPECT_EQ(slurp(dir / "o" / "summary.json"), kEarlierSummary);
  EXPECT_EQ(fs::directory_iterator(dir / "o")->path().filename(), "summary.json");  // nothing else written

  fs::create_directories(dir / "d" / "camera");
  std::ofstream(dir / "d" / "camera" / "rgb_0000_t000.0330s.png") << "the other run's";
  {
    const HeldFolder other(dir / "d");
    ASSERT_TRUE(other.locked());
    EXPECT_EQ(runTwin(shortClosedLoop(dir / "o", "--dump " + (dir / "d").string()), &out), 2) << out;
    EXPECT_NE(out.find((dir / "d").string() + ": another twin run is writing to this folder"), std::string::npos) << out;
    EXPECT_NE(out.find("choose another --dump"), std::string::npos) << out;
    // The images there are the writing run's, not an earlier dump's: no warning that says they are,
    // nor that this run left data there.
    EXPECT_EQ(out.find("already holds"), std::string::npos) << out;
    EXPECT_EQ(out.find(".csv.partial"), std::string::npos) << out;
  }
  EXPECT_EQ(slurp(dir / "o" / "summary.json"), kEarlierSummary);
  EXPECT_EQ(slurp(dir / "d" / "camera" / "rgb_0000_t000.0330s.png"), "the other run's");
  fs::remove(dir / "d" / "camera" / "rgb_0000_t000.0330s.png");
  fs::remove(dir / "d" / "camera");
  EXPECT_TRUE(fs::is_empty(dir / "d"));

  // Released, the same folders are written; one folder for both is one writer.
  EXPECT_EQ(runTwin(shortClosedLoop(dir / "o", "--dump " + (dir / "o").string()), &out), 0) << out;
  EXPECT_TRUE(fs::exists(dir / "o" / "trace.csv"));
  EXPECT_TRUE(fs::exists(dir / "o" / "ft.csv"));
  fs::remove_all(dir);
}
