// Sound speed in a space-filling column (Sec. 2: the characteristic length l "serves to adapt the sound velocity
// in a space filling packing to the sound velocity of the continuum material", c = sqrt(Y/ρ)).
//
// A column of blocks of width a in face contact is a chain of masses ρ·a·h_k joined by linear springs
// K = Y·a/l (A = a·δ in eq. (1)). With l = l1 + l2 (the two half-blocks in series) the compliance per unit length
// is 1/(Y·a), the mass per unit length ρ·a, so long waves travel at c = sqrt(Y/ρ) for any block heights. With the
// reference form l = 4·l1·l2/(l1 + l2) equal blocks give c too, but blocks of heights a and 2a give
// c·3/(2√2) ≈ 1.061·c; the formula as printed, l = l1·l2/(l1 + l2), gives l = a/4 for equal blocks, so 2·c.
//
// The test pushes the bottom block with a smooth force pulse (sin², 20/ω0 long, so the wavelength is ≫ a and the
// discrete chain's dispersion is below 1 %) and fits the arrival time of the velocity peak against height.
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace cosim::dem {
namespace {

constexpr double kSide = 0.01, kYoung = 1e6, kDensity = 5000;
const double kContinuum = std::sqrt(kYoung / kDensity);

// Heights of the blocks from the bottom; returns the measured front speed.
double pulse_speed(const std::vector<double>& heights, CharacteristicLength kind) {
  Material material = testing::frictionless();
  material.characteristic_length = kind;
  const double mass = kDensity * kSide * kSide;
  const double omega0 = std::sqrt(kYoung / mass);
  Parameters params = testing::free_space(material, 0.01 / omega0);
  std::vector<Particle> column;
  double y = 1.0;
  for (double h : heights) {
    column.push_back(make_particle(testing::rectangle(kSide, h), kDensity, {50.0, y + h / 2}, 0.0));
    y += h;
  }
  Simulation sim(column, params);
  const std::size_t n = column.size();
  const double pulse = 20.0 / omega0, force = 1.0;  // N/m: overlaps ~1e-6 of a
  std::vector<Eigen::Vector2d> loads(n, Eigen::Vector2d::Zero());
  std::vector<double> torques(n, 0.0);
  std::vector<double> peak_time(n, 0.0);
  std::vector<double> v_prev(n, 0.0), v_prev2(n, 0.0);
  // Free-flight speed the pulse leaves behind in a uniform chain is of the order of the pulse's velocity
  // amplitude; a peak counts when it exceeds a quarter of the largest speed the driven block reached.
  double drive_peak = 0.0;
  const double end = pulse + 1.5 * (y - 1.0) / kContinuum;
  while (sim.time() < end) {
    const double t = sim.time() + sim.dt();
    const double s = t < pulse ? std::sin(std::numbers::pi * t / pulse) : 0.0;
    loads[0].y() = force * s * s;
    sim.set_external_loads(loads, torques);
    sim.step();
    drive_peak = std::max(drive_peak, sim.particles()[0].velocity.y());
    for (std::size_t k = 0; k < n; ++k) {
      const double v = sim.particles()[k].velocity.y();
      // The first local maximum above the threshold (the incident pulse, before any reflection from the free
      // top): refined by the parabola through three samples.
      if (peak_time[k] == 0.0 && v_prev[k] > v && v_prev[k] >= v_prev2[k] && v_prev[k] > 0.25 * drive_peak) {
        const double denom = v_prev2[k] - 2 * v_prev[k] + v;
        const double shift = denom != 0.0 ? 0.5 * (v_prev2[k] - v) / denom : 0.0;
        peak_time[k] = sim.time() - sim.dt() + shift * sim.dt();
      }
      v_prev2[k] = v_prev[k];
      v_prev[k] = v;
    }
  }
  // Least squares of peak time against the block centre height, over the blocks past the first fifth.
  double sx = 0, sy = 0, sxx = 0, sxy = 0, count = 0;
  double centre = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double h = centre + heights[k] / 2;
    centre += heights[k];
    if (k < n / 5 || k > (3 * n) / 5 || peak_time[k] == 0.0) continue;
    sx += h;
    sy += peak_time[k];
    sxx += h * h;
    sxy += h * peak_time[k];
    ++count;
  }
  EXPECT_GT(count, 0.3 * n);
  const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  std::printf("speed/c = %.4f\n", 1.0 / slope / kContinuum);
  return 1.0 / slope;
}

TEST(SoundSpeed, ColumnOfSquaresTravelsAtTheContinuumSpeed) {
  const std::vector<double> squares(120, kSide);
  EXPECT_NEAR(pulse_speed(squares, CharacteristicLength::series) / kContinuum, 1.0, 0.03);
  EXPECT_NEAR(pulse_speed(squares, CharacteristicLength::reference) / kContinuum, 1.0, 0.03);
}

TEST(SoundSpeed, PrintedFormulaDoublesTheSpeed) {
  const std::vector<double> squares(120, kSide);
  EXPECT_NEAR(pulse_speed(squares, CharacteristicLength::printed) / kContinuum, 2.0, 0.06);
}

TEST(SoundSpeed, UnequalBlocksOnlySeriesKeepsTheContinuumSpeed) {
  std::vector<double> blocks;
  for (int k = 0; k < 80; ++k) blocks.push_back(k % 2 == 0 ? kSide : 2 * kSide);
  const double series = pulse_speed(blocks, CharacteristicLength::series);
  EXPECT_NEAR(series / kContinuum, 1.0, 0.03);
  // The same chain with the reference form is faster by the factor derived above (the chain's dispersion,
  // ~2 % at this pulse length, cancels in the ratio).
  const double reference = pulse_speed(blocks, CharacteristicLength::reference);
  EXPECT_NEAR(reference / series, 3.0 / (2.0 * std::sqrt(2.0)), 0.01);
}

}  // namespace
}  // namespace cosim::dem
