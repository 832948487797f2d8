// The geometry map of one element at a reference point: straight (affine, from the corners) or isoparametric
// (quadratic, from all six P2 nodes), and the physical gradients of the P2 basis.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

#include "reference_element.hpp"

namespace cosim::fluid {

using ElementCoordinates = Eigen::Matrix<double, 6, 2>;  ///< row a: position of local P2 node a (m)

struct MappedPoint {
  Eigen::Vector2d x;                         ///< physical position, m
  double det_j;                              ///< det of ∂x/∂ξ (> 0 for a valid element)
  Eigen::Matrix<double, 6, 2> grad_phi;      ///< row a: ∇φ_a in physical coordinates, 1/m
  Eigen::Matrix2d jacobian;                  ///< ∂x/∂ξ, column j = ∂x/∂ξ_j
};

inline MappedPoint map_point(const ElementCoordinates& nodes, bool curved, const Eigen::Vector2d& xi,
                             const Eigen::Matrix<double, 6, 1>& phi, const Eigen::Matrix<double, 6, 2>& dphi) {
  MappedPoint m;
  if (curved) {
    m.x = nodes.transpose() * phi;
    m.jacobian = nodes.transpose() * dphi;
  } else {
    const Eigen::Vector2d x0 = nodes.row(0).transpose();
    m.jacobian.col(0) = nodes.row(1).transpose() - x0;
    m.jacobian.col(1) = nodes.row(2).transpose() - x0;
    m.x = x0 + m.jacobian * xi;
  }
  m.det_j = m.jacobian.determinant();
  // ∇φ = J^{-T} ∇̂φ, i.e. row-wise grad_phi = dphi · J^{-1}.
  m.grad_phi = dphi * m.jacobian.inverse();
  return m;
}

inline MappedPoint map_point(const ElementCoordinates& nodes, bool curved, const reference::TabulatedPoint& q) {
  return map_point(nodes, curved, q.xi, q.phi, q.dphi);
}

}  // namespace cosim::fluid
