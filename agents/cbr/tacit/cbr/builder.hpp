#pragma once
// Case-base extraction (sec. III-D): raw (input, output) samples in log order -> drop
// null outputs -> greedy in-order Chebyshev clustering -> cases, with each pair whose inputs
// are similar but whose outputs are not marked for supervised review, both of them.
//
// The paper's words, made exact here:
//  * "null output": every axis |x| < null_epsilon (0.05, the residue a joystick leaves
//    inside its dead zone) and no action. Strict <.
//  * "similar": Chebyshev distance (Eq. 1) *lower than* the threshold, i.e. strict <.
//    Two cases exactly 5 cm apart are not similar. Inputs are compared unscaled, in the
//    paper's cm and degrees (angles the short way round: 350 deg and 10 deg are 20 apart).
//  * Outputs: Chebyshev over (forward, strafe, turn); a different action counts as
//    kActionMismatchDistance (2, the largest possible axis difference), so cases that kick
//    and cases that do not are never merged.
//  * Clustering: take the first remaining case C0; for every later remaining case Cn with
//    input distance < input threshold: if the output distance < output threshold, remove
//    Cn; otherwise keep Cn and mark Cn and C0 conflicts with each other. Then take the next
//    remaining case (conflicts included) as C0, and so on to the end. Order matters: the
//    first case of a group represents it. A conflict that a later C0 removes (it shares that
//    C0's output) is struck from the lists of the cases it clashed with, and a case whose
//    list is then empty is no conflict: every listed partner is in the case-base.
//  * Why both sides: the first case of a group is no more right than a later one that
//    clashes with it (it may stand for fewer samples, or come from a run in which the
//    robot's belief was off); marking only the later one left a person (or a review policy)
//    no way to drop the first.

#include <cstdint>
#include <span>
#include <vector>

#include "tacit/cbr/case_base.hpp"

namespace tacit::cbr {

inline constexpr double kActionMismatchDistance = 2.0;

struct Sample {
  InputVector inputs;  // paper units, from compute_inputs()
  Output output;
  std::uint64_t id = 0;  // the case id if it survives; 0: its 1-based position in the samples
};

bool is_null_output(const Output& o, double null_epsilon);

// Chebyshev distance over inputs in paper units; angle columns wrap.
double input_distance(const InputVector& a, const InputVector& b,
                      std::span<const InputColumn> columns);
// Chebyshev distance over the axes, or kActionMismatchDistance if the actions differ.
double output_distance(const Output& a, const Output& b);

struct BuildOptions {
  Thresholds thresholds;
  std::vector<double> scales;           // per input, for retrieval; empty: all 1
  std::vector<std::string> provenance;  // copied into the header
};

// Builds a case-base from samples in log order. A case's id is its sample's id (which
// must then increase strictly along `samples`; std::invalid_argument otherwise) or else its
// 1-based position in `samples`, so a case can be traced back to its log record.
CaseBase build_case_base(Behavior b, std::span<const Sample> samples, const BuildOptions& options);

struct InputRange {
  double min = 0;
  double max = 0;
};
// Per-input min/max over the cases (all zero for an empty case-base).
std::vector<InputRange> input_ranges(const CaseBase& cb);

}  // namespace tacit::cbr
