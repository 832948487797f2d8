// The re-meshing decision (see remesh_policy.hpp).
#include "cosim/fluid/mesh/remesh_policy.hpp"

#include "cosim/fluid/mesh/quality.hpp"

namespace cosim::fluid {

std::string_view to_string(RemeshReason reason) {
  switch (reason) {
    case RemeshReason::None: return "none";
    case RemeshReason::Inverted: return "inverted element";
    case RemeshReason::Quality: return "element quality";
    case RemeshReason::Travel: return "core travel";
  }
  return "?";
}

RemeshReason remesh_reason(const Mesh& mesh, std::span<const Eigen::Vector2d> nodes, double travel,
                           const RemeshCriteria& criteria) {
  const double worst = min_shape_quality(mesh, nodes);
  if (worst <= 0) return RemeshReason::Inverted;
  if (worst < criteria.min_shape_quality) return RemeshReason::Quality;
  if (travel > criteria.max_travel) return RemeshReason::Travel;
  return RemeshReason::None;
}

}  // namespace cosim::fluid
