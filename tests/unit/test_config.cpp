#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "core/config.h"
#include "core/error.h"

using twin::ConfigNode;
using twin::InputError;

namespace {
// What `read` throws as an InputError, or "" when it does not.
template <class Read>
std::string message(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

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
  // Not whole as written, though some are as doubles (u is 1.0, w is 2^52 + 0.5 rounded); v is
  // whole as written, exactly, though no double holds it.
  for (const char* key : {"r", "s", "u", "w"}) EXPECT_THROW(c.integer(key, 0, -1, 1LL << 62), InputError) << key;
  EXPECT_EQ(c.integer("v", 0, 0, 1LL << 62), 9'007'199'254'740'993LL);
  try {
    c.integer("p", 0, 0, 10);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected an integer in [0, 10], found 100000"), std::string::npos) << e.what();
  }
}

// Integers are read in decimal, as YAML 1.2 reads them: a leading zero is not octal (yaml-cpp read
// 020 as 16, which then passed a range that 20 fails), and 0x or 0o forms are refused. A number
// whole as written in any form (3.2e2, 1.5e3) is that whole number.
TEST(Config, IntegersAreDecimalAndWholeNumbersMayHaveFractionDigitsTheExponentTakes) {
  auto c = ConfigNode::loadString("a: 020\nb: 01750\nc: 017\nd: 3.2e2\ne: 1.5e3\nf: 0x10\ng: 0o10\nh: 1.25e1\n"
                                  "i: 0e999\nj: 12.50e1\nk: 9007199254740993\nl: 9223372036854775808\nm: 1e19\n"
                                  "n: 123456789e-4\no: -0012\np: 5.\nq: .5e1\nr: 1e+000005\ns: 10e-000001\n"
                                  "t: 9223372036854775807\nu: -9223372036854775808\nv: 1e9999999\nw: 1e-9999999\n",
                                  "i.yaml");
  EXPECT_EQ(c.integer("a", 0, 0, 100), 20);
  EXPECT_EQ(c.integer("b", 0, 0, 10'000), 1750);
  EXPECT_EQ(c.integer("c", 0, 0, 100), 17);
  EXPECT_EQ(c.integer("d", 0, 0, 1000), 320);
  EXPECT_EQ(c.integer("e", 0, 0, 10'000), 1500);
  EXPECT_EQ(c.integer("i", 7, 0, 10), 0);
  EXPECT_EQ(c.integer("j", 0, 0, 1000), 125);
  EXPECT_EQ(c.integer("k", 0, 0, 1LL << 62), 9'007'199'254'740'993LL) << "a seed beyond 2^53, exact";
  EXPECT_EQ(c.integer("r", 0, 0, 1'000'000), 100'000);
  EXPECT_EQ(c.integer("s", 0, 0, 100), 1);
  EXPECT_EQ(c.integer("t", 0, 0, std::numeric_limits<long long>::max()), std::numeric_limits<long long>::max());
  EXPECT_EQ(c.integer("u", 0, std::numeric_limits<long long>::min(), 0), std::numeric_limits<long long>::min());
  EXPECT_EQ(c.integer("o", 0, -100, 100), -12);
  EXPECT_EQ(c.integer("p", 0, 0, 100), 5);
  EXPECT_EQ(c.integer("q", 0, 0, 100), 5);
  for (const char* key : {"f", "g", "h", "l", "m", "n", "v", "w"}) {
    try {
      c.integer(key, 0, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
      ADD_FAILURE() << key << " was taken as an integer";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("i.yaml: field '" + std::string(key) + "': expected an integer"),
                std::string::npos)
          << e.what();
    }
  }
  // 020 is twenty, outside [0, 16] (as sixteen it had passed).
  EXPECT_THROW(c.integer("a", 0, 0, 16), InputError);
}

// A value under an explicit tag is not taken as a number or a flag: !!str 80 is text.
TEST(Config, TaggedValuesAreNotNumbersOrFlags) {
  auto c = ConfigNode::loadString("a: !!str 80\nb: !!str true\nc: !weird 3\nd: [1, !!str 2]\n", "t.yaml");
  EXPECT_NE(message([&] { c.number("a"); }).find("found '80' tagged tag:yaml.org,2002:str"), std::string::npos)
      << message([&] { c.number("a"); });
  EXPECT_NE(message([&] { c.boolean("b", false); }).find("t.yaml: field 'b': expected true or false"), std::string::npos);
  EXPECT_NE(message([&] { c.integer("c", 0, 0, 10); }).find("t.yaml: field 'c': expected an integer"), std::string::npos);
  EXPECT_NE(message([&] { c.vector("d", 2); }).find("t.yaml: field 'd': element 1"), std::string::npos);
}

// A key that is a list or a map names no setting: an input error naming the map and the line, not
// a yaml-cpp conversion error (which left as an internal error, exit 4).
TEST(Config, AKeyThatIsAListOrAMapIsAnInputError) {
  for (const char* text : {"camera: {[a, b]: 1}\n", "camera:\n  ? {a: 1}\n  : 2\n"}) {
    try {
      const auto root = ConfigNode::loadString(text, "k.yaml");
      root.map("camera");
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("k.yaml: field 'camera': expected each key to be a name, found a "),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("(line "), std::string::npos) << e.what();
    }
  }
}

// A list of numbers in a range says which element is out of it, and its value as written.
TEST(Config, AListOutOfRangeNamesTheElementAndItsValue) {
  auto c = ConfigNode::loadString("colour: [0.5, 1.5, 0]\n", "l.yaml");
  try {
    c.vectorIn("colour", 3, {1, 1, 1}, 0, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("l.yaml: field 'colour': element 1: expected a number in [0, 1], found 1.5"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(c.vectorIn("absent", 2, {0.25, 0.5}, 0, 1), (std::vector<double>{0.25, 0.5}));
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
