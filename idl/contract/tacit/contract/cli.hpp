#pragma once
// The process shells' command lines, parsed one way (STYLE.md: exit non-zero with one clear
// line on bad input): a misspelt flag, a missing value or a --log-level spdlog does not know
// is one line on stderr, "<program>: <what> (see --help)", and exit kExitBadInput, not CLI11's
// two lines and its own status (105-109). Header only: each shell links CLI11 itself.

#include <spdlog/fmt/fmt.h>

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tacit/config.hpp"

namespace tacit::contract::cli {

// spdlog's level names; an unknown one would silently turn logging off.
inline const std::vector<std::string>& log_levels() {
  static const std::vector<std::string> levels = {"trace", "debug",    "info", "warn",
                                                  "error", "critical", "off"};
  return levels;
}

// --log-level into `level` (whose value is the default), checked against log_levels().
inline CLI::Option* add_log_level(CLI::App& app, std::string& level) {
  return app.add_option("--log-level", level, "trace, debug, info, warn, error, critical or off")
      ->check(CLI::IsMember(log_levels()))
      ->capture_default_str();
}

// Parses the command line. Returns the status to exit with (0 after --help, kExitBadInput
// after one line on stderr) or nothing when the program goes on.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv, const char* program) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "{}: {} (see --help)\n", program, e.what());
    return kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace tacit::contract::cli
