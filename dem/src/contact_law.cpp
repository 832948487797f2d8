#include "cosim/dem/contact_law.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace cosim::dem {

namespace {

// The geometry from the first-outline normal sum (see particle_contact_geometry in the header).
ContactGeometry from_normal_sum(double area, const Vec2& centroid, const Vec2& sum, const Vec2& first_to_second) {
  ContactGeometry g;
  g.area = area;
  g.point = centroid;
  const double length = sum.norm();
  // No edge of the first outline inside the second, or all of them (one polygon inside the other): no chord.
  if (length > 1e-9 * std::sqrt(area)) {
    g.chord_length = length;
    g.normal = sum / length;
  } else {
    g.normal = first_to_second.normalized();
  }
  return g;
}

}  // namespace

ContactGeometry particle_contact_geometry(const geometry::Overlap& overlap, const Vec2& first_to_second) {
  assert(!overlap.empty());
  // Σ of the outward edge normals (scaled by edge length) of the overlap along the first outline. The part of
  // the first outline inside the second runs from one crossing to the other, so with two crossings p, q this
  // sum is exactly perp(q − p) oriented away from the first body: the chord normal times the chord length.
  // It is also the gradient of A with respect to a translation of the first body, hence continuous where the
  // crossing points are not (nearly collinear faces, deep contacts with more than two crossings).
  const std::size_t n = overlap.polygon.size();
  Vec2 sum = Vec2::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    if (overlap.edge_on_second[k]) continue;
    const Vec2 d = overlap.polygon[k + 1 < n ? k + 1 : 0] - overlap.polygon[k];
    sum += Vec2(d.y(), -d.x());
  }
  return from_normal_sum(overlap.area, overlap.centroid, sum, first_to_second);
}

ContactGeometry particle_contact_geometry(const geometry::OverlapMeasures& overlap, const Vec2& first_to_second) {
  assert(!overlap.empty());
  return from_normal_sum(overlap.area, overlap.centroid, overlap.first_outline_normal, first_to_second);
}

double wall_characteristic_length(double l1, CharacteristicLength kind) {
  return 0.5 * characteristic_length(l1, l1, kind);
}

ContactLawResult contact_law(const ContactLawInput& in, const Material& material) {
  ContactLawResult out;
  const double y = material.young;
  const double elastic = y * in.area / in.length;                                                  // eq. (1)
  const double damping = material.damping * std::sqrt(y * in.reduced_mass) / in.length * in.area_rate;  // eq. (2)
  out.normal_force = std::max(elastic + damping, 0.0);  // no attraction from damping during separation
  const double yt = material.tangential_ratio * y;
  const double spring = in.spring + yt * in.tangential_velocity * in.dt;                         // eq. (3)
  double resisting = spring + std::sqrt(in.tangential_mass * yt) * in.tangential_velocity;       // eqs. (3)–(4)
  const double limit = in.friction * out.normal_force;
  out.spring = spring;
  if (std::abs(resisting) > limit) {
    resisting = std::copysign(limit, resisting);
    out.spring = resisting;
    out.sliding = true;
  }
  out.tangential_force = -resisting;
  return out;
}

}  // namespace cosim::dem
