#pragma once
// Supervised verification (sec. III-D): a person keeps or drops each case marked
// conflict-unreviewed. Kept cases become conflict-kept; dropped cases leave the case-base.

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "tacit/cbr/case_base.hpp"

namespace tacit::cbr {

enum class ReviewPolicy {
  kKeepAll,    // keep every conflict
  kDropAll,    // drop every conflict
  kKeepFirst,  // in file (= log) order, keep a conflict only if none of the cases it
               // conflicts with has been kept before it: of each group of mutually
               // conflicting cases the first one seen stays
};
std::optional<ReviewPolicy> parse_review_policy(std::string_view name);  // "keep-all", ...

struct ReviewSummary {
  std::size_t kept = 0;
  std::size_t dropped = 0;
  std::size_t undecided = 0;  // left conflict-unreviewed (interactive quit or end of input)
};

ReviewSummary apply_review_policy(CaseBase& cb, ReviewPolicy policy);

// Asks about each unreviewed conflict on `out` (showing the case and the cases it
// conflicts with) and reads one answer a line from `in`: k(eep), d(rop), s(kip) or q(uit).
// End of input counts as quit. Decisions made so far are applied.
ReviewSummary review_interactive(CaseBase& cb, std::istream& in, std::ostream& out);

// "case 7: O_rho=36 cm, O_theta=-10 deg -> forward=-0.6 strafe=0.1 turn=0 action=0"
std::string describe_case(const CaseBase& cb, const Case& c);

}  // namespace tacit::cbr
