#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "tacit/training/training_log.hpp"

namespace tacit::training {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "tacit_log_XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

TrainingLogHeader make_header() {
  TrainingLogHeader h;
  h.robot = "r2";
  h.behavior = "get_object";
  h.bindings = {{"object", "ball"}, {"reference", "sideline"}};
  h.source = "demonstrator seed=3";
  return h;
}

// Every field distinct and awkward (not exactly representable in decimal, negative, tiny).
TrainingRecord make_record(std::uint64_t seq) {
  TrainingRecord r;
  r.seq = seq;
  r.stamp_s = 0.1 * static_cast<double>(seq);
  r.episode = 4000000000u;
  r.robot = {0.1 + 1e-12, -0.7000000000000001, std::nextafter(kPi, 0.0)};
  r.position_sigma_m = 0.0123456789012345;
  r.holding_ball = true;
  r.ball = {true, 1.0 / 3.0, -2.0 / 3.0};
  r.ball_age_s = 1e-300;
  r.nearest_teammate = {false, 0.25, -0.125};
  r.nearest_opponent = {true, -0.9999999999999999, 0.3};
  r.own_goal = {true, -1.0, 0.0};
  r.enemy_goal = {false, 1.0, -0.0};
  r.sideline_ref_rad = kPi;
  r.forward = 1.0;
  r.strafe = -1.0;
  r.turn = 0.30000000000000004;
  r.action = 2;
  return r;
}

void expect_same(const TrainingRecord& a, const TrainingRecord& b) {
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.stamp_s, b.stamp_s);
  EXPECT_EQ(a.episode, b.episode);
  EXPECT_EQ(a.robot.x, b.robot.x);
  EXPECT_EQ(a.robot.y, b.robot.y);
  EXPECT_EQ(a.robot.theta, b.robot.theta);
  EXPECT_EQ(a.position_sigma_m, b.position_sigma_m);
  EXPECT_EQ(a.holding_ball, b.holding_ball);
  auto same_object = [](const ObjectState& x, const ObjectState& y, const char* what) {
    EXPECT_EQ(x.valid, y.valid) << what;
    EXPECT_EQ(x.x_m, y.x_m) << what;
    EXPECT_EQ(x.y_m, y.y_m) << what;
  };
  same_object(a.ball, b.ball, "ball");
  EXPECT_EQ(a.ball_age_s, b.ball_age_s);
  same_object(a.nearest_teammate, b.nearest_teammate, "teammate");
  same_object(a.nearest_opponent, b.nearest_opponent, "opponent");
  same_object(a.own_goal, b.own_goal, "own goal");
  same_object(a.enemy_goal, b.enemy_goal, "enemy goal");
  EXPECT_EQ(a.sideline_ref_rad, b.sideline_ref_rad);
  EXPECT_EQ(a.forward, b.forward);
  EXPECT_EQ(a.strafe, b.strafe);
  EXPECT_EQ(a.turn, b.turn);
  EXPECT_EQ(a.action, b.action);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

void append_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out << text;
}

std::string column_line() {
  std::string out;
  for (std::size_t i = 0; i < kColumns.size(); ++i) out += (i ? "," : "") + kColumns[i];
  return out;
}

// A valid header, in the writer's own words.
std::string header_text() {
  return "# tacit training log v1\n# robot: r2\n# behavior: get_object\n# bindings: object=ball\n"
         "# source: test\n# units: m, rad, s\n" +
         column_line() + "\n";
}

std::string message_of(const std::string& path) {
  try {
    read_training_log(path);
  } catch (const LogError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TrainingLog, RoundTripsEveryField) {
  TempDir dir;
  const std::string path = dir.file("a.csv");
  const TrainingLogHeader header = make_header();
  {
    TrainingLogWriter w(path, header);
    for (std::uint64_t i = 1; i <= 3; ++i) ASSERT_TRUE(w.append(make_record(i)));
    TrainingRecord plain;  // all defaults
    plain.seq = 4;
    ASSERT_TRUE(w.append(plain));
    EXPECT_EQ(w.written(), 4u);
    EXPECT_EQ(w.failed(), 0u);
  }
  const TrainingLog log = read_training_log(path);
  EXPECT_EQ(log.path, path);
  EXPECT_EQ(log.header.version, 1);
  EXPECT_EQ(log.header.robot, "r2");
  EXPECT_EQ(log.header.behavior, "get_object");
  EXPECT_EQ(log.header.bindings, header.bindings);
  EXPECT_EQ(log.header.source, "demonstrator seed=3");
  EXPECT_EQ(log.torn_lines, 0);
  EXPECT_TRUE(log.bad_lines.empty()) << log.bad_lines.front();
  ASSERT_EQ(log.records.size(), 4u);
  for (std::uint64_t i = 1; i <= 3; ++i) expect_same(log.records[i - 1], make_record(i));
  TrainingRecord plain;
  plain.seq = 4;
  expect_same(log.records[3], plain);

  // A person can read it: the header and the column line are there verbatim, and short
  // numbers stay short.
  const std::string text = slurp(path);
  EXPECT_EQ(text.rfind("# tacit training log v1\n# robot: r2\n# behavior: get_object\n", 0), 0u);
  EXPECT_NE(text.find("# bindings: object=ball reference=sideline\n"), std::string::npos);
  EXPECT_NE(text.find("\n" + column_line() + "\n"), std::string::npos);
  EXPECT_NE(text.find("\n1,0.1,4000000000,"), std::string::npos) << text;
}

TEST(TrainingLog, WriterRefusesUnreadableRecordsAndHeaders) {
  TempDir dir;
  const std::string path = dir.file("a.csv");
  {
    TrainingLogWriter w(path, make_header());
    TrainingRecord r = make_record(1);
    r.ball.x_m = std::nan("");
    EXPECT_FALSE(w.append(r));
    r = make_record(1);
    r.action = 3;
    EXPECT_FALSE(w.append(r));
    EXPECT_EQ(w.failed(), 2u);
    EXPECT_TRUE(w.append(make_record(1)));
  }
  const TrainingLog log = read_training_log(path);
  EXPECT_EQ(log.records.size(), 1u);
  EXPECT_TRUE(log.bad_lines.empty());

  TrainingLogHeader h = make_header();
  h.robot = "r 2";
  EXPECT_THROW(TrainingLogWriter(dir.file("b.csv"), h), LogError);
  h = make_header();
  h.source = "two\nlines";
  EXPECT_THROW(TrainingLogWriter(dir.file("c.csv"), h), LogError);
  EXPECT_FALSE(fs::exists(dir.file("b.csv")));
}

TEST(TrainingLog, HeaderErrorsNameFileAndLine) {
  TempDir dir;
  const std::string path = dir.file("h.csv");
  const std::string cols = column_line() + "\n";
  struct Case {
    std::string text;
    std::string expected;  // "path:line: ..." prefix plus a word of the problem
  };
  const Case cases[] = {
      {"", ":1: empty file"},
      {"seq,stamp_s\n", ":1: not a tacit training log"},
      {"# tacit training log v2\n# robot: r\n# behavior: b\n" + cols, ":1: unsupported version 2"},
      {"# tacit training log v1\n# robot: r2\n# colour: red\n" + cols, ":3: unknown header key"},
      {"# tacit training log v1\n# robot: r2\n# robot: r3\n" + cols, ":3: duplicate header key"},
      {"# tacit training log v1\n# robot: r2\n" + cols, ":3: header has no '# behavior:'"},
      {"# tacit training log v1\n# behavior: b\n# robot:\n" + cols, ":3: robot is empty"},
      {"# tacit training log v1\n# robot: r2\n# behavior: b\n# bindings: object\n" + cols,
       ":4: binding 'object' is not name=value"},
      {"# tacit training log v1\n# robot: r2\n# behavior: b\nseq,stamp_s,episode\n",
       ":4: expected a '# key: value' header line or the column line"},
      {"# tacit training log v1\n# robot: r2\n# behavior: b\n",
       ":3: header ends without the column line"},
      {"# tacit training log v1\n# robot: r2\n# beh", ":3: header cut short"},
  };
  for (const Case& c : cases) {
    write_text(path, c.text);
    const std::string msg = message_of(path);
    EXPECT_EQ(msg.rfind(path + c.expected, 0), 0u) << "text:\n" << c.text << "\ngot: " << msg;
  }
  EXPECT_EQ(message_of(dir.file("missing.csv")).rfind(dir.file("missing.csv") + ": open", 0), 0u);
}

// tacit-casebase build names its logs on the command line: /dev/zero used to be read until
// memory ran out, a FIFO blocked for ever.
TEST(TrainingLog, DevicesDirectoriesAndFifosAreRefusedUnread) {
  TempDir dir;
  const std::string fifo = dir.file("pipe.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), fifo}) {
    EXPECT_EQ(message_of(path), path + ": not a regular file");
  }
}

// The in-memory reader (the fuzz target's entry point) is the file reader.
TEST(TrainingLog, ParsingTextIsReadingTheFile) {
  TempDir dir;
  const std::string path = dir.file("m.csv");
  const std::string text = "# tacit training log v1\n# robot: r2\n# behavior: b\n" + column_line() +
                           "\n1,0.1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\nbad\n";
  write_text(path, text);
  const TrainingLog from_file = read_training_log(path);
  const TrainingLog from_text = parse_training_log(text, path);
  EXPECT_EQ(from_text.records.size(), 1u);
  EXPECT_EQ(from_text.records.size(), from_file.records.size());
  EXPECT_EQ(from_text.bad_lines, from_file.bad_lines);
  EXPECT_EQ(from_text.header.robot, "r2");
}

TEST(TrainingLog, TornLastLineIsCountedAndSkipped) {
  TempDir dir;
  const std::string path = dir.file("t.csv");
  {
    TrainingLogWriter w(path, make_header());
    ASSERT_TRUE(w.append(make_record(1)));
    ASSERT_TRUE(w.append(make_record(2)));
  }
  // What a crash inside write(2) leaves: the start of record 3, no newline.
  std::string third;
  {
    const std::string full = slurp(path);
    const std::size_t last = full.rfind('\n', full.size() - 2);
    third = full.substr(last + 1);  // record 2's line, reused for its shape
  }
  append_text(path, third.substr(0, third.size() / 2));
  TrainingLog log = read_training_log(path);
  EXPECT_EQ(log.torn_lines, 1);
  EXPECT_TRUE(log.bad_lines.empty());
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.records[1].seq, 2u);

  // Even a complete-looking record without its newline is torn: it may be cut mid-number.
  write_text(path, header_text() + third.substr(0, third.size() - 1));
  log = read_training_log(path);
  EXPECT_EQ(log.torn_lines, 1);
  EXPECT_TRUE(log.records.empty());
}

TEST(TrainingLog, MalformedLinesAreSkippedAndListed) {
  TempDir dir;
  const std::string path = dir.file("b.csv");
  {
    TrainingLogWriter w(path, make_header());
    ASSERT_TRUE(w.append(make_record(1)));
  }
  const std::string good = slurp(path).substr(slurp(path).rfind('\n', slurp(path).size() - 2) + 1);
  auto with_field = [&](std::size_t column, const std::string& value) {
    std::string line = good.substr(0, good.size() - 1);
    std::size_t start = 0;
    for (std::size_t i = 0; i < column; ++i) start = line.find(',', start) + 1;
    const std::size_t end = line.find(',', start);
    line.replace(start, end == std::string::npos ? std::string::npos : end - start, value);
    return line + "\n";
  };
  append_text(path, "1,2,3\n");                                 // line 9: too few fields
  append_text(path, with_field(3, "abc"));                      // line 10: robot_x_m not a number
  append_text(path, with_field(4, "nan"));                      // line 11: not finite
  append_text(path, with_field(5, "inf"));                      // line 12: not finite
  append_text(path, with_field(7, "2"));                        // line 13: holding_ball not a flag
  append_text(path, with_field(28, "7"));                       // line 14: action out of range
  append_text(path, with_field(25, "1.5"));                     // line 15: forward outside [-1, 1]
  append_text(path, with_field(0, "-1"));                       // line 16: seq negative
  append_text(path, with_field(3, "1.0x"));                     // line 17: trailing junk
  append_text(path, "\n");                                      // line 18: empty
  append_text(path, good.substr(0, good.size() - 1) + ",0\n");  // line 19: one field too many
  append_text(path, with_field(2, "4294967296"));               // line 20: episode beyond uint32
  append_text(path, with_field(0, "2"));                        // line 21: good

  const TrainingLog log = read_training_log(path);
  EXPECT_EQ(log.torn_lines, 0);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.records[0].seq, 1u);
  EXPECT_EQ(log.records[1].seq, 2u);
  ASSERT_EQ(log.bad_lines.size(), 12u);
  for (std::size_t i = 0; i < log.bad_lines.size(); ++i) {
    const std::string prefix = path + ":" + std::to_string(9 + i) + ": ";
    EXPECT_EQ(log.bad_lines[i].rfind(prefix, 0), 0u) << log.bad_lines[i];
  }
  EXPECT_NE(log.bad_lines[0].find("3 fields, expected 29"), std::string::npos);
  EXPECT_NE(log.bad_lines[1].find("robot_x_m"), std::string::npos) << log.bad_lines[1];
  EXPECT_NE(log.bad_lines[2].find("not finite"), std::string::npos) << log.bad_lines[2];
  EXPECT_NE(log.bad_lines[5].find("column 'action': '7' is not 0, 1 or 2"), std::string::npos)
      << log.bad_lines[5];
  EXPECT_NE(log.bad_lines[11].find("column 'episode'"), std::string::npos) << log.bad_lines[11];
}

TEST(TrainingLog, AppendsToAMatchingLog) {
  TempDir dir;
  const std::string path = dir.file("a.csv");
  {
    TrainingLogWriter w(path, make_header());
    ASSERT_TRUE(w.append(make_record(1)));
  }
  {
    TrainingLogHeader h = make_header();
    h.source = "keyboard";  // a new session by another trainer: fine
    TrainingLogWriter w(path, h);
    ASSERT_TRUE(w.append(make_record(2)));
  }
  const TrainingLog log = read_training_log(path);
  EXPECT_EQ(log.header.source, "demonstrator seed=3");  // the first session's header stays
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.records[1].seq, 2u);
  const std::string text = slurp(path);
  EXPECT_EQ(text.find("# robot"), text.rfind("# robot"));  // one header only

  TrainingLogHeader other = make_header();
  other.robot = "r3";
  EXPECT_THROW(TrainingLogWriter(path, other), LogError);
  other = make_header();
  other.behavior = "go_sideline";
  EXPECT_THROW(TrainingLogWriter(path, other), LogError);
  other = make_header();
  other.bindings["object"] = "enemy_goal";
  EXPECT_THROW(TrainingLogWriter(path, other), LogError);
  EXPECT_EQ(slurp(path), text);  // refused appends change nothing

  write_text(dir.file("junk.csv"), "hello\n");
  EXPECT_THROW(TrainingLogWriter(dir.file("junk.csv"), make_header()), LogError);
  EXPECT_THROW(TrainingLogWriter(dir.file("no/such/dir.csv"), make_header()), LogError);
}

TEST(TrainingLog, AppendAfterTornLineStartsAFreshLine) {
  TempDir dir;
  const std::string path = dir.file("a.csv");
  {
    TrainingLogWriter w(path, make_header());
    ASSERT_TRUE(w.append(make_record(1)));
  }
  append_text(path, "2,0.2,4000");  // torn record 2
  {
    TrainingLogWriter w(path, make_header());
    ASSERT_TRUE(w.append(make_record(3)));
  }
  const TrainingLog log = read_training_log(path);
  EXPECT_EQ(log.torn_lines, 0);
  ASSERT_EQ(log.bad_lines.size(), 1u);  // the terminated fragment
  EXPECT_EQ(log.bad_lines[0].rfind(path + ":9: ", 0), 0u) << log.bad_lines[0];
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.records[0].seq, 1u);
  expect_same(log.records[1], make_record(3));
}

// The real thing: a recorder process killed with SIGKILL at an arbitrary moment.
TEST(TrainingLog, SurvivesKillNineMidRun) {
  TempDir dir;
  const std::string path = dir.file("crash.csv");
  for (int round = 0; round < 5; ++round) {
    std::error_code ec;
    fs::remove(path, ec);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        TrainingLogWriter w(path, make_header());
        for (std::uint64_t seq = 1;; ++seq) {
          if (!w.append(make_record(seq))) ::_exit(3);
        }
      } catch (...) {
        ::_exit(4);
      }
    }
    // Kill it once it is well into the run (a few hundred records), at a moment that varies.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    struct stat st {};
    while ((::stat(path.c_str(), &st) != 0 || st.st_size < 100000 + round * 37000) &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child exited early with " << WEXITSTATUS(status);
    ASSERT_EQ(WTERMSIG(status), SIGKILL);

    TrainingLog log = read_training_log(path);
    EXPECT_TRUE(log.bad_lines.empty()) << log.bad_lines.front();
    EXPECT_LE(log.torn_lines, 1);
    ASSERT_GT(log.records.size(), 100u);
    for (std::size_t i = 0; i < log.records.size(); ++i) {
      ASSERT_EQ(log.records[i].seq, i + 1) << "gap at record " << i;
    }
    expect_same(log.records.back(), make_record(log.records.size()));

    // The next session appends after whatever the crash left.
    const std::uint64_t next = log.records.size() + 1;
    {
      TrainingLogWriter w(path, make_header());
      ASSERT_TRUE(w.append(make_record(next)));
    }
    // A torn line becomes a bad line, unless all it lacked was its newline (then it is a
    // whole record again): either way nothing is lost or invented.
    const std::size_t before = log.records.size() + static_cast<std::size_t>(log.torn_lines);
    log = read_training_log(path);
    EXPECT_EQ(log.torn_lines, 0);
    EXPECT_EQ(log.records.size() + log.bad_lines.size(), before + 1);
    ASSERT_EQ(log.records.back().seq, next);
  }
}

}  // namespace
}  // namespace tacit::training
