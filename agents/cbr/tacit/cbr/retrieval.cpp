#include "tacit/cbr/retrieval.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "tacit/cbr/behavior.hpp"

namespace tacit::cbr {
namespace {

constexpr std::uint32_t kNoPoint = 0xffffffffu;

template <std::size_t D>
struct Item {
  std::array<double, D> p;
  std::uint32_t row;
};

// Degrees to [-180, 180), skipping fmod for the usual already-wrapped value.
double wrapped(double deg) { return deg >= -180.0 && deg < 180.0 ? deg : wrap_deg(deg); }

}  // namespace

NearestNeighborIndex::NearestNeighborIndex(std::span<const double> points,
                                           std::span<const DimensionSpec> dims)
    : NearestNeighborIndex(points, dims, Options{}) {}

NearestNeighborIndex::NearestNeighborIndex(std::span<const double> points,
                                           std::span<const DimensionSpec> dims, Options options) {
  if (dims.empty() || dims.size() > kMaxDims) {
    throw std::invalid_argument("NearestNeighborIndex: 1 to 4 dimensions");
  }
  if (points.size() % dims.size() != 0) {
    throw std::invalid_argument("NearestNeighborIndex: points.size() is not a multiple of dims");
  }
  if (points.size() / dims.size() >= kNoPoint) {
    throw std::invalid_argument("NearestNeighborIndex: too many points");
  }
  if (options.leaf_size == 0) throw std::invalid_argument("NearestNeighborIndex: leaf_size 0");
  dims_ = dims.size();
  for (std::size_t d = 0; d < dims_; ++d) {
    if (!(dims[d].scale > 0) || !std::isfinite(dims[d].scale)) {
      throw std::invalid_argument("NearestNeighborIndex: scales must be finite and > 0");
    }
    scale_[d] = dims[d].scale;
    if (dims[d].angle) {
      period_[d] = 360.0 / dims[d].scale;
      angle_dims_[n_angle_dims_++] = static_cast<std::uint32_t>(d);
    }
  }
  switch (dims_) {
    case 1:
      build<1>(points, options);
      break;
    case 2:
      build<2>(points, options);
      break;
    case 3:
      build<3>(points, options);
      break;
    default:
      build<4>(points, options);
      break;
  }
}

template <std::size_t D>
void NearestNeighborIndex::build(std::span<const double> points, const Options& options) {
  const std::size_t n = points.size() / D;
  std::vector<Item<D>> items(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t d = 0; d < D; ++d) {
      double v = points[i * D + d];
      if (!std::isfinite(v)) throw std::invalid_argument("NearestNeighborIndex: non-finite point");
      if (period_[d] != 0) v = wrapped(v);
      items[i].p[d] = v / scale_[d];
    }
    items[i].row = static_cast<std::uint32_t>(i);
  }
  for (std::size_t d = 0; d < D; ++d) {
    lo_[d] = n ? items[0].p[d] : 0;
    hi_[d] = lo_[d];
    for (const auto& it : items) {
      lo_[d] = std::min(lo_[d], it.p[d]);
      hi_[d] = std::max(hi_[d], it.p[d]);
    }
  }

  if (n >= options.brute_force_below && n > options.leaf_size) {
    nodes_.reserve(2 * (n / options.leaf_size + 1));
    // Median split on the widest dimension of each cell's points: a balanced tree.
    const auto split = [&](auto& self, std::size_t begin, std::size_t end) -> std::uint32_t {
      const auto ni = static_cast<std::uint32_t>(nodes_.size());
      nodes_.emplace_back();
      std::size_t dim = 0;
      double widest = 0;
      if (end - begin > options.leaf_size) {
        for (std::size_t d = 0; d < D; ++d) {
          double lo = items[begin].p[d], hi = lo;
          for (std::size_t i = begin + 1; i < end; ++i) {
            lo = std::min(lo, items[i].p[d]);
            hi = std::max(hi, items[i].p[d]);
          }
          if (hi - lo > widest) {
            widest = hi - lo;
            dim = d;
          }
        }
      }
      if (widest == 0) {  // small enough, or all points equal
        nodes_[ni] = {
            0, 0, kLeaf, 0, static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end)};
        return ni;
      }
      const std::size_t mid = begin + (end - begin) / 2;
      const auto by_dim = [dim](const Item<D>& a, const Item<D>& b) { return a.p[dim] < b.p[dim]; };
      std::nth_element(items.begin() + static_cast<std::ptrdiff_t>(begin),
                       items.begin() + static_cast<std::ptrdiff_t>(mid),
                       items.begin() + static_cast<std::ptrdiff_t>(end), by_dim);
      double left_max = items[begin].p[dim];
      for (std::size_t i = begin + 1; i < mid; ++i) left_max = std::max(left_max, items[i].p[dim]);
      const double right_min = items[mid].p[dim];
      self(self, begin, mid);
      const std::uint32_t right = self(self, mid, end);
      nodes_[ni] = {left_max, right_min, static_cast<std::uint32_t>(dim), right, 0, 0};
      return ni;
    };
    split(split, 0, n);
  }

  coords_.resize(n * D);
  index_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::copy(items[i].p.begin(), items[i].p.end(),
              coords_.begin() + static_cast<std::ptrdiff_t>(i * D));
    index_[i] = items[i].row;
  }
}

template <std::size_t D>
void NearestNeighborIndex::search(std::uint32_t ni, const double* q, double rd, double* off,
                                  double& best_d2, std::uint32_t& best) const noexcept {
  const Node& node = nodes_[ni];
  if (node.dim == kLeaf) {
    const double* p = coords_.data() + static_cast<std::size_t>(node.begin) * D;
    for (std::uint32_t i = node.begin; i < node.end; ++i, p += D) {
      double d2 = 0;
      for (std::size_t d = 0; d < D; ++d) {
        const double t = q[d] - p[d];
        d2 += t * t;
      }
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    return;
  }
  const std::uint32_t dim = node.dim;
  const double to_left = q[dim] - node.left_max;    // > 0: query right of the left cell
  const double to_right = q[dim] - node.right_min;  // < 0: query left of the right cell
  std::uint32_t near = ni + 1, far = node.right;
  double cut = to_right;
  if (to_left + to_right >= 0) {
    near = node.right;
    far = ni + 1;
    cut = to_left;
  }
  search<D>(near, q, rd, off, best_d2, best);
  const double old = off[dim];
  const double rd_far = rd + (cut * cut - old * old);
  if (rd_far < best_d2) {
    off[dim] = cut;
    search<D>(far, q, rd_far, off, best_d2, best);
    off[dim] = old;
  }
}

template <std::size_t D>
Match NearestNeighborIndex::nearest_tree(std::span<const double> query) const noexcept {
  double q[D];
  for (std::size_t d = 0; d < D; ++d) {
    double v = query[d];
    if (!std::isfinite(v)) return {};
    if (period_[d] != 0) v = wrapped(v);
    q[d] = v / scale_[d];
  }
  double best_d2 = std::numeric_limits<double>::infinity();
  std::uint32_t best = kNoPoint;
  // Searches from the root with the query's distance to the bounding box as the start.
  const auto from_root = [&](const double* qq) {
    double off[D];
    double rd = 0;
    for (std::size_t d = 0; d < D; ++d) {
      off[d] = qq[d] < lo_[d] ? qq[d] - lo_[d] : (qq[d] > hi_[d] ? qq[d] - hi_[d] : 0.0);
      rd += off[d] * off[d];
    }
    if (rd < best_d2) search<D>(0, qq, rd, off, best_d2, best);
  };
  from_root(q);
  if (n_angle_dims_ > 0) {
    // Every combination of {q, q + period, q - period} over the angle dims, but q itself;
    // the bounding-box test skips images whose ball does not reach across the seam.
    std::size_t combos = 1;
    for (std::size_t a = 0; a < n_angle_dims_; ++a) combos *= 3;
    for (std::size_t c = 1; c < combos; ++c) {
      double image[D];
      std::copy(q, q + D, image);
      std::size_t code = c;
      for (std::size_t a = 0; a < n_angle_dims_; ++a, code /= 3) {
        const std::uint32_t d = angle_dims_[a];
        if (code % 3 == 1) image[d] = q[d] + period_[d];
        if (code % 3 == 2) image[d] = q[d] - period_[d];
      }
      from_root(image);
    }
  }
  if (best == kNoPoint) return {};
  return {index_[best], std::sqrt(best_d2)};
}

template <std::size_t D>
Match NearestNeighborIndex::nearest_scan(std::span<const double> query) const noexcept {
  double q[D], q_plus[D], q_minus[D];
  for (std::size_t d = 0; d < D; ++d) {
    double v = query[d];
    if (!std::isfinite(v)) return {};
    if (period_[d] != 0) v = wrapped(v);
    q[d] = v / scale_[d];
    q_plus[d] = q[d] + period_[d];
    q_minus[d] = q[d] - period_[d];
  }
  double best_d2 = std::numeric_limits<double>::infinity();
  std::uint32_t best = kNoPoint;
  const double* p = coords_.data();
  const auto n = static_cast<std::uint32_t>(index_.size());
  for (std::uint32_t i = 0; i < n; ++i, p += D) {
    double d2 = 0;
    for (std::size_t d = 0; d < D; ++d) {
      const double t = q[d] - p[d];
      double t2 = t * t;
      if (period_[d] != 0) {
        const double a = q_plus[d] - p[d], b = q_minus[d] - p[d];
        t2 = std::min({t2, a * a, b * b});
      }
      d2 += t2;
    }
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  if (best == kNoPoint) return {};
  return {index_[best], std::sqrt(best_d2)};
}

Match NearestNeighborIndex::nearest(std::span<const double> query) const noexcept {
  if (index_.empty() || query.size() != dims_) return {};
  if (nodes_.empty()) return nearest_brute_force(query);
  switch (dims_) {
    case 1:
      return nearest_tree<1>(query);
    case 2:
      return nearest_tree<2>(query);
    case 3:
      return nearest_tree<3>(query);
    default:
      return nearest_tree<4>(query);
  }
}

Match NearestNeighborIndex::nearest_brute_force(std::span<const double> query) const noexcept {
  if (index_.empty() || query.size() != dims_) return {};
  switch (dims_) {
    case 1:
      return nearest_scan<1>(query);
    case 2:
      return nearest_scan<2>(query);
    case 3:
      return nearest_scan<3>(query);
    default:
      return nearest_scan<4>(query);
  }
}

}  // namespace tacit::cbr
