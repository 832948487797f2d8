#pragma once
// O(N) neighbour search: a cell list on the particles' bounding circles, and on top of it a Verlet list with a
// skin that is rebuilt only when some centre has moved by half the skin.

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace cosim::dem {

/// Cells of side ≥ 2·max radius + skin over the bounding box of the centres; each particle is binned by its
/// centre, so every pair whose bounding circles (grown by skin/2 each) overlap lies in the same or in adjacent
/// cells.
class CellList {
 public:
  /// Bins the centres. `max_radius` > 0 is the largest bounding-circle radius, `skin` ≥ 0 (m).
  void build(std::span<const Eigen::Vector2d> centres, double max_radius, double skin = 0.0);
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

/// A Verlet list: for every particle i the particles j > i (increasing) whose bounding circles were closer than
/// `skin` when the list was built, |x_i − x_j| < r_i + r_j + skin. Invariant: while every centre stays within
/// skin/2 of where it was at the build, every pair whose bounding circles overlap now is in the list (their
/// distance shrank by at most skin). `update` checks that and rebuilds (through a CellList) when it fails, so the
/// candidates are always a superset of the overlapping circles, in the same order as a fresh cell-list search.
class NeighbourList {
 public:
  /// Brings the list up to date for `centres` (m) and bounding-circle `radii` (m, fixed per particle);
  /// `skin` > 0 (m). Rebuilds on the first call, when the particle count or skin changed, or when a centre has
  /// moved by skin/2 or more since the last build.
  void update(std::span<const Eigen::Vector2d> centres, std::span<const double> radii, double skin);
  /// Calls visit(j) for every listed j > i, in increasing j.
  template <class Visit>
  void for_each_candidate_above(std::int32_t i, Visit&& visit) const {
    for (std::int32_t k = start_[i]; k < start_[i + 1]; ++k) visit(neighbour_[k]);
  }
  /// Calls visit(j, note, slot) for every listed j > i, in increasing j, with a byte the caller may keep per listed
  /// pair between updates (zero after every rebuild; the DEM keeps a separating edge in it, simulation.cpp) and the
  /// pair's slot in the list (0 ≤ slot < pair_count(), fixed until the next rebuild: the index of caller-kept data
  /// per listed pair).
  template <class Visit>
  void for_each_candidate_above_with_note(std::int32_t i, Visit&& visit) {
    for (std::int32_t k = start_[i]; k < start_[i + 1]; ++k) visit(neighbour_[k], note_[k], static_cast<std::size_t>(k));
  }
  /// Builds so far (for diagnostics and tests).
  std::int64_t build_count() const { return build_count_; }
  /// Listed pairs.
  std::size_t pair_count() const { return neighbour_.size(); }

 private:
  void build(std::span<const Eigen::Vector2d> centres, std::span<const double> radii, double skin);
  CellList cells_;
  double skin_ = 0.0;
  std::vector<Eigen::Vector2d> built_at_;  ///< the centres at the last build
  std::vector<std::int32_t> start_;        ///< N + 1 offsets into neighbour_
  std::vector<std::int32_t> neighbour_;
  std::vector<std::uint8_t> note_;         ///< per listed pair, the caller's
  std::int64_t build_count_ = 0;
};

}  // namespace cosim::dem
