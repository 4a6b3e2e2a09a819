// What `twin --version` and `--help` tell a user who has only the binary: the twin's version with
// the engine it was built on (summaries record the same engine string), and the exit codes.
#include <gtest/gtest.h>

#include <string>

#include "tests/app/twin_cli_fixture.h"

using namespace twin_cli_test;

TEST(TwinCommandLine, VersionNamesTheTwinAndItsEngine) {
  std::string out;
  ASSERT_EQ(runTwin("--version", &out), 0) << out;
  EXPECT_EQ(out.rfind("twin 0.", 0), 0u) << out;
  EXPECT_NE(out.find("(Bullet 3.24-float64)"), std::string::npos) << out;  // the build this project pins
}

TEST(TwinCommandLine, HelpOfEveryCommandListsTheExitCodes) {
  for (const char* command : {"", "run ", "bench ", "catalog "}) {
    std::string out;
    ASSERT_EQ(runTwin(std::string(command) + "--help", &out), 0) << out;
    for (const char* code : {"\n  0 ", "\n  2 ", "\n  3 ", "\n  4 ", "\n  130 "})
      EXPECT_NE(out.find(code), std::string::npos) << "'" << command << "--help' lacks exit code" << code << ":\n" << out;
  }
}

// A mistyped command is named back with the commands there are (CLI11 alone said only that a
// subcommand is required), exit 2 as for any bad input.
TEST(TwinCommandLine, AnUnknownCommandIsNamedWithTheCommandsThereAre) {
  std::string out;
  EXPECT_EQ(runTwin("rn assets/scenarios/default_grasp.yaml", &out), 2) << out;
  EXPECT_NE(out.find("unknown command 'rn'; expected one of run, bench, catalog"), std::string::npos) << out;
  EXPECT_EQ(runTwin("", &out), 2) << out;
  EXPECT_NE(out.find("A subcommand is required"), std::string::npos) << out;
}
