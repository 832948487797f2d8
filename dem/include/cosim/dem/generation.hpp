#pragma once
// Packing generation after the paper's Sec. 5.1: regular polygons inscribed in ellipses (semi-axes aspect·L and
// L), each corner's radius randomized by ±jitter, only convex shapes kept, random orientation, centres on a
// regular grid with a free stripe along the left and right walls. Deterministic for a given seed (std::mt19937_64
// is fully specified by the C++ standard, and uniform numbers are formed from its bits here, not by the
// implementation-defined std::uniform_real_distribution).

#include "cosim/dem/parameters.hpp"
#include "cosim/dem/particle.hpp"

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace cosim::dem {

struct GenerationSpec {
  std::int64_t count = 0;         ///< number of particles
  double length_scale = 0.0;      ///< L: the ellipse's semi-minor axis, m
  int corners_min = 5;            ///< corner count drawn uniformly from [corners_min, corners_max]
  int corners_max = 9;
  double aspect = 1.2;            ///< semi-major / semi-minor axis
  double radius_jitter = 0.1;     ///< each corner radius is multiplied by 1 + U(−jitter, +jitter)
  std::uint64_t seed = 1;
  double free_stripe = 0.0;       ///< m, left free along each side wall
  std::optional<double> spacing;  ///< grid pitch, m; empty: the largest possible diameter + 5 %
};

/// Uniform in [0, 1) from the top 53 bits of one draw.
double uniform01(std::mt19937_64& rng);

/// One random convex shape in its ellipse frame (ellipse centre at the origin, major axis along x, not yet
/// rotated): corner k at (1 + u_k)·(aspect·L·cos φ_k, L·sin φ_k), φ_k = 2πk/n. Redrawn until convex.
geometry::Polygon random_shape(std::mt19937_64& rng, const GenerationSpec& spec);

/// The grid pitch used for `spec` (spacing or the default).
double grid_spacing(const GenerationSpec& spec);

/// All particles on the grid, at rest, lowest row first. Throws std::invalid_argument when not one column fits
/// between the free stripes, or when the grid does not fit under a lid.
std::vector<Particle> generate_particles(const GenerationSpec& spec, const BoxWalls& box, double density);

}  // namespace cosim::dem
