#pragma once
// Reading YAML configuration at the boundary: every problem becomes a ConfigError that
// names the file, the line, the key and what is wrong, so a process can print one line
// and exit 2.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tacit {

inline constexpr int kExitBadInput = 2;

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& key,
              const std::string& problem);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }

 private:
  std::string file_;
  std::string key_;
  int line_;
};

// How an error message quotes a value: a scalar as 'text', anything else by its kind.
std::string describe_value(const YAML::Node& n);

// A YAML node that remembers where it came from.
class ConfigNode {
 public:
  static ConfigNode load_file(const std::string& path);
  static ConfigNode from_string(const std::string& text, const std::string& name);

  bool has(const std::string& key) const;
  ConfigNode child(const std::string& key) const;  // required map or sequence
  std::optional<ConfigNode> maybe_child(const std::string& key) const;
  std::vector<ConfigNode> elements() const;  // this node must be a sequence
  std::vector<std::string> keys() const;     // this node must be a map

  template <typename T>
  T get(const std::string& key) const {
    return convert<T>(key, raw(key, /*required=*/true));
  }
  template <typename T>
  T get_or(const std::string& key, T fallback) const {
    const YAML::Node n = raw(key, /*required=*/false);
    return n ? convert<T>(key, n) : fallback;
  }
  // A finite number in [lo, hi].
  double number(const std::string& key, double lo, double hi) const;
  double number_or(const std::string& key, double fallback, double lo, double hi) const;
  // Rejects keys that are not in `allowed` (catches typos in hand-written files).
  void expect_only(std::initializer_list<const char*> allowed) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& yaml() const { return node_; }
  int line() const { return node_.Mark().line + 1; }

 private:
  ConfigNode(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}
  YAML::Node raw(const std::string& key, bool required) const;
  std::string key_path(const std::string& key) const;
  template <typename T>
  T convert(const std::string& key, const YAML::Node& n) const {
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file_, n.Mark().line + 1, key_path(key),
                        "cannot read " + describe_value(n) + " as the expected type");
    }
  }

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

// The path of a file shipped under deploy/, e.g. shipped_path("dds/tacit_profiles.xml").
std::string shipped_path(const std::string& relative);

}  // namespace tacit
