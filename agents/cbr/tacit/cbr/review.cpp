#include "tacit/cbr/review.hpp"

#include <istream>
#include <ostream>
#include <string>
#include <unordered_set>
#include <vector>

namespace tacit::cbr {
namespace {

enum class Decision { kKeep, kDrop, kUndecided };

// Applies per-case decisions (indexed like cb.cases) and updates the header's tallies.
ReviewSummary apply_decisions(CaseBase& cb, const std::vector<Decision>& decisions) {
  ReviewSummary s;
  std::vector<Case> kept;
  kept.reserve(cb.cases.size());
  for (std::size_t i = 0; i < cb.cases.size(); ++i) {
    Case& c = cb.cases[i];
    if (c.review == ReviewFlag::kConflictUnreviewed) {
      if (decisions[i] == Decision::kDrop) {
        ++s.dropped;
        continue;
      }
      if (decisions[i] == Decision::kKeep) {
        c.review = ReviewFlag::kConflictKept;
        ++s.kept;
      } else {
        ++s.undecided;
      }
    }
    kept.push_back(std::move(c));
  }
  cb.cases = std::move(kept);
  cb.reviewed_kept += s.kept;
  cb.reviewed_dropped += s.dropped;
  return s;
}

}  // namespace

std::optional<ReviewPolicy> parse_review_policy(std::string_view name) {
  if (name == "keep-all") return ReviewPolicy::kKeepAll;
  if (name == "drop-all") return ReviewPolicy::kDropAll;
  if (name == "keep-first") return ReviewPolicy::kKeepFirst;
  return std::nullopt;
}

ReviewSummary apply_review_policy(CaseBase& cb, ReviewPolicy policy) {
  std::vector<Decision> decisions(cb.cases.size(), Decision::kUndecided);
  std::unordered_set<std::uint64_t> staying;  // ids that are (so far) in the case-base
  for (std::size_t i = 0; i < cb.cases.size(); ++i) {
    const Case& c = cb.cases[i];
    if (c.review != ReviewFlag::kConflictUnreviewed) {
      staying.insert(c.id);
      continue;
    }
    switch (policy) {
      case ReviewPolicy::kKeepAll:
        decisions[i] = Decision::kKeep;
        break;
      case ReviewPolicy::kDropAll:
        decisions[i] = Decision::kDrop;
        break;
      case ReviewPolicy::kKeepFirst: {
        bool partner_stays = false;
        for (std::uint64_t p : c.conflicts_with) partner_stays = partner_stays || staying.count(p);
        decisions[i] = partner_stays ? Decision::kDrop : Decision::kKeep;
        break;
      }
    }
    if (decisions[i] == Decision::kKeep) staying.insert(c.id);
  }
  return apply_decisions(cb, decisions);
}

std::string describe_case(const CaseBase& cb, const Case& c) {
  std::string s = "case " + std::to_string(c.id) + ":";
  for (std::size_t k = 0; k < c.inputs.size && k < cb.inputs.size(); ++k) {
    s += (k ? ", " : " ") + cb.inputs[k].name + "=" + display_number(c.inputs[k]) + " " +
         cb.inputs[k].unit;
  }
  s += " -> forward=" + display_number(c.output.forward) +
       " strafe=" + display_number(c.output.strafe) + " turn=" + display_number(c.output.turn) +
       " action=" + std::to_string(c.output.action);
  return s;
}

ReviewSummary review_interactive(CaseBase& cb, std::istream& in, std::ostream& out) {
  std::vector<Decision> decisions(cb.cases.size(), Decision::kUndecided);
  const std::size_t total = cb.count(ReviewFlag::kConflictUnreviewed);
  std::size_t asked = 0;
  bool quit = false;
  for (std::size_t i = 0; i < cb.cases.size() && !quit; ++i) {
    const Case& c = cb.cases[i];
    if (c.review != ReviewFlag::kConflictUnreviewed) continue;
    ++asked;
    out << "\nconflict " << asked << " of " << total << ": similar input, different output\n";
    out << "  " << describe_case(cb, c) << '\n';
    for (std::uint64_t p : c.conflicts_with) {
      const std::size_t j = cb.find(p);
      if (j < cb.cases.size()) {
        out << "  vs " << describe_case(cb, cb.cases[j]) << '\n';
      } else {
        out << "  vs case " << p << " (no longer in the case-base)\n";
      }
    }
    for (;;) {
      out << "keep case " << c.id << "? [k]eep [d]rop [s]kip [q]uit: " << std::flush;
      std::string answer;
      if (!std::getline(in, answer)) {
        quit = true;
        out << '\n';
        break;
      }
      const char a = answer.empty() ? '\0' : answer.front();
      if (a == 'k' || a == 'K') {
        decisions[i] = Decision::kKeep;
      } else if (a == 'd' || a == 'D') {
        decisions[i] = Decision::kDrop;
      } else if (a == 'q' || a == 'Q') {
        quit = true;
      } else if (a != 's' && a != 'S') {
        out << "please answer k, d, s or q\n";
        continue;
      }
      break;
    }
  }
  return apply_decisions(cb, decisions);
}

}  // namespace tacit::cbr
