// The reference element: quadrature exactness (the degrees the assembly relies on) and the P2/P1 bases.
#include <gtest/gtest.h>

#include <cmath>

#include "reference_element.hpp"

namespace cosim::fluid {
namespace {

// ∫_T̂ ξ^a η^b = a! b! / (a + b + 2)!
double exact_monomial(int a, int b) {
  return std::tgamma(a + 1) * std::tgamma(b + 1) / std::tgamma(a + b + 3);
}

double integrate(const reference::Rule& rule, int a, int b) {
  double s = 0;
  for (const auto& q : rule) s += q.weight * std::pow(q.xi.x(), a) * std::pow(q.xi.y(), b);
  return s;
}

TEST(ReferenceElement, Radon7IsExactToDegree5) {
  for (int a = 0; a <= 5; ++a) {
    for (int b = 0; a + b <= 5; ++b) {
      EXPECT_NEAR(integrate(reference::volume_rule_degree5(), a, b), exact_monomial(a, b), 1e-15) << a << "," << b;
    }
  }
  EXPECT_GT(std::abs(integrate(reference::volume_rule_degree5(), 6, 0) - exact_monomial(6, 0)), 1e-8);
}

TEST(ReferenceElement, Dunavant12IsExactToDegree6) {
  for (int a = 0; a <= 6; ++a) {
    for (int b = 0; a + b <= 6; ++b) {
      // The tabulated weights carry 15 digits.
      EXPECT_NEAR(integrate(reference::volume_rule_degree6(), a, b), exact_monomial(a, b), 1e-14) << a << "," << b;
    }
  }
}

TEST(ReferenceElement, EdgeRuleIsExactToDegree9) {
  for (int k = 0; k <= 9; ++k) {
    double s = 0;
    for (const auto& q : reference::edge_rule()) s += q.weight * std::pow(q.s, k);
    EXPECT_NEAR(s, 1.0 / (k + 1), 1e-15) << k;
  }
}

TEST(ReferenceElement, P2BasisIsNodalAndPartitionsUnity) {
  const std::array<Eigen::Vector2d, 6> nodes{Eigen::Vector2d(0, 0),   Eigen::Vector2d(1, 0),   Eigen::Vector2d(0, 1),
                                             Eigen::Vector2d(0.5, 0), Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0, 0.5)};
  for (int i = 0; i < 6; ++i) {
    const auto phi = reference::p2_values(nodes[static_cast<std::size_t>(i)]);
    for (int a = 0; a < 6; ++a) EXPECT_NEAR(phi(a), a == i ? 1.0 : 0.0, 1e-15);
  }
  const Eigen::Vector2d xi(0.21, 0.37);
  EXPECT_NEAR(reference::p2_values(xi).sum(), 1.0, 1e-15);
  EXPECT_NEAR(reference::p2_gradients(xi).colwise().sum().norm(), 0.0, 1e-14);
}

TEST(ReferenceElement, P2GradientsMatchFiniteDifferences) {
  const Eigen::Vector2d xi(0.23, 0.41);
  const double h = 1e-6;
  const auto g = reference::p2_gradients(xi);
  for (int d = 0; d < 2; ++d) {
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    e(d) = h;
    const Eigen::Matrix<double, 6, 1> fd = (reference::p2_values(xi + e) - reference::p2_values(xi - e)) / (2 * h);
    EXPECT_LT((fd - g.col(d)).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace cosim::fluid
