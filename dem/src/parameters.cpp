#include "cosim/dem/parameters.hpp"

#include "cosim/dem/particle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cosim::dem {

// dt ≤ safety·π·sqrt(m_min/Y) (benchmarks.md, DEM). π·sqrt(m/Y) is about half the period of the stiffest
// contact a particle of mass m can have with this law: a face contact of a particle pair, k ≈ Y and
// m_red = m/2, has period 2π·sqrt(m/(2Y)) = √2·π·sqrt(m/Y); against a wall (k ≈ 2Y, m_red = m) the same.
double stable_time_step(std::span<const Particle> particles, const Material& material, double safety) {
  if (particles.empty()) throw std::invalid_argument("stable_time_step: no particles");
  double m_min = particles[0].mass;
  for (const Particle& p : particles) m_min = std::min(m_min, p.mass);
  return safety * std::numbers::pi * std::sqrt(m_min / material.young);
}

}  // namespace cosim::dem
