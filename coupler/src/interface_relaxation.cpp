#include "cosim/coupler/interface_relaxation.hpp"

#include <cassert>
#include <cmath>

namespace cosim::coupler {

bool AitkenRelaxation::update(std::vector<double>& loads, const std::vector<double>& produced) {
  assert(loads.size() == produced.size());
  const std::size_t n = loads.size();
  std::vector<double> residual(n);
  double r2 = 0.0, h2 = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    residual[k] = produced[k] - loads[k];
    r2 += residual[k] * residual[k];
    h2 += produced[k] * produced[k];
  }
  ++iterations_;
  ratio_ = h2 > 0.0 ? std::sqrt(r2 / h2) : std::sqrt(r2);
  if (std::sqrt(r2) <= tolerance_ * std::sqrt(h2)) return true;
  if (!previous_residual_.empty()) {
    // Küttler & Wall eq. (43): ω_i = −ω_{i−1}·r_{i−1}·Δr / |Δr|², Δr = r_i − r_{i−1}.
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double dr = residual[k] - previous_residual_[k];
      num += previous_residual_[k] * dr;
      den += dr * dr;
    }
    if (den > 0.0) omega_ = -omega_ * num / den;
  }
  for (std::size_t k = 0; k < n; ++k) loads[k] += omega_ * residual[k];
  previous_residual_ = std::move(residual);
  return false;
}

}  // namespace cosim::coupler
