#pragma once
// O(N) neighbour search: a cell list on the particles' bounding circles, rebuilt every step.

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace cosim::dem {

/// Cells of side ≥ 2·max radius over the bounding box of the centres; each particle is binned by its centre, so
/// every pair whose bounding circles overlap lies in the same or in adjacent cells.
class CellList {
 public:
  /// Bins the centres. `max_radius` > 0 is the largest bounding-circle radius.
  void build(std::span<const Eigen::Vector2d> centres, double max_radius);
  /// Calls visit(j) for every particle j > i in the 3×3 cells around particle i, in increasing j.
  template <class Visit>
  void for_each_candidate_above(std::int32_t i, Visit&& visit) const;

 private:
  void gather_above(std::int32_t i, std::vector<std::int32_t>& out) const;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double inverse_cell_ = 1.0;
  std::int32_t nx_ = 1, ny_ = 1;
  std::vector<std::int32_t> cell_of_;      ///< per particle
  std::vector<std::int32_t> cell_start_;   ///< nx·ny + 1 offsets into sorted_
  std::vector<std::int32_t> sorted_;       ///< particle indices ordered by cell
  mutable std::vector<std::int32_t> scratch_;
};

template <class Visit>
void CellList::for_each_candidate_above(std::int32_t i, Visit&& visit) const {
  gather_above(i, scratch_);
  for (std::int32_t j : scratch_) visit(j);
}

}  // namespace cosim::dem
