// Value types <-> cosim.proto Envelopes. Decoding validates everything a receiver relies on, so code above
// the wire layer can index per-particle arrays without checking them again.
#include "cosim/wire/codec.hpp"

#include "cosim/wire/errors.hpp"
#include "cosim.pb.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cosim::wire {
namespace {

namespace pb = cosim::wire::v1;

// ---- errors ---------------------------------------------------------------------------------------------

/// Collects the context of a validation failure: "message from 'dem' (StepReply): states.x has 3 ...".
class Checker {
 public:
  Checker(std::string_view peer, std::string_view type) : peer_(peer), type_(type) {}

  [[noreturn]] void fail(const std::string& what) const {
    std::ostringstream out;
    out << "wire: message from '" << peer_ << "' (" << type_ << "): " << what;
    throw WireError(out.str());
  }
  void finite(double value, std::string_view field) const {
    if (!std::isfinite(value)) fail(std::string(field) + " is not finite (" + std::to_string(value) + ")");
  }
  template <class Repeated>
  void finite_all(const Repeated& values, std::string_view field) const {
    for (int i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]))
        fail(std::string(field) + "[" + std::to_string(i) + "] is not finite (" + std::to_string(values[i]) + ")");
  }
  void positive(double value, std::string_view field) const {
    finite(value, field);
    if (!(value > 0.0)) fail(std::string(field) + " must be > 0, got " + std::to_string(value));
  }
  void same_size(int size, int expected, std::string_view field, std::string_view reference) const {
    if (size != expected)
      fail(std::string(field) + " has " + std::to_string(size) + " entries, expected " + std::to_string(expected) +
           " (as " + std::string(reference) + ")");
  }

 private:
  std::string_view peer_;
  std::string_view type_;
};

// ---- enums ----------------------------------------------------------------------------------------------

pb::Wall to_proto(Wall wall) {
  switch (wall) {
    case Wall::bottom: return pb::WALL_BOTTOM;
    case Wall::left: return pb::WALL_LEFT;
    case Wall::right: return pb::WALL_RIGHT;
    case Wall::top: return pb::WALL_TOP;
  }
  return pb::WALL_UNSPECIFIED;
}

// ---- encoding -------------------------------------------------------------------------------------------

void put(const std::vector<WallVelocity>& walls, google::protobuf::RepeatedPtrField<pb::WallVelocity>* out) {
  for (const auto& w : walls) {
    auto* p = out->Add();
    p->set_wall(to_proto(w.wall));
    p->set_vx(w.velocity.x());
    p->set_vy(w.velocity.y());
  }
}

void put(const std::vector<ParticleState>& states, pb::ParticleStates* out) {
  const int n = static_cast<int>(states.size());
  out->mutable_ids()->Reserve(n);
  for (auto* r : {out->mutable_x(), out->mutable_y(), out->mutable_angle(), out->mutable_vx(), out->mutable_vy(),
                  out->mutable_omega()})
    r->Reserve(n);
  for (const auto& s : states) {
    out->add_ids(s.id);
    out->add_x(s.position.x());
    out->add_y(s.position.y());
    out->add_angle(s.angle);
    out->add_vx(s.velocity.x());
    out->add_vy(s.velocity.y());
    out->add_omega(s.angular_velocity);
  }
}

void put(const std::vector<Load>& loads, pb::ParticleLoads* out) {
  for (const auto& l : loads) {
    out->add_fx(l.force.x());
    out->add_fy(l.force.y());
    out->add_torque(l.torque);
  }
}

void put(const DemEnergy& e, pb::DemEnergy* out) {
  out->set_kinetic_translational(e.kinetic_translational);
  out->set_kinetic_rotational(e.kinetic_rotational);
  out->set_potential(e.potential);
  out->set_elastic(e.elastic);
  out->set_tangential_spring(e.tangential_spring);
  out->set_normal_damping(e.normal_damping);
  out->set_tangential_damping(e.tangential_damping);
  out->set_sliding(e.sliding);
  out->set_wall_work(e.wall_work);
  out->set_external_work(e.external_work);
  out->set_contact_model_work(e.contact_model_work);
  out->set_residual(e.residual);
}

void put(const std::vector<FluidLoad>& loads, pb::FluidLoads* out) {
  for (const auto& l : loads) {
    out->mutable_pressure()->add_fx(l.pressure.force.x());
    out->mutable_pressure()->add_fy(l.pressure.force.y());
    out->mutable_pressure()->add_torque(l.pressure.torque);
    out->mutable_viscous()->add_fx(l.viscous.force.x());
    out->mutable_viscous()->add_fy(l.viscous.force.y());
    out->mutable_viscous()->add_torque(l.viscous.torque);
    if (l.reaction) {
      out->mutable_reaction()->add_fx(l.reaction->force.x());
      out->mutable_reaction()->add_fy(l.reaction->force.y());
      out->mutable_reaction()->add_torque(l.reaction->torque);
    }
  }
}

struct Encoder {
  pb::Envelope& env;

  void operator()(const Hello& m) {
    auto* p = env.mutable_hello();
    p->set_peer_name(m.peer_name);
    p->set_scenario_yaml(m.scenario_yaml);
    p->set_scenario_name(m.scenario_name);
  }
  void operator()(const Handshake& m) {
    auto* p = env.mutable_handshake();
    p->set_solver_name(m.solver_name);
    p->set_solver_version(m.solver_version);
    p->set_kind(m.kind == SolverKind::dem ? pb::SOLVER_KIND_DEM : pb::SOLVER_KIND_FLUID);
    auto* c = p->mutable_capabilities();
    c->set_provides_poses(m.capabilities.provides_poses);
    c->set_provides_forces(m.capabilities.provides_forces);
    c->set_supports_subcycling(m.capabilities.supports_subcycling);
    c->set_provides_fluid_fields(m.capabilities.provides_fluid_fields);
    p->set_threads(m.threads);
  }
  void operator()(const Setup& m) {
    auto* p = env.mutable_setup();
    p->add_offsets(0);
    for (const auto& shape : m.particles) {
      p->add_ids(shape.id);
      for (const auto& v : shape.outline) {
        p->add_vertex_x(v.x());
        p->add_vertex_y(v.y());
      }
      p->add_offsets(static_cast<std::uint32_t>(p->vertex_x_size()));
      p->add_mass(shape.mass);
      p->add_inertia(shape.inertia);
    }
    p->set_outlines_are_cores(m.outlines_are_cores);
    p->mutable_box()->set_width(m.box.width);
    p->mutable_box()->set_height(m.box.height);
    p->mutable_box()->set_lid(m.box.lid);
    p->set_dt(m.dt);
    p->set_start_time(m.start_time);
    p->set_end_time(m.end_time);
    put(m.initial, p->mutable_initial());
    put(m.walls, p->mutable_walls());
    if (m.energy) put(*m.energy, p->mutable_energy());
  }
  void operator()(const Ready& m) {
    auto* p = env.mutable_ready();
    p->set_mesh_nodes(m.mesh_nodes);
    p->set_mesh_triangles(m.mesh_triangles);
  }
  void operator()(const StepRequest& m) {
    auto* p = env.mutable_step_request();
    p->set_step(m.step);
    p->set_time(m.time);
    p->set_dt(m.dt);
    put(m.walls, p->mutable_walls());
    put(m.states, p->mutable_states());
    put(m.loads, p->mutable_loads());
    p->set_repeat(m.repeat);
    p->set_substeps(m.substeps);
    put(m.load_slopes, p->mutable_load_slopes());
  }
  void operator()(const StepReply& m) {
    auto* p = env.mutable_step_reply();
    p->set_step(m.step);
    p->set_time(m.time);
    put(m.states, p->mutable_states());
    put(m.loads, p->mutable_loads());
    put(m.walls, p->mutable_walls());
    p->mutable_seconds()->set_compute(m.seconds.compute);
    p->mutable_seconds()->set_mesh(m.seconds.mesh);
    p->mutable_seconds()->set_assemble(m.seconds.assemble);
    p->mutable_seconds()->set_factor(m.seconds.factor);
    p->mutable_seconds()->set_solve(m.seconds.solve);
    p->set_remeshes(m.remeshes);
    p->set_factorizations(m.factorizations);
    p->set_krylov_iterations(m.krylov_iterations);
    if (m.dem_energy) put(*m.dem_energy, p->mutable_dem_energy());
    if (m.fluid_energy) {
      auto* q = p->mutable_fluid_energy();
      q->set_kinetic(m.fluid_energy->kinetic);
      q->set_dissipation_rate(m.fluid_energy->dissipation_rate);
      q->set_gravity_power(m.fluid_energy->gravity_power);
    }
  }
  void operator()(const FrameRequest& m) { env.mutable_frame_request()->set_step(m.step); }
  void operator()(const FluidFrame& m) {
    auto* p = env.mutable_fluid_frame();
    p->set_step(m.step);
    p->set_time(m.time);
    for (const auto& n : m.nodes) {
      p->add_node_x(n.x());
      p->add_node_y(n.y());
    }
    for (const auto& t : m.triangles)
      for (auto i : t) p->add_triangles(i);
    for (const auto& u : m.velocity) {
      p->add_velocity_x(u.x());
      p->add_velocity_y(u.y());
    }
    for (double q : m.pressure) p->add_pressure(q);
  }
  void operator()(const ErrorReport& m) {
    auto* p = env.mutable_error();
    p->set_message(m.message);
    p->set_has_step(m.has_step);
    p->set_step(m.step);
  }
  void operator()(const Shutdown& m) { env.mutable_shutdown()->set_reason(m.reason); }
  void operator()(const CheckpointRequest& m) {
    auto* p = env.mutable_checkpoint_request();
    p->set_path(m.path);
    p->set_restore(m.restore);
    p->set_next_step(m.next_step);
  }
  void operator()(const CheckpointDone& m) {
    auto* p = env.mutable_checkpoint_done();
    p->set_path(m.path);
    p->set_time(m.time);
  }
};

// ---- decoding -------------------------------------------------------------------------------------------

Wall from_proto(pb::Wall wall, const Checker& check) {
  switch (wall) {
    case pb::WALL_BOTTOM: return Wall::bottom;
    case pb::WALL_LEFT: return Wall::left;
    case pb::WALL_RIGHT: return Wall::right;
    case pb::WALL_TOP: return Wall::top;
    default: check.fail("walls: unknown wall id " + std::to_string(static_cast<int>(wall)));
  }
}

std::vector<WallVelocity> get(const google::protobuf::RepeatedPtrField<pb::WallVelocity>& walls,
                              const Checker& check) {
  std::vector<WallVelocity> out;
  out.reserve(walls.size());
  for (const auto& w : walls) {
    check.finite(w.vx(), "walls.vx");
    check.finite(w.vy(), "walls.vy");
    out.push_back({from_proto(w.wall(), check), {w.vx(), w.vy()}});
  }
  return out;
}

std::vector<ParticleState> get(const pb::ParticleStates& s, const Checker& check, std::string_view name) {
  const int n = s.ids_size();
  const std::string prefix(name);
  const std::string ids = prefix + ".ids";
  check.same_size(s.x_size(), n, prefix + ".x", ids);
  check.same_size(s.y_size(), n, prefix + ".y", ids);
  check.same_size(s.angle_size(), n, prefix + ".angle", ids);
  check.same_size(s.vx_size(), n, prefix + ".vx", ids);
  check.same_size(s.vy_size(), n, prefix + ".vy", ids);
  check.same_size(s.omega_size(), n, prefix + ".omega", ids);
  check.finite_all(s.x(), prefix + ".x");
  check.finite_all(s.y(), prefix + ".y");
  check.finite_all(s.angle(), prefix + ".angle");
  check.finite_all(s.vx(), prefix + ".vx");
  check.finite_all(s.vy(), prefix + ".vy");
  check.finite_all(s.omega(), prefix + ".omega");
  std::vector<ParticleState> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    out[i] = {s.ids(i), {s.x(i), s.y(i)}, s.angle(i), {s.vx(i), s.vy(i)}, s.omega(i)};
  return out;
}

std::vector<Load> get(const pb::ParticleLoads& l, const Checker& check, std::string_view name) {
  const std::string prefix(name);
  const int n = l.fx_size();
  check.same_size(l.fy_size(), n, prefix + ".fy", prefix + ".fx");
  check.same_size(l.torque_size(), n, prefix + ".torque", prefix + ".fx");
  check.finite_all(l.fx(), prefix + ".fx");
  check.finite_all(l.fy(), prefix + ".fy");
  check.finite_all(l.torque(), prefix + ".torque");
  std::vector<Load> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[i] = {{l.fx(i), l.fy(i)}, l.torque(i)};
  return out;
}

Hello get(const pb::Hello& p, const Checker&) { return {p.peer_name(), p.scenario_yaml(), p.scenario_name()}; }

Handshake get(const pb::Handshake& p, const Checker& check) {
  Handshake m;
  m.solver_name = p.solver_name();
  m.solver_version = p.solver_version();
  if (p.kind() == pb::SOLVER_KIND_DEM)
    m.kind = SolverKind::dem;
  else if (p.kind() == pb::SOLVER_KIND_FLUID)
    m.kind = SolverKind::fluid;
  else
    check.fail("kind: unknown solver kind " + std::to_string(static_cast<int>(p.kind())));
  if (m.solver_name.empty()) check.fail("solver_name is empty");
  const auto& c = p.capabilities();
  m.capabilities = {c.provides_poses(), c.provides_forces(), c.supports_subcycling(), c.provides_fluid_fields()};
  m.threads = p.threads();
  return m;
}

DemEnergy get(const pb::DemEnergy& q, const Checker& check, const std::string& field) {
  const double values[] = {q.kinetic_translational(), q.kinetic_rotational(), q.potential(), q.elastic(),
                           q.tangential_spring(), q.normal_damping(), q.tangential_damping(), q.sliding(),
                           q.wall_work(), q.external_work(), q.contact_model_work(), q.residual()};
  const char* names[] = {"kinetic_translational", "kinetic_rotational", "potential", "elastic",
                         "tangential_spring", "normal_damping", "tangential_damping", "sliding",
                         "wall_work", "external_work", "contact_model_work", "residual"};
  for (std::size_t k = 0; k < std::size(values); ++k) check.finite(values[k], field + "." + names[k]);
  return {values[0], values[1], values[2], values[3], values[4],  values[5],
          values[6], values[7], values[8], values[9], values[10], values[11]};
}

Setup get(const pb::Setup& p, const Checker& check) {
  const int n = p.ids_size();
  check.same_size(p.offsets_size(), n + 1, "offsets", "ids + 1");
  check.same_size(p.mass_size(), n, "mass", "ids");
  check.same_size(p.inertia_size(), n, "inertia", "ids");
  check.same_size(p.vertex_y_size(), p.vertex_x_size(), "vertex_y", "vertex_x");
  check.finite_all(p.vertex_x(), "vertex_x");
  check.finite_all(p.vertex_y(), "vertex_y");
  if (p.offsets(0) != 0) check.fail("offsets[0] must be 0, got " + std::to_string(p.offsets(0)));
  if (static_cast<int>(p.offsets(n)) != p.vertex_x_size())
    check.fail("offsets[" + std::to_string(n) + "] = " + std::to_string(p.offsets(n)) + " does not match the " +
               std::to_string(p.vertex_x_size()) + " vertices");
  Setup m;
  m.particles.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto begin = p.offsets(i), end = p.offsets(i + 1);
    // Offsets non-decreasing and within the vertices before any vertex is read, and the count in 64 bits: with
    // offsets near 2^32, begin + 3 would wrap and a vertex far past the end would be read (ASan
    // reports the heap overflow on tests/fuzz/corpus/wire_*/crash-setup-offsets-wrap.bin without this check).
    if (end < begin || end > static_cast<std::uint32_t>(p.vertex_x_size()))
      check.fail("offsets[" + std::to_string(i + 1) + "] = " + std::to_string(end) + " is not between offsets[" +
                 std::to_string(i) + "] = " + std::to_string(begin) + " and the " +
                 std::to_string(p.vertex_x_size()) + " vertices");
    if (std::uint64_t{end} < std::uint64_t{begin} + 3)
      check.fail("particle " + std::to_string(p.ids(i)) + ": outline has " +
                 std::to_string(static_cast<long>(end) - static_cast<long>(begin)) + " vertices, needs >= 3");
    auto& shape = m.particles[i];
    shape.id = p.ids(i);
    for (auto k = begin; k < end; ++k) shape.outline.emplace_back(p.vertex_x(k), p.vertex_y(k));
    check.positive(p.mass(i), "mass[" + std::to_string(i) + "]");
    check.positive(p.inertia(i), "inertia[" + std::to_string(i) + "]");
    shape.mass = p.mass(i);
    shape.inertia = p.inertia(i);
  }
  m.outlines_are_cores = p.outlines_are_cores();
  check.positive(p.box().width(), "box.width");
  check.positive(p.box().height(), "box.height");
  m.box = {p.box().width(), p.box().height(), p.box().lid()};
  check.positive(p.dt(), "dt");
  check.finite(p.start_time(), "start_time");
  check.finite(p.end_time(), "end_time");
  if (p.end_time() < p.start_time()) check.fail("end_time is before start_time");
  m.dt = p.dt();
  m.start_time = p.start_time();
  m.end_time = p.end_time();
  m.initial = get(p.initial(), check, "initial");
  check.same_size(static_cast<int>(m.initial.size()), n, "initial.ids", "ids");
  for (int i = 0; i < n; ++i)
    if (m.initial[i].id != m.particles[i].id)
      check.fail("initial.ids[" + std::to_string(i) + "] = " + std::to_string(m.initial[i].id) +
                 " differs from ids[" + std::to_string(i) + "] = " + std::to_string(m.particles[i].id));
  m.walls = get(p.walls(), check);
  if (p.has_energy()) m.energy = get(p.energy(), check, "energy");
  return m;
}

Ready get(const pb::Ready& p, const Checker&) { return {p.mesh_nodes(), p.mesh_triangles()}; }

StepRequest get(const pb::StepRequest& p, const Checker& check) {
  StepRequest m;
  m.step = p.step();
  check.finite(p.time(), "time");
  check.positive(p.dt(), "dt");
  m.time = p.time();
  m.dt = p.dt();
  m.walls = get(p.walls(), check);
  m.states = get(p.states(), check, "states");
  m.loads = get(p.loads(), check, "loads");
  m.repeat = p.repeat();
  m.substeps = std::max<std::uint32_t>(1, p.substeps());
  m.load_slopes = get(p.load_slopes(), check, "load_slopes");
  if (!m.load_slopes.empty())
    check.same_size(static_cast<int>(m.load_slopes.size()), static_cast<int>(m.loads.size()), "load_slopes", "loads");
  return m;
}

StepReply get(const pb::StepReply& p, const Checker& check) {
  StepReply m;
  m.step = p.step();
  check.finite(p.time(), "time");
  m.time = p.time();
  m.states = get(p.states(), check, "states");
  const auto pressure = get(p.loads().pressure(), check, "loads.pressure");
  const auto viscous = get(p.loads().viscous(), check, "loads.viscous");
  check.same_size(static_cast<int>(viscous.size()), static_cast<int>(pressure.size()), "loads.viscous",
                  "loads.pressure");
  const auto reaction = get(p.loads().reaction(), check, "loads.reaction");
  if (!reaction.empty())
    check.same_size(static_cast<int>(reaction.size()), static_cast<int>(pressure.size()), "loads.reaction",
                    "loads.pressure");
  m.loads.resize(pressure.size());
  for (std::size_t i = 0; i < pressure.size(); ++i) {
    m.loads[i] = {pressure[i], viscous[i], std::nullopt};
    if (!reaction.empty()) m.loads[i].reaction = reaction[i];
  }
  m.walls = get(p.walls(), check);
  check.finite(p.seconds().compute(), "seconds.compute");
  check.finite(p.seconds().mesh(), "seconds.mesh");
  check.finite(p.seconds().assemble(), "seconds.assemble");
  check.finite(p.seconds().factor(), "seconds.factor");
  check.finite(p.seconds().solve(), "seconds.solve");
  m.seconds = {p.seconds().compute(), p.seconds().mesh(), p.seconds().assemble(), p.seconds().factor(),
               p.seconds().solve()};
  m.remeshes = p.remeshes();
  m.factorizations = p.factorizations();
  m.krylov_iterations = p.krylov_iterations();
  if (p.has_dem_energy()) m.dem_energy = get(p.dem_energy(), check, "dem_energy");
  if (p.has_fluid_energy()) {
    const auto& q = p.fluid_energy();
    check.finite(q.kinetic(), "fluid_energy.kinetic");
    check.finite(q.dissipation_rate(), "fluid_energy.dissipation_rate");
    check.finite(q.gravity_power(), "fluid_energy.gravity_power");
    m.fluid_energy = FluidEnergy{q.kinetic(), q.dissipation_rate(), q.gravity_power()};
  }
  return m;
}

FrameRequest get(const pb::FrameRequest& p, const Checker&) { return {p.step()}; }

FluidFrame get(const pb::FluidFrame& p, const Checker& check) {
  FluidFrame m;
  m.step = p.step();
  check.finite(p.time(), "time");
  m.time = p.time();
  const int n = p.node_x_size();
  check.same_size(p.node_y_size(), n, "node_y", "node_x");
  check.same_size(p.velocity_x_size(), n, "velocity_x", "node_x");
  check.same_size(p.velocity_y_size(), n, "velocity_y", "node_x");
  check.same_size(p.pressure_size(), n, "pressure", "node_x");
  check.finite_all(p.node_x(), "node_x");
  check.finite_all(p.node_y(), "node_y");
  check.finite_all(p.velocity_x(), "velocity_x");
  check.finite_all(p.velocity_y(), "velocity_y");
  check.finite_all(p.pressure(), "pressure");
  if (p.triangles_size() % 3 != 0)
    check.fail("triangles has " + std::to_string(p.triangles_size()) + " entries, not a multiple of 3");
  for (int i = 0; i < p.triangles_size(); ++i)
    if (static_cast<int>(p.triangles(i)) >= n)
      check.fail("triangles[" + std::to_string(i) + "] = " + std::to_string(p.triangles(i)) + " is not one of the " +
                 std::to_string(n) + " nodes");
  for (int i = 0; i < n; ++i) {
    m.nodes.emplace_back(p.node_x(i), p.node_y(i));
    m.velocity.emplace_back(p.velocity_x(i), p.velocity_y(i));
    m.pressure.push_back(p.pressure(i));
  }
  for (int t = 0; t < p.triangles_size(); t += 3) m.triangles.push_back({p.triangles(t), p.triangles(t + 1), p.triangles(t + 2)});
  return m;
}

ErrorReport get(const pb::Error& p, const Checker&) { return {p.message(), p.has_step(), p.step()}; }
Shutdown get(const pb::Shutdown& p, const Checker&) { return {p.reason()}; }

CheckpointRequest get(const pb::CheckpointRequest& p, const Checker& check) {
  if (p.path().empty()) check.fail("path is empty");
  if (p.path().find('\0') != std::string::npos) check.fail("path contains a NUL character");
  return {p.path(), p.restore(), p.next_step()};
}

CheckpointDone get(const pb::CheckpointDone& p, const Checker& check) {
  check.finite(p.time(), "time");
  return {p.path(), p.time()};
}

const char* body_name(pb::Envelope::BodyCase body) {
  switch (body) {
    case pb::Envelope::kHello: return "Hello";
    case pb::Envelope::kHandshake: return "Handshake";
    case pb::Envelope::kSetup: return "Setup";
    case pb::Envelope::kReady: return "Ready";
    case pb::Envelope::kStepRequest: return "StepRequest";
    case pb::Envelope::kStepReply: return "StepReply";
    case pb::Envelope::kFrameRequest: return "FrameRequest";
    case pb::Envelope::kFluidFrame: return "FluidFrame";
    case pb::Envelope::kError: return "Error";
    case pb::Envelope::kShutdown: return "Shutdown";
    case pb::Envelope::kCheckpointRequest: return "CheckpointRequest";
    case pb::Envelope::kCheckpointDone: return "CheckpointDone";
    case pb::Envelope::BODY_NOT_SET: break;
  }
  return "no body";
}

}  // namespace

std::string encode(const Message& message) {
  pb::Envelope env;
  env.set_protocol_version(kProtocolVersion);
  std::visit(Encoder{env}, message);
  return env.SerializeAsString();
}

Message decode(std::string_view bytes, std::string_view peer, std::size_t max_bytes) {
  if (bytes.size() > max_bytes) {
    Checker(peer, "unparsed")
        .fail("message of " + std::to_string(bytes.size()) + " bytes exceeds the limit of " +
              std::to_string(max_bytes) + " bytes");
  }
  pb::Envelope env;
  if (!env.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())))
    Checker(peer, "unparsed").fail("not a cosim.wire.v1.Envelope (" + std::to_string(bytes.size()) + " bytes)");
  const Checker check(peer, body_name(env.body_case()));
  if (env.protocol_version() != kProtocolVersion)
    check.fail("protocol version " + std::to_string(env.protocol_version()) + ", this program speaks version " +
               std::to_string(kProtocolVersion));
  switch (env.body_case()) {
    case pb::Envelope::kHello: return get(env.hello(), check);
    case pb::Envelope::kHandshake: return get(env.handshake(), check);
    case pb::Envelope::kSetup: return get(env.setup(), check);
    case pb::Envelope::kReady: return get(env.ready(), check);
    case pb::Envelope::kStepRequest: return get(env.step_request(), check);
    case pb::Envelope::kStepReply: return get(env.step_reply(), check);
    case pb::Envelope::kFrameRequest: return get(env.frame_request(), check);
    case pb::Envelope::kFluidFrame: return get(env.fluid_frame(), check);
    case pb::Envelope::kError: return get(env.error(), check);
    case pb::Envelope::kShutdown: return get(env.shutdown(), check);
    case pb::Envelope::kCheckpointRequest: return get(env.checkpoint_request(), check);
    case pb::Envelope::kCheckpointDone: return get(env.checkpoint_done(), check);
    case pb::Envelope::BODY_NOT_SET: break;
  }
  check.fail("envelope has no body");
}

std::string_view message_name(const Message& message) {
  static constexpr std::string_view names[] = {"Hello",       "Handshake",  "Setup",        "Ready",
                                               "StepRequest", "StepReply",  "FrameRequest", "FluidFrame",
                                               "Error",       "Shutdown",   "CheckpointRequest", "CheckpointDone"};
  return names[message.index()];
}

std::string_view to_string(SolverKind kind) { return kind == SolverKind::dem ? "dem" : "fluid"; }

std::string_view to_string(Wall wall) {
  switch (wall) {
    case Wall::bottom: return "bottom";
    case Wall::left: return "left";
    case Wall::right: return "right";
    case Wall::top: return "top";
  }
  return "?";
}

}  // namespace cosim::wire
