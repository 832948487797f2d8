#include "cosim/dem/generation.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cosim::dem {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

geometry::Polygon random_shape(std::mt19937_64& rng, const GenerationSpec& spec) {
  const auto span = static_cast<std::uint64_t>(spec.corners_max - spec.corners_min + 1);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const int n = spec.corners_min + static_cast<int>(rng() % span);
    geometry::Polygon shape;
    shape.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / n;
      const double factor = 1.0 + spec.radius_jitter * (2.0 * uniform01(rng) - 1.0);
      shape.emplace_back(factor * spec.aspect * spec.length_scale * std::cos(phi), factor * spec.length_scale * std::sin(phi));
    }
    if (geometry::is_convex(shape)) return shape;  // Sec. 5.1: only convex particles are used
  }
  throw std::invalid_argument("generation: no convex shape in 10000 attempts (radius_jitter too large for the corner count)");
}

double grid_spacing(const GenerationSpec& spec) {
  return spec.spacing ? *spec.spacing : 1.05 * 2.0 * spec.aspect * spec.length_scale * (1.0 + spec.radius_jitter);
}

std::vector<Particle> generate_particles(const GenerationSpec& spec, const BoxWalls& box, double density) {
  const double s = grid_spacing(spec);
  const double usable = box.width - 2.0 * spec.free_stripe;
  const auto columns = static_cast<std::int64_t>(std::floor(usable / s));
  if (columns < 1)
    throw std::invalid_argument("generation: the grid pitch " + std::to_string(s) + " m does not fit between the free stripes (" +
                                std::to_string(usable) + " m wide)");
  const std::int64_t rows = (spec.count + columns - 1) / columns;
  if (box.lid && static_cast<double>(rows) * s > box.height)
    throw std::invalid_argument("generation: " + std::to_string(rows) + " rows of pitch " + std::to_string(s) +
                                " m do not fit under the lid at " + std::to_string(box.height) + " m");
  const double x0 = spec.free_stripe + 0.5 * (usable - static_cast<double>(columns) * s) + 0.5 * s;
  std::mt19937_64 rng(spec.seed);
  std::vector<Particle> particles;
  particles.reserve(static_cast<std::size_t>(spec.count));
  for (std::int64_t i = 0; i < spec.count; ++i) {
    const std::int64_t row = i / columns, column = i % columns;
    geometry::Polygon shape = random_shape(rng, spec);
    const double angle = 2.0 * std::numbers::pi * uniform01(rng);
    const Eigen::Vector2d centre(x0 + static_cast<double>(column) * s, 0.5 * s + static_cast<double>(row) * s);
    particles.push_back(make_particle(std::move(shape), density, centre, angle));
  }
  return particles;
}

}  // namespace cosim::dem
