#pragma once
// A learnt behaviour at run time: retrieve the nearest case, reuse its output (sec. III-B;
// revise and retain are skipped, as in the paper). This is what an agent calls every
// control period:
//
//   auto get_ball = tacit::cbr::LearntBehavior::load("deploy/casebases/get_object.csv");
//   tacit::cbr::Situation s{.robot = pose, .object1 = ball};
//   tacit::cbr::Decision d = get_ball.decide(s);   // d.output, d.case_id, d.distance
//
// decide() allocates nothing and throws nothing.

#include <cstdint>
#include <limits>
#include <string>

#include "tacit/cbr/behavior.hpp"
#include "tacit/cbr/case_base.hpp"
#include "tacit/cbr/retrieval.hpp"

namespace tacit::cbr {

struct Decision {
  Output output;              // the retrieved case's output (all zero if none)
  std::uint64_t case_id = 0;  // 0: no case (query not finite)
  double distance = std::numeric_limits<double>::infinity();  // scaled input units
  InputVector inputs;  // the input instance the case was retrieved for (paper units)
  bool valid() const { return case_id != 0; }
};

class LearntBehavior {
 public:
  // Throws CaseBaseError (naming `name`) if the case-base has no cases.
  explicit LearntBehavior(CaseBase cb, const std::string& name = "case-base");
  // Reads the file (CaseBaseError on any problem) and indexes it.
  static LearntBehavior load(const std::string& path);

  Behavior behavior() const { return cb_.behavior; }
  const CaseBase& case_base() const { return cb_; }
  // Cases still waiting for review: used like the others, but worth a warning at start-up.
  std::size_t unreviewed_conflicts() const { return cb_.count(ReviewFlag::kConflictUnreviewed); }

  Decision decide(const Situation& s) const noexcept {
    return decide(compute_inputs(cb_.behavior, s));
  }
  Decision decide(const InputVector& inputs) const noexcept;

 private:
  CaseBase cb_;
  NearestNeighborIndex index_;
};

}  // namespace tacit::cbr
