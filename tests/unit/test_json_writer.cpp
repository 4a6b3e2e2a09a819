// JsonObject (core/json_writer.h), which writes every summary: its strings stay valid JSON whatever
// they hold (a quote, a backslash, a line break, any control character, as a --set value may),
// lists of strings keep their order, and a non-finite number is null.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/json_writer.h"

TEST(JsonWriter, StringsAreEscapedAsJsonRequires) {
  EXPECT_EQ(twin::JsonObject::quote("a\"b\\c\nd\te\x01"), "\"a\\\"b\\\\c\\nd\\u0009e\\u0001\"");
  EXPECT_EQ(twin::JsonObject::quote("Bullet 3.24 \xc2\xb5s"), "\"Bullet 3.24 \xc2\xb5s\"");  // UTF-8 passes as it is
}

TEST(JsonWriter, ListsOfStringsKeepTheirOrderAndNonFiniteNumbersAreNull) {
  twin::JsonObject j;
  j.add("overrides", std::vector<std::string>{"b=2", "a=\"1\""}).add("x", std::nan("")).add("empty", std::vector<std::string>{});
  EXPECT_EQ(j.str(), "{\"overrides\": [\"b=2\", \"a=\\\"1\\\"\"], \"x\": null, \"empty\": []}");
}
