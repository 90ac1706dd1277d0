#include "tacit/training/training_log.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>
#include <system_error>

// Decisions worth knowing when reading a log:
//  * Numbers are printed with std::to_chars' shortest form that round-trips exactly
//    (0.1 prints as "0.1", not "0.10000000000000001"), and parsed back with from_chars.
//  * `action` is the last column and always one digit, so a record cut short anywhere
//    either lacks fields or ends in an empty field: a torn record can never pass for a
//    whole one with a truncated number. The single exception is a record that lost only
//    its '\n'; it is complete, and once the next writer terminates it (below) it is read
//    as a good record.
//  * A new log is written to "<path>.tmp.<pid>", synced, and hard-linked into place, so a
//    crash while creating it never leaves a log with half a header, and two writers racing
//    to create the same log cannot overwrite each other (link fails with EEXIST; the loser
//    appends).
//  * Appending to a log that ends in a torn line first writes a lone '\n', so the fragment
//    becomes a line of its own: the reader reports it in bad_lines (it is no longer the
//    last line, hence not "torn"), and the new records start on a fresh line.
//  * The same repair is applied after a write(2) fails part-way through a line.
//  * A record with a non-finite number is refused by append() (returns false, counted in
//    failed()): it could not be read back anyway.

namespace tacit::training {

const std::vector<std::string> kColumns = {"seq",
                                           "stamp_s",
                                           "episode",
                                           "robot_x_m",
                                           "robot_y_m",
                                           "robot_theta_rad",
                                           "position_sigma_m",
                                           "holding_ball",
                                           "ball_valid",
                                           "ball_x_m",
                                           "ball_y_m",
                                           "ball_age_s",
                                           "teammate_valid",
                                           "teammate_x_m",
                                           "teammate_y_m",
                                           "opponent_valid",
                                           "opponent_x_m",
                                           "opponent_y_m",
                                           "own_goal_valid",
                                           "own_goal_x_m",
                                           "own_goal_y_m",
                                           "enemy_goal_valid",
                                           "enemy_goal_x_m",
                                           "enemy_goal_y_m",
                                           "sideline_ref_rad",
                                           "forward",
                                           "strafe",
                                           "turn",
                                           "action"};

namespace {

constexpr std::string_view kMagicPrefix = "# tacit training log v";
constexpr int kSupportedVersion = 1;
constexpr std::string_view kUnitsLine =
    "# units: m, rad, s; axes in [-1, 1]; action 0 none, 1 kick, 2 pass";
constexpr int kMaxAction = 2;

std::string errno_text(int err) { return std::system_category().message(err); }

[[noreturn]] void fail_at(const std::string& path, int line, const std::string& problem) {
  throw LogError(path + ":" + std::to_string(line) + ": " + problem);
}

[[noreturn]] void fail_io(const std::string& path, const std::string& what, int err) {
  throw LogError(path + ": " + what + ": " + errno_text(err));
}

std::string column_line() {
  std::string out;
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (i > 0) out += ',';
    out += kColumns[i];
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// Writes all of [data, data + size) or fails; retries on EINTR and after short writes.
// Returns 0, or the errno of the failure; `*done` says how much reached the file.
int write_all(int fd, const char* data, std::size_t size, std::size_t* done) {
  *done = 0;
  while (*done < size) {
    const ssize_t n = ::write(fd, data + *done, size - *done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;  // a regular file never does this; do not spin if it does
    *done += static_cast<std::size_t>(n);
  }
  return 0;
}

int datasync_retry(int fd) {
  while (::fdatasync(fd) != 0) {
    if (errno != EINTR) return errno;
  }
  return 0;
}

std::string read_all(const std::string& path, int fd) {
  std::string text;
  std::array<char, 1 << 16> chunk{};
  for (;;) {
    const ssize_t n = ::read(fd, chunk.data(), chunk.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_io(path, "read", errno);
    }
    if (n == 0) break;
    text.append(chunk.data(), static_cast<std::size_t>(n));
  }
  return text;
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_;
};

// ---- header -------------------------------------------------------------------------

void check_header_text(const std::string& path, const TrainingLogHeader& h) {
  auto bad = [&](const std::string& problem) { throw LogError(path + ": header: " + problem); };
  if (h.version != kSupportedVersion) bad("only version 1 can be written");
  auto one_token = [&](const std::string& what, const std::string& v) {
    if (v.empty()) bad(what + " is empty");
    for (const char c : v) {
      if (c == '\n' || c == '\r' || c == ' ' || c == '\t' || c == '=' || c == ',') {
        bad(what + " '" + v + "' must not contain spaces, '=', ',' or line breaks");
      }
    }
  };
  one_token("robot", h.robot);
  one_token("behavior", h.behavior);
  for (const auto& [name, value] : h.bindings) {
    one_token("binding name", name);
    one_token("binding value", value);
  }
  if (h.source.find_first_of("\r\n") != std::string::npos) bad("source must be one line");
}

std::string format_header(const TrainingLogHeader& h) {
  std::string out(kMagicPrefix);
  out += std::to_string(h.version) + "\n";
  out += "# robot: " + h.robot + "\n";
  out += "# behavior: " + h.behavior + "\n";
  out += "# bindings:";
  for (const auto& [name, value] : h.bindings) out += " " + name + "=" + value;
  out += "\n";
  out += "# source: " + h.source + "\n";
  out += kUnitsLine;
  out += "\n";
  out += column_line() + "\n";
  return out;
}

// Splits text into lines; `torn` is set when the text does not end with '\n' (the last
// element is then the fragment).
std::vector<std::string_view> split_lines(std::string_view text, bool* torn) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) {
      lines.push_back(text.substr(start));
      *torn = true;
      return lines;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  *torn = false;
  return lines;
}

// Parses the header lines; returns the index of the first record line.
std::size_t parse_header(const std::string& path, const std::vector<std::string_view>& lines,
                         bool torn, TrainingLogHeader* header) {
  const std::string columns = column_line();
  auto line_of = [](std::size_t index) { return static_cast<int>(index + 1); };
  auto check_complete = [&](std::size_t i) {
    if (torn && i + 1 == lines.size()) fail_at(path, line_of(i), "header cut short (no newline)");
  };
  if (lines.empty()) fail_at(path, 1, "empty file, expected '" + std::string(kMagicPrefix) + "1'");
  check_complete(0);
  const std::string_view first = trim(lines[0]);
  if (!first.starts_with(kMagicPrefix)) {
    fail_at(path, 1, "not a tacit training log (expected '" + std::string(kMagicPrefix) + "1')");
  }
  const std::string_view version_text = first.substr(kMagicPrefix.size());
  int version = 0;
  const auto [vend, verr] =
      std::from_chars(version_text.data(), version_text.data() + version_text.size(), version);
  if (verr != std::errc() || vend != version_text.data() + version_text.size()) {
    fail_at(path, 1, "bad version '" + std::string(version_text) + "'");
  }
  if (version != kSupportedVersion) {
    fail_at(path, 1, "unsupported version " + std::to_string(version) + " (this reader knows 1)");
  }
  header->version = version;

  bool have_robot = false, have_behavior = false, have_bindings = false, have_source = false,
       have_units = false;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    check_complete(i);
    const int ln = line_of(i);
    const std::string_view line = trim(lines[i]);
    if (line == columns) {
      if (!have_robot) fail_at(path, ln, "header has no '# robot:' line");
      if (!have_behavior) fail_at(path, ln, "header has no '# behavior:' line");
      return i + 1;
    }
    if (!line.starts_with("#")) {
      fail_at(path, ln,
              "expected a '# key: value' header line or the column line '" + columns + "', got '" +
                  std::string(line.substr(0, 80)) + "'");
    }
    const std::string_view body = trim(line.substr(1));
    const std::size_t colon = body.find(':');
    if (colon == std::string_view::npos) {
      fail_at(path, ln, "header line without 'key:': '" + std::string(line) + "'");
    }
    const std::string key(trim(body.substr(0, colon)));
    const std::string_view value = trim(body.substr(colon + 1));
    auto once = [&](bool* seen) {
      if (*seen) fail_at(path, ln, "duplicate header key '" + key + "'");
      *seen = true;
    };
    if (key == "robot") {
      once(&have_robot);
      if (value.empty()) fail_at(path, ln, "robot is empty");
      header->robot = value;
    } else if (key == "behavior") {
      once(&have_behavior);
      if (value.empty()) fail_at(path, ln, "behavior is empty");
      header->behavior = value;
    } else if (key == "bindings") {
      once(&have_bindings);
      std::string_view rest = value;
      while (!rest.empty()) {
        const std::size_t sp = rest.find(' ');
        const std::string_view token = rest.substr(0, sp);
        rest = sp == std::string_view::npos ? std::string_view() : trim(rest.substr(sp + 1));
        const std::size_t eq = token.find('=');
        if (eq == std::string_view::npos || eq == 0 || eq + 1 == token.size()) {
          fail_at(path, ln, "binding '" + std::string(token) + "' is not name=value");
        }
        const std::string name(token.substr(0, eq));
        if (!header->bindings.emplace(name, std::string(token.substr(eq + 1))).second) {
          fail_at(path, ln, "binding '" + name + "' given twice");
        }
      }
    } else if (key == "source") {
      once(&have_source);
      header->source = value;
    } else if (key == "units") {
      once(&have_units);  // informational: fixed by the format version
    } else {
      fail_at(path, ln, "unknown header key '" + key + "'");
    }
  }
  fail_at(path, line_of(lines.size() - 1), "header ends without the column line '" + columns + "'");
}

// ---- records --------------------------------------------------------------------------

void append_double(std::string* out, double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out->append(buf.data(), res.ptr);
}

void append_uint(std::string* out, std::uint64_t v) {
  std::array<char, 24> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out->append(buf.data(), res.ptr);
}

bool all_finite(const TrainingRecord& r) {
  const double values[] = {r.stamp_s,
                           r.robot.x,
                           r.robot.y,
                           r.robot.theta,
                           r.position_sigma_m,
                           r.ball.x_m,
                           r.ball.y_m,
                           r.ball_age_s,
                           r.nearest_teammate.x_m,
                           r.nearest_teammate.y_m,
                           r.nearest_opponent.x_m,
                           r.nearest_opponent.y_m,
                           r.own_goal.x_m,
                           r.own_goal.y_m,
                           r.enemy_goal.x_m,
                           r.enemy_goal.y_m,
                           r.sideline_ref_rad,
                           r.forward,
                           r.strafe,
                           r.turn};
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// The record as one line, '\n' included, in kColumns order.
void format_record(const TrainingRecord& r, std::string* out) {
  auto sep = [&] { out->push_back(','); };
  auto object = [&](const ObjectState& o) {
    sep();
    out->push_back(o.valid ? '1' : '0');
    sep();
    append_double(out, o.x_m);
    sep();
    append_double(out, o.y_m);
  };
  append_uint(out, r.seq);
  sep();
  append_double(out, r.stamp_s);
  sep();
  append_uint(out, r.episode);
  sep();
  append_double(out, r.robot.x);
  sep();
  append_double(out, r.robot.y);
  sep();
  append_double(out, r.robot.theta);
  sep();
  append_double(out, r.position_sigma_m);
  sep();
  out->push_back(r.holding_ball ? '1' : '0');
  object(r.ball);
  sep();
  append_double(out, r.ball_age_s);
  object(r.nearest_teammate);
  object(r.nearest_opponent);
  object(r.own_goal);
  object(r.enemy_goal);
  sep();
  append_double(out, r.sideline_ref_rad);
  sep();
  append_double(out, r.forward);
  sep();
  append_double(out, r.strafe);
  sep();
  append_double(out, r.turn);
  sep();
  append_uint(out, static_cast<std::uint64_t>(r.action));
  out->push_back('\n');
}

// Reads one record line; returns an empty string on success, else the problem.
class RecordParser {
 public:
  explicit RecordParser(std::string_view line) : rest_(line) {}

  std::string parse(TrainingRecord* r) {
    const std::size_t fields =
        1 + static_cast<std::size_t>(std::count(rest_.begin(), rest_.end(), ','));
    if (fields != kColumns.size()) {
      return std::to_string(fields) + " fields, expected " + std::to_string(kColumns.size());
    }
    unsigned_field(&r->seq);
    number(&r->stamp_s);
    std::uint64_t episode = 0;
    if (const std::string_view f = unsigned_field(&episode);
        error_.empty() && episode > UINT32_MAX) {
      problem(f, "too large");
    }
    r->episode = static_cast<std::uint32_t>(episode);
    number(&r->robot.x);
    number(&r->robot.y);
    number(&r->robot.theta);
    number(&r->position_sigma_m);
    flag(&r->holding_ball);
    object(&r->ball);
    number(&r->ball_age_s);
    object(&r->nearest_teammate);
    object(&r->nearest_opponent);
    object(&r->own_goal);
    object(&r->enemy_goal);
    number(&r->sideline_ref_rad);
    axis(&r->forward);
    axis(&r->strafe);
    axis(&r->turn);
    std::uint64_t action = 0;
    if (const std::string_view f = unsigned_field(&action); error_.empty() && action > kMaxAction) {
      problem(f, "not 0, 1 or 2");
    }
    r->action = static_cast<int>(action);
    return error_;
  }

 private:
  std::string_view next() {
    const std::size_t comma = rest_.find(',');
    const std::string_view field = rest_.substr(0, comma);
    rest_ = comma == std::string_view::npos ? std::string_view() : rest_.substr(comma + 1);
    ++column_;
    return field;
  }
  void problem(std::string_view field, const char* what) {
    if (!error_.empty()) return;
    error_ = "column '" + kColumns[column_ - 1] + "': '" + std::string(field.substr(0, 40)) +
             "' is " + what;
  }
  std::string_view unsigned_field(std::uint64_t* v) {
    const std::string_view f = next();
    const auto [end, err] = std::from_chars(f.data(), f.data() + f.size(), *v);
    if (f.empty() || err != std::errc() || end != f.data() + f.size()) {
      problem(f, "not a non-negative integer");
    }
    return f;
  }
  std::string_view number(double* v) {
    const std::string_view f = next();
    const auto [end, err] = std::from_chars(f.data(), f.data() + f.size(), *v);
    if (f.empty() || err != std::errc() || end != f.data() + f.size()) {
      problem(f, "not a number");
    } else if (!std::isfinite(*v)) {
      problem(f, "not finite");
    }
    return f;
  }
  void axis(double* v) {
    const std::string_view f = number(v);
    if (error_.empty() && (*v < -1.0 || *v > 1.0)) problem(f, "outside [-1, 1]");
  }
  void flag(bool* v) {
    const std::string_view f = next();
    if (f == "0" || f == "1") {
      *v = f == "1";
    } else {
      problem(f, "not 0 or 1");
    }
  }
  void object(ObjectState* o) {
    flag(&o->valid);
    number(&o->x_m);
    number(&o->y_m);
  }

  std::string_view rest_;
  std::size_t column_ = 0;
  std::string error_;
};

}  // namespace

// ---- writer ---------------------------------------------------------------------------

TrainingLogWriter::TrainingLogWriter(const std::string& path, const TrainingLogHeader& header)
    : path_(path) {
  check_header_text(path, header);
  line_.reserve(512);

  // Try to create the log whole (header included) under a temporary name, then link it
  // into place; if the log exists already, append to it instead.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    Fd out(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (out.get() < 0) fail_io(path, "create", errno);
    const std::string text = format_header(header);
    std::size_t done = 0;
    int err = write_all(out.get(), text.data(), text.size(), &done);
    if (err == 0) err = datasync_retry(out.get());
    if (err != 0) {
      ::unlink(tmp.c_str());
      fail_io(tmp, "write header", err);
    }
  }
  const bool created = ::link(tmp.c_str(), path.c_str()) == 0;
  const int link_err = errno;
  ::unlink(tmp.c_str());
  if (!created && link_err != EEXIST) fail_io(path, "create", link_err);
  if (created) {
    // Make the new directory entry durable too.
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash + 1);
    Fd d(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (d.get() >= 0) ::fsync(d.get());
  }

  Fd fd(::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC));
  if (fd.get() < 0) fail_io(path, "open", errno);
  if (!created) {
    const std::string text = read_all(path, fd.get());
    bool torn = false;
    const std::vector<std::string_view> lines = split_lines(text, &torn);
    TrainingLogHeader existing;
    parse_header(path, lines, torn, &existing);
    auto mismatch = [&](const char* what, const std::string& have, const std::string& want) {
      throw LogError(path + ": cannot append: the log is for " + what + " '" + have + "', not '" +
                     want + "'");
    };
    if (existing.robot != header.robot) mismatch("robot", existing.robot, header.robot);
    if (existing.behavior != header.behavior) {
      mismatch("behavior", existing.behavior, header.behavior);
    }
    if (existing.bindings != header.bindings) {
      throw LogError(path + ": cannot append: the log's object bindings differ");
    }
    if (torn) {
      std::size_t done = 0;
      const int err = write_all(fd.get(), "\n", 1, &done);
      if (err != 0) fail_io(path, "terminate torn last line", err);
    }
  }
  fd_ = fd.release();
}

TrainingLogWriter::~TrainingLogWriter() {
  if (fd_ < 0) return;
  sync();
  ::close(fd_);
}

bool TrainingLogWriter::append(const TrainingRecord& record) {
  if (!all_finite(record) || record.action < 0 || record.action > kMaxAction) {
    ++failed_;
    return false;
  }
  line_.clear();
  if (line_torn_) line_.push_back('\n');  // a failed write left a fragment: close it off
  format_record(record, &line_);
  std::size_t done = 0;
  const int err = write_all(fd_, line_.data(), line_.size(), &done);
  if (err != 0) {
    // Part of this record reached the file: a fragment to close off before the next one.
    // Only the repair '\n' reached it: the old fragment is closed, nothing new is open.
    const std::size_t repair = line_torn_ ? 1 : 0;
    if (done > repair) {
      line_torn_ = true;
    } else if (done > 0) {
      line_torn_ = false;
    }
    ++failed_;
    return false;
  }
  line_torn_ = false;
  ++written_;
  if (sync_every_ > 0 && written_ % static_cast<std::uint64_t>(sync_every_) == 0) sync();
  return true;
}

void TrainingLogWriter::sync() {
  if (fd_ >= 0) datasync_retry(fd_);
}

// ---- reader ---------------------------------------------------------------------------

TrainingLog read_training_log(const std::string& path) {
  Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (fd.get() < 0) fail_io(path, "open", errno);
  // Not a device or a FIFO, which may never end (O_NONBLOCK: opening a FIFO does not wait).
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) fail_io(path, "stat", errno);
  if (!S_ISREG(st.st_mode)) throw LogError(path + ": not a regular file");
  return parse_training_log(read_all(path, fd.get()), path);
}

TrainingLog parse_training_log(std::string_view text, const std::string& path) {
  TrainingLog log;
  log.path = path;
  bool torn = false;
  const std::vector<std::string_view> lines = split_lines(text, &torn);
  const std::size_t first_record = parse_header(path, lines, torn, &log.header);
  log.records.reserve(lines.size() - first_record);
  for (std::size_t i = first_record; i < lines.size(); ++i) {
    if (torn && i + 1 == lines.size()) {
      ++log.torn_lines;
      break;
    }
    std::string_view line = lines[i];
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string where = path + ":" + std::to_string(i + 1) + ": ";
    if (line.empty()) {
      log.bad_lines.push_back(where + "empty line");
      continue;
    }
    TrainingRecord record;
    const std::string problem = RecordParser(line).parse(&record);
    if (problem.empty()) {
      log.records.push_back(record);
    } else {
      log.bad_lines.push_back(where + problem);
    }
  }
  return log;
}

}  // namespace tacit::training
