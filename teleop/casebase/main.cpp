// tacit-casebase: builds a behaviour's case-base from training logs (sec. III-D), lets a
// person review the cases marked for supervised verification, and shows case-bases.
//
//   tacit-casebase build --behavior get_object logs/*.csv -o casebases/get_object.csv
//   tacit-casebase review casebases/get_object.csv [--policy keep-all|drop-all|keep-first]
//   tacit-casebase show casebases/get_object.csv
//   tacit-casebase stats casebases/get_object.csv
//
// Exit codes: 0 done, 2 bad input (flags, logs, case-base files), 1 anything else (I/O).
// Logs go to stderr; results to stdout.

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include "tacit/casebase/log_samples.hpp"
#include "tacit/cbr/builder.hpp"
#include "tacit/cbr/review.hpp"
#include "tacit/config.hpp"

namespace {

using namespace tacit;
constexpr const char* kProgram = "tacit-casebase";

// Bad input: reported as one line, exit 2.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

cbr::CaseBase read_input(const std::string& path) {
  try {
    return cbr::read_case_base(path);
  } catch (const cbr::CaseBaseError& e) {
    throw BadInput(e.what());
  }
}

void write_output(const std::string& path, const cbr::CaseBase& cb) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  cbr::write_case_base(path, cb);  // CaseBaseError here is an I/O failure: exit 1
}

struct BuildArgs {
  std::string behavior;
  std::vector<std::string> logs;
  std::string out;
  double input_threshold = cbr::Thresholds{}.input;
  double output_threshold = cbr::Thresholds{}.output;
  std::vector<std::string> scales;  // NAME=VALUE
  double max_sigma_m = casebase::LogFilter{}.max_position_sigma_m;
  double command_lag_s = 0;
};

int run_build(const BuildArgs& a) {
  const auto behavior = cbr::parse_behavior(a.behavior);
  if (!behavior) {
    throw BadInput("--behavior " + a.behavior + ": unknown (one of " + cbr::behavior_names_list() +
                   ")");
  }
  cbr::BuildOptions opt;
  opt.thresholds.input = a.input_threshold;
  opt.thresholds.output = a.output_threshold;
  if (!a.scales.empty()) {
    const auto specs = cbr::input_specs(*behavior);
    opt.scales.assign(specs.size(), 1.0);
    for (const std::string& s : a.scales) {
      const std::size_t eq = s.find('=');
      const std::string name = s.substr(0, eq);
      std::size_t k = 0;
      while (k < specs.size() && specs[k].name != name) ++k;
      if (eq == std::string::npos || k == specs.size()) {
        std::string names;
        for (const auto& sp : specs) names += (names.empty() ? "" : ", ") + std::string(sp.name);
        throw BadInput("--scale " + s + ": expected NAME=VALUE with NAME one of " + names);
      }
      double v = 0;
      try {
        std::size_t used = 0;
        v = std::stod(s.substr(eq + 1), &used);
        if (used != s.size() - eq - 1) v = 0;
      } catch (const std::exception&) {
        v = 0;
      }
      if (!(v >= cbr::kMinInputScale && v <= cbr::kMaxInputScale)) {
        throw BadInput("--scale " + s + ": VALUE must be in [" +
                       cbr::format_number(cbr::kMinInputScale) + ", " +
                       cbr::format_number(cbr::kMaxInputScale) + "]");
      }
      opt.scales[k] = v;
    }
  }
  casebase::BuildReport report;
  try {
    report = casebase::build_from_logs(a.logs, *behavior, opt,
                                       casebase::LogFilter{.max_position_sigma_m = a.max_sigma_m,
                                                           .command_lag_s = a.command_lag_s});
  } catch (const training::LogError& e) {
    throw BadInput(e.what());
  } catch (const casebase::BuildError& e) {
    throw BadInput(e.what());
  }
  for (const auto& use : report.logs) {
    spdlog::info("{}: {} records, {} used, {} skipped (bound object not valid)", use.path,
                 use.records, use.used, use.skipped);
    if (use.bad_lines > 0) spdlog::warn("{}: {} malformed lines skipped", use.path, use.bad_lines);
    if (use.torn_lines > 0) spdlog::warn("{}: torn last line skipped", use.path);
  }
  const cbr::CaseBase& cb = report.case_base;
  write_output(a.out, cb);
  fmt::print("behavior={} raw={} filtered={} clustered={} conflicts={} skipped={} out={}\n",
             cbr::behavior_name(cb.behavior), cb.counts.raw, cb.counts.filtered,
             cb.counts.clustered, cb.counts.conflicts, report.skipped, a.out);
  return 0;
}

int run_review(const std::string& path, const std::string& policy_name) {
  cbr::CaseBase cb = read_input(path);
  cbr::ReviewSummary s;
  if (!policy_name.empty()) {
    s = cbr::apply_review_policy(cb, *cbr::parse_review_policy(policy_name));
  } else {
    if (!::isatty(STDIN_FILENO)) {
      throw BadInput(
          "review: stdin is not a terminal; choose --policy keep-all, drop-all or "
          "keep-first");
    }
    s = cbr::review_interactive(cb, std::cin, std::cout);
  }
  if (s.kept + s.dropped > 0) write_output(path, cb);
  fmt::print("kept={} dropped={} unreviewed={} cases={}\n", s.kept, s.dropped, s.undecided,
             cb.cases.size());
  return 0;
}

void print_counts(const cbr::CaseBase& cb) {
  fmt::print("behavior: {}\n", cbr::behavior_name(cb.behavior));
  fmt::print("raw: {}\nafter filtering: {}\nafter clustering: {}\nconflicts: {}\n", cb.counts.raw,
             cb.counts.filtered, cb.counts.clustered, cb.counts.conflicts);
  fmt::print("reviewed: kept {}, dropped {}; unreviewed now {}\n", cb.reviewed_kept,
             cb.reviewed_dropped, cb.count(cbr::ReviewFlag::kConflictUnreviewed));
  fmt::print("cases: {}\n", cb.cases.size());
}

int run_stats(const std::string& path) {
  const cbr::CaseBase cb = read_input(path);
  print_counts(cb);
  fmt::print("thresholds: input {} output {} null_epsilon {}\n",
             cbr::format_number(cb.thresholds.input), cbr::format_number(cb.thresholds.output),
             cbr::format_number(cb.thresholds.null_epsilon));
  const auto ranges = cbr::input_ranges(cb);
  for (std::size_t k = 0; k < cb.inputs.size(); ++k) {
    const auto& in = cb.inputs[k];
    fmt::print("input {}: {} .. {} {}{} (scale {})\n", in.name, cbr::display_number(ranges[k].min),
               cbr::display_number(ranges[k].max), in.unit, in.angle ? ", angle" : "",
               cbr::display_number(in.scale));
  }
  for (const auto& p : cb.provenance) fmt::print("log: {}\n", p);
  return 0;
}

int run_show(const std::string& path) {
  const cbr::CaseBase cb = read_input(path);
  print_counts(cb);
  std::vector<std::string> header = {"id"};
  for (const auto& in : cb.inputs) header.push_back(in.name + " " + in.unit);
  for (const char* h : {"forward", "strafe", "turn", "action", "review", "conflicts_with"}) {
    header.emplace_back(h);
  }
  std::vector<std::vector<std::string>> rows = {header};
  for (const auto& c : cb.cases) {
    std::vector<std::string> row = {std::to_string(c.id)};
    for (std::size_t k = 0; k < c.inputs.size; ++k) row.push_back(cbr::display_number(c.inputs[k]));
    row.push_back(cbr::display_number(c.output.forward));
    row.push_back(cbr::display_number(c.output.strafe));
    row.push_back(cbr::display_number(c.output.turn));
    row.emplace_back(c.output.action == 1   ? "kick"
                     : c.output.action == 2 ? "pass"
                     : c.output.action == 0 ? "-"
                                            : std::to_string(c.output.action));
    row.emplace_back(cbr::review_flag_name(c.review));
    std::string partners;
    for (auto p : c.conflicts_with) partners += (partners.empty() ? "" : ";") + std::to_string(p);
    row.push_back(partners.empty() ? "-" : partners);
    rows.push_back(std::move(row));
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  }
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t i = 0; i < r.size(); ++i) {
      line += fmt::format("{:>{}}", r[i], width[i]) + (i + 1 < r.size() ? "  " : "");
    }
    fmt::print("{}\n", line);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tacit-casebase: build, review and inspect CBR case-bases (paper sec. III-D)"};
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));

  BuildArgs build;
  CLI::App* build_cmd = app.add_subcommand("build", "turn training logs into a case-base");
  build_cmd->fallthrough();
  build_cmd->add_option("--behavior", build.behavior, cbr::behavior_names_list())->required();
  build_cmd->add_option("logs", build.logs, "training logs, in the order to cluster them")
      ->required()
      ->check(CLI::ExistingFile);
  build_cmd->add_option("-o,--output", build.out, "the case-base file to write")->required();
  build_cmd
      ->add_option("--input-threshold", build.input_threshold,
                   "clustering: inputs closer than this (cm / deg, Chebyshev) are similar")
      ->check(CLI::Range(1e-9, 1e6));
  build_cmd
      ->add_option("--output-threshold", build.output_threshold,
                   "clustering: outputs closer than this (axes in [-1, 1]) are similar")
      ->check(CLI::Range(1e-9, 2.0));
  build_cmd
      ->add_option("--max-sigma-m", build.max_sigma_m,
                   "skip records whose own position sigma is above this (m): the robot did not "
                   "know where it was yet")
      ->check(CLI::Range(0.0, 100.0));
  build_cmd
      ->add_option("--command-lag-s", build.command_lag_s,
                   "the trainer's reaction time (s): each command is paired with what the robot "
                   "perceived this long before it, in the same episode (default 0)")
      ->check(CLI::Range(0.0, 5.0));
  build_cmd->add_option("--scale", build.scales,
                        "NAME=VALUE: retrieval divides input NAME by VALUE (default 1)");

  std::string review_path, policy;
  CLI::App* review_cmd =
      app.add_subcommand("review", "keep or drop each case marked for verification");
  review_cmd->fallthrough();
  review_cmd->add_option("casebase", review_path, "case-base file")->required();
  review_cmd
      ->add_option("--policy", policy,
                   "decide without asking: keep-all, drop-all or keep-first (without it, asks "
                   "on the terminal)")
      ->check(CLI::IsMember({"keep-all", "drop-all", "keep-first"}));

  std::string show_path, stats_path;
  CLI::App* show_cmd = app.add_subcommand("show", "print a case-base's counts and cases");
  show_cmd->fallthrough();
  show_cmd->add_option("casebase", show_path, "case-base file")->required();
  CLI::App* stats_cmd =
      app.add_subcommand("stats", "print counts at each stage and per-input ranges");
  stats_cmd->fallthrough();
  stats_cmd->add_option("casebase", stats_path, "case-base file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    const std::vector<std::string> rest = app.remaining();
    if (app.get_subcommands().empty() && !rest.empty()) {
      what = "unknown subcommand '" + rest.front() + "' (build, review, show or stats)";
    }
    fmt::print(stderr, "{}: {} (see --help)\n", kProgram, what);
    return kExitBadInput;
  }

  auto logger = spdlog::stderr_color_mt("casebase");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("[%H:%M:%S.%e] [casebase] [%l] %v");

  try {
    if (*build_cmd) return run_build(build);
    if (*review_cmd) return run_review(review_path, policy);
    if (*show_cmd) return run_show(show_path);
    if (*stats_cmd) return run_stats(stats_path);
    return kExitBadInput;
  } catch (const BadInput& e) {
    fmt::print(stderr, "{}: {}\n", kProgram, e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: {}\n", kProgram, e.what());
    return 1;
  }
}
