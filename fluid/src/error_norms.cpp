#include <cmath>

#include "cosim/fluid/field_evaluation.hpp"
#include "element_geometry.hpp"
#include "element_values.hpp"

namespace cosim::fluid {

namespace {

// Calls visit(mapped point, dV, u_h, ∇u_h, p_h) at every degree-6 quadrature point of every element.
template <class Visit>
void for_each_quadrature_point(const TaylorHoodSpace& space, std::span<const double> solution, Visit&& visit) {
  for (int t = 0; t < space.triangle_count(); ++t) {
    const auto [coords, u, p] = gather_element_values(space, solution, t);
    for (const auto& q : reference::volume_rule_degree6()) {
      const MappedPoint m = map_point(coords, space.is_curved(t), q);
      const Eigen::Vector2d uh = u.transpose() * q.phi;
      const Eigen::Matrix2d grad_uh = u.transpose() * m.grad_phi;
      visit(m, q.weight * m.det_j, uh, grad_uh, p.dot(q.psi));
    }
  }
}

}  // namespace

double domain_area(const TaylorHoodSpace& space) {
  std::vector<double> zero(static_cast<std::size_t>(space.dof_count()), 0.0);
  double area = 0;
  for_each_quadrature_point(space, zero, [&](const MappedPoint&, double dv, const auto&, const auto&, double) { area += dv; });
  return area;
}

double pressure_integral(const TaylorHoodSpace& space, std::span<const double> solution) {
  double integral = 0;
  for_each_quadrature_point(space, solution,
                            [&](const MappedPoint&, double dv, const auto&, const auto&, double ph) { integral += ph * dv; });
  return integral;
}

ErrorNorms error_norms(const TaylorHoodSpace& space, std::span<const double> solution, const ExactSolution& exact,
                       bool pressure_mean_free) {
  double mean = 0;
  if (pressure_mean_free) {
    double integral = 0, area = 0;
    for_each_quadrature_point(space, solution, [&](const MappedPoint& m, double dv, const auto&, const auto&, double ph) {
      integral += (ph - exact.pressure(m.x)) * dv;
      area += dv;
    });
    mean = integral / area;
  }
  ErrorNorms e;
  for_each_quadrature_point(space, solution,
                            [&](const MappedPoint& m, double dv, const Eigen::Vector2d& uh, const Eigen::Matrix2d& guh,
                                double ph) {
                              e.velocity_l2 += (exact.velocity(m.x) - uh).squaredNorm() * dv;
                              e.velocity_h1_semi += (exact.velocity_gradient(m.x) - guh).squaredNorm() * dv;
                              const double ep = ph - exact.pressure(m.x) - mean;
                              e.pressure_l2 += ep * ep * dv;
                            });
  e.velocity_l2 = std::sqrt(e.velocity_l2);
  e.velocity_h1_semi = std::sqrt(e.velocity_h1_semi);
  e.pressure_l2 = std::sqrt(e.pressure_l2);
  return e;
}

}  // namespace cosim::fluid
