// Fluid kernels under Google Benchmark: one DFG 2D-1 Newton solve per level (reported per Newton step, split
// into assembly, factorization and triangular solves), and the element kernel alone.
//   build/bin/bench_fluid --benchmark_filter=Dfg      # levels 1, 2 (≈ 22k, 65k DOFs)
#include <benchmark/benchmark.h>

#include "cosim/fluid/benchmarks.hpp"
#include "element_kernel.hpp"

namespace cosim::fluid {
namespace {

void BM_Dfg2d1NewtonStep(benchmark::State& state) {
  BenchmarkOptions options;
  options.level = static_cast<int>(state.range(0));
  double assemble = 0, factor = 0, solve = 0;
  int steps = 0, dofs = 0;
  for (auto _ : state) {
    const BenchmarkResult r = run_dfg_2d1(options);
    assemble += r.seconds.assemble;
    factor += r.seconds.factor;
    solve += r.seconds.solve;
    steps += r.newton_iterations;
    dofs = r.dofs;
  }
  state.counters["dofs"] = dofs;
  state.counters["assemble_s_per_step"] = assemble / steps;
  state.counters["factor_s_per_step"] = factor / steps;
  state.counters["solve_s_per_step"] = solve / steps;
  state.counters["newton_step_s"] = (assemble + factor + solve) / steps;
}
BENCHMARK(BM_Dfg2d1NewtonStep)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

void BM_ElementKernelNewton(benchmark::State& state) {
  ElementCoordinates nodes;
  nodes << 0, 0, 1, 0.1, 0.2, 0.9, 0.5, 0.05, 0.6, 0.5, 0.1, 0.45;
  ElementFields fields;
  fields.velocity.setRandom();
  fields.convecting = fields.velocity;
  fields.history.setRandom();
  fields.pressure.setRandom();
  KernelCoefficients k;
  k.time_coefficient = 100;
  ElementVector r;
  ElementMatrix j;
  const bool curved = state.range(0) != 0;
  for (auto _ : state) {
    r.setZero();
    j.setZero();
    navier_stokes_element(nodes, curved, fields, k, r, &j);
    benchmark::DoNotOptimize(j.data());
  }
}
BENCHMARK(BM_ElementKernelNewton)->Arg(0)->Arg(1);

}  // namespace
}  // namespace cosim::fluid

BENCHMARK_MAIN();
