// DEM performance: the convex-overlap kernel, and steps of settled packings of 195 and ~10,000 particles.
//   build/bin/bench_dem --benchmark_counters_tabular=true
// The settled 195-particle packing is the paper's wide system (generated with seed 1 and settled here, ~2 s);
// the large case tiles it 51 times side by side in one box 51 × 0.06 m wide (9,945 particles, the same contact
// structure), so the cost per particle-step of the two can be compared directly.
#include "cosim/dem/generation.hpp"
#include "cosim/dem/simulation.hpp"
#include "cosim/geometry/intersection.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

using namespace cosim;

geometry::Polygon heptagon(double radius, double phase, const geometry::Vec2& centre) {
  geometry::Polygon p;
  for (int k = 0; k < 7; ++k) {
    const double phi = phase + 2 * std::numbers::pi * k / 7;
    p.push_back(centre + radius * geometry::Vec2(std::cos(phi), std::sin(phi)));
  }
  return p;
}

void BM_OverlapOfTwoHeptagons(benchmark::State& state) {
  const auto a = heptagon(1.0, 0.0, {0, 0}), b = heptagon(1.0, 0.3, {1.9, 0.1});
  for (auto _ : state) {
    auto o = geometry::overlap_of(a, b);
    benchmark::DoNotOptimize(o.area);
  }
  state.counters["intersections_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OverlapOfTwoHeptagons);

const std::vector<dem::Particle>& settled_wide() {
  static const std::vector<dem::Particle> particles = [] {
    dem::GenerationSpec spec;
    spec.count = 195;
    spec.length_scale = 2.4e-3;
    spec.free_stripe = 4e-3;
    dem::Parameters params;
    params.box = {0.06, 0.25, false};
    dem::Simulation sim(dem::generate_particles(spec, params.box, params.material.density), params);
    while (sim.time() < 3.0 && !(sim.time() > 0.2 && sim.kinetic_energy() < 1e-7)) sim.step();
    return sim.particles();
  }();
  return particles;
}

void run_packing(benchmark::State& state, std::vector<dem::Particle> particles, double width) {
  dem::Parameters params;
  params.box = {width, 0.25, false};
  dem::Simulation sim(std::move(particles), params);
  for (auto _ : state) sim.step();
  const double n = static_cast<double>(sim.particles().size());
  state.counters["particles"] = n;
  state.counters["contacts"] = static_cast<double>(sim.contact_count());
  // Share of the particle–particle overlaps taken from the remembered arcs (the rest: the full clip).
  state.counters["from_arcs"] =
      static_cast<double>(sim.overlaps_from_arcs()) / std::max<double>(1.0, static_cast<double>(sim.pair_overlaps()));
  state.counters["steps_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["particle_steps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate);
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SettledWide195(benchmark::State& state) { run_packing(state, settled_wide(), 0.06); }
BENCHMARK(BM_SettledWide195)->Unit(benchmark::kMicrosecond);

void BM_Tiled9945(benchmark::State& state) {
  std::vector<dem::Particle> tiled;
  const int copies = 51;
  for (int c = 0; c < copies; ++c)
    for (dem::Particle p : settled_wide()) {
      p.position.x() += 0.06 * c;
      tiled.push_back(std::move(p));
    }
  run_packing(state, std::move(tiled), 0.06 * copies);
}
BENCHMARK(BM_Tiled9945)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
