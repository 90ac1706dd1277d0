#include "tacit/casebase/log_samples.hpp"

#include <cmath>
#include <utility>

namespace tacit::casebase {
namespace {

using training::ObjectState;
using training::TrainingRecord;
using Member = const ObjectState TrainingRecord::*;

struct NamedObject {
  const char* name;
  Member member;
};
constexpr NamedObject kObjects[] = {
    {"ball", &TrainingRecord::ball},
    {"nearest_teammate", &TrainingRecord::nearest_teammate},
    {"nearest_opponent", &TrainingRecord::nearest_opponent},
    {"own_goal", &TrainingRecord::own_goal},
    {"enemy_goal", &TrainingRecord::enemy_goal},
};

std::string object_names() {
  std::string out;
  for (const auto& o : kObjects) out += std::string(out.empty() ? "" : ", ") + o.name;
  return out;
}

Member bound(const training::TrainingLog& log, cbr::Behavior b, const std::string& key) {
  const auto it = log.header.bindings.find(key);
  if (it == log.header.bindings.end()) {
    throw BuildError(log.path + ": " + std::string(cbr::behavior_name(b)) + " needs the binding " +
                     key + "=<" + object_names() + "> in the log header");
  }
  for (const auto& o : kObjects) {
    if (it->second == o.name) return o.member;
  }
  throw BuildError(log.path + ": binding " + key + "=" + it->second + ": unknown object (one of " +
                   object_names() + ")");
}

// Rounds to 1/per_unit; dividing the rounded integer gives the double nearest the decimal
// (35.19, not 35.190000000000005).
double round_to(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }

std::string describe_bindings(const training::TrainingLog& log) {
  std::string out;
  for (const auto& [k, v] : log.header.bindings) out += (out.empty() ? "" : " ") + k + "=" + v;
  return out.empty() ? "none" : out;
}

}  // namespace

Bindings resolve_bindings(const training::TrainingLog& log, cbr::Behavior b) {
  if (log.header.behavior != cbr::behavior_name(b)) {
    throw BuildError(log.path + ": the log is for behavior '" + log.header.behavior + "', not '" +
                     std::string(cbr::behavior_name(b)) + "'");
  }
  Bindings out;
  switch (b) {
    case cbr::Behavior::kGetObject:
    case cbr::Behavior::kAvoidObject:
      out.object1 = bound(log, b, "object");
      break;
    case cbr::Behavior::kMoveInParallel:
      out.object2 = bound(log, b, "object");
      break;
    case cbr::Behavior::kDefendObject:
      out.object1 = bound(log, b, "object1");
      out.object2 = bound(log, b, "object2");
      break;
    case cbr::Behavior::kGoSideline:
      break;
  }
  return out;
}

std::vector<cbr::Sample> samples_from_log(const training::TrainingLog& log, cbr::Behavior b,
                                          LogUse& use, std::uint64_t first_record_id,
                                          const LogFilter& filter) {
  const Bindings bind = resolve_bindings(log, b);
  const auto specs = cbr::input_specs(b);
  use.path = log.path;
  use.records = log.records.size();
  use.bad_lines = log.bad_lines.size();
  use.torn_lines = log.torn_lines;
  std::vector<cbr::Sample> samples;
  samples.reserve(log.records.size());
  const bool lagged = filter.command_lag_s > 0;
  std::size_t seen = 0;  // lagged: the record whose perception the command answers, or later
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    const TrainingRecord& command = log.records[i];
    std::size_t at = i;
    if (lagged) {
      constexpr double kStampTolerance_s = 1e-3;
      const double want = command.stamp_s - filter.command_lag_s;
      while (seen < i && (log.records[seen].episode != command.episode ||
                          log.records[seen].stamp_s < want - kStampTolerance_s)) {
        ++seen;
      }
      if (seen == i || std::abs(log.records[seen].stamp_s - want) > kStampTolerance_s) {
        ++use.unpaired;
        ++use.skipped;
        continue;
      }
      at = seen;
    }
    const TrainingRecord& r = log.records[at];
    const bool objects_valid =
        (!bind.object1 || (r.*bind.object1).valid) && (!bind.object2 || (r.*bind.object2).valid);
    if (!objects_valid || !std::isfinite(r.robot.x) || !std::isfinite(r.robot.y) ||
        !std::isfinite(r.robot.theta)) {
      ++use.skipped;
      continue;
    }
    if (!(r.position_sigma_m <= filter.max_position_sigma_m)) {
      ++use.unlocalised;
      ++use.skipped;
      continue;
    }
    cbr::Situation s;
    s.robot = r.robot;
    if (bind.object1) s.object1 = {(r.*bind.object1).x_m, (r.*bind.object1).y_m};
    if (bind.object2) s.object2 = {(r.*bind.object2).x_m, (r.*bind.object2).y_m};
    s.theta_ref_rad = r.sideline_ref_rad;
    cbr::Sample sample;
    sample.id = first_record_id + i;
    sample.inputs = cbr::compute_inputs(b, s);
    for (std::size_t k = 0; k < sample.inputs.size; ++k) {
      sample.inputs[k] = round_to(sample.inputs[k], 100);
      if (specs[k].angle) sample.inputs[k] = cbr::wrap_deg(sample.inputs[k]);
    }
    sample.output = {round_to(command.forward, 1000), round_to(command.strafe, 1000),
                     round_to(command.turn, 1000), command.action};
    samples.push_back(sample);
  }
  use.used = samples.size();
  use.provenance = log.path + " (robot " + log.header.robot + ", bindings " +
                   describe_bindings(log) +
                   ", source: " + (log.header.source.empty() ? "unknown" : log.header.source) +
                   ", " + std::to_string(use.records) + " records, " + std::to_string(use.used) +
                   " used, " + std::to_string(use.skipped) + " skipped without their objects, " +
                   std::to_string(use.bad_lines) + " malformed lines, " +
                   std::to_string(use.torn_lines) + " torn" +
                   (lagged ? ", each command paired with the perception " +
                                 cbr::format_number(filter.command_lag_s) + " s before it (" +
                                 std::to_string(use.unpaired) + " without one)"
                           : std::string()) +
                   ")";
  return samples;
}

BuildReport build_from_logs(std::span<const std::string> paths, cbr::Behavior b,
                            const cbr::BuildOptions& options, const LogFilter& filter) {
  std::vector<training::TrainingLog> logs;
  for (const std::string& p : paths) {
    logs.push_back(training::read_training_log(p));
    resolve_bindings(logs.back(), b);  // every log is checked before any is used
  }
  BuildReport report;
  std::vector<cbr::Sample> samples;
  std::uint64_t next_record_id = 1;
  for (const auto& log : logs) {
    LogUse use;
    const auto s = samples_from_log(log, b, use, next_record_id, filter);
    next_record_id += log.records.size();
    samples.insert(samples.end(), s.begin(), s.end());
    report.skipped += use.skipped;
    report.logs.push_back(std::move(use));
  }
  cbr::BuildOptions opt = options;
  for (const auto& use : report.logs) opt.provenance.push_back(use.provenance);
  report.case_base = cbr::build_case_base(b, samples, opt);
  if (report.case_base.cases.empty()) {
    throw BuildError(std::string(paths.empty() ? "build" : paths.front()) + ": no cases for " +
                     std::string(cbr::behavior_name(b)) + " (" + std::to_string(samples.size()) +
                     " samples, all with a null output or none usable)");
  }
  return report;
}

}  // namespace tacit::casebase
