// The colour table: the shipped one classifies the sim camera's palette, and every mistake
// in a hand-written table is one ConfigError naming the file, line and key.

#include <gtest/gtest.h>

#include <string>

#include "tacit/perception/colour_table.hpp"

namespace tacit::perception {
namespace {

std::string class_of(const ColourTable& t, int b, int g, int r) {
  const std::uint8_t l = t.label(static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(g),
                                 static_cast<std::uint8_t>(r));
  return l == kUnclassified ? "none" : t.classes()[l - 1u].name;
}

TEST(ColourTable, ShippedTableClassifiesTheFieldsColours) {
  const ColourTable t = ColourTable::load_file(ColourTable::shipped());
  EXPECT_EQ(class_of(t, 40, 140, 30), "green");
  EXPECT_EQ(class_of(t, 245, 245, 245), "white");
  EXPECT_EQ(class_of(t, 0, 110, 255), "orange");
  EXPECT_EQ(class_of(t, 180, 60, 255), "pink");
  EXPECT_EQ(class_of(t, 0, 225, 235), "yellow");
  EXPECT_EQ(class_of(t, 230, 140, 0), "blue");
  EXPECT_EQ(class_of(t, 45, 45, 45), "robot");
  EXPECT_EQ(class_of(t, 120, 110, 100), "none");  // beyond the walls
}

TEST(ColourTable, FirstMatchingClassWinsAndHueWraps) {
  const ColourTable t = ColourTable::parse(
      "classes:\n"
      "  - {name: red, hue: [170, 10], saturation: [100, 255]}\n"
      "  - {name: anything}\n",
      "t.yaml");
  EXPECT_EQ(class_of(t, 0, 0, 255), "red");
  EXPECT_EQ(class_of(t, 20, 0, 255), "red");  // hue just below 180
  EXPECT_EQ(class_of(t, 0, 255, 0), "anything");
  EXPECT_EQ(t.index_of("anything"), 1);
  EXPECT_EQ(t.index_of("nothing"), -1);
}

void expect_error(const std::string& text, int line, const std::string& key,
                  const std::string& problem_part) {
  try {
    ColourTable::parse(text, "bad.yaml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem_part), std::string::npos) << e.what();
  }
}

TEST(ColourTable, EveryMistakeIsOneErrorWithFileLineAndKey) {
  expect_error("classes: [\n", 2, "", "YAML syntax");
  expect_error("colours: []\n", 1, "colours", "unknown key");
  expect_error("other: 1\n", 1, "other", "unknown key");
  expect_error("classes: []\n", 1, "classes", "at least one");
  expect_error("classes:\n  - {name: a, hue: [0, 200]}\n", 2, "classes[0].hue", "[0, 179]");
  expect_error("classes:\n  - {name: a, value: [10, 5]}\n", 2, "classes[0].value", "exceed");
  expect_error("classes:\n  - {name: a, saturation: [1]}\n", 2, "classes[0].saturation",
               "[min, max]");
  expect_error("classes:\n  - {name: a, hue: x}\n", 2, "classes[0].hue", "expected type");
  expect_error("classes:\n  - {name: a}\n  - {name: a}\n", 3, "classes[1].name", "twice");
  expect_error("classes:\n  - {hue: [1, 2]}\n", 2, "classes[0].name", "missing");
  expect_error("classes:\n  - {name: a, colour: 3}\n", 2, "classes[0].colour", "unknown key");
  expect_error("classes:\n  - 5\n", 2, "classes[0]", "expected a map");
  expect_error("? [a, b]\n: 1\n", 1, "", "");
}

TEST(ColourTable, MissingClassTheDetectorNeedsNamesTheTable) {
  const ColourTable t = ColourTable::parse("classes:\n  - {name: orange}\n", "small.yaml");
  try {
    t.require("pink", "beacon_pink_yellow");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "small.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("pink"), std::string::npos);
  }
}

}  // namespace
}  // namespace tacit::perception
