// Point evaluation and integral norms of P2–P1 fields.
#pragma once

#include <functional>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "cosim/fluid/taylor_hood_space.hpp"

namespace cosim::fluid {

/// The P2 velocity and P1 pressure at a point, located by a search over the triangles (straight-sided: the
/// point is placed by its barycentric coordinates in the corner triangle). Cost O(triangles): for probes,
/// not for inner loops. std::nullopt if x is outside the mesh (by more than 1e-10 relative).
struct PointValue { Eigen::Vector2d velocity; double pressure; };
std::optional<PointValue> evaluate_at(const TaylorHoodSpace& space, std::span<const double> solution,
                                      const Eigen::Vector2d& x);

/// Errors of a discrete solution against an exact one, by 12-point (degree-6) quadrature on every triangle
/// (on the isoparametric geometry). The pressure error is taken after removing the mean of p_h − p over Ω
/// (pressure defined up to a constant); set `pressure_mean_free = false` to compare absolute levels.
struct ErrorNorms {
  double velocity_l2 = 0;      ///< ‖u − u_h‖_{L2}
  double velocity_h1_semi = 0; ///< ‖∇(u − u_h)‖_{L2}
  double pressure_l2 = 0;      ///< ‖p − p_h − mean‖_{L2}
};
struct ExactSolution {
  std::function<Eigen::Vector2d(const Eigen::Vector2d&)> velocity;
  std::function<Eigen::Matrix2d(const Eigen::Vector2d&)> velocity_gradient;  ///< (i, j) = ∂u_i/∂x_j
  std::function<double(const Eigen::Vector2d&)> pressure;
};
ErrorNorms error_norms(const TaylorHoodSpace& space, std::span<const double> solution, const ExactSolution& exact,
                       bool pressure_mean_free = true);

/// ∫_Ω 1 dx and ∫_Ω p_h dx on the (isoparametric) geometry.
double domain_area(const TaylorHoodSpace& space);
double pressure_integral(const TaylorHoodSpace& space, std::span<const double> solution);

}  // namespace cosim::fluid
