// libFuzzer target: a case-base file (deploy/casebases/*.csv). Any input either parses or
// is a CaseBaseError. A case-base that parses must write out and read back to the same
// cases, and index and answer a retrieval like the agent's.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tacit/cbr/case_base.hpp"
#include "tacit/cbr/learnt_behavior.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace cbr = tacit::cbr;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  cbr::CaseBase cb;
  try {
    cb = cbr::parse_case_base(in, "fuzz.csv");
  } catch (const cbr::CaseBaseError&) {
    return 0;
  }
  std::ostringstream out;
  cbr::format_case_base(out, cb);
  std::istringstream again(out.str());
  const cbr::CaseBase back = cbr::parse_case_base(again, "rewritten.csv");  // must not throw
  if (back.cases.size() != cb.cases.size()) __builtin_trap();
  for (std::size_t i = 0; i < cb.cases.size(); ++i) {
    if (back.cases[i].id != cb.cases[i].id || !(back.cases[i].output == cb.cases[i].output)) {
      __builtin_trap();
    }
  }
  if (cb.cases.empty()) return 0;
  const cbr::LearntBehavior behavior(std::move(cb), "fuzz.csv");
  cbr::Situation s;
  s.robot = {0.1, -0.2, 0.5};
  s.object1 = {0.4, 0.3};
  s.object2 = {-0.5, 0.2};
  s.theta_ref_rad = 0;
  const cbr::Decision d = behavior.decide(s);
  if (!d.valid()) __builtin_trap();  // a finite query always retrieves a case
  return 0;
}
