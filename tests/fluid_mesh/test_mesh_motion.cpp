// Mesh motion (ALE) with re-meshing: rigid placement of hole nodes, conservation of the fluid area over many
// steps of a rotating and a translating core, no inverted elements, the mesh velocity of a rotating boundary.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "cosim/fluid/mesh/mesh.hpp"
#include "cosim/fluid/mesh/mesh_motion.hpp"
#include "cosim/fluid/mesh/quality.hpp"
#include "cosim/fluid/mesh/remesh_policy.hpp"
#include "test_domains.hpp"

namespace cosim::fluid {
namespace {

using namespace testing;

constexpr double kPi = std::numbers::pi;

/// A box with cores given in their body frames (centroid at the origin) at `poses`.
struct MovingCores {
  double width, height;
  std::vector<geometry::Polygon> body;  // body-frame outlines
  MeshSizing sizing;

  Domain domain(std::span<const RigidPose> poses) const {
    std::vector<geometry::Polygon> holes;
    for (std::size_t i = 0; i < body.size(); ++i) {
      geometry::Polygon p;
      for (const auto& v : body[i]) p.push_back(to_lab(poses[i], v));
      holes.push_back(std::move(p));
    }
    return box_domain(width, height, std::move(holes));
  }
  double fluid_area() const {
    double area = width * height;
    for (const auto& b : body) area -= geometry::area(b);
    return area;
  }
  std::vector<int> markers() const {
    std::vector<int> m;
    for (std::size_t i = 0; i < body.size(); ++i) m.push_back(kFirstHole + static_cast<int>(i));
    return m;
  }
};

struct RunCounts {
  int steps = 0, remeshes = 0;
  double worst_area_error = 0;  // relative
  int inverted = 0;
};

/// Moves the cores along `pose_at(step)` for `steps` steps, re-meshing whenever the criteria say so, and checks
/// the area and inversion of every accepted mesh.
RunCounts run(const MovingCores& setup, int steps, const std::function<std::vector<RigidPose>(int)>& pose_at,
              ExtensionFrame frame, const RemeshCriteria& criteria) {
  RunCounts counts;
  std::vector<RigidPose> poses = pose_at(0);
  Mesh mesh = generate_mesh(setup.domain(poses), setup.sizing);
  MeshMotion motion(mesh, setup.markers(), poses, frame);
  const double exact = setup.fluid_area();
  for (int step = 1; step <= steps; ++step) {
    const std::vector<RigidPose> next = pose_at(step);
    std::vector<Eigen::Vector2d> moved = motion.moved_nodes(next);
    if (remesh_reason(mesh, moved, motion.travel(next), criteria) != RemeshReason::None) {
      // Re-mesh the current (valid) configuration, then move the fresh mesh.
      mesh = generate_mesh(setup.domain(motion.poses()), setup.sizing);
      motion = MeshMotion(mesh, setup.markers(), motion.poses(), frame);
      ++counts.remeshes;
      moved = motion.moved_nodes(next);
    }
    motion.accept(moved, next);
    const MeshQuality q = measure_quality(mesh, moved);
    counts.inverted += q.inverted_count;
    counts.worst_area_error = std::max(counts.worst_area_error, std::abs(q.total_area - exact) / exact);
    ++counts.steps;
  }
  return counts;
}

MovingCores one_pentagon() {
  return {1.0, 1.0, {regular_polygon(5, 0.2, {0, 0}, 0.1)}, {.max_edge = 0.05, .min_angle_deg = 25}};
}

TEST(MeshMotion, UnchangedPosesLeaveEveryNodeInPlace) {
  const MovingCores setup = one_pentagon();
  const std::vector<RigidPose> poses{{{0.5, 0.5}, 0.3}};
  const Mesh mesh = generate_mesh(setup.domain(poses), setup.sizing);
  for (const auto frame : {ExtensionFrame::Reference, ExtensionFrame::Current}) {
    const MeshMotion motion(mesh, setup.markers(), poses, frame);
    const auto moved = motion.moved_nodes(poses);
    for (std::size_t i = 0; i < moved.size(); ++i) EXPECT_LT((moved[i] - mesh.nodes[i]).norm(), 1e-16);
  }
}

TEST(MeshMotion, HoleNodesMoveRigidlyAndWallNodesStay) {
  const MovingCores setup = one_pentagon();
  const std::vector<RigidPose> start{{{0.5, 0.5}, 0.0}}, moved_pose{{{0.52, 0.47}, 0.2}};
  const Mesh mesh = generate_mesh(setup.domain(start), setup.sizing);
  const MeshMotion motion(mesh, setup.markers(), start, ExtensionFrame::Reference);
  const auto moved = motion.moved_nodes(moved_pose);
  for (const auto& e : mesh.boundary)
    for (int n : {e.a, e.b}) {
      if (e.marker == kFirstHole) {
        const Eigen::Vector2d expected = to_lab(moved_pose[0], to_body(start[0], mesh.nodes[n]));
        EXPECT_LT((moved[n] - expected).norm(), 1e-15);
      } else {
        EXPECT_EQ(moved[n], mesh.nodes[n]);
      }
    }
}

TEST(MeshMotion, MeshVelocityOfARotatingBoundaryIsTheChordVelocity) {
  // A node at distance r from the centre, rotated by ω·dt: |x_after − x_before| / dt = 2 r sin(ω dt / 2) / dt.
  const MovingCores setup = one_pentagon();
  const double omega = 3.0, dt = 0.05;
  const std::vector<RigidPose> before{{{0.5, 0.5}, 0.0}}, after{{{0.5, 0.5}, omega * dt}};
  const Mesh mesh = generate_mesh(setup.domain(before), setup.sizing);
  const MeshMotion motion(mesh, setup.markers(), before, ExtensionFrame::Reference);
  const auto w = mesh_velocity(mesh.nodes, motion.moved_nodes(after), dt);
  for (const auto& e : mesh.boundary) {
    if (e.marker != kFirstHole) continue;
    const double r = (mesh.nodes[e.a] - before[0].position).norm();
    EXPECT_NEAR(w[e.a].norm(), 2 * r * std::sin(omega * dt / 2) / dt, 1e-13);
  }
}

TEST(MeshMotion, Bdf2MeshVelocityOfARotatingNodeIsSecondOrder) {
  // x(t) = r (cos ωt, sin ωt): the BDF2 derivative at t_{n+1} errs by dt²·|x‴|/3 = dt² ω³ r / 3 (leading order),
  // the BDF1 (chord) one by dt·|x''|/2 = dt ω² r / 2.
  const double r = 0.003, omega = 5.0;
  auto x = [&](double t) { return Eigen::Vector2d(r * std::cos(omega * t), r * std::sin(omega * t)); };
  auto v = [&](double t) { return Eigen::Vector2d(-r * omega * std::sin(omega * t), r * omega * std::cos(omega * t)); };
  for (const double dt : {1e-2, 5e-3, 2.5e-3}) {
    const double t = 0.3;
    const std::vector<Eigen::Vector2d> previous{x(t - 2 * dt)}, before{x(t - dt)}, after{x(t)};
    const double e2 = (mesh_velocity_bdf2(previous, before, after, dt, dt)[0] - v(t)).norm();
    const double e1 = (mesh_velocity(before, after, dt)[0] - v(t)).norm();
    EXPECT_NEAR(e2, dt * dt * std::pow(omega, 3) * r / 3, 0.1 * dt * dt * std::pow(omega, 3) * r / 3) << dt;
    EXPECT_NEAR(e1, dt * omega * omega * r / 2, 0.1 * dt * omega * omega * r / 2) << dt;
  }
  // Variable step: exact for a quadratic path x = a + b t + c t².
  auto q = [](double t) { return Eigen::Vector2d(1 + 2 * t + 3 * t * t, -t * t); };
  const double t0 = 0.1, h1 = 0.02, h2 = 0.035;
  const std::vector<Eigen::Vector2d> q0{q(t0)}, q1{q(t0 + h1)}, q2{q(t0 + h1 + h2)};
  const auto w = mesh_velocity_bdf2(q0, q1, q2, h1, h2);
  const double t = t0 + h1 + h2;
  EXPECT_LT((w[0] - Eigen::Vector2d(2 + 6 * t, -2 * t)).norm(), 1e-12);
}

TEST(MeshMotion, RotatingCoreKeepsTheFluidAreaOverTwoTurns) {
  const MovingCores setup = one_pentagon();
  const int steps = 720;  // 1° per step
  auto pose_at = [](int step) { return std::vector<RigidPose>{{{0.5, 0.5}, 2 * kPi * step / 360.0}}; };
  for (const auto frame : {ExtensionFrame::Reference, ExtensionFrame::Current}) {
    const RunCounts c = run(setup, steps, pose_at, frame, {.min_shape_quality = 0.3});
    std::printf("rotating pentagon, %s frame: %d steps, %d re-meshes, worst relative area error %.2e\n",
                frame == ExtensionFrame::Reference ? "reference" : "current", c.steps, c.remeshes,
                c.worst_area_error);
    EXPECT_EQ(c.inverted, 0);
    EXPECT_LT(c.worst_area_error, 1e-10);
    EXPECT_GT(c.remeshes, 0);       // two turns cannot be absorbed by one mesh
    EXPECT_LT(c.remeshes, steps / 10);  // but the extension absorbs many degrees per mesh
  }
}

TEST(MeshMotion, TranslatingCoresKeepTheFluidAreaAcrossTheBox) {
  // Two cores: a square crossing the box while a hexagon rotates and bobs.
  MovingCores setup{1.0, 0.6,
                    {regular_polygon(4, 0.08, {0, 0}, 0.4), regular_polygon(6, 0.07, {0, 0})},
                    {.max_edge = 0.04, .min_angle_deg = 25}};
  const int steps = 400;
  auto pose_at = [&](int step) {
    const double s = static_cast<double>(step) / steps;
    return std::vector<RigidPose>{{{0.15 + 0.7 * s, 0.2}, 0.0},
                                  {{0.5, 0.42 + 0.05 * std::sin(2 * kPi * s)}, kPi * s}};
  };
  for (const auto frame : {ExtensionFrame::Reference, ExtensionFrame::Current}) {
    const RunCounts c = run(setup, steps, pose_at, frame, {.min_shape_quality = 0.3, .max_travel = 0.2});
    std::printf("translating square + rotating hexagon, %s frame: %d steps, %d re-meshes, worst area error %.2e\n",
                frame == ExtensionFrame::Reference ? "reference" : "current", c.steps, c.remeshes,
                c.worst_area_error);
    EXPECT_EQ(c.inverted, 0);
    EXPECT_LT(c.worst_area_error, 1e-10);
    EXPECT_GE(c.remeshes, 3);  // 0.7 m of travel with re-meshing at least every 0.2 m
  }
}

TEST(MeshMotion, RejectsMismatchedInput) {
  const MovingCores setup = one_pentagon();
  const std::vector<RigidPose> poses{{{0.5, 0.5}, 0.0}};
  const Mesh mesh = generate_mesh(setup.domain(poses), setup.sizing);
  EXPECT_THROW(MeshMotion(mesh, {kFirstHole, kFirstHole + 1}, poses), std::invalid_argument);
  EXPECT_THROW(MeshMotion(mesh, {999}, poses), std::invalid_argument);
  const MeshMotion motion(mesh, setup.markers(), poses);
  EXPECT_THROW(motion.moved_nodes({}), std::invalid_argument);
}

}  // namespace
}  // namespace cosim::fluid
