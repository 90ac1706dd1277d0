#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tacit/config.hpp"

namespace tacit {
namespace {

TEST(Config, ReadsTypedValues) {
  const auto c = ConfigNode::from_string("a: 3\nb: {c: 2.5, d: hello}\nl: [1, 2]\n", "t.yaml");
  EXPECT_EQ(c.get<int>("a"), 3);
  EXPECT_DOUBLE_EQ(c.child("b").number("c", 0, 10), 2.5);
  EXPECT_EQ(c.child("b").get<std::string>("d"), "hello");
  EXPECT_EQ(c.child("l").elements().size(), 2u);
  EXPECT_EQ(c.get_or<int>("missing", 7), 7);
}

TEST(Config, ErrorsNameFileLineAndKey) {
  const auto c = ConfigNode::from_string("a: 3\nb:\n  c: 99\n  s: [x]\n", "cfg.yaml");
  try {
    c.child("b").number("c", 0, 10);
    FAIL() << "out of range accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "cfg.yaml");
    EXPECT_EQ(e.key(), "b.c");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("cfg.yaml:3: b.c:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(c.get<int>("nope"), ConfigError);
  EXPECT_THROW(c.child("b").get<double>("s"), ConfigError);
  EXPECT_THROW(c.expect_only({"a"}), ConfigError);
  EXPECT_NO_THROW(c.expect_only({"a", "b"}));
}

TEST(Config, RejectsNonFiniteNumbers) {
  const auto c = ConfigNode::from_string("x: .nan\ny: .inf\n", "n.yaml");
  EXPECT_THROW(c.number("x", -1e9, 1e9), ConfigError);
  EXPECT_THROW(c.number("y", -1e9, 1e9), ConfigError);
}

TEST(Config, BadFilesGiveOneClearError) {
  EXPECT_THROW(ConfigNode::load_file("/nonexistent/file.yaml"), ConfigError);
  const auto path = std::filesystem::temp_directory_path() / "tacit_bad_syntax.yaml";
  std::ofstream(path) << "a: [1, 2\nb: 3\n";
  try {
    ConfigNode::load_file(path.string());
    FAIL() << "syntax error accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("YAML syntax"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// Found by fuzzing (fuzz_scenario): a key that is a list or a map escaped as yaml-cpp's own
// exception, not a ConfigError, so a process printed no file or line.
TEST(Config, ANonScalarKeyIsAConfigError) {
  const auto c = ConfigNode::from_string("a: 1\n[x, y]: 2\n", "k.yaml");
  try {
    c.expect_only({"a"});
    FAIL() << "a list as a key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "k.yaml:2: a key must be a plain name, not a list");
  }
  EXPECT_THROW(c.keys(), ConfigError);
}

// Every error is one line however the file quotes its keys and values: a block map where a
// string belongs used to be printed whole, over several lines.
TEST(Config, ErrorsStayOnOneLine) {
  const auto c = ConfigNode::from_string(
      "name:\n  a: 1\n  b: 2\ntext: |\n  two\n  lines\n\"x\\ny\": 3\n", "l.yaml");
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string m1 = message([&] { c.get<double>("name"); });
  EXPECT_EQ(m1, "l.yaml:2: name: cannot read a map as the expected type");
  const std::string m2 = message([&] { c.number("text", 0, 1); });
  EXPECT_EQ(m2.find('\n'), std::string::npos) << m2;
  EXPECT_NE(m2.find("l.yaml:4: text:"), std::string::npos) << m2;
  const std::string m3 = message([&] { c.expect_only({"name", "text"}); });
  EXPECT_EQ(m3, "l.yaml:7: x\\ny: unknown key");
  const std::string m4 = message([&] { c.fail("name", std::string(5000, 'z')); });
  EXPECT_LE(m4.size(), 410u);
}

}  // namespace
}  // namespace tacit
