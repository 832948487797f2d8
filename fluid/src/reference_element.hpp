// The reference triangle T̂ = {(ξ, η): ξ, η >= 0, ξ + η <= 1}, its P2 and P1 bases and the quadrature rules used
// by the assembly, tabulated once.
//
// Local node order (the same for the geometry map and the P2 velocity): 0, 1, 2 the corners (CCW), 3 the
// midpoint of edge 0–1, 4 of edge 1–2, 5 of edge 2–0. Barycentric λ0 = 1 − ξ − η, λ1 = ξ, λ2 = η;
// φ_i = λ_i(2λ_i − 1) (i < 3), φ_3 = 4λ0λ1, φ_4 = 4λ1λ2, φ_5 = 4λ2λ0; P1 pressure ψ_k = λ_k.
//
// Quadrature (weights include the reference area 1/2):
//  - `volume_rule_degree5()`: Radon's 7-point rule, exact for degree 5. On straight elements this integrates
//    every term of the Navier–Stokes residual and Jacobian exactly: mass φφ (4), convection φ(u·∇φ) (5),
//    viscous ∇φ·∇φ (2), pressure ψ∇φ (2).
//  - `volume_rule_degree6()`: Dunavant's 12-point rule, exact for degree 6. Used on curved (isoparametric)
//    elements, where the integrands are rational in (ξ, η) and no rule is exact, and for error norms.
//  - `edge_rule()`: 5-point Gauss–Legendre on [0, 1], exact for degree 9 on straight edges.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace cosim::fluid::reference {

inline constexpr int kVelocityNodes = 6;  ///< P2 nodes per triangle
inline constexpr int kPressureNodes = 3;  ///< P1 nodes per triangle

/// Corner pairs of the local edges, in the order of the mid-edge nodes 3, 4, 5.
inline constexpr std::array<std::array<int, 2>, 3> kEdgeCorners{{{0, 1}, {1, 2}, {2, 0}}};

/// A quadrature point with everything the element loop needs, tabulated on the reference triangle.
struct TabulatedPoint {
  Eigen::Vector2d xi;                                     ///< reference coordinates
  double weight;                                          ///< reference weight (sums to 1/2)
  Eigen::Matrix<double, kVelocityNodes, 1> phi;           ///< P2 basis values
  Eigen::Matrix<double, kVelocityNodes, 2> dphi;          ///< P2 basis gradients w.r.t. (ξ, η), one row each
  Eigen::Matrix<double, kPressureNodes, 1> psi;           ///< P1 basis values
};

using Rule = std::vector<TabulatedPoint>;

/// P2 basis values at a reference point.
Eigen::Matrix<double, kVelocityNodes, 1> p2_values(const Eigen::Vector2d& xi);
/// P2 basis gradients w.r.t. (ξ, η) at a reference point (row a = ∇̂φ_a).
Eigen::Matrix<double, kVelocityNodes, 2> p2_gradients(const Eigen::Vector2d& xi);
/// P1 basis values (barycentric coordinates) at a reference point.
Eigen::Matrix<double, kPressureNodes, 1> p1_values(const Eigen::Vector2d& xi);

TabulatedPoint tabulate(const Eigen::Vector2d& xi, double weight);

const Rule& volume_rule_degree5();
const Rule& volume_rule_degree6();

/// Gauss–Legendre points s ∈ [0, 1] with weights summing to 1.
struct EdgePoint { double s; double weight; };
const std::array<EdgePoint, 5>& edge_rule();

/// Reference coordinates of the point at parameter s ∈ [0, 1] along local edge `edge` (0: 0→1, 1: 1→2, 2: 2→0).
Eigen::Vector2d edge_point(int edge, double s);

}  // namespace cosim::fluid::reference
