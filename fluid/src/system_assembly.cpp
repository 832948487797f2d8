#include "system_assembly.hpp"

#include <algorithm>

namespace cosim::fluid {

namespace {

/// The triangles 0 … count − 1 in order, as a range for the element loop. (Not std::views::iota: clang 14 with
/// libstdc++ 12 — the sanitizer build's pair on Debian 12 — rejects it.)
struct AllTriangles {
  struct Iterator {
    int t;
    int operator*() const { return t; }
    Iterator& operator++() { ++t; return *this; }
    bool operator!=(const Iterator& other) const { return t != other.t; }
  };
  int count;
  Iterator begin() const { return {0}; }
  Iterator end() const { return {count}; }
};

/// The element loop of assemble_system over the triangles `triangles` yields (ascending), or all of them.
template <typename TriangleRange>
void assemble_over(const TaylorHoodSpace& space, const SystemPattern* pattern, const AssemblyInput& input,
                   const TriangleRange& triangles, std::vector<double>& residual, std::vector<double>* values) {
  residual.assign(static_cast<std::size_t>(space.dof_count()), 0.0);
  if (values != nullptr) values->assign(static_cast<std::size_t>(pattern->nonzeros()), 0.0);
  const auto& x = input.solution;
  const auto& p2 = space.p2_nodes();
  const int n2 = space.p2_node_count();
  ElementCoordinates coords;
  ElementFields fields;
  ElementVector r_e;
  ElementMatrix j_e;
  for (const int t : triangles) {
    const auto& nodes = space.element_nodes(t);
    const auto dofs = space.element_dofs(t);
    for (int a = 0; a < 6; ++a) {
      const auto node = static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)]);
      coords.row(a) = p2[node].transpose();
      fields.velocity(a, 0) = x[node];
      fields.velocity(a, 1) = x[node + static_cast<std::size_t>(n2)];
      const Eigen::Vector2d c = input.convecting != nullptr ? (*input.convecting)[node]
                                                            : Eigen::Vector2d(fields.velocity.row(a).transpose());
      const Eigen::Vector2d w = input.mesh_velocity != nullptr ? (*input.mesh_velocity)[node] : Eigen::Vector2d::Zero();
      fields.convecting.row(a) = (c - w).transpose();
      const Eigen::Vector2d h = input.history != nullptr ? (*input.history)[node] : Eigen::Vector2d::Zero();
      fields.history.row(a) = h.transpose();
    }
    for (int k = 0; k < 3; ++k) fields.pressure(k) = x[static_cast<std::size_t>(dofs[12 + static_cast<std::size_t>(k)])];
    r_e.setZero();
    if (values != nullptr) j_e.setZero();
    navier_stokes_element(coords, space.is_curved(t), fields, input.coefficients, r_e, values != nullptr ? &j_e : nullptr);
    for (int i = 0; i < 15; ++i) residual[static_cast<std::size_t>(dofs[static_cast<std::size_t>(i)])] += r_e(i);
    if (values != nullptr) {
      const auto scatter = pattern->element_scatter(t);
      double* v = values->data();
      const double* je = j_e.data();  // column-major, as the scatter map
      for (int k = 0; k < 225; ++k) {
        const std::int32_t pos = scatter[static_cast<std::size_t>(k)];
        if (pos >= 0) v[pos] += je[k];
      }
    }
  }
  if (values != nullptr) {
    for (std::int64_t pos : pattern->constrained_diagonal) (*values)[static_cast<std::size_t>(pos)] = 1.0;
  }
}

}  // namespace

void assemble_system(const TaylorHoodSpace& space, const SystemPattern& pattern, const AssemblyInput& input,
                     std::vector<double>& residual, std::vector<double>* values) {
  assemble_over(space, &pattern, input, AllTriangles{space.triangle_count()}, residual, values);
}

BoundaryRows boundary_rows(const TaylorHoodSpace& space) {
  std::vector<char> on_boundary(static_cast<std::size_t>(space.p2_node_count()), 0);
  for (int marker : space.markers())
    for (int node : space.boundary_nodes(marker)) on_boundary[static_cast<std::size_t>(node)] = 1;
  BoundaryRows rows;
  rows.complete.assign(static_cast<std::size_t>(space.dof_count()), 0);
  for (int t = 0; t < space.triangle_count(); ++t) {
    const auto& nodes = space.element_nodes(t);
    if (std::none_of(nodes.begin(), nodes.end(), [&](int n) { return on_boundary[static_cast<std::size_t>(n)] != 0; }))
      continue;
    rows.triangles.push_back(t);
  }
  for (int node = 0; node < space.p2_node_count(); ++node) {
    if (!on_boundary[static_cast<std::size_t>(node)]) continue;
    rows.complete[static_cast<std::size_t>(space.u_dof(node))] = 1;
    rows.complete[static_cast<std::size_t>(space.v_dof(node))] = 1;
    if (node < space.vertex_count()) rows.complete[static_cast<std::size_t>(space.p_dof(node))] = 1;
  }
  return rows;
}

void assemble_boundary_residual(const TaylorHoodSpace& space, const BoundaryRows& rows, const AssemblyInput& input,
                                std::vector<double>& residual) {
  assemble_over(space, nullptr, input, rows.triangles, residual, nullptr);
  for (std::size_t i = 0; i < residual.size(); ++i)
    if (!rows.complete[i]) residual[i] = 0.0;
}

}  // namespace cosim::fluid
