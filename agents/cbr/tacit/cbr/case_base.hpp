#pragma once
// A behaviour's case-base (sec. III-C/D) and its plain-text file.
//
// File layout (one case a line, paper units; '#' header lines first):
//   # tacit case-base v1
//   # behavior: get_object
//   # input: O_rho unit=cm angle=no scale=1          (one line per input, Table I order)
//   # input: O_theta unit=deg angle=yes scale=1
//   # thresholds: input=5 output=0.25 null_epsilon=0.05
//   # counts: raw=612 filtered=580 clustered=52 conflicts=4
//   # reviewed: kept=1 dropped=3                      (conflicts decided by `review`)
//   # log: logs/get_object.csv (robot r2, ...)        (provenance; zero or more, free text)
//   # outputs: ...                                    (a reminder for the reader; ignored)
//   id,O_rho,O_theta,forward,strafe,turn,action,review,conflicts_with
//   1,35.2,-12.5,0.8,0,-0.2,0,conflict-unreviewed,7
//   7,36,-10,-0.6,0.1,0,0,conflict-unreviewed,1
//
// `scale` divides an input before retrieval's Euclidean distance (the clustering
// thresholds work on unscaled paper units, as in the paper). `conflicts_with` lists the
// ids of the other cases (earlier or later) whose input is similar but whose output is not
// ('-' for none, ids separated by ';'); the builder marks both cases of each such pair.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "tacit/cbr/behavior.hpp"

namespace tacit::cbr {

// Bad case-base file or I/O failure. what() is "file:line: problem" (or "file: problem"
// when no line applies).
class CaseBaseError : public std::runtime_error {
 public:
  CaseBaseError(const std::string& file, int line, const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// A behaviour's output: the motion command, normalised like joystick axes.
struct Output {
  double forward = 0;  // [-1, 1]
  double strafe = 0;   // [-1, 1]
  double turn = 0;     // [-1, 1]
  int action = 0;      // 0 none, 1 kick, 2 pass
  friend bool operator==(const Output&, const Output&) = default;
};
inline constexpr int kMaxAction = 2;

enum class ReviewFlag {
  kOk,                  // no conflict
  kConflictUnreviewed,  // similar input, different output: waiting for a person
  kConflictKept,        // a person (or policy) looked at the conflict and kept the case
};
std::string_view review_flag_name(ReviewFlag f);  // "ok", "conflict-unreviewed", ...

struct Case {
  std::uint64_t id = 0;  // unique within the case-base, > 0
  InputVector inputs;    // paper units; angle inputs in [-180, 180)
  Output output;
  ReviewFlag review = ReviewFlag::kOk;
  std::vector<std::uint64_t> conflicts_with;  // the other side's case ids (see file comment)
};

// Bounds that keep retrieval's scaled distances finite (a case-base outside them is refused
// with its line): input scales, and the magnitude of any input value (cm or deg).
inline constexpr double kMinInputScale = 1e-3;
inline constexpr double kMaxInputScale = 1e6;
inline constexpr double kMaxInputMagnitude = 1e6;

struct InputColumn {
  std::string name;
  std::string unit;
  bool angle = false;
  double scale = 1;  // retrieval divides the input by this (> 0)
};

struct Thresholds {
  double input = 5;            // cm / deg, Chebyshev over inputs (sec. III-D)
  double output = 0.25;        // 25 % of the axes' maximum (1), Chebyshev over outputs
  double null_epsilon = 0.05;  // an axis is "null" when |x| < this (joystick dead-zone residue)
};

// How many cases survived each stage of the build (sec. III-D).
struct StageCounts {
  std::size_t raw = 0;        // samples taken from the logs
  std::size_t filtered = 0;   // after dropping null outputs
  std::size_t clustered = 0;  // after clustering (the cases written)
  std::size_t conflicts = 0;  // of those, marked for supervised verification
};

struct CaseBase {
  Behavior behavior = Behavior::kGetObject;
  std::vector<InputColumn> inputs;  // Table I order, with the retrieval scales
  Thresholds thresholds;
  StageCounts counts;
  std::size_t reviewed_kept = 0;
  std::size_t reviewed_dropped = 0;
  std::vector<std::string> provenance;  // one line per source log
  std::vector<Case> cases;

  // An empty case-base for `b` with Table I's inputs, each with scale 1.
  static CaseBase for_behavior(Behavior b);
  std::size_t count(ReviewFlag f) const;
  // Index into `cases` of the case with this id, or cases.size().
  std::size_t find(std::uint64_t id) const;
};

// Reads and checks a case-base. Throws CaseBaseError naming the file and line; a path that
// is not a regular file, or a file over kMaxCaseBaseFileBytes, is refused before reading.
inline constexpr std::uintmax_t kMaxCaseBaseFileBytes = std::uintmax_t{64} << 20;
CaseBase read_case_base(const std::string& path);
// `name` is what errors call the stream (normally its path).
CaseBase parse_case_base(std::istream& in, const std::string& name);

// Writes to a temporary file beside `path`, fsyncs it and renames it over `path`, so a
// crash leaves either the old or the new file, never a torn one. Throws CaseBaseError.
void write_case_base(const std::string& path, const CaseBase& cb);
void format_case_base(std::ostream& out, const CaseBase& cb);

// Shortest text that reads back to exactly `v`.
std::string format_number(double v);

// `v` for a person to read (tacit-casebase show, stats and review): at most 3 decimals, no
// trailing zeros, no "-0". A file keeps format_number's every digit; an angle stored in
// degrees reads -1.1899999999999977 there.
std::string display_number(double v);

}  // namespace tacit::cbr
