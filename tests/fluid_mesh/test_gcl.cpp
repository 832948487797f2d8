// The geometric conservation law (GCL) of the discrete ALE scheme (docs/fluid.md, "ALE and the GCL").
//
// The solver integrates on the new configuration Ω_{n+1} with the mesh velocity w = BDF2 derivative of the node
// positions. The discrete GCL would require, per element K,
//   D_K = (a0 |K_{n+1}| + a1 |K_n| + a2 |K_{n−1}|)/Δt − ∫_{K_{n+1}} ∇·w = 0.
// It does not hold: |K| is quadratic in the node positions and BDF2 differentiates it differently from w. For a
// core in rigid rotation θ = ωΔt per step inside a fixed box the sum is known in closed form: the box walls do
// not move, the hole nodes move by w = B(x − x_c) with B = (a0 I + a1 R(−θ) + a2 R(−2θ))/Δt, the total area is
// constant (hole nodes are placed rigidly), so Σ_K D_K = −∮_hole w·n_Ω = |core|·tr B
// = |core|·2(a0 + a1 cos θ + a2 cos 2θ)/Δt ≈ |core| θ⁴/(2Δt): a defect of order Δt³ relative to |core|·ω.
// (BDF1: |core|·2(1 − cos θ)/Δt ≈ |core| ω²Δt.) The local defect of a smooth mesh motion is O(Δt³) per step.
// The P2 mesh velocity of straight-edged elements is the P1 one (mid-edge nodes at chord midpoints), so
// ∫_K ∇·w = |K_{n+1}| ∇·w_h with the P1 gradient, exact.
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

#include "cosim/fluid/mesh/mesh.hpp"
#include "cosim/fluid/mesh/mesh_motion.hpp"
#include "cosim/fluid/mesh/quality.hpp"
#include "test_domains.hpp"

namespace cosim::fluid {
namespace {

using namespace testing;

double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

/// ∫_K ∇·w for the P1 field w (vertex values) on the triangle with vertices x: |K| · div(w_h).
double divergence_integral(const std::array<Eigen::Vector2d, 3>& x, const std::array<Eigen::Vector2d, 3>& w) {
  // For a counter-clockwise K, ∇λ_i = perp(x_{i+2} − x_{i+1}) / (2|K|) with perp(v) = (−v_y, v_x) (pointing
  // from the opposite edge towards vertex i); ∫ ∇·w = Σ_i w_i · ∇λ_i |K|.
  double integral = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d e = x[(i + 2) % 3] - x[(i + 1) % 3];
    integral += 0.5 * w[i].dot(Eigen::Vector2d(-e.y(), e.x()));
  }
  return integral;
}

struct GclDefect {
  double total = 0;      ///< Σ_K D_K (m²/s)
  double max_local = 0;  ///< max_K |D_K| Δt / |K_{n+1}| (dimensionless: relative area mismatch per step)
};

/// BDF2 GCL defect of the step (x_{n−1}, x_n) → x_{n+1} (equal steps Δt: a0, a1, a2 = 3/2, −2, 1/2).
GclDefect bdf2_defect(const Mesh& mesh, const std::vector<Eigen::Vector2d>& xm1, const std::vector<Eigen::Vector2d>& x0,
                      const std::vector<Eigen::Vector2d>& x1, double dt) {
  const double a0 = 1.5, a1 = -2.0, a2 = 0.5;
  const std::vector<Eigen::Vector2d> w = mesh_velocity_bdf2(xm1, x0, x1, dt, dt);
  GclDefect d;
  for (const auto& t : mesh.triangles) {
    const auto area = [&](const std::vector<Eigen::Vector2d>& x) { return signed_area(x[t[0]], x[t[1]], x[t[2]]); };
    const double k1 = area(x1);
    const double defect = (a0 * k1 + a1 * area(x0) + a2 * area(xm1)) / dt -
                          divergence_integral({x1[t[0]], x1[t[1]], x1[t[2]]}, {w[t[0]], w[t[1]], w[t[2]]});
    d.total += defect;
    d.max_local = std::max(d.max_local, std::abs(defect) * dt / k1);
  }
  return d;
}

constexpr double kWidth = 0.02, kHeight = 0.02;
const Eigen::Vector2d kCentre(0.01, 0.01);

struct Trajectory {
  Mesh mesh;
  std::vector<std::vector<Eigen::Vector2d>> nodes;  ///< positions at steps 0, 1, 2, ...
};

/// A pentagon (circumradius 3 mm) in a 2 cm box, mesh 1 mm, moved along pose(t) for `steps` steps of dt by the
/// stiffened-Laplace extension on the current mesh (as PoreFlow does), without re-meshing.
Trajectory move_pentagon(double dt, int steps, const std::function<RigidPose(double)>& pose) {
  const geometry::Polygon body = regular_polygon(5, 3.0e-3, {0, 0}, 0.1);
  std::vector<RigidPose> poses{pose(0)};
  geometry::Polygon hole;
  for (const auto& b : body) hole.push_back(to_lab(poses[0], b));
  Trajectory traj{generate_mesh(box_domain(kWidth, kHeight, {hole}), {.max_edge = 1.0e-3, .min_angle_deg = 25}), {}};
  MeshMotion motion(traj.mesh, {kFirstHole}, poses, ExtensionFrame::Current);
  traj.nodes.push_back(traj.mesh.nodes);
  for (int n = 1; n <= steps; ++n) {
    poses[0] = pose(n * dt);
    const auto moved = motion.moved_nodes(poses);
    motion.accept(moved, poses);
    traj.nodes.push_back(moved);
  }
  return traj;
}

TEST(GeometricConservation, Bdf2DefectOfARotatingCoreIsTheClosedFormOne) {
  const double omega = 2 * std::numbers::pi;  // one turn per second
  const double core_area = geometry::area(regular_polygon(5, 3.0e-3, {0, 0}, 0.1));
  for (const double dt : {1.0 / 60, 1.0 / 120}) {
    const Trajectory traj = move_pentagon(dt, 4, [&](double t) { return RigidPose{kCentre, omega * t}; });
    const double theta = omega * dt;
    const double expected = core_area * 2 * (1.5 - 2 * std::cos(theta) + 0.5 * std::cos(2 * theta)) / dt;
    for (std::size_t n = 2; n < traj.nodes.size(); ++n) {
      const GclDefect d = bdf2_defect(traj.mesh, traj.nodes[n - 2], traj.nodes[n - 1], traj.nodes[n], dt);
      std::printf("rotation θ = %.4f rad per step, step %zu: Σ D_K = %.6e m²/s (closed form %.6e), max local %.2e\n",
                  theta, n, d.total, expected, d.max_local);
      // Round-off: the terms a_i|Ω|/Δt are ~1e8 times the defect; 1e-6 relative leaves a wide margin.
      EXPECT_NEAR(d.total, expected, 1e-6 * expected);
      Mesh moved = traj.mesh;
      moved.nodes = traj.nodes[n];
      EXPECT_EQ(measure_quality(moved).inverted_count, 0);
    }
  }
}

TEST(GeometricConservation, LocalBdf2DefectIsThirdOrderInTheStep) {
  // Sinking, swinging and turning, smooth in t: the largest per-element relative area mismatch of one step must
  // fall as Δt³ (order 3 ± 0.3).
  const auto pose = [](double t) {
    return RigidPose{kCentre + Eigen::Vector2d(1.0e-3 * std::sin(8 * t), -2.0e-3 * t), 3.0 * t + 0.5 * std::sin(5 * t)};
  };
  double previous = 0;
  for (const double dt : {0.01, 0.005, 0.0025}) {  // at 0.02 s (0.1 rad per step) still pre-asymptotic: 3.57
    const Trajectory traj = move_pentagon(dt, 3, pose);
    const GclDefect d = bdf2_defect(traj.mesh, traj.nodes[1], traj.nodes[2], traj.nodes[3], dt);
    std::printf("smooth motion, dt = %.3f s: max local BDF2 GCL defect %.3e, total %.3e m²/s\n", dt, d.max_local, d.total);
    if (previous > 0) {
      const double order = std::log2(previous / d.max_local);
      std::printf("  order %.3f\n", order);
      EXPECT_NEAR(order, 3.0, 0.3);
    }
    previous = d.max_local;
  }
}

}  // namespace
}  // namespace cosim::fluid
