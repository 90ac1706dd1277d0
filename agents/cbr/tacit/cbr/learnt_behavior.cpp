#include "tacit/cbr/learnt_behavior.hpp"

#include <utility>
#include <vector>

namespace tacit::cbr {

LearntBehavior::LearntBehavior(CaseBase cb, const std::string& name) : cb_(std::move(cb)) {
  if (cb_.cases.empty()) throw CaseBaseError(name, 0, "the case-base has no cases");
  const std::size_t n = cb_.inputs.size();
  std::vector<DimensionSpec> dims;
  for (const InputColumn& c : cb_.inputs) dims.push_back({c.scale, c.angle});
  std::vector<double> points;
  points.reserve(cb_.cases.size() * n);
  for (const Case& c : cb_.cases) {
    for (std::size_t k = 0; k < n; ++k) points.push_back(c.inputs[k]);
  }
  index_ = NearestNeighborIndex(points, dims);
}

LearntBehavior LearntBehavior::load(const std::string& path) {
  return LearntBehavior(read_case_base(path), path);
}

Decision LearntBehavior::decide(const InputVector& inputs) const noexcept {
  Decision d;
  d.inputs = inputs;
  const Match m = index_.nearest(inputs.view());
  if (!m.found()) return d;
  const Case& c = cb_.cases[m.index];
  d.output = c.output;
  d.case_id = c.id;
  d.distance = m.distance;
  return d;
}

}  // namespace tacit::cbr
