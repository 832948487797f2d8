#include "reference_element.hpp"

#include <cmath>

namespace cosim::fluid::reference {

Eigen::Matrix<double, kVelocityNodes, 1> p2_values(const Eigen::Vector2d& xi) {
  const double l1 = xi.x(), l2 = xi.y(), l0 = 1.0 - l1 - l2;
  Eigen::Matrix<double, kVelocityNodes, 1> phi;
  phi << l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1), 4 * l0 * l1, 4 * l1 * l2, 4 * l2 * l0;
  return phi;
}

Eigen::Matrix<double, kVelocityNodes, 2> p2_gradients(const Eigen::Vector2d& xi) {
  const double l1 = xi.x(), l2 = xi.y(), l0 = 1.0 - l1 - l2;
  // ∂λ0 = (−1, −1), ∂λ1 = (1, 0), ∂λ2 = (0, 1).
  Eigen::Matrix<double, kVelocityNodes, 2> d;
  d << -(4 * l0 - 1), -(4 * l0 - 1),
       4 * l1 - 1, 0.0,
       0.0, 4 * l2 - 1,
       4 * (l0 - l1), -4 * l1,
       4 * l2, 4 * l1,
       -4 * l2, 4 * (l0 - l2);
  return d;
}

Eigen::Matrix<double, kPressureNodes, 1> p1_values(const Eigen::Vector2d& xi) {
  return {1.0 - xi.x() - xi.y(), xi.x(), xi.y()};
}

TabulatedPoint tabulate(const Eigen::Vector2d& xi, double weight) {
  return {xi, weight, p2_values(xi), p2_gradients(xi), p1_values(xi)};
}

namespace {

// Adds the points of a symmetric orbit given in barycentric coordinates (a, b, c) with weight w (sum 1).
void add_orbit(Rule& rule, double a, double b, double c, double w) {
  const std::array<std::array<double, 3>, 6> perms{{{a, b, c}, {b, c, a}, {c, a, b}, {b, a, c}, {a, c, b}, {c, b, a}}};
  const int count = (a == b && b == c) ? 1 : (a == b || b == c || a == c) ? 3 : 6;
  for (int k = 0; k < count; ++k) {
    rule.push_back(tabulate({perms[k][1], perms[k][2]}, 0.5 * w));
  }
}

Rule make_radon7() {
  Rule rule;
  const double s15 = std::sqrt(15.0);
  const double a1 = (6.0 - s15) / 21.0, a2 = (6.0 + s15) / 21.0;
  add_orbit(rule, 1.0 / 3, 1.0 / 3, 1.0 / 3, 9.0 / 40.0);
  add_orbit(rule, a1, a1, 1 - 2 * a1, (155.0 - s15) / 1200.0);
  add_orbit(rule, a2, a2, 1 - 2 * a2, (155.0 + s15) / 1200.0);
  return rule;
}

Rule make_dunavant12() {
  Rule rule;
  add_orbit(rule, 0.249286745170910, 0.249286745170910, 0.501426509658179, 0.116786275726379);
  add_orbit(rule, 0.063089014491502, 0.063089014491502, 0.873821971016996, 0.050844906370207);
  add_orbit(rule, 0.053145049844817, 0.310352451033784, 0.636502499121399, 0.082851075618374);
  return rule;
}

}  // namespace

const Rule& volume_rule_degree5() {
  static const Rule rule = make_radon7();
  return rule;
}

const Rule& volume_rule_degree6() {
  static const Rule rule = make_dunavant12();
  return rule;
}

const std::array<EdgePoint, 5>& edge_rule() {
  static const std::array<EdgePoint, 5> rule = [] {
    const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
    const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                         0.2369268850561891};
    std::array<EdgePoint, 5> r{};
    for (int i = 0; i < 5; ++i) r[i] = {0.5 * (x[i] + 1.0), 0.5 * w[i]};
    return r;
  }();
  return rule;
}

Eigen::Vector2d edge_point(int edge, double s) {
  static const std::array<Eigen::Vector2d, 3> corners{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                                      Eigen::Vector2d(0, 1)};
  const auto [i, j] = kEdgeCorners[edge];
  return (1.0 - s) * corners[i] + s * corners[j];
}

}  // namespace cosim::fluid::reference
