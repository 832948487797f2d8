#include "cosim/dem/neighbour_search.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::dem {

void CellList::build(std::span<const Eigen::Vector2d> centres, double max_radius, double skin) {
  const std::size_t n = centres.size();
  Eigen::Vector2d lo = centres.empty() ? Eigen::Vector2d::Zero() : centres[0];
  Eigen::Vector2d hi = lo;
  for (const auto& c : centres) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  double cell = 2.0 * max_radius + skin;
  // Cap the grid at ~4 cells per particle (a few particles flung far away must not make it huge).
  const Eigen::Vector2d extent = hi - lo;
  const double max_cells = 4.0 * static_cast<double>(n) + 16.0;
  while ((std::floor(extent.x() / cell) + 1.0) * (std::floor(extent.y() / cell) + 1.0) > max_cells) cell *= 2.0;
  origin_ = lo;
  inverse_cell_ = 1.0 / cell;
  nx_ = static_cast<std::int32_t>(std::floor(extent.x() * inverse_cell_)) + 1;
  ny_ = static_cast<std::int32_t>(std::floor(extent.y() * inverse_cell_)) + 1;
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = std::min(static_cast<std::int32_t>((centres[i].x() - lo.x()) * inverse_cell_), nx_ - 1);
    const auto cy = std::min(static_cast<std::int32_t>((centres[i].y() - lo.y()) * inverse_cell_), ny_ - 1);
    cell_of_[i] = cy * nx_ + cx;
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  scratch_ = std::vector<std::int32_t>(cell_start_.begin(), cell_start_.end() - 1);  // fill cursors
  for (std::size_t i = 0; i < n; ++i) sorted_[scratch_[cell_of_[i]]++] = static_cast<std::int32_t>(i);
  scratch_.clear();
}

void CellList::gather_above(std::int32_t i, std::vector<std::int32_t>& out) const {
  out.clear();
  const std::int32_t c = cell_of_[i];
  const std::int32_t cx = c % nx_, cy = c / nx_;
  for (std::int32_t y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y)
    for (std::int32_t x = std::max(cx - 1, 0); x <= std::min(cx + 1, nx_ - 1); ++x) {
      const std::int32_t cell = y * nx_ + x;
      for (std::int32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
        if (sorted_[k] > i) out.push_back(sorted_[k]);
    }
  // Insertion sort: a handful of candidates per particle.
  for (std::size_t a = 1; a < out.size(); ++a) {
    const std::int32_t v = out[a];
    std::size_t b = a;
    for (; b > 0 && out[b - 1] > v; --b) out[b] = out[b - 1];
    out[b] = v;
  }
}

void NeighbourList::update(std::span<const Eigen::Vector2d> centres, std::span<const double> radii, double skin) {
  const std::size_t n = centres.size();
  bool stale = build_count_ == 0 || built_at_.size() != n || skin != skin_;
  // Moved by skin/2 or more (or a non-finite centre, which the comparison also catches): rebuild.
  const double limit = 0.25 * skin * skin;
  for (std::size_t i = 0; i < n && !stale; ++i) stale = !((centres[i] - built_at_[i]).squaredNorm() < limit);
  if (stale) build(centres, radii, skin);
}

void NeighbourList::build(std::span<const Eigen::Vector2d> centres, std::span<const double> radii, double skin) {
  const std::size_t n = centres.size();
  skin_ = skin;
  built_at_.assign(centres.begin(), centres.end());
  double max_radius = 0.0;
  for (double r : radii) max_radius = std::max(max_radius, r);
  cells_.build(centres, max_radius, skin);
  start_.assign(1, 0);
  start_.reserve(n + 1);
  neighbour_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = static_cast<std::int32_t>(i);
    cells_.for_each_candidate_above(index, [&](std::int32_t j) {
      const double reach = radii[i] + radii[j] + skin;
      if ((centres[j] - centres[i]).squaredNorm() < reach * reach) neighbour_.push_back(j);
    });
    start_.push_back(static_cast<std::int32_t>(neighbour_.size()));
  }
  note_.assign(neighbour_.size(), 0);
  ++build_count_;
}

}  // namespace cosim::dem
