// Rigid placement of hole nodes and the stiffened-Laplace extension to the interior (see mesh_motion.hpp).
#include "cosim/fluid/mesh/mesh_motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace cosim::fluid {

Eigen::Vector2d to_lab(const RigidPose& pose, const Eigen::Vector2d& body) {
  const double c = std::cos(pose.angle), s = std::sin(pose.angle);
  return pose.position + Eigen::Vector2d(c * body.x() - s * body.y(), s * body.x() + c * body.y());
}

Eigen::Vector2d to_body(const RigidPose& pose, const Eigen::Vector2d& x) {
  const double c = std::cos(pose.angle), s = std::sin(pose.angle);
  const Eigen::Vector2d r = x - pose.position;
  return {c * r.x() + s * r.y(), -s * r.x() + c * r.y()};
}

namespace {
constexpr int kFree = -1;   // interior node: moved by the extension
constexpr int kFixed = -2;  // boundary node on a wall: stays
}  // namespace

struct MeshMotion::Impl {
  Mesh mesh;                              // topology; mesh.nodes are the positions as generated
  std::vector<int> hole_markers;
  ExtensionFrame frame;
  std::vector<int> owner;                 // per node: hole index, kFree or kFixed
  std::vector<Eigen::Vector2d> body;      // per node on a hole: its body-frame coordinates
  std::vector<int> free_index;            // per node: row in the free system, or −1
  std::vector<int> free_nodes;            // row → node
  std::vector<Eigen::Vector2d> nodes;     // current positions
  std::vector<RigidPose> poses, initial_poses;
  Eigen::SparseMatrix<double> k_ff, k_fb; // stiffness: free × free, free × all nodes (boundary columns used)
  // k_ff is SPD (a stiffened Laplacian with Dirichlet rows removed): a sparse Cholesky factorization (AMD
  // ordering from the lower triangle, once per topology) costs a fraction of a general LU's numeric phase.
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> lu;
  int factorizations = 0;
  // Per triangle, 3 × 3 positions (row-major: local row i, column j at 3i + j) into k_ff's values (≥ 0) or,
  // encoded as −2 − position, into k_fb's; −1 for a row that is not free. Fixed with the topology: a re-assembly
  // is a scatter into the kept patterns, summing each entry in the triangle order setFromTriplets used.
  std::vector<std::array<std::int64_t, 9>> scatter;

  // ∇λ_i of triangle t on positions x, times 2A (b_i = y_j − y_k, c_i = x_k − x_j; i, j, k cyclic), and the area.
  struct P1Gradients { std::array<Eigen::Vector2d, 3> g; double area; };
  P1Gradients gradients(const std::array<int, 3>& t, std::span<const Eigen::Vector2d> x) const {
    const Eigen::Vector2d &p0 = x[t[0]], &p1 = x[t[1]], &p2 = x[t[2]];
    P1Gradients r;
    r.area = 0.5 * ((p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x());
    if (!(r.area > 0)) throw std::runtime_error("MeshMotion: inverted triangle in the mesh being extended");
    const std::array<Eigen::Vector2d, 3> p{p0, p1, p2};
    for (int i = 0; i < 3; ++i) {
      const auto &pj = p[(i + 1) % 3], &pk = p[(i + 2) % 3];
      r.g[i] = Eigen::Vector2d(pj.y() - pk.y(), pk.x() - pj.x());
    }
    return r;
  }

  // The patterns of k_ff and k_fb and the scatter map (once per topology).
  void build_patterns() {
    std::vector<Eigen::Triplet<double>> ff, fb;
    ff.reserve(9 * mesh.triangles.size());
    fb.reserve(6 * mesh.triangles.size());
    for (const auto& t : mesh.triangles)
      for (int i = 0; i < 3; ++i) {
        const int row = free_index[t[i]];
        if (row < 0) continue;
        for (int j = 0; j < 3; ++j) {
          const int col = free_index[t[j]];
          if (col >= 0) ff.emplace_back(row, col, 0.0);
          else fb.emplace_back(row, t[j], 0.0);
        }
      }
    const auto n_free = static_cast<Eigen::Index>(free_nodes.size());
    k_ff.resize(n_free, n_free);
    k_ff.setFromTriplets(ff.begin(), ff.end());
    k_fb.resize(n_free, static_cast<Eigen::Index>(mesh.nodes.size()));
    k_fb.setFromTriplets(fb.begin(), fb.end());
    auto position = [](const Eigen::SparseMatrix<double>& a, int row, int col) {
      const auto* rows = a.innerIndexPtr();
      const auto* begin = rows + a.outerIndexPtr()[col];
      const auto* end = rows + a.outerIndexPtr()[col + 1];
      return static_cast<std::int64_t>(std::lower_bound(begin, end, row) - rows);
    };
    scatter.assign(mesh.triangles.size(), {});
    for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
      const auto& t = mesh.triangles[e];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const int row = free_index[t[i]], col = free_index[t[j]];
          auto& pos = scatter[e][static_cast<std::size_t>(3 * i + j)];
          pos = row < 0 ? -1 : col >= 0 ? position(k_ff, row, col) : -2 - position(k_fb, row, t[j]);
        }
    }
  }

  // Assembles k_ff and k_fb on positions x and factorizes k_ff (symbolic analysis on the first call only).
  void assemble_and_factorize(std::span<const Eigen::Vector2d> x) {
    if (scatter.empty()) build_patterns();
    double* ff = k_ff.valuePtr();
    double* fb = k_fb.valuePtr();
    std::fill(ff, ff + k_ff.nonZeros(), 0.0);
    std::fill(fb, fb + k_fb.nonZeros(), 0.0);
    for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
      const auto [g, area] = gradients(mesh.triangles[e], x);
      // k ∫_T ∇λ_i·∇λ_j = (1/A) · A · g_i·g_j / (4A²) = g_i·g_j / (4A²).
      const double scale = 1 / (4 * area * area);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const std::int64_t pos = scatter[e][static_cast<std::size_t>(3 * i + j)];
          if (pos == -1) continue;
          const double value = scale * g[i].dot(g[j]);
          if (pos >= 0) ff[pos] += value;
          else fb[-2 - pos] += value;
        }
    }
    const auto n_free = static_cast<Eigen::Index>(free_nodes.size());
    if (n_free == 0) return;
    if (factorizations == 0) lu.analyzePattern(k_ff);
    lu.factorize(k_ff);
    if (lu.info() != Eigen::Success)
      throw std::runtime_error("MeshMotion: the extension's Cholesky factorization failed (matrix not SPD)");
    ++factorizations;
  }
};

MeshMotion::MeshMotion(const Mesh& mesh, std::vector<int> hole_markers, std::span<const RigidPose> poses,
                       ExtensionFrame frame)
    : impl_(std::make_unique<Impl>()) {
  if (hole_markers.size() != poses.size())
    throw std::invalid_argument("MeshMotion: " + std::to_string(hole_markers.size()) + " hole markers but " +
                                std::to_string(poses.size()) + " poses");
  auto& m = *impl_;
  m.mesh = mesh;
  m.hole_markers = std::move(hole_markers);
  m.frame = frame;
  m.poses.assign(poses.begin(), poses.end());
  m.initial_poses = m.poses;
  m.nodes = mesh.nodes;
  std::map<int, int> hole_of_marker;
  for (std::size_t i = 0; i < m.hole_markers.size(); ++i) hole_of_marker[m.hole_markers[i]] = static_cast<int>(i);
  std::map<int, int> seen_markers;
  for (const auto& e : mesh.boundary) ++seen_markers[e.marker];
  for (int marker : m.hole_markers)
    if (!seen_markers.contains(marker))
      throw std::invalid_argument("MeshMotion: hole marker " + std::to_string(marker) + " is not on the mesh boundary");

  const auto n = mesh.nodes.size();
  m.owner.assign(n, kFree);
  m.body.assign(n, Eigen::Vector2d::Zero());
  for (const auto& e : mesh.boundary) {
    const auto hole = hole_of_marker.find(e.marker);
    const int owner = hole == hole_of_marker.end() ? kFixed : hole->second;
    for (int node : {e.a, e.b}) {
      auto& o = m.owner[static_cast<std::size_t>(node)];
      if (o != kFree && o != owner)
        throw std::invalid_argument("MeshMotion: node " + std::to_string(node) +
                                    " lies on two boundaries that move differently (marker " +
                                    std::to_string(e.marker) + ")");
      o = owner;
      if (owner >= 0) m.body[static_cast<std::size_t>(node)] = to_body(m.poses[static_cast<std::size_t>(owner)], mesh.nodes[static_cast<std::size_t>(node)]);
    }
  }
  m.free_index.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    if (m.owner[i] == kFree) {
      m.free_index[i] = static_cast<int>(m.free_nodes.size());
      m.free_nodes.push_back(static_cast<int>(i));
    }
  m.assemble_and_factorize(m.nodes);
}

MeshMotion::~MeshMotion() = default;
MeshMotion::MeshMotion(MeshMotion&&) noexcept = default;
MeshMotion& MeshMotion::operator=(MeshMotion&&) noexcept = default;

std::vector<Eigen::Vector2d> MeshMotion::moved_nodes(std::span<const RigidPose> poses) const {
  auto& m = *impl_;
  if (poses.size() != m.hole_markers.size())
    throw std::invalid_argument("MeshMotion::moved_nodes: " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(m.hole_markers.size()) + " holes");
  // The extension starts from the positions its matrix was assembled on.
  const std::vector<Eigen::Vector2d>& base = m.frame == ExtensionFrame::Current ? m.nodes : m.mesh.nodes;

  const auto n = m.mesh.nodes.size();
  std::vector<Eigen::Vector2d> moved(base);
  Eigen::VectorXd dx_boundary = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  Eigen::VectorXd dy_boundary = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (m.owner[i] < 0) continue;
    moved[i] = to_lab(poses[static_cast<std::size_t>(m.owner[i])], m.body[i]);
    dx_boundary[static_cast<Eigen::Index>(i)] = moved[i].x() - base[i].x();
    dy_boundary[static_cast<Eigen::Index>(i)] = moved[i].y() - base[i].y();
  }
  if (m.free_nodes.empty()) return moved;
  const Eigen::VectorXd rhs_x = -(m.k_fb * dx_boundary), rhs_y = -(m.k_fb * dy_boundary);
  const Eigen::VectorXd dx = m.lu.solve(rhs_x);
  const Eigen::VectorXd dy = m.lu.solve(rhs_y);
  for (std::size_t r = 0; r < m.free_nodes.size(); ++r) {
    const auto node = static_cast<std::size_t>(m.free_nodes[r]);
    moved[node] = base[node] + Eigen::Vector2d(dx[static_cast<Eigen::Index>(r)], dy[static_cast<Eigen::Index>(r)]);
  }
  return moved;
}

void MeshMotion::accept(std::span<const Eigen::Vector2d> nodes, std::span<const RigidPose> poses) {
  auto& m = *impl_;
  if (nodes.size() != m.nodes.size() || poses.size() != m.poses.size())
    throw std::invalid_argument("MeshMotion::accept: size mismatch");
  m.nodes.assign(nodes.begin(), nodes.end());
  m.poses.assign(poses.begin(), poses.end());
  if (m.frame == ExtensionFrame::Current) m.assemble_and_factorize(m.nodes);
}

const std::vector<Eigen::Vector2d>& MeshMotion::nodes() const { return impl_->nodes; }
std::span<const RigidPose> MeshMotion::poses() const { return impl_->poses; }
const std::vector<int>& MeshMotion::hole_markers() const { return impl_->hole_markers; }
int MeshMotion::factorizations() const { return impl_->factorizations; }

double MeshMotion::travel(std::span<const RigidPose> poses) const {
  if (poses.size() != impl_->initial_poses.size()) throw std::invalid_argument("MeshMotion::travel: size mismatch");
  double farthest = 0;
  for (std::size_t i = 0; i < poses.size(); ++i)
    farthest = std::max(farthest, (poses[i].position - impl_->initial_poses[i].position).norm());
  return farthest;
}

std::vector<Eigen::Vector2d> mesh_velocity(std::span<const Eigen::Vector2d> before,
                                           std::span<const Eigen::Vector2d> after, double dt) {
  if (before.size() != after.size()) throw std::invalid_argument("mesh_velocity: size mismatch");
  if (!(dt > 0)) throw std::invalid_argument("mesh_velocity: dt must be > 0");
  std::vector<Eigen::Vector2d> w(before.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = (after[i] - before[i]) / dt;
  return w;
}

std::vector<Eigen::Vector2d> mesh_velocity_bdf2(std::span<const Eigen::Vector2d> previous,
                                                std::span<const Eigen::Vector2d> before,
                                                std::span<const Eigen::Vector2d> after, double dt_previous,
                                                double dt) {
  if (previous.size() != after.size() || before.size() != after.size())
    throw std::invalid_argument("mesh_velocity_bdf2: size mismatch");
  if (!(dt > 0) || !(dt_previous > 0)) throw std::invalid_argument("mesh_velocity_bdf2: time steps must be > 0");
  const double r = dt / dt_previous;
  const double a0 = (1 + 2 * r) / (1 + r), a1 = -(1 + r), a2 = r * r / (1 + r);  // eq. (5) for r = 1
  std::vector<Eigen::Vector2d> w(after.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = (a0 * after[i] + a1 * before[i] + a2 * previous[i]) / dt;
  return w;
}

}  // namespace cosim::fluid
