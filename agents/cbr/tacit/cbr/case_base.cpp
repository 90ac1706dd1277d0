#include "tacit/cbr/case_base.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_set>

namespace tacit::cbr {
namespace {

constexpr std::string_view kVersionLine = "# tacit case-base v1";
constexpr std::string_view kOutputsNote =
    "# outputs: forward strafe turn in [-1, 1]; action 0 none, 1 kick, 2 pass; "
    "review ok | conflict-unreviewed | conflict-kept";

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = s.find(sep, start);
    out.push_back(trim(s.substr(start, end == std::string_view::npos ? end : end - start)));
    if (end == std::string_view::npos) return out;
    start = end + 1;
  }
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  for (std::string_view w : split(s, ' ')) {
    if (!w.empty()) out.push_back(w);
  }
  return out;
}

std::optional<double> to_double(std::string_view s) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::optional<std::uint64_t> to_uint(std::string_view s) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string column_line(const CaseBase& cb) {
  std::string line = "id";
  for (const auto& in : cb.inputs) line += "," + in.name;
  line += ",forward,strafe,turn,action,review,conflicts_with";
  return line;
}

std::optional<ReviewFlag> parse_review_flag(std::string_view s) {
  for (ReviewFlag f :
       {ReviewFlag::kOk, ReviewFlag::kConflictUnreviewed, ReviewFlag::kConflictKept}) {
    if (review_flag_name(f) == s) return f;
  }
  return std::nullopt;
}

// Reads the file line by line; every problem becomes "name:line: problem".
class Parser {
 public:
  Parser(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  CaseBase parse() {
    if (!next_line()) fail("empty file (expected '" + std::string(kVersionLine) + "')");
    if (trim(line_) != kVersionLine) {
      fail("not a tacit case-base v1 (first line must be '" + std::string(kVersionLine) + "')");
    }
    for (;;) {
      if (!next_line()) fail("no case table (expected the column line after the header)");
      const std::string_view l = trim(line_);
      if (l.empty()) continue;
      if (l.front() != '#') break;
      header_line(l);
    }
    finish_header();
    const std::string expected = column_line(cb_);
    if (trim(line_) != expected) fail("bad column line: expected '" + expected + "'");
    std::unordered_set<std::uint64_t> ids;
    while (next_line()) {
      const std::string_view l = trim(line_);
      if (l.empty()) continue;
      Case c = case_line(l);
      if (!ids.insert(c.id).second) fail("duplicate case id " + std::to_string(c.id));
      cb_.cases.push_back(std::move(c));
    }
    if (in_.bad()) fail("read error");
    return std::move(cb_);
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw CaseBaseError(name_, line_no_, problem);
  }

  bool next_line() {
    if (!std::getline(in_, line_)) return false;
    ++line_no_;
    return true;
  }

  // "key=value" pairs of a header line, each key once and from `allowed`.
  std::map<std::string, std::string_view> pairs(std::string_view key,
                                                std::span<const std::string_view> tokens,
                                                std::initializer_list<std::string_view> allowed) {
    std::map<std::string, std::string_view> out;
    for (std::string_view t : tokens) {
      const std::size_t eq = t.find('=');
      if (eq == std::string_view::npos) {
        fail(std::string(key) + ": expected name=value, got '" + std::string(t) + "'");
      }
      const std::string k(t.substr(0, eq));
      bool known = false;
      for (std::string_view a : allowed) known = known || a == k;
      if (!known) fail(std::string(key) + ": unknown field '" + k + "'");
      if (!out.emplace(k, t.substr(eq + 1)).second) {
        fail(std::string(key) + ": field '" + k + "' given twice");
      }
    }
    return out;
  }

  double number_field(std::string_view key, const std::map<std::string, std::string_view>& p,
                      const std::string& field, double lo, double hi) {
    const auto it = p.find(field);
    if (it == p.end()) fail(std::string(key) + ": missing " + field + "=");
    const auto v = to_double(it->second);
    if (!v || *v < lo || *v > hi) {
      fail(std::string(key) + ": " + field + "=" + std::string(it->second) +
           " is not a number in [" + format_number(lo) + ", " + format_number(hi) + "]");
    }
    return *v;
  }

  std::size_t count_field(std::string_view key, const std::map<std::string, std::string_view>& p,
                          const std::string& field) {
    const auto it = p.find(field);
    if (it == p.end()) fail(std::string(key) + ": missing " + field + "=");
    const auto v = to_uint(it->second);
    if (!v)
      fail(std::string(key) + ": " + field + "=" + std::string(it->second) + " is not a count");
    return static_cast<std::size_t>(*v);
  }

  void header_line(std::string_view l) {
    l.remove_prefix(1);
    l = trim(l);
    const std::size_t colon = l.find(':');
    if (colon == std::string_view::npos) fail("bad header line: expected '# key: value'");
    const std::string_view key = trim(l.substr(0, colon));
    const std::string_view value = trim(l.substr(colon + 1));
    const auto tokens = words(value);
    if (key == "behavior") {
      if (behavior_line_) fail("behavior given twice");
      const auto b = parse_behavior(value);
      if (!b) {
        fail("unknown behavior '" + std::string(value) + "' (one of " + behavior_names_list() +
             ")");
      }
      cb_.behavior = *b;
      behavior_line_ = line_no_;
    } else if (key == "input") {
      if (!behavior_line_) fail("input: the behavior line must come first");
      const auto specs = input_specs(cb_.behavior);
      const std::size_t i = cb_.inputs.size();
      if (tokens.empty()) fail("input: missing the input name");
      if (i >= specs.size()) {
        fail("input: " + std::string(behavior_name(cb_.behavior)) + " has only " +
             std::to_string(specs.size()) + " inputs");
      }
      const InputSpec& spec = specs[i];
      const auto p = pairs(key, std::span(tokens).subspan(1), {"unit", "angle", "scale"});
      InputColumn col;
      col.name = std::string(tokens[0]);
      if (col.name != spec.name) {
        fail("input " + std::to_string(i + 1) + " of " + std::string(behavior_name(cb_.behavior)) +
             " is " + std::string(spec.name) + ", not " + col.name);
      }
      const auto unit = p.find("unit");
      if (unit == p.end() || unit->second != spec.unit) {
        fail("input " + col.name + ": unit must be unit=" + std::string(spec.unit));
      }
      col.unit = std::string(spec.unit);
      const auto angle = p.find("angle");
      const std::string_view expected_angle = spec.angle ? "yes" : "no";
      if (angle == p.end() || angle->second != expected_angle) {
        fail("input " + col.name + ": must be angle=" + std::string(expected_angle));
      }
      col.angle = spec.angle;
      col.scale = number_field(key, p, "scale", kMinInputScale, kMaxInputScale);
      cb_.inputs.push_back(std::move(col));
    } else if (key == "thresholds") {
      if (thresholds_) fail("thresholds given twice");
      const auto p = pairs(key, tokens, {"input", "output", "null_epsilon"});
      cb_.thresholds.input = number_field(key, p, "input", 0, 1e9);
      cb_.thresholds.output = number_field(key, p, "output", 0, 2);
      cb_.thresholds.null_epsilon = number_field(key, p, "null_epsilon", 0, 1);
      thresholds_ = true;
    } else if (key == "counts") {
      if (counts_) fail("counts given twice");
      const auto p = pairs(key, tokens, {"raw", "filtered", "clustered", "conflicts"});
      cb_.counts.raw = count_field(key, p, "raw");
      cb_.counts.filtered = count_field(key, p, "filtered");
      cb_.counts.clustered = count_field(key, p, "clustered");
      cb_.counts.conflicts = count_field(key, p, "conflicts");
      counts_ = true;
    } else if (key == "reviewed") {
      const auto p = pairs(key, tokens, {"kept", "dropped"});
      cb_.reviewed_kept = count_field(key, p, "kept");
      cb_.reviewed_dropped = count_field(key, p, "dropped");
    } else if (key == "log") {
      cb_.provenance.emplace_back(value);
    } else if (key == "outputs") {
      // A reminder for people reading the file.
    } else {
      fail("unknown header key '" + std::string(key) + "'");
    }
  }

  void finish_header() {
    if (!behavior_line_) fail("the header has no 'behavior:' line");
    const std::size_t n = input_specs(cb_.behavior).size();
    if (cb_.inputs.size() != n) {
      fail("the header declares " + std::to_string(cb_.inputs.size()) + " inputs; " +
           std::string(behavior_name(cb_.behavior)) + " has " + std::to_string(n));
    }
    if (!thresholds_) fail("the header has no 'thresholds:' line");
    if (!counts_) fail("the header has no 'counts:' line");
  }

  Case case_line(std::string_view l) {
    const auto f = split(l, ',');
    const std::size_t n = cb_.inputs.size();
    const std::size_t expected = n + 7;
    if (f.size() != expected) {
      fail("expected " + std::to_string(expected) + " fields, got " + std::to_string(f.size()));
    }
    Case c;
    const auto id = to_uint(f[0]);
    if (!id || *id == 0) fail("case id '" + std::string(f[0]) + "' is not a positive integer");
    c.id = *id;
    c.inputs.size = n;
    for (std::size_t i = 0; i < n; ++i) {
      const auto v = to_double(f[1 + i]);
      const InputColumn& col = cb_.inputs[i];
      if (!v) fail(col.name + " '" + std::string(f[1 + i]) + "' is not a finite number");
      if (std::abs(*v) > kMaxInputMagnitude) {
        fail(col.name + " " + std::string(f[1 + i]) + " is outside [-" +
             format_number(kMaxInputMagnitude) + ", " + format_number(kMaxInputMagnitude) + "]");
      }
      if (col.angle && (*v < -180.0 || *v > 180.0)) {
        fail(col.name + " " + std::string(f[1 + i]) + " is outside [-180, 180] deg");
      }
      c.inputs[i] = col.angle ? wrap_deg(*v) : *v;
    }
    const char* axis_names[] = {"forward", "strafe", "turn"};
    double* axes[] = {&c.output.forward, &c.output.strafe, &c.output.turn};
    for (std::size_t a = 0; a < 3; ++a) {
      const auto v = to_double(f[1 + n + a]);
      if (!v || *v < -1.0 || *v > 1.0) {
        fail(std::string(axis_names[a]) + " '" + std::string(f[1 + n + a]) +
             "' is not a number in [-1, 1]");
      }
      *axes[a] = *v;
    }
    const auto action = to_uint(f[n + 4]);
    if (!action || *action > static_cast<std::uint64_t>(kMaxAction)) {
      fail("action '" + std::string(f[n + 4]) + "' is not 0 (none), 1 (kick) or 2 (pass)");
    }
    c.output.action = static_cast<int>(*action);
    const auto flag = parse_review_flag(f[n + 5]);
    if (!flag) {
      fail("review '" + std::string(f[n + 5]) +
           "' is not ok, conflict-unreviewed or conflict-kept");
    }
    c.review = *flag;
    if (f[n + 6] != "-") {
      for (std::string_view s : split(f[n + 6], ';')) {
        const auto partner = to_uint(s);
        if (!partner || *partner == 0) {
          fail("conflicts_with '" + std::string(f[n + 6]) +
               "' is not '-' or case ids separated by ';'");
        }
        c.conflicts_with.push_back(*partner);
      }
    }
    if ((c.review == ReviewFlag::kOk) != c.conflicts_with.empty()) {
      fail(c.review == ReviewFlag::kOk ? "review 'ok' but conflicts_with lists cases"
                                       : "a conflict must list the cases it conflicts with");
    }
    return c;
  }

  std::istream& in_;
  const std::string& name_;
  std::string line_;
  int line_no_ = 0;
  CaseBase cb_;
  int behavior_line_ = 0;
  bool thresholds_ = false;
  bool counts_ = false;
};

std::string describe_errno(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace

CaseBaseError::CaseBaseError(const std::string& file, int line, const std::string& problem)
    : std::runtime_error(line > 0 ? file + ":" + std::to_string(line) + ": " + problem
                                  : file + ": " + problem),
      file_(file),
      line_(line) {}

std::string_view review_flag_name(ReviewFlag f) {
  switch (f) {
    case ReviewFlag::kOk:
      return "ok";
    case ReviewFlag::kConflictUnreviewed:
      return "conflict-unreviewed";
    case ReviewFlag::kConflictKept:
      return "conflict-kept";
  }
  return "?";
}

CaseBase CaseBase::for_behavior(Behavior b) {
  CaseBase cb;
  cb.behavior = b;
  for (const InputSpec& s : input_specs(b)) {
    cb.inputs.push_back({std::string(s.name), std::string(s.unit), s.angle, 1.0});
  }
  return cb;
}

std::size_t CaseBase::count(ReviewFlag f) const {
  std::size_t n = 0;
  for (const Case& c : cases) n += c.review == f;
  return n;
}

std::size_t CaseBase::find(std::uint64_t id) const {
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (cases[i].id == id) return i;
  }
  return cases.size();
}

std::string format_number(double v) {
  if (v == 0) return "0";  // no "-0"
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

std::string display_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

CaseBase parse_case_base(std::istream& in, const std::string& name) {
  return Parser(in, name).parse();
}

CaseBase read_case_base(const std::string& path) {
  // A configuration may name any path: not a device or a FIFO that never ends or blocks.
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!ec && fs::exists(status)) {
    if (!fs::is_regular_file(status)) throw CaseBaseError(path, 0, "not a regular file");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxCaseBaseFileBytes) {
      throw CaseBaseError(path, 0,
                          "larger than " + std::to_string(kMaxCaseBaseFileBytes >> 20) + " MiB");
    }
  }
  std::ifstream in(path);
  if (!in) throw CaseBaseError(path, 0, describe_errno("cannot open"));
  return parse_case_base(in, path);
}

void format_case_base(std::ostream& out, const CaseBase& cb) {
  out << kVersionLine << '\n';
  out << "# behavior: " << behavior_name(cb.behavior) << '\n';
  for (const auto& in : cb.inputs) {
    out << "# input: " << in.name << " unit=" << in.unit << " angle=" << (in.angle ? "yes" : "no")
        << " scale=" << format_number(in.scale) << '\n';
  }
  out << "# thresholds: input=" << format_number(cb.thresholds.input)
      << " output=" << format_number(cb.thresholds.output)
      << " null_epsilon=" << format_number(cb.thresholds.null_epsilon) << '\n';
  out << "# counts: raw=" << cb.counts.raw << " filtered=" << cb.counts.filtered
      << " clustered=" << cb.counts.clustered << " conflicts=" << cb.counts.conflicts << '\n';
  if (cb.reviewed_kept + cb.reviewed_dropped > 0) {
    out << "# reviewed: kept=" << cb.reviewed_kept << " dropped=" << cb.reviewed_dropped << '\n';
  }
  for (std::string p : cb.provenance) {
    std::replace(p.begin(), p.end(), '\n', ' ');  // one header line per log, whatever the path
    std::replace(p.begin(), p.end(), '\r', ' ');
    out << "# log: " << p << '\n';
  }
  out << kOutputsNote << '\n';
  out << column_line(cb) << '\n';
  for (const Case& c : cb.cases) {
    out << c.id;
    for (std::size_t i = 0; i < c.inputs.size; ++i) out << ',' << format_number(c.inputs[i]);
    out << ',' << format_number(c.output.forward) << ',' << format_number(c.output.strafe) << ','
        << format_number(c.output.turn) << ',' << c.output.action << ','
        << review_flag_name(c.review) << ',';
    if (c.conflicts_with.empty()) out << '-';
    for (std::size_t i = 0; i < c.conflicts_with.size(); ++i) {
      out << (i ? ";" : "") << c.conflicts_with[i];
    }
    out << '\n';
  }
}

void write_case_base(const std::string& path, const CaseBase& cb) {
  std::ostringstream text;
  format_case_base(text, cb);
  const std::string data = text.str();

  const std::filesystem::path target(path);
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw CaseBaseError(tmp, 0, describe_errno("cannot create"));
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = describe_errno("write failed");
      ::close(fd);
      ::unlink(tmp.c_str());
      throw CaseBaseError(tmp, 0, why);
    }
    done += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  const std::string sync_error = synced ? std::string() : describe_errno("fsync failed");
  if (::close(fd) != 0 || !synced) {
    const std::string why = synced ? describe_errno("close failed") : sync_error;
    ::unlink(tmp.c_str());
    throw CaseBaseError(tmp, 0, why);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = describe_errno("cannot rename over " + path);
    ::unlink(tmp.c_str());
    throw CaseBaseError(tmp, 0, why);
  }
  // Make the rename itself durable.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace tacit::cbr
