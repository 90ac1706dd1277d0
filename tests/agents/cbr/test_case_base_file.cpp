// The case-base file: round trip, atomic replacement, and one clear "file:line: problem"
// error for each kind of malformed file.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tacit/cbr/builder.hpp"
#include "tacit/cbr/case_base.hpp"

namespace tacit::cbr {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("tacit_cbr_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

CaseBase sample_case_base() {
  const std::vector<Sample> samples = {
      {InputVector{{100.125, -12.3456789012345, 0, 0}, 2}, Output{0.8, 0, -0.2, 0}},
      {InputVector{{102, -10, 0, 0}, 2}, Output{-0.6, 0.1, 0, 0}},
      {InputVector{{30, 179.99, 0, 0}, 2}, Output{0.3, 0, 0.1, 1}},
      {InputVector{{0.1 + 0.2, -180, 0, 0}, 2}, Output{1.0 / 3.0, -1, 1, 2}},
  };
  BuildOptions opt;
  opt.scales = {1, 0.5};
  opt.provenance = {"logs/a.csv (robot r2, 4 records)", "logs/b.csv (robot r2, source: demo)"};
  CaseBase cb = build_case_base(Behavior::kGetObject, samples, opt);
  cb.reviewed_kept = 1;
  cb.reviewed_dropped = 2;
  return cb;
}

std::string text_of(const CaseBase& cb) {
  std::ostringstream out;
  format_case_base(out, cb);
  return out.str();
}

CaseBase parse_text(const std::string& text) {
  std::istringstream in(text);
  return parse_case_base(in, "mem.csv");
}

void expect_same(const CaseBase& a, const CaseBase& b) {
  EXPECT_EQ(a.behavior, b.behavior);
  ASSERT_EQ(a.inputs.size(), b.inputs.size());
  for (std::size_t i = 0; i < a.inputs.size(); ++i) {
    EXPECT_EQ(a.inputs[i].name, b.inputs[i].name);
    EXPECT_EQ(a.inputs[i].unit, b.inputs[i].unit);
    EXPECT_EQ(a.inputs[i].angle, b.inputs[i].angle);
    EXPECT_EQ(a.inputs[i].scale, b.inputs[i].scale);
  }
  EXPECT_EQ(a.thresholds.input, b.thresholds.input);
  EXPECT_EQ(a.thresholds.output, b.thresholds.output);
  EXPECT_EQ(a.thresholds.null_epsilon, b.thresholds.null_epsilon);
  EXPECT_EQ(a.counts.raw, b.counts.raw);
  EXPECT_EQ(a.counts.filtered, b.counts.filtered);
  EXPECT_EQ(a.counts.clustered, b.counts.clustered);
  EXPECT_EQ(a.counts.conflicts, b.counts.conflicts);
  EXPECT_EQ(a.reviewed_kept, b.reviewed_kept);
  EXPECT_EQ(a.reviewed_dropped, b.reviewed_dropped);
  EXPECT_EQ(a.provenance, b.provenance);
  ASSERT_EQ(a.cases.size(), b.cases.size());
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    const Case &x = a.cases[i], &y = b.cases[i];
    EXPECT_EQ(x.id, y.id);
    ASSERT_EQ(x.inputs.size, y.inputs.size);
    for (std::size_t k = 0; k < x.inputs.size; ++k) EXPECT_EQ(x.inputs[k], y.inputs[k]);  // exact
    EXPECT_EQ(x.output, y.output);
    EXPECT_EQ(x.review, y.review);
    EXPECT_EQ(x.conflicts_with, y.conflicts_with);
  }
}

TEST(CaseBaseFile, RoundTripIsExact) {
  const CaseBase cb = sample_case_base();
  ASSERT_EQ(cb.count(ReviewFlag::kConflictUnreviewed), 2u);  // cases 1 and 2, each other's
  const std::string text = text_of(cb);
  expect_same(cb, parse_text(text));
  // And the text is what a person would expect to read.
  EXPECT_NE(text.find("# behavior: get_object\n"), std::string::npos);
  EXPECT_NE(text.find("# input: O_theta unit=deg angle=yes scale=0.5\n"), std::string::npos);
  EXPECT_NE(text.find("# thresholds: input=5 output=0.25 null_epsilon=0.05\n"), std::string::npos);
  EXPECT_NE(text.find("# log: logs/a.csv (robot r2, 4 records)\n"), std::string::npos);
  EXPECT_NE(text.find("id,O_rho,O_theta,forward,strafe,turn,action,review,conflicts_with\n"),
            std::string::npos);
  EXPECT_NE(text.find("2,102,-10,-0.6,0.1,0,0,conflict-unreviewed,1\n"), std::string::npos);
  EXPECT_NE(text.find(",0.8,0,-0.2,0,conflict-unreviewed,2\n"), std::string::npos) << text;
}

TEST(CaseBaseFile, EveryBehaviourRoundTrips) {
  for (Behavior b : kAllBehaviors) {
    CaseBase cb = CaseBase::for_behavior(b);
    Case c;
    c.id = 42;
    c.inputs.size = cb.inputs.size();
    for (std::size_t k = 0; k < c.inputs.size; ++k) c.inputs[k] = -10.5 * static_cast<double>(k);
    c.output = {0.25, -0.5, 0.75, 1};
    c.review = ReviewFlag::kConflictKept;
    c.conflicts_with = {3, 7};
    cb.cases.push_back(c);
    expect_same(cb, parse_text(text_of(cb)));
  }
}

TEST(CaseBaseFile, WriteReplacesAtomically) {
  TempDir dir;
  const std::string path = dir.file("get_object.csv");
  CaseBase first = sample_case_base();
  write_case_base(path, first);
  expect_same(first, read_case_base(path));

  // A reader holding the old file keeps seeing it whole while the new one is renamed in.
  std::ifstream old_reader(path);
  CaseBase second = first;
  second.cases.resize(1);
  write_case_base(path, second);
  expect_same(first, parse_case_base(old_reader, path));
  expect_same(second, read_case_base(path));

  // No temporary left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST(CaseBaseFile, FailedWriteLeavesTheOldFile) {
  TempDir dir;
  const std::string path = dir.file("cb.csv");
  const CaseBase cb = sample_case_base();
  write_case_base(path, cb);
  // Renaming a file over a non-empty directory fails: the write must throw and change
  // nothing that was there.
  const std::string blocked = dir.file("blocked");
  fs::create_directories(fs::path(blocked) / "inside");
  EXPECT_THROW(write_case_base(blocked, cb), CaseBaseError);
  EXPECT_TRUE(fs::is_directory(fs::path(blocked) / "inside"));
  expect_same(cb, read_case_base(path));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 2);  // cb.csv and blocked/, no temporary
}

// An agent configuration may name any path as a case-base: /dev/zero used to be read until
// memory ran out, a FIFO blocked the agent for ever.
TEST(CaseBaseFile, DevicesDirectoriesAndFifosAreRefusedUnread) {
  TempDir dir;
  const std::string fifo = dir.file("pipe.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), dir.path().string(), fifo}) {
    try {
      read_case_base(path);
      FAIL() << path << " was read";
    } catch (const CaseBaseError& e) {
      EXPECT_EQ(std::string(e.what()), path + ": not a regular file");
    }
  }
}

TEST(CaseBaseFile, MissingFileNamesThePath) {
  try {
    read_case_base("/nonexistent/dir/cb.csv");
    FAIL() << "expected CaseBaseError";
  } catch (const CaseBaseError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/dir/cb.csv: cannot open", 0), 0u)
        << e.what();
  }
}

// A valid file, then one mutation per case: the error names the right line and problem.
struct Malformed {
  std::string name;
  std::string from;  // replaced (first occurrence) ...
  std::string to;    // ... by this
  int line;
  std::string problem;  // substring of the message
};

const std::string kValid =
    "# tacit case-base v1\n"                                               // 1
    "# behavior: get_object\n"                                             // 2
    "# input: O_rho unit=cm angle=no scale=1\n"                            // 3
    "# input: O_theta unit=deg angle=yes scale=1\n"                        // 4
    "# thresholds: input=5 output=0.25 null_epsilon=0.05\n"                // 5
    "# counts: raw=10 filtered=8 clustered=3 conflicts=1\n"                // 6
    "# log: logs/a.csv\n"                                                  // 7
    "id,O_rho,O_theta,forward,strafe,turn,action,review,conflicts_with\n"  // 8
    "1,100,-12.5,0.8,0,-0.2,0,ok,-\n"                                      // 9
    "4,102,-10,-0.6,0.1,0,0,conflict-unreviewed,1\n"                       // 10
    "9,30,170,0.3,0,0.1,1,ok,-\n";                                         // 11

class MalformedFile : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedFile, OneClearErrorWithTheLine) {
  const Malformed& m = GetParam();
  std::string text = kValid;
  const std::size_t at = text.find(m.from);
  ASSERT_NE(at, std::string::npos) << m.from;
  text.replace(at, m.from.size(), m.to);
  try {
    parse_text(text);
    FAIL() << "expected CaseBaseError";
  } catch (const CaseBaseError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), m.line) << what;
    EXPECT_EQ(what.rfind("mem.csv:" + std::to_string(m.line) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(m.problem), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    CaseBaseFile, MalformedFile,
    ::testing::Values(
        Malformed{"version", "v1\n", "v2\n", 1, "not a tacit case-base v1"},
        Malformed{"behavior", "get_object\n", "get_ball\n", 2, "unknown behavior 'get_ball'"},
        Malformed{"input_name", "O_rho unit", "O_r unit", 3, "is O_rho, not O_r"},
        Malformed{"input_unit", "unit=cm", "unit=m", 3, "unit must be unit=cm"},
        Malformed{"input_angle", "angle=yes", "angle=no", 4, "must be angle=yes"},
        Malformed{"scale", "deg angle=yes scale=1", "deg angle=yes scale=0", 4, "scale=0"},
        // Retrieval divides by the scale: a tiny one (or a huge input) made the distances
        // infinite and the case-base, though read, could not be indexed.
        Malformed{"scale_tiny", "cm angle=no scale=1", "cm angle=no scale=1e-300", 3,
                  "scale=1e-300 is not a number in [0.001, 1e+06]"},
        Malformed{"input_huge", "1,100,", "1,1e300,", 9, "O_rho 1e300 is outside [-1e+06, 1e+06]"},
        Malformed{"missing_input", "# input: O_theta unit=deg angle=yes scale=1\n", "", 7,
                  "declares 1 inputs"},
        Malformed{"missing_thresholds", "# thresholds: input=5 output=0.25 null_epsilon=0.05\n", "",
                  7, "no 'thresholds:' line"},
        Malformed{"threshold_field", "output=0.25", "outptu=0.25", 5, "unknown field 'outptu'"},
        Malformed{"counts_value", "raw=10", "raw=ten", 6, "raw=ten is not a count"},
        Malformed{"header_key", "# log:", "# lgo:", 7, "unknown header key 'lgo'"},
        Malformed{"columns", "forward,strafe", "fwd,strafe", 8, "bad column line"},
        Malformed{"field_count", "0.8,0,-0.2,0,ok,-", "0.8,0,-0.2,ok,-", 9,
                  "expected 9 fields, got 8"},
        Malformed{"id", "1,100,", "x,100,", 9, "case id 'x'"},
        Malformed{"id_zero", "1,100,", "0,100,", 9, "case id '0'"},
        Malformed{"number", "1,100,", "1,1e0x,", 9, "O_rho '1e0x' is not a finite number"},
        Malformed{"nan", "1,100,", "1,nan,", 9, "is not a finite number"},
        Malformed{"angle_range", "30,170,", "30,270,", 11, "outside [-180, 180]"},
        Malformed{"axis_range", "-0.6,0.1", "-1.6,0.1", 10, "forward '-1.6'"},
        Malformed{"action", "0.1,1,ok", "0.1,3,ok", 11, "action '3'"},
        Malformed{"review", "conflict-unreviewed", "conflict", 10, "review 'conflict'"},
        Malformed{"partners", "conflict-unreviewed,1", "conflict-unreviewed,1;x", 10,
                  "conflicts_with '1;x'"},
        Malformed{"ok_with_partners", "0,ok,-", "0,ok,4", 9, "review 'ok' but conflicts_with"},
        Malformed{"conflict_no_partner", "conflict-unreviewed,1", "conflict-unreviewed,-", 10,
                  "must list the cases"},
        Malformed{"duplicate_id", "9,30,", "4,30,", 11, "duplicate case id 4"},
        Malformed{"no_table",
                  "id,O_rho,O_theta,forward,strafe,turn,action,review,conflicts_with\n1,100,-12.5,"
                  "0.8,0,-0.2,0,ok,-\n4,102,-10,-0.6,0.1,0,0,conflict-unreviewed,1\n9,30,170,0.3,"
                  "0,0.1,1,ok,-\n",
                  "", 7, "no case table"}),
    [](const ::testing::TestParamInfo<Malformed>& p) { return p.param.name; });

TEST(CaseBaseFile, EmptyFile) {
  try {
    parse_text("");
    FAIL();
  } catch (const CaseBaseError& e) {
    EXPECT_NE(std::string(e.what()).find("empty file"), std::string::npos);
  }
}

TEST(CaseBaseFile, ToleratesCrLfAndBlankLines) {
  std::string text;
  for (char c : kValid) {
    if (c == '\n') text += '\r';
    text += c;
  }
  text += "\n\n";
  const CaseBase cb = parse_text(text);
  EXPECT_EQ(cb.cases.size(), 3u);
  EXPECT_EQ(cb.cases[1].conflicts_with, (std::vector<std::uint64_t>{1}));
}

}  // namespace
}  // namespace tacit::cbr
