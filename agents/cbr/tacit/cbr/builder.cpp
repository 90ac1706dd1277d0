#include "tacit/cbr/builder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tacit::cbr {

bool is_null_output(const Output& o, double null_epsilon) {
  return o.action == 0 && std::abs(o.forward) < null_epsilon && std::abs(o.strafe) < null_epsilon &&
         std::abs(o.turn) < null_epsilon;
}

double input_distance(const InputVector& a, const InputVector& b,
                      std::span<const InputColumn> columns) {
  double d = 0;
  for (std::size_t i = 0; i < a.size; ++i) {
    const double diff = columns[i].angle ? wrap_deg(a[i] - b[i]) : a[i] - b[i];
    d = std::max(d, std::abs(diff));
  }
  return d;
}

double output_distance(const Output& a, const Output& b) {
  if (a.action != b.action) return kActionMismatchDistance;
  return std::max(
      {std::abs(a.forward - b.forward), std::abs(a.strafe - b.strafe), std::abs(a.turn - b.turn)});
}

CaseBase build_case_base(Behavior b, std::span<const Sample> samples, const BuildOptions& options) {
  CaseBase cb = CaseBase::for_behavior(b);
  cb.thresholds = options.thresholds;
  cb.provenance = options.provenance;
  if (!options.scales.empty()) {
    if (options.scales.size() != cb.inputs.size()) {
      throw std::invalid_argument("build_case_base: one scale per input expected");
    }
    for (std::size_t i = 0; i < cb.inputs.size(); ++i) cb.inputs[i].scale = options.scales[i];
  }
  const std::size_t n_inputs = cb.inputs.size();

  // Filtering: null outputs would make the robot stop and never move again.
  std::vector<Case> remaining;
  std::uint64_t last_id = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].inputs.size != n_inputs) {
      throw std::invalid_argument("build_case_base: sample with the wrong number of inputs");
    }
    const std::uint64_t id = samples[i].id != 0 ? samples[i].id : i + 1;
    if (id <= last_id) throw std::invalid_argument("build_case_base: sample ids must increase");
    last_id = id;
    if (is_null_output(samples[i].output, cb.thresholds.null_epsilon)) continue;
    Case c;
    c.id = id;
    c.inputs = samples[i].inputs;
    for (std::size_t k = 0; k < n_inputs; ++k) {
      if (cb.inputs[k].angle) c.inputs[k] = wrap_deg(c.inputs[k]);
    }
    c.output = samples[i].output;
    remaining.push_back(std::move(c));
  }
  cb.counts.raw = samples.size();
  cb.counts.filtered = remaining.size();

  // Greedy in-order clustering (see the header for the exact rule).
  std::vector<bool> removed(remaining.size(), false);
  std::vector<std::vector<std::size_t>> later_partners(remaining.size());  // of each C0
  for (std::size_t i = 0; i < remaining.size(); ++i) {
    if (removed[i]) continue;
    const Case& c0 = remaining[i];
    for (std::size_t j = i + 1; j < remaining.size(); ++j) {
      if (removed[j]) continue;
      Case& cn = remaining[j];
      if (input_distance(c0.inputs, cn.inputs, cb.inputs) >= cb.thresholds.input) continue;
      if (output_distance(c0.output, cn.output) < cb.thresholds.output) {
        removed[j] = true;
      } else {
        cn.conflicts_with.push_back(c0.id);
        later_partners[i].push_back(j);
      }
    }
  }
  // Both sides of a conflict are marked: C0 lists the later cases it clashes with that are
  // still there (one can be removed by a later C0 whose output it shares), after the earlier
  // ones. A case-base's conflicts are always between cases still in it.
  for (std::size_t i = 0; i < remaining.size(); ++i) {
    if (removed[i]) continue;
    Case& c = remaining[i];
    for (std::size_t j : later_partners[i]) {
      if (!removed[j]) c.conflicts_with.push_back(remaining[j].id);
    }
    if (!c.conflicts_with.empty()) c.review = ReviewFlag::kConflictUnreviewed;
    cb.cases.push_back(std::move(c));
  }
  cb.counts.clustered = cb.cases.size();
  cb.counts.conflicts = cb.count(ReviewFlag::kConflictUnreviewed);
  return cb;
}

std::vector<InputRange> input_ranges(const CaseBase& cb) {
  std::vector<InputRange> r(cb.inputs.size());
  for (std::size_t k = 0; k < r.size() && !cb.cases.empty(); ++k) {
    r[k] = {cb.cases.front().inputs[k], cb.cases.front().inputs[k]};
    for (const Case& c : cb.cases) {
      r[k].min = std::min(r[k].min, c.inputs[k]);
      r[k].max = std::max(r[k].max, c.inputs[k]);
    }
  }
  return r;
}

}  // namespace tacit::cbr
