// generate_mesh: the only translation unit that includes CGAL (it costs ~15 s to compile; keep it alone).
//
// 1. Every edge of the outer polygon and of every hole is inserted as a constraint of a
//    Constrained_triangulation_plus_2, which remembers, for every sub-edge created later, the input
//    constraint it came from: that is how each boundary edge gets the marker of its input polygon edge.
// 2. The faces are marked in or out of the domain by their nesting depth (number of constraints crossed from
//    the infinite face): depth 1 is fluid, depth 2 is inside a hole, anything deeper is an input error.
// 3. CGAL::Delaunay_mesher_2 refines the marked faces until every triangle's smallest angle is above the bound
//    and its longest edge below the local size (a size field evaluated at the triangle's centroid).
// 4. The in-domain faces are written out with compact node numbers; edges between an in-domain face and an
//    out-of-domain one become BoundaryEdge, oriented with the fluid on the left.
#include <cmath>
#include <deque>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "cosim/fluid/mesh/mesh.hpp"

namespace cosim::fluid {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel, CGAL::Delaunay_mesh_vertex_base_2<Kernel>>;
using FaceBase = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Intersecting input polygons are an error: this tag makes CGAL throw instead of inserting crossing points.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;
using Cdtp = CGAL::Constrained_triangulation_plus_2<Cdt>;
using Point = Kernel::Point_2;

/// Delaunay_mesh_size_criteria_2 with a size field: a triangle is imperatively bad when its longest edge
/// exceeds min(max_edge, size_at(centroid)), and bad when sin²(smallest angle) < B.
class LocalSizeCriteria : public virtual CGAL::Delaunay_mesh_criteria_2<Cdtp> {
 public:
  using Base = CGAL::Delaunay_mesh_criteria_2<Cdtp>;
  using Quality = CGAL::Delaunay_mesh_size_criteria_2<Cdtp>::Quality;  // (sin², longest² / bound²)

  LocalSizeCriteria(double sin2_bound, const MeshSizing& sizing) : Base(sin2_bound), sizing_(&sizing) {}

  class Is_bad : public Base::Is_bad {
   public:
    Is_bad(double sin2_bound, const MeshSizing* sizing, const Kernel& traits)
        : Base::Is_bad(sin2_bound, traits), sizing_(sizing) {}

    CGAL::Mesh_2::Face_badness operator()(const Quality q) const {
      if (q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < this->B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

    CGAL::Mesh_2::Face_badness operator()(const Cdtp::Face_handle& fh, Quality& q) const {
      const Point& pa = fh->vertex(0)->point();
      const Point& pb = fh->vertex(1)->point();
      const Point& pc = fh->vertex(2)->point();
      const double a = CGAL::squared_distance(pb, pc);
      const double b = CGAL::squared_distance(pc, pa);
      const double c = CGAL::squared_distance(pa, pb);
      // The smallest angle lies between the two longest edges: 2·area = l_max · l_mid · sin(θ_min).
      const double l_max = std::max({a, b, c});
      const double l_mid = a + b + c - l_max - std::min({a, b, c});
      double bound = sizing_->max_edge;
      if (sizing_->size_at) {
        const Eigen::Vector2d centroid((pa.x() + pb.x() + pc.x()) / 3, (pa.y() + pb.y() + pc.y()) / 3);
        bound = std::min(bound, sizing_->size_at(centroid));
      }
      q.second = l_max / (bound * bound);
      if (q.size() > 1) {
        q.first = 1;  // not computed
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double twice_area = 2 * CGAL::area(pa, pb, pc);
      q.first = twice_area * twice_area / (l_max * l_mid);
      return q.sine() < this->B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    const MeshSizing* sizing_;
  };

  Is_bad is_bad_object() const { return Is_bad(this->bound(), sizing_, this->traits); }

 private:
  const MeshSizing* sizing_;  // not owned; outlives the mesher
};

std::string polygon_name(int polygon) {
  return polygon < 0 ? std::string("outer polygon") : "hole " + std::to_string(polygon);
}

void validate(const Domain& domain, const MeshSizing& sizing) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("generate_mesh: " + what); };
  if (domain.outer.size() < 3) fail("outer polygon has " + std::to_string(domain.outer.size()) + " vertices, needs >= 3");
  if (domain.outer_markers.size() != domain.outer.size())
    fail("outer_markers has " + std::to_string(domain.outer_markers.size()) + " entries for " +
         std::to_string(domain.outer.size()) + " outer edges");
  if (domain.hole_markers.size() != domain.holes.size())
    fail("hole_markers has " + std::to_string(domain.hole_markers.size()) + " entries for " +
         std::to_string(domain.holes.size()) + " holes");
  for (std::size_t h = 0; h < domain.holes.size(); ++h)
    if (domain.holes[h].size() < 3)
      fail("hole " + std::to_string(h) + " has " + std::to_string(domain.holes[h].size()) + " vertices, needs >= 3");
  if (!(sizing.max_edge > 0) || !std::isfinite(sizing.max_edge))
    fail("max_edge must be a positive finite length, got " + std::to_string(sizing.max_edge));
  if (!(sizing.min_angle_deg >= 0 && sizing.min_angle_deg <= 33.8))
    fail("min_angle_deg must be in [0, 33.8] (Delaunay refinement does not terminate above), got " +
         std::to_string(sizing.min_angle_deg));
  auto check_finite = [&](const geometry::Polygon& p, int polygon) {
    for (const auto& v : p)
      if (!v.allFinite()) fail(polygon_name(polygon) + " has a non-finite vertex");
  };
  check_finite(domain.outer, -1);
  for (std::size_t h = 0; h < domain.holes.size(); ++h) check_finite(domain.holes[h], static_cast<int>(h));
}

Point to_point(const Eigen::Vector2d& v) { return Point(v.x(), v.y()); }

/// Inserts the edges of `polygon` as constraints and records their markers by constraint id.
void insert_polygon(Cdtp& cdt, const geometry::Polygon& polygon, int polygon_index,
                    const std::function<int(std::size_t)>& marker_of_edge,
                    std::map<Cdtp::Constraint_id, int>& marker_of) {
  std::vector<Cdtp::Vertex_handle> vertices;
  vertices.reserve(polygon.size());
  for (const auto& v : polygon) vertices.push_back(cdt.insert(to_point(v)));
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto va = vertices[i];
    const auto vb = vertices[(i + 1) % polygon.size()];
    if (va == vb)
      throw std::invalid_argument("generate_mesh: " + polygon_name(polygon_index) + " has a repeated vertex " +
                                  std::to_string(i) + " (or a vertex shared with another polygon)");
    try {
      marker_of[cdt.insert_constraint(va, vb)] = marker_of_edge(i);
    } catch (const Cdtp::Intersection_of_constraints_exception&) {
      throw std::invalid_argument("generate_mesh: edge " + std::to_string(i) + " of " + polygon_name(polygon_index) +
                                  " crosses another input edge (polygons must be simple and disjoint)");
    }
  }
}

/// Marks each finite face with its nesting depth (constraints crossed from the infinite face) and sets
/// in-domain = (depth == 1). Returns the largest depth.
int mark_domain_by_nesting(Cdtp& cdt) {
  std::map<Cdtp::Face_handle, int> depth;
  std::deque<std::pair<Cdtp::Face_handle, int>> borders{{cdt.infinite_face(), 0}};
  int max_depth = 0;
  while (!borders.empty()) {
    const auto [seed, level] = borders.front();
    borders.pop_front();
    if (depth.contains(seed)) continue;
    std::deque<Cdtp::Face_handle> queue{seed};
    depth[seed] = level;
    max_depth = std::max(max_depth, level);
    while (!queue.empty()) {
      const auto f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const auto n = f->neighbor(i);
        if (depth.contains(n)) continue;
        if (cdt.is_constrained(Cdtp::Edge(f, i))) {
          borders.emplace_back(n, level + 1);
        } else {
          depth[n] = level;
          queue.push_back(n);
        }
      }
    }
  }
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->set_in_domain(depth[f] == 1);
  return max_depth;
}

}  // namespace

Mesh generate_mesh(const Domain& domain, const MeshSizing& sizing) {
  validate(domain, sizing);

  Cdtp cdt;
  std::map<Cdtp::Constraint_id, int> marker_of;
  insert_polygon(cdt, domain.outer, -1, [&](std::size_t i) { return domain.outer_markers[i]; }, marker_of);
  for (std::size_t h = 0; h < domain.holes.size(); ++h)
    insert_polygon(cdt, domain.holes[h], static_cast<int>(h), [&](std::size_t) { return domain.hole_markers[h]; },
                   marker_of);

  // A hole outside the outer polygon would be meshed as fluid; one inside another shows up as depth 3.
  std::vector<Point> outer;
  for (const auto& v : domain.outer) outer.push_back(to_point(v));
  for (std::size_t h = 0; h < domain.holes.size(); ++h)
    for (const auto& v : domain.holes[h])
      if (CGAL::bounded_side_2(outer.begin(), outer.end(), to_point(v), Kernel()) != CGAL::ON_BOUNDED_SIDE)
        throw std::invalid_argument("generate_mesh: hole " + std::to_string(h) +
                                    " is not strictly inside the outer polygon");
  if (mark_domain_by_nesting(cdt) > 2)
    throw std::invalid_argument("generate_mesh: a hole lies inside another hole");

  const double sin_min = std::sin(sizing.min_angle_deg * std::numbers::pi / 180);
  LocalSizeCriteria criteria(sin_min * sin_min, sizing);
  CGAL::refine_Delaunay_mesh_2(cdt, criteria, /*domain_specified=*/true);

  Mesh mesh;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) v->info() = -1;
  auto node_of = [&](Cdtp::Vertex_handle v) {
    if (v->info() < 0) {
      v->info() = static_cast<int>(mesh.nodes.size());
      mesh.nodes.emplace_back(v->point().x(), v->point().y());
    }
    return v->info();
  };
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    mesh.triangles.push_back({node_of(f->vertex(0)), node_of(f->vertex(1)), node_of(f->vertex(2))});
    for (int i = 0; i < 3; ++i) {
      const auto n = f->neighbor(i);
      if (!cdt.is_infinite(n) && n->is_in_domain()) continue;
      // CGAL faces are counter-clockwise: ccw(i) → cw(i) has this (fluid) face on its left.
      const auto va = f->vertex(Cdtp::ccw(i));
      const auto vb = f->vertex(Cdtp::cw(i));
      auto context = cdt.context(va, vb);
      const auto found = marker_of.find(context.id());
      if (found == marker_of.end())
        throw std::logic_error("generate_mesh: a boundary edge lies on no input constraint");
      mesh.boundary.push_back({node_of(va), node_of(vb), found->second});
    }
  }
  return mesh;
}

}  // namespace cosim::fluid
