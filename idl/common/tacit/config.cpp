#include "tacit/config.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace tacit {

namespace {
// One line, whatever the file held: keys and values quoted in a message may contain line
// breaks or control characters, and may be long.
std::string describe(const std::string& file, int line, const std::string& key,
                     const std::string& problem) {
  constexpr std::size_t kMaxLength = 400;
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  if (!key.empty()) text += ": " + key;
  text += ": " + problem;
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += '?';
    } else {
      out += c;
    }
    if (out.size() >= kMaxLength) return out + "...";
  }
  return out;
}
}  // namespace

std::string describe_value(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    default:
      return "nothing";
  }
}

ConfigError::ConfigError(const std::string& file, int line, const std::string& key,
                         const std::string& problem)
    : std::runtime_error(describe(file, line, key, problem)), file_(file), key_(key), line_(line) {}

ConfigNode ConfigNode::load_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw ConfigError(path, 0, "", "no such file");
  }
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap()) throw ConfigError(path, 1, "", "expected a map at the top level");
    return ConfigNode(root, path, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, e.mark.line + 1, "", "YAML syntax: " + e.msg);
  }
}

ConfigNode ConfigNode::from_string(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw ConfigError(name, 1, "", "expected a map at the top level");
    return ConfigNode(root, name, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(name, e.mark.line + 1, "", "YAML syntax: " + e.msg);
  }
}

std::string ConfigNode::key_path(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

YAML::Node ConfigNode::raw(const std::string& key, bool required) const {
  if (!node_.IsMap()) fail("", "expected a map");
  YAML::Node n = node_[key];
  if (!n || n.IsNull()) {
    if (required) fail(key, "missing");
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return n;
}

bool ConfigNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key] && !node_[key].IsNull();
}

ConfigNode ConfigNode::child(const std::string& key) const {
  YAML::Node n = raw(key, true);
  return ConfigNode(n, file_, key_path(key));
}

std::optional<ConfigNode> ConfigNode::maybe_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<ConfigNode> ConfigNode::elements() const {
  if (!node_.IsSequence()) fail("", "expected a list");
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.push_back(ConfigNode(node_[i], file_, path_ + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<std::string> ConfigNode::keys() const {
  if (!node_.IsMap()) fail("", "expected a map");
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw ConfigError(file_, kv.first.Mark().line + 1, path_,
                        "a key must be a plain name, not " + describe_value(kv.first));
    }
    out.push_back(kv.first.Scalar());
  }
  return out;
}

double ConfigNode::number(const std::string& key, double lo, double hi) const {
  const double v = get<double>(key);
  if (!std::isfinite(v) || v < lo || v > hi) {
    fail(key, "must be a number in [" + YAML::Dump(YAML::Node(lo)) + ", " +
                  YAML::Dump(YAML::Node(hi)) + "], got " + describe_value(raw(key, true)));
  }
  return v;
}

double ConfigNode::number_or(const std::string& key, double fallback, double lo, double hi) const {
  return has(key) ? number(key, lo, hi) : fallback;
}

void ConfigNode::expect_only(std::initializer_list<const char*> allowed) const {
  for (const std::string& k : keys()) {
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; });
    if (!known) {
      throw ConfigError(file_, node_[k].Mark().line + 1, key_path(k), "unknown key");
    }
  }
}

void ConfigNode::fail(const std::string& key, const std::string& problem) const {
  const YAML::Node n = (node_.IsMap() && !key.empty() && node_[key]) ? node_[key] : node_;
  throw ConfigError(file_, n.Mark().line + 1, key_path(key), problem);
}

std::string shipped_path(const std::string& relative) {
  const char* env = std::getenv("TACIT_DEPLOY_DIR");
  const std::string base = (env && *env) ? env : TACIT_DEPLOY_DIR;
  return base + "/" + relative;
}

}  // namespace tacit
