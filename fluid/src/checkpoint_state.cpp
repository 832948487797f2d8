// PoreFlowState in HDF5 (pore_flow_state.hpp: write_state, read_state), for checkpoints of coupled runs.
#include "cosim/fluid/pore_flow_state.hpp"

#include "cosim/output/checkpoint_group_reader.hpp"
#include "cosim/output/h5_file.hpp"

#include <string>

namespace cosim::fluid {
namespace {

std::string join(std::string_view group, std::string_view name) { return std::string(group) + "/" + std::string(name); }

std::vector<double> flatten(std::span<const Eigen::Vector2d> v) {
  std::vector<double> out;
  out.reserve(2 * v.size());
  for (const auto& x : v) out.insert(out.end(), {x.x(), x.y()});
  return out;
}
std::vector<double> flatten(std::span<const RigidPose> poses) {
  std::vector<double> out;
  for (const auto& p : poses) out.insert(out.end(), {p.position.x(), p.position.y(), p.angle});
  return out;
}

/// Rows of (x, y, θ) as poses.
std::vector<RigidPose> poses(const output::CheckpointGroupReader& r, std::string_view name) {
  std::size_t rows = 0;
  const std::vector<double> flat = r.double_rows(name, 3, rows);
  std::vector<RigidPose> out(rows);
  for (std::size_t i = 0; i < rows; ++i) out[i] = {{flat[3 * i], flat[3 * i + 1]}, flat[3 * i + 2]};
  return out;
}

std::vector<double> column(const output::CheckpointGroupReader& r, std::string_view name) {
  std::size_t rows = 0;
  return r.double_rows(name, 0, rows);
}

}  // namespace

void write_state(output::H5File& file, std::string_view group, const PoreFlowState& s) {
  const std::string g(group);
  file.create_group(g);
  file.set_attribute(g, "steps", s.solver.steps);
  file.set_attribute(g, "solver_dt_previous", s.solver.dt_previous);
  file.set_attribute(g, "time", s.solver.time);
  file.set_attribute(g, "dt_previous", s.dt_previous);
  file.set_attribute(g, "remesh_count", s.remesh_count);
  file.set_attribute(g, "mesh_version", s.mesh_version);
  file.set_attribute(g, "factorization_stale", s.solver.factorization_stale ? 1 : 0);
  file.set_attribute(g, "factored_time_coefficient", s.solver.factored_time_coefficient);
  const Mesh& m = s.generated_mesh;
  file.write_dataset(join(g, "generated_nodes"), flatten(m.nodes), {m.nodes.size(), 2});
  std::vector<std::int64_t> triangles, boundary;
  for (const auto& t : m.triangles) triangles.insert(triangles.end(), {t[0], t[1], t[2]});
  for (const auto& e : m.boundary) boundary.insert(boundary.end(), {e.a, e.b, e.marker});
  file.write_dataset(join(g, "triangles"), triangles, {m.triangles.size(), 3});
  file.write_dataset(join(g, "boundary_edges"), boundary, {m.boundary.size(), 3});
  file.write_dataset(join(g, "generated_poses"), flatten(s.generated_poses), {s.generated_poses.size(), 3});
  file.write_dataset(join(g, "poses"), flatten(s.poses), {s.poses.size(), 3});
  file.write_dataset(join(g, "p2_nodes"), flatten(s.p2_nodes), {s.p2_nodes.size(), 2});
  file.write_dataset(join(g, "p2_previous"), flatten(s.p2_previous), {s.p2_previous.size(), 2});
  const WallVelocities& w = s.boundary.walls;
  const std::vector<Eigen::Vector2d> walls{w.floor, w.left, w.right, w.lid};
  file.write_dataset(join(g, "wall_velocities"), flatten(walls), {4, 2});
  file.write_dataset(join(g, "core_velocities"), flatten(s.boundary.core_velocities), {s.boundary.core_velocities.size(), 2});
  file.write_dataset(join(g, "core_angular_velocities"), s.boundary.core_angular_velocities, {s.boundary.core_angular_velocities.size()});
  file.write_dataset(join(g, "solution"), s.solver.solution, {s.solver.solution.size()});
  file.write_dataset(join(g, "u_n"), flatten(s.solver.u_n), {s.solver.u_n.size(), 2});
  file.write_dataset(join(g, "u_nm1"), flatten(s.solver.u_nm1), {s.solver.u_nm1.size(), 2});
  file.write_dataset(join(g, "last_residual"), s.solver.last_residual, {s.solver.last_residual.size()});
  file.write_dataset(join(g, "last_residual_true_stress"), s.solver.last_residual_true_stress,
                     {s.solver.last_residual_true_stress.size()});
  file.write_dataset(join(g, "factored_values"), s.solver.factored_values, {s.solver.factored_values.size()});
}

PoreFlowState read_state(const output::H5File& file, std::string_view group) {
  const output::CheckpointGroupReader r(file, group);
  PoreFlowState s;
  s.solver.steps = static_cast<int>(r.integer("steps"));
  s.solver.dt_previous = r.number("solver_dt_previous");
  s.solver.time = r.number("time");
  s.dt_previous = r.number("dt_previous");
  s.remesh_count = static_cast<int>(r.integer("remesh_count"));
  s.mesh_version = static_cast<int>(r.integer("mesh_version"));
  s.solver.factorization_stale = r.integer("factorization_stale") != 0;
  s.solver.factored_time_coefficient = r.number("factored_time_coefficient");
  s.generated_mesh.nodes = r.vectors("generated_nodes");
  const auto node_count = static_cast<std::int64_t>(s.generated_mesh.nodes.size());
  auto node = [&](std::int64_t k, const char* what) {
    if (k < 0 || k >= node_count) r.fail(join(group, what) + " refers to node " + std::to_string(k) + " of " + std::to_string(node_count));
    return static_cast<int>(k);
  };
  std::size_t rows = 0;
  const std::vector<std::int64_t> triangles = r.int64_rows("triangles", 3, rows);
  for (std::size_t t = 0; t < rows; ++t)
    s.generated_mesh.triangles.push_back({node(triangles[3 * t], "triangles"), node(triangles[3 * t + 1], "triangles"),
                                          node(triangles[3 * t + 2], "triangles")});
  const std::vector<std::int64_t> boundary = r.int64_rows("boundary_edges", 3, rows);
  for (std::size_t e = 0; e < rows; ++e)
    s.generated_mesh.boundary.push_back({node(boundary[3 * e], "boundary_edges"), node(boundary[3 * e + 1], "boundary_edges"),
                                         static_cast<int>(boundary[3 * e + 2])});
  s.generated_poses = poses(r, "generated_poses");
  s.poses = poses(r, "poses");
  s.p2_nodes = r.vectors("p2_nodes");
  s.p2_previous = r.vectors("p2_previous");
  const std::vector<Eigen::Vector2d> walls = r.vectors("wall_velocities");
  if (walls.size() != 4) r.fail(join(group, "wall_velocities") + " must have 4 rows (floor, left, right, lid)");
  s.boundary.walls = {walls[0], walls[1], walls[2], walls[3]};
  s.boundary.core_velocities = r.vectors("core_velocities");
  s.boundary.core_angular_velocities = column(r, "core_angular_velocities");
  s.solver.solution = column(r, "solution");
  s.solver.u_n = r.vectors("u_n");
  s.solver.u_nm1 = r.vectors("u_nm1");
  s.solver.last_residual = column(r, "last_residual");
  s.solver.last_residual_true_stress = column(r, "last_residual_true_stress");
  s.solver.factored_values = column(r, "factored_values");
  return s;
}

}  // namespace cosim::fluid
