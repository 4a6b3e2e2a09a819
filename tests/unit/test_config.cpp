#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config.h"
#include "core/error.h"

using twin::ConfigNode;
using twin::InputError;

TEST(Config, ReadsTypedValuesWithDefaults) {
  auto c = ConfigNode::loadString("a: 2.5\nb: true\nname: foam\nv: [1, 2, 3]\n", "mem.yaml");
  EXPECT_DOUBLE_EQ(c.number("a"), 2.5);
  EXPECT_DOUBLE_EQ(c.number("missing", 7.0), 7.0);
  EXPECT_TRUE(c.boolean("b", false));
  EXPECT_EQ(c.text("name"), "foam");
  EXPECT_EQ(c.vector("v", 3)[2], 3.0);
}

TEST(Config, UnknownKeyNamesFileFieldLineAndAllowedKeys) {
  auto c = ConfigNode::loadString("object:\n  radius: 0.03\n  colour: red\n", "scn.yaml");
  auto o = c.map("object");
  try {
    o.allowOnly({"radius", "material"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scn.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("object.colour"), std::string::npos) << m;
    EXPECT_NE(m.find("line 3"), std::string::npos) << m;
    EXPECT_NE(m.find("radius, material"), std::string::npos) << m;
  }
}

TEST(Config, OutOfRangeAndWrongTypeSayWhatWasExpected) {
  auto c = ConfigNode::loadString("E: -5\nnu: abc\n", "m.yaml");
  EXPECT_THROW(c.numberIn("E", 1.0, 1e9), InputError);
  try {
    c.number("nu");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a finite number, found 'abc'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(c.number("absent"), InputError);
  // A list of the wrong length says how long it was.
  auto v = ConfigNode::loadString("xy: [1, 2, 3]\n", "m.yaml");
  try {
    v.vector("xy", 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a list of 2 numbers, found a list of 3"), std::string::npos) << e.what();
  }
}

// A quoted value is text in YAML: a number, whole number, flag or list entry written in quotes is
// an error that says so, not silently converted.
TEST(Config, QuotedNumbersAndFlagsAreTextNotValues) {
  auto c = ConfigNode::loadString("age: \"3\"\nn: '4'\non: \"true\"\nxy: [1, \"2\"]\nok: 3\n", "q.yaml");
  const auto message = [&](auto read) -> std::string {
    try {
      read();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message([&] { c.number("age"); }).find("found the quoted text '3'"), std::string::npos);
  EXPECT_NE(message([&] { c.integer("n", 0, 0, 10); }).find("q.yaml: field 'n'"), std::string::npos);
  EXPECT_NE(message([&] { c.boolean("on", false); }).find("found the quoted text 'true'"), std::string::npos);
  EXPECT_NE(message([&] { c.vector("xy", 2); }).find("q.yaml: field 'xy'"), std::string::npos);
  EXPECT_DOUBLE_EQ(c.number("ok"), 3.0);
}

// Flags are YAML 1.2's true and false: yaml-cpp's YAML 1.1 spellings (yes, on, y, off) are errors,
// as the messages say. A whole number may be written as any number that is one (1e5, 66000.0).
TEST(Config, FlagsAreTrueOrFalseAndWholeNumbersMayBeWrittenAsNumbers) {
  auto c = ConfigNode::loadString("a: yes\nb: on\nc: y\nd: True\ne: FALSE\nf: 1\n"
                                  "p: 1e5\nq: 66000.0\nr: 1.5\ns: 1e300\nt: -4.0\nu: 1.0000000000000001\n"
                                  "v: 9.007199254740993e15\nw: 4503599627370496.5\n",
                                  "f.yaml");
  for (const char* key : {"a", "b", "c", "f"}) {
    try {
      c.boolean(key, false);
      ADD_FAILURE() << key << " was taken as a flag";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("f.yaml: field '" + std::string(key) + "': expected true or false"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(c.boolean("d", false));
  EXPECT_FALSE(c.boolean("e", true));
  EXPECT_EQ(c.integer("p", 0, 0, 1'000'000), 100'000);
  EXPECT_EQ(c.integer("q", 0, 0, 1'000'000), 66'000);
  EXPECT_EQ(c.integer("t", 0, -10, 10), -4);
  // Not whole as written, though some are as doubles (u is 1.0, w is 2^52, v rounds to 2^53).
  for (const char* key : {"r", "s", "u", "v", "w"}) EXPECT_THROW(c.integer(key, 0, -1, 1LL << 62), InputError) << key;
  try {
    c.integer("p", 0, 0, 10);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected an integer in [0, 10], found 100000"), std::string::npos) << e.what();
  }
}

TEST(Config, MissingFileAndSyntaxErrorNameTheFile) {
  EXPECT_THROW(ConfigNode::loadFile("/nonexistent/x.yaml"), InputError);
  try {
    ConfigNode::loadString("a: [1, 2\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
  }
}

namespace {
std::string loadFileError(const std::string& path) {
  try {
    ConfigNode::loadFile(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// A folder, an empty file and a file of comments only are refused by name, not run on defaults.
TEST(Config, FolderAndEmptyFileAreRefusedWithTheirName) {
  const std::string dir = ::testing::TempDir() + "twin_config_test";
  std::filesystem::create_directories(dir);
  std::string m = loadFileError(dir);
  EXPECT_NE(m.find(dir), std::string::npos) << m;
  EXPECT_NE(m.find("is a folder"), std::string::npos) << m;
  for (const char* text : {"", "# only a comment\n"}) {
    const std::string path = dir + "/empty.yaml";
    std::ofstream(path) << text;
    m = loadFileError(path);
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("holds no settings"), std::string::npos) << m;
  }
  std::ofstream(dir + "/ok.yaml") << "a: 1\n";
  EXPECT_EQ(loadFileError(dir + "/ok.yaml"), "");
}

// A CSV passed where a YAML file belongs parses as one scalar of the whole file: the error quotes
// its start, not every row.
TEST(Config, AFileThatIsNotSettingsIsQuotedByItsStartOnly) {
  const std::string dir = ::testing::TempDir() + "twin_config_test";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/trial.csv";
  {
    std::ofstream out(path);
    out << "t_s,force_N,position_mm\n";
    for (int i = 0; i < 500; ++i) out << i * 0.01 << ",1.5,42.7\n";
  }
  const std::string m = loadFileError(path);
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("expected a map of settings, found 't_s,force_N,position_mm"), std::string::npos) << m;
  EXPECT_NE(m.find("...' ("), std::string::npos) << m;
  EXPECT_LT(m.size(), 300u) << m;
}

TEST(Config, TextForMessageQuotesShortTextWholeAndCutsLongTextAtACharacter) {
  EXPECT_EQ(twin::textForMessage("sphere"), "'sphere'");
  EXPECT_EQ(twin::textForMessage(std::string(60, 'x')), "'" + std::string(60, 'x') + "'");
  EXPECT_EQ(twin::textForMessage(std::string(61, 'x')), "'" + std::string(60, 'x') + "...' (61 characters)");
  // 59 ASCII bytes then a two-byte character across the cut at 60: it is left out whole.
  const std::string mixed = std::string(59, 'a') + "\xc3\xa9" + std::string(10, 'b');
  EXPECT_EQ(twin::textForMessage(mixed), "'" + std::string(59, 'a') + "...' (71 characters)");
}

// YAML forbids a key twice in one map; yaml-cpp would keep both and read the first.
TEST(Config, KeyGivenTwiceIsAnError) {
  auto c = ConfigNode::loadString("grasp:\n  hold_s: 2.0\n  lift_s: 1\n  hold_s: 3.0\n", "scn.yaml");
  try {
    c.map("grasp").allowOnly({"hold_s", "lift_s"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scn.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("grasp.hold_s"), std::string::npos) << m;
    EXPECT_NE(m.find("given twice"), std::string::npos) << m;
    EXPECT_NE(m.find("line 4"), std::string::npos) << m;
  }
}

// `key:` with no value is YAML null: an error, not the default; a missing required key says where
// its map is; a value out of range is quoted as written (2.0000001, not a rounded 2).
TEST(Config, EmptyValueMissingKeyAndRangeMessagesPointAtTheFile) {
  auto c = ConfigNode::loadString("gel:\n  blur_sigma_px:\n  age: 2.0000001\nintrinsics:\n  fx: 600\n", "pad.yaml");
  const ConfigNode gel = c.map("gel");
  try {
    gel.number("blur_sigma_px", 0.0);
    FAIL() << "an empty value took the default";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gel.blur_sigma_px': has no value"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  try {
    gel.numberIn("age", 0.0, 2.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("found 2.0000001"), std::string::npos) << e.what();
  }
  try {
    c.map("intrinsics").number("fy");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("intrinsics.fy': is required but missing (in 'intrinsics' at line 5)"),
              std::string::npos)
        << e.what();
  }
}
