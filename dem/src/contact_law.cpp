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
  const auto& x = overlap.crossings;
  Vec2 chord = Vec2::Zero();
  if (x.size() == 2) {
    chord = x[1] - x[0];
  } else if (x.size() > 2) {
    double best = -1.0;
    for (std::size_t a = 0; a < x.size(); ++a)
      for (std::size_t b = a + 1; b < x.size(); ++b)
        if (const double d = (x[b] - x[a]).squaredNorm(); d > best) {
          best = d;
          chord = x[b] - x[a];
        }
  }
  const double chord_length = chord.norm();
  // A chord shorter than 1e-9 of the centroid distance carries no direction information.
  if (chord_length > 1e-9 * first_to_second.norm()) {
    g.chord_length = chord_length;
    g.normal = geometry::perp(chord) / chord_length;
    if (g.normal.dot(first_to_second) < 0.0) g.normal = -g.normal;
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
