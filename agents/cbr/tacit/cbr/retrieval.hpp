#pragma once
// Retrieve (sec. III-B): the exact nearest case to a query, Euclidean over inputs divided
// by their per-input scale, angle inputs compared the short way round.
//
// A k-d tree with bucket leaves over the scaled coordinates. Points are stored in leaf
// order (contiguous per leaf) so a query touches few cache lines; each split keeps the
// largest coordinate on its left and the smallest on its right, and the search carries the
// incremental distance from the query to the current cell (Arya & Mount), like nanoflann.
// Angle inputs live on a circle of period 360/scale: the query is answered for its image
// q and, when the current best ball reaches past the seam, for q +- period too (exact,
// since both query and points are wrapped to one period). Small sets are scanned linearly,
// which is faster there. A query allocates nothing and throws nothing.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace tacit::cbr {

struct DimensionSpec {
  double scale = 1;    // coordinates are divided by this before distances (> 0)
  bool angle = false;  // degrees, period 360 (before scaling)
};

struct Match {
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t index = kNone;                                  // row of the point given to the index
  double distance = std::numeric_limits<double>::infinity();  // in scaled units
  bool found() const { return index != kNone; }
};

class NearestNeighborIndex {
 public:
  static constexpr std::size_t kMaxDims = 4;
  struct Options {
    std::size_t leaf_size = 8;           // points per leaf bucket
    std::size_t brute_force_below = 24;  // linear scan for fewer points than this
  };

  NearestNeighborIndex() = default;
  // `points` is row-major, points.size() / dims.size() rows, in the inputs' own units.
  // Throws std::invalid_argument on a bad shape, scale or non-finite coordinate.
  NearestNeighborIndex(std::span<const double> points, std::span<const DimensionSpec> dims);
  NearestNeighborIndex(std::span<const double> points, std::span<const DimensionSpec> dims,
                       Options options);

  // `query` has dims() values. No match (found() false) if the index is empty or the query
  // is not finite.
  Match nearest(std::span<const double> query) const noexcept;
  // The same answer by scanning every point (used by tests and for small sets).
  Match nearest_brute_force(std::span<const double> query) const noexcept;

  std::size_t size() const { return index_.size(); }
  std::size_t dims() const { return dims_; }
  bool uses_tree() const { return !nodes_.empty(); }

 private:
  struct Node {
    double left_max = 0;      // largest coordinate `dim` in the left child
    double right_min = 0;     // smallest coordinate `dim` in the right child
    std::uint32_t dim = 0;    // kLeaf for a leaf
    std::uint32_t right = 0;  // right child (the left child is the next node)
    std::uint32_t begin = 0;  // leaf: points [begin, end)
    std::uint32_t end = 0;
  };
  static constexpr std::uint32_t kLeaf = 0xffffffffu;

  template <std::size_t D>
  void build(std::span<const double> points, const Options& options);
  template <std::size_t D>
  Match nearest_tree(std::span<const double> query) const noexcept;
  template <std::size_t D>
  Match nearest_scan(std::span<const double> query) const noexcept;
  template <std::size_t D>
  void search(std::uint32_t node, const double* q, double rd, double* off, double& best_d2,
              std::uint32_t& best) const noexcept;

  std::size_t dims_ = 0;
  double scale_[kMaxDims] = {1, 1, 1, 1};   // coordinates are divided by these
  double period_[kMaxDims] = {0, 0, 0, 0};  // scaled period of angle dims, 0 otherwise
  std::uint32_t angle_dims_[kMaxDims] = {0, 0, 0, 0};
  std::size_t n_angle_dims_ = 0;
  double lo_[kMaxDims] = {0, 0, 0, 0};  // bounding box of the scaled points
  double hi_[kMaxDims] = {0, 0, 0, 0};
  std::vector<double> coords_;        // scaled, wrapped; dims_ per point, in leaf order
  std::vector<std::uint32_t> index_;  // row given to the constructor, per stored point
  std::vector<Node> nodes_;           // preorder; empty when scanning linearly
};

}  // namespace tacit::cbr
