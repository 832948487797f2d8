#include "sample_messages.hpp"

namespace cosim::wire::testing {

std::vector<ParticleState> sample_states(int n) {
  std::vector<ParticleState> out;
  for (int i = 0; i < n; ++i)
    out.push_back({static_cast<std::uint32_t>(10 + i), {0.25 * i, 0.5 + i}, -0.125 * i, {1e-3 * i, -2e-3}, 0.75 * i});
  return out;
}

Setup sample_setup(int n) {
  Setup s;
  for (int i = 0; i < n; ++i) {
    ParticleShape p;
    p.id = static_cast<std::uint32_t>(10 + i);
    for (int k = 0; k < 3 + i; ++k) p.outline.emplace_back(0.001 * k, 0.002 * (k % 2) - 0.0005 * i);
    p.mass = 0.5 + i;
    p.inertia = 1e-6 * (1 + i);
    s.particles.push_back(p);
  }
  s.outlines_are_cores = true;
  s.box = {0.06, 0.07, true};
  s.dt = 1e-5;
  s.start_time = 0.25;
  s.end_time = 1.5;
  s.initial = sample_states(n);
  s.walls = {{Wall::bottom, {0.0, 0.125}}, {Wall::top, {-0.5, 0.0}}};
  s.energy = DemEnergy{0.5, 0.25, -1.5, 1e-3, 2e-4, 0.125, 0.0625, 3e-2, 0.75, -0.375, 1.5e-3, -2e-9};
  return s;
}

StepRequest sample_step_request(int n) {
  StepRequest r;
  r.step = 1234567890123ULL;
  r.time = 0.0625;
  r.dt = 1.0 / 1024;
  r.walls = {{Wall::left, {0.25, 0.0}}, {Wall::right, {0.0, -0.25}}};
  r.states = sample_states(n);
  for (int i = 0; i < n; ++i) r.loads.push_back({{0.5 * i, -1.0 - i}, 1e-7 * i});
  return r;
}

StepReply sample_step_reply(int n) {
  StepReply r;
  r.step = 42;
  r.time = 0.5;
  r.states = sample_states(n);
  for (int i = 0; i < n; ++i)
    r.loads.push_back({{{0.125 * i, 2.0}, -1e-3 * i}, {{-0.25, 0.5 * i}, 4e-3}, Load{{-0.125, 2.5 + i}, 3e-3}});
  r.walls = {{Wall::bottom, {0.0, 0.0625}}};
  r.seconds = {0.5, 0.25};
  r.remeshes = 3;
  r.dem_energy = DemEnergy{1.5, 0.5, -2.5, 2e-3, 4e-4, 0.25, 0.125, 6e-2, 1.75, -0.875, 3e-3, 4e-9};
  r.fluid_energy = FluidEnergy{1e-6, 2.5e-4, -1.25e-3};
  return r;
}

FluidFrame sample_fluid_frame() {
  FluidFrame f;
  f.step = 7;
  f.time = 0.125;
  f.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  f.triangles = {{0, 1, 2}, {0, 2, 3}};
  f.velocity = {{0, 0}, {0.5, 0}, {0.25, -0.125}, {0, 0}};
  f.pressure = {1.0, 2.0, -3.0, 0.0};
  return f;
}

std::vector<Message> every_message() {
  return {Hello{"dem", "time: {end: 1.0}\n", "scenarios/wide.yaml"},
          Handshake{"drag-law", "0.1.0 (abc)", SolverKind::fluid, {false, true, true, false}, 2},
          sample_setup(3),
          Ready{1000, 1900},
          sample_step_request(4),
          sample_step_reply(5),
          FrameRequest{9},
          sample_fluid_frame(),
          ErrorReport{"mesh inverted", true, 17},
          Shutdown{"end of run"},
          CheckpointRequest{"/tmp/run/checkpoint.h5.tmp", true, 1234},
          CheckpointDone{"/tmp/run/checkpoint.h5.tmp", 0.0125}};
}

}  // namespace cosim::wire::testing
