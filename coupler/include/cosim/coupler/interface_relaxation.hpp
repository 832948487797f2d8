// Fixed-point sub-iterations of an implicitly (strongly) coupled step, on the interface loads, with Aitken's
// dynamic relaxation (Irons & Tuck 1969; Küttler & Wall, Comput. Mech. 43 (2008) 61, eqs. (42)–(44)).
//
// The coupled step t_n → t_{n+1} is the fixed point F = H(F) of "DEM step with the loads F, then the fluid step to
// the DEM's new poses and velocities, which returns the loads H(F)". With the residual r_i = H(F_i) − F_i:
//   F_{i+1} = F_i + ω_i·r_i,    ω_i = −ω_{i−1}·r_{i−1}·(r_i − r_{i−1}) / |r_i − r_{i−1}|²   (i ≥ 1).
// For the added-mass model problem H(F) = b − s·F (s = slope > 0, s > 1 being where the plain iteration
// diverges) the optimal ω is 1/(1 + s), and Aitken finds it after one step: the second update is exact.
// Vectors are the loads of all particles as (fx, fy, torque / radius_i), N/m, so force and torque residuals have
// one unit and the same weight.
#pragma once

#include <cstddef>
#include <vector>

namespace cosim::coupler {

/// The sub-iterations of one step (a value type; one per coupled step, seeded with the last step's ω).
/// Converged when |r_i| <= tolerance·|H(F_i)| (Euclidean norms).
class AitkenRelaxation {
 public:
  AitkenRelaxation(double omega0, double tolerance) : omega_(omega0), tolerance_(tolerance) {}

  /// Given the loads used, F_i, and the loads they produced, H(F_i): true if |r_i| <= tolerance·|H(F_i)|;
  /// otherwise writes the next loads F_{i+1} into `loads` (in place of F_i).
  bool update(std::vector<double>& loads, const std::vector<double>& produced);

  int iterations() const { return iterations_; }   ///< calls to update so far
  double omega() const { return omega_; }          ///< the last relaxation factor used
  double residual_ratio() const { return ratio_; } ///< |r_i| / |H(F_i)| of the last call

 private:
  double omega_;
  double tolerance_;
  int iterations_ = 0;
  double ratio_ = 0.0;
  std::vector<double> previous_residual_;
};

}  // namespace cosim::coupler
