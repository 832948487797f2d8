// Small helpers shared by the benchmark cases.
#pragma once

#include <chrono>
#include <cmath>
#include <string>

#include "cosim/fluid/benchmarks.hpp"

namespace cosim::fluid::bench_support {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

inline void add_step(BenchmarkResult& result, const StepReport& step) {
  result.newton_iterations += step.newton_iterations;
  result.krylov_iterations += step.krylov_iterations;
  result.seconds.assemble += step.seconds.assemble;
  result.seconds.factor += step.seconds.factor;
  result.seconds.solve += step.seconds.solve;
}

inline void add_quantity(BenchmarkResult& result, std::string name, double value, double reference,
                         double scale = 0) {
  result.quantities.push_back({std::move(name), value, reference, scale});
}

inline BenchmarkResult make_result(std::string bench, int level) {
  BenchmarkResult r;
  r.bench = std::move(bench);
  r.level = level;
  return r;
}

inline MeshSizing uniform_sizing(double max_edge) {
  MeshSizing s;
  s.max_edge = max_edge;
  return s;
}

inline int level_or(const BenchmarkOptions& options, int fallback, int min_level, int max_level,
                    std::string_view bench) {
  const int level = options.level < 0 ? fallback : options.level;
  if (level < min_level || level > max_level) {
    throw std::invalid_argument("fluid bench " + std::string(bench) + ": --level must be in [" +
                                std::to_string(min_level) + ", " + std::to_string(max_level) + "], got " +
                                std::to_string(level));
  }
  return level;
}

}  // namespace cosim::fluid::bench_support
