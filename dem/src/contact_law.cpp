#include "cosim/dem/contact_law.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace cosim::dem {

ContactGeometry particle_contact_geometry(const geometry::Overlap& overlap, const Vec2& first_to_second) {
  assert(!overlap.empty());
  ContactGeometry g;
  g.area = overlap.area;
  g.point = overlap.centroid;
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
  const double length = sum.norm();
  // No edge of the first outline inside the second, or all of them (one polygon inside the other): no chord.
  if (length > 1e-9 * std::sqrt(overlap.area)) {
    g.chord_length = length;
    g.normal = sum / length;
  } else {
    g.normal = first_to_second.normalized();
  }
  return g;
}

double characteristic_length(double l1, double l2, CharacteristicLength kind) {
  switch (kind) {
    case CharacteristicLength::series: return l1 + l2;
    case CharacteristicLength::reference: return 4.0 * l1 * l2 / (l1 + l2);
    case CharacteristicLength::printed: return l1 * l2 / (l1 + l2);
  }
  return l1 + l2;
}

double wall_characteristic_length(double l1, CharacteristicLength kind) {
  return 0.5 * characteristic_length(l1, l1, kind);
}

double effective_tangential_mass(double m1, double m2, double inertia1, double inertia2, double l1, double l2) {
  // Eq. (4); a wall passes m = I = +inf, whose terms vanish.
  return 1.0 / (1.0 / m1 + 1.0 / m2 + l1 * l1 / inertia1 + l2 * l2 / inertia2);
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
