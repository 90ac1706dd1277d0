#include "tacit/contract/shell.hpp"

#include <fmt/core.h>
#include <spdlog/spdlog.h>

namespace tacit::contract::shell {

void start_logging(const std::string& log_level, const std::string& tag) {
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("[%H:%M:%S.%e] [" + tag + "] [%l] %v");
}

void report_error(const char* program, const std::exception& e) {
  fmt::print(stderr, "{}: {}\n", program, e.what());
}

}  // namespace tacit::contract::shell
