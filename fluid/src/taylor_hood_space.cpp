#include "cosim/fluid/taylor_hood_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "reference_element.hpp"

namespace cosim::fluid {

namespace {

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

Eigen::Vector2d project_to_circle(const Eigen::Vector2d& p, const CircularBoundary& circle) {
  const Eigen::Vector2d d = p - circle.centre;
  const double len = d.norm();
  return len > 0 ? Eigen::Vector2d(circle.centre + circle.radius * d / len) : p;
}

}  // namespace

TaylorHoodSpace::TaylorHoodSpace(Mesh mesh, std::vector<CircularBoundary> curved) : mesh_(std::move(mesh)) {
  const int nv = vertex_count();
  const int nt = triangle_count();
  if (nt == 0) throw std::invalid_argument("TaylorHoodSpace: the mesh has no triangles");
  std::vector<char> used(static_cast<std::size_t>(nv), 0);
  for (int t = 0; t < nt; ++t) {
    const auto& tri = mesh_.triangles[static_cast<std::size_t>(t)];
    for (int k : tri) {
      if (k < 0 || k >= nv) {
        throw std::invalid_argument("TaylorHoodSpace: triangle " + std::to_string(t) + " has node index " +
                                    std::to_string(k) + " outside [0, " + std::to_string(nv) + ")");
      }
      used[static_cast<std::size_t>(k)] = 1;
    }
    if (!(signed_area(mesh_.nodes[tri[0]], mesh_.nodes[tri[1]], mesh_.nodes[tri[2]]) > 0)) {
      throw std::invalid_argument("TaylorHoodSpace: triangle " + std::to_string(t) +
                                  " is not counter-clockwise (non-positive area)");
    }
  }
  for (int k = 0; k < nv; ++k) {
    if (!used[static_cast<std::size_t>(k)]) {
      throw std::invalid_argument("TaylorHoodSpace: mesh node " + std::to_string(k) + " belongs to no triangle");
    }
  }

  // Edge numbering: sort the 3 nt half-edges by their vertex pair; equal keys are one edge.
  struct HalfEdge { std::uint64_t key; int triangle; int local; };
  std::vector<HalfEdge> half;
  half.reserve(static_cast<std::size_t>(3 * nt));
  for (int t = 0; t < nt; ++t) {
    const auto& tri = mesh_.triangles[static_cast<std::size_t>(t)];
    for (int e = 0; e < 3; ++e) {
      const auto [i, j] = reference::kEdgeCorners[static_cast<std::size_t>(e)];
      half.push_back({edge_key(tri[i], tri[j]), t, e});
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });
  element_nodes_.resize(static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    const auto& tri = mesh_.triangles[static_cast<std::size_t>(t)];
    element_nodes_[static_cast<std::size_t>(t)] = {tri[0], tri[1], tri[2], -1, -1, -1};
  }
  std::vector<std::uint64_t> edge_keys;
  for (std::size_t h = 0; h < half.size();) {
    std::size_t end = h;
    while (end < half.size() && half[end].key == half[h].key) ++end;
    if (end - h > 2) {
      throw std::invalid_argument("TaylorHoodSpace: the mesh is not conforming: an edge is shared by " +
                                  std::to_string(end - h) + " triangles (first: " +
                                  std::to_string(half[h].triangle) + ")");
    }
    const int edge = static_cast<int>(edge_keys.size());
    edge_keys.push_back(half[h].key);
    edge_vertices_.push_back({static_cast<int>(half[h].key & 0xffffffffu), static_cast<int>(half[h].key >> 32)});
    for (std::size_t k = h; k < end; ++k) {
      element_nodes_[static_cast<std::size_t>(half[k].triangle)][static_cast<std::size_t>(3 + half[k].local)] =
          nv + edge;
    }
    h = end;
  }

  // Curved boundaries: the mesher may have split the polygon's edges, leaving vertices on chords; put every
  // vertex of a curved marker on its circle (a move of O(h²), far below the element size), so that the
  // quadratic map below interpolates the circle at three points per edge.
  for (const CircularBoundary& circle : curved) {
    for (const BoundaryEdge& be : mesh_.boundary) {
      if (be.marker != circle.marker) continue;
      for (int v : {be.a, be.b}) mesh_.nodes[static_cast<std::size_t>(v)] = project_to_circle(mesh_.nodes[static_cast<std::size_t>(v)], circle);
    }
  }
  for (int t = 0; t < nt; ++t) {
    const auto& tri = mesh_.triangles[static_cast<std::size_t>(t)];
    if (!(signed_area(mesh_.nodes[tri[0]], mesh_.nodes[tri[1]], mesh_.nodes[tri[2]]) > 0)) {
      throw std::invalid_argument("TaylorHoodSpace: triangle " + std::to_string(t) +
                                  " is inverted after moving its vertices onto a circular boundary (mesh too coarse)");
    }
  }

  p2_nodes_ = mesh_.nodes;
  p2_nodes_.reserve(static_cast<std::size_t>(nv) + edge_vertices_.size());
  for (const auto& [a, b] : edge_vertices_) p2_nodes_.push_back(0.5 * (mesh_.nodes[a] + mesh_.nodes[b]));

  // Boundary edges: find the owning triangle of each (a, b).
  boundary_edges_.reserve(mesh_.boundary.size());
  for (std::size_t k = 0; k < mesh_.boundary.size(); ++k) {
    const BoundaryEdge& be = mesh_.boundary[k];
    const std::uint64_t key = edge_key(be.a, be.b);
    const auto it = std::lower_bound(half.begin(), half.end(), key,
                                     [](const HalfEdge& x, std::uint64_t v) { return x.key < v; });
    if (it == half.end() || it->key != key) {
      throw std::invalid_argument("TaylorHoodSpace: boundary edge " + std::to_string(k) + " (" +
                                  std::to_string(be.a) + ", " + std::to_string(be.b) +
                                  ") is not an edge of the mesh");
    }
    const int mid = element_nodes_[static_cast<std::size_t>(it->triangle)][static_cast<std::size_t>(3 + it->local)];
    boundary_edges_.push_back({it->triangle, it->local, be.marker, {be.a, be.b, mid}});
  }

  for (const CircularBoundary& circle : curved) {
    for (const P2BoundaryEdge& be : boundary_edges_) {
      if (be.marker == circle.marker) {
        p2_nodes_[static_cast<std::size_t>(be.nodes[2])] =
            project_to_circle(p2_nodes_[static_cast<std::size_t>(be.nodes[2])], circle);
      }
    }
  }
  update_curved_flags();
}

std::array<int, TaylorHoodSpace::kLocalDofs> TaylorHoodSpace::element_dofs(int t) const {
  const auto& nodes = element_nodes(t);
  const auto& tri = mesh_.triangles[static_cast<std::size_t>(t)];
  std::array<int, kLocalDofs> dofs{};
  for (int a = 0; a < 6; ++a) {
    dofs[static_cast<std::size_t>(a)] = u_dof(nodes[static_cast<std::size_t>(a)]);
    dofs[static_cast<std::size_t>(6 + a)] = v_dof(nodes[static_cast<std::size_t>(a)]);
  }
  for (int k = 0; k < 3; ++k) dofs[static_cast<std::size_t>(12 + k)] = p_dof(tri[static_cast<std::size_t>(k)]);
  return dofs;
}

std::vector<int> TaylorHoodSpace::markers() const {
  std::vector<int> out;
  for (const auto& be : boundary_edges_) out.push_back(be.marker);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> TaylorHoodSpace::boundary_nodes(int marker) const {
  std::vector<int> out;
  for (const auto& be : boundary_edges_) {
    if (be.marker == marker) out.insert(out.end(), be.nodes.begin(), be.nodes.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void TaylorHoodSpace::set_p2_nodes(std::span<const Eigen::Vector2d> positions) {
  if (positions.size() != p2_nodes_.size()) {
    throw std::invalid_argument("TaylorHoodSpace::set_p2_nodes: expected " + std::to_string(p2_nodes_.size()) +
                                " positions, got " + std::to_string(positions.size()));
  }
  p2_nodes_.assign(positions.begin(), positions.end());
  for (int k = 0; k < vertex_count(); ++k) mesh_.nodes[static_cast<std::size_t>(k)] = p2_nodes_[static_cast<std::size_t>(k)];
  update_curved_flags();
}

std::vector<Eigen::Vector2d> TaylorHoodSpace::p2_nodes_for_vertices(std::span<const Eigen::Vector2d> vertices,
                                                                    std::span<const CircularBoundary> curved) const {
  if (vertices.size() != mesh_.nodes.size()) {
    throw std::invalid_argument("TaylorHoodSpace::p2_nodes_for_vertices: expected " +
                                std::to_string(mesh_.nodes.size()) + " vertices, got " +
                                std::to_string(vertices.size()));
  }
  std::vector<Eigen::Vector2d> out(vertices.begin(), vertices.end());
  for (const auto& [a, b] : edge_vertices_) out.push_back(0.5 * (vertices[a] + vertices[b]));
  for (const CircularBoundary& circle : curved) {
    for (const P2BoundaryEdge& be : boundary_edges_) {
      if (be.marker == circle.marker) {
        auto& m = out[static_cast<std::size_t>(be.nodes[2])];
        m = project_to_circle(m, circle);
      }
    }
  }
  return out;
}

void TaylorHoodSpace::update_curved_flags() {
  curved_.assign(element_nodes_.size(), 0);
  for (std::size_t t = 0; t < element_nodes_.size(); ++t) {
    const auto& n = element_nodes_[t];
    double h = 0;
    for (int e = 0; e < 3; ++e) {
      const auto [i, j] = reference::kEdgeCorners[static_cast<std::size_t>(e)];
      h = std::max(h, (p2_nodes_[n[i]] - p2_nodes_[n[j]]).norm());
    }
    for (int e = 0; e < 3; ++e) {
      const auto [i, j] = reference::kEdgeCorners[static_cast<std::size_t>(e)];
      const Eigen::Vector2d chord_mid = 0.5 * (p2_nodes_[n[i]] + p2_nodes_[n[j]]);
      if ((p2_nodes_[n[3 + e]] - chord_mid).norm() > 1e-12 * h) curved_[t] = 1;
    }
  }
}

}  // namespace cosim::fluid
