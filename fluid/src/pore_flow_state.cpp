// Bit-for-bit comparison of PoreFlow snapshots (pore_flow_state.hpp).
#include "cosim/fluid/pore_flow_state.hpp"

#include <cstring>

namespace cosim::fluid {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }
bool same_bits(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()); }
bool same_bits(const RigidPose& a, const RigidPose& b) { return same_bits(a.position, b.position) && same_bits(a.angle, b.angle); }

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

bool same_bits(const WallVelocities& a, const WallVelocities& b) {
  return same_bits(a.floor, b.floor) && same_bits(a.left, b.left) && same_bits(a.right, b.right) && same_bits(a.lid, b.lid);
}

}  // namespace

bool bitwise_equal(const Mesh& a, const Mesh& b) {
  if (a.triangles != b.triangles || a.boundary.size() != b.boundary.size()) return false;
  for (std::size_t i = 0; i < a.boundary.size(); ++i) {
    const BoundaryEdge &u = a.boundary[i], &v = b.boundary[i];
    if (u.a != v.a || u.b != v.b || u.marker != v.marker) return false;
  }
  return same_bits(a.nodes, b.nodes);
}

bool bitwise_equal(const PoreFlowState& a, const PoreFlowState& b) {
  const SolverHistory &u = a.solver, &v = b.solver;
  const bool solver = same_bits(u.solution, v.solution) && same_bits(u.u_n, v.u_n) && same_bits(u.u_nm1, v.u_nm1) &&
                      u.steps == v.steps && same_bits(u.dt_previous, v.dt_previous) && same_bits(u.time, v.time) &&
                      same_bits(u.last_residual, v.last_residual) &&
                      same_bits(u.last_residual_true_stress, v.last_residual_true_stress) &&
                      same_bits(u.factored_values, v.factored_values) &&
                      u.factorization_stale == v.factorization_stale &&
                      same_bits(u.factored_time_coefficient, v.factored_time_coefficient);
  return solver && bitwise_equal(a.generated_mesh, b.generated_mesh) && same_bits(a.generated_poses, b.generated_poses) &&
         same_bits(a.p2_nodes, b.p2_nodes) && same_bits(a.poses, b.poses) && same_bits(a.boundary.walls, b.boundary.walls) &&
         same_bits(a.boundary.core_velocities, b.boundary.core_velocities) &&
         same_bits(a.boundary.core_angular_velocities, b.boundary.core_angular_velocities) &&
         same_bits(a.p2_previous, b.p2_previous) && same_bits(a.dt_previous, b.dt_previous) &&
         a.remesh_count == b.remesh_count && a.mesh_version == b.mesh_version;
}

}  // namespace cosim::fluid
