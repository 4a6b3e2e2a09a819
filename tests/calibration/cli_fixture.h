#pragma once
// Shared by the command-line tests: runs the `twin` executable as a user would, and a fixture that
// skips (saying where it looked) when the real shared data is absent.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "calibration/data_location.h"

namespace cli_fixture {

namespace cal = twin::calibration;
namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  std::string out;
};

/// Runs `twin ARGS`, stdout and stderr together. With timeout_s > 0 it is stopped after that many
/// seconds (exit code 124 then): a check that should fail at once must not run minutes.
inline RunResult run(const std::string& args, int timeout_s = 0) {
  const std::string prefix = timeout_s > 0 ? "timeout " + std::to_string(timeout_s) + " " : "";
  const std::string cmd = prefix + std::string(TWIN_TWIN_EXE) + " " + args + " 2>&1";
  RunResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class RealData : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto dir = cal::findFruitSqueezeDir();
    if (!dir) {
      GTEST_SKIP() << "real fruit-squeeze data not found under " << cal::resolveDataDir()
                   << " (set TWIN_DATA_DIR or place the data at ../shared/data)";
    }
    fruit_dir_ = *dir;
    tmp_ = fs::temp_directory_path() / ("twin_cal_cli_" + std::to_string(::getpid()));
    fs::create_directories(tmp_);
  }
  void TearDown() override {
    if (!tmp_.empty()) fs::remove_all(tmp_);
  }
  std::string data_root() const { return fs::path(fruit_dir_).parent_path().string(); }
  std::string fruit_dir_;
  fs::path tmp_;
};

}  // namespace cli_fixture
