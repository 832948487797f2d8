#include <cmath>
#include <stdexcept>
#include <string>

#include "cosim/fluid/benchmarks.hpp"

namespace cosim::fluid {

double BenchmarkQuantity::relative_error() const {
  const double diff = std::abs(value - reference);
  if (scale > 0) return diff / scale;
  return reference == 0 ? diff : diff / std::abs(reference);
}

namespace {
struct Entry {
  const char* name;
  BenchmarkResult (*run)(const BenchmarkOptions&);
};
constexpr Entry kBenchmarks[] = {
    {"poiseuille", run_poiseuille}, {"hydrostatic", run_hydrostatic}, {"kovasznay", run_kovasznay},
    {"cavity", run_cavity},         {"dfg-2d1", run_dfg_2d1},         {"dfg-2d2", run_dfg_2d2},
    {"dfg-2d3", run_dfg_2d3},
};
}  // namespace

std::vector<std::string> benchmark_names() {
  std::vector<std::string> names;
  for (const Entry& e : kBenchmarks) names.emplace_back(e.name);
  return names;
}

BenchmarkResult run_benchmark(std::string_view name, const BenchmarkOptions& options) {
  for (const Entry& e : kBenchmarks) {
    if (name == e.name) return e.run(options);
  }
  std::string known;
  for (const Entry& e : kBenchmarks) known += std::string(known.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument("unknown benchmark '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace cosim::fluid
