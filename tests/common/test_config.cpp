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

}  // namespace
}  // namespace tacit
