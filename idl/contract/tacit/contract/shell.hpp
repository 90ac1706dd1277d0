#pragma once
// What the process shells' main() functions share: the names they use for the contract and
// the clock, logging set up from --log-level, and the mapping of what a run throws to one
// line on stderr and the exit status (STYLE.md: exit non-zero with one clear line on bad
// input).

#include <chrono>
#include <exception>
#include <string>

#include "tacit/config.hpp"
#include "tacit/contract/dds.hpp"

namespace tacit::contract::shell {

namespace msg = tacit::msg;
namespace topics = tacit::contract::topics;
using Clock = std::chrono::steady_clock;

// spdlog at `log_level` (trace, debug, info, warn, error), each line tagged "[tag]".
void start_logging(const std::string& log_level, const std::string& tag);

// "<program>: <what>" on stderr.
void report_error(const char* program, const std::exception& e);

// Runs `body` and returns its status; what it throws becomes "<program>: <what>" on stderr
// and the status kExitBadInput for a ConfigError (bad input), 1 for anything else.
template <typename Body>
int run_reporting_errors(const char* program, Body&& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    report_error(program, e);
    return kExitBadInput;
  } catch (const std::exception& e) {
    report_error(program, e);
    return 1;
  }
}

}  // namespace tacit::contract::shell
