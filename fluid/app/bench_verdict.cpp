#include "bench_verdict.hpp"

#include <array>
#include <cstdio>

namespace cosim::fluid::app {
namespace {

struct BandEntry {
  std::string_view bench, quantity;
  ReferenceBand band;
};

// Schäfer & Turek (1996): the bounds their participants' best results fell in (benchmarks.md, "1996 bounds").
constexpr std::array<BandEntry, 8> kBands{{
    {"dfg-2d1", "cd", {5.57, 5.59}},
    {"dfg-2d1", "cl", {0.0104, 0.0110}},
    {"dfg-2d1", "dp", {0.1172, 0.1176}},
    {"dfg-2d2", "cd_max", {3.22, 3.24}},
    {"dfg-2d2", "cl_max", {0.99, 1.01}},
    {"dfg-2d2", "strouhal", {0.295, 0.305}},
    {"dfg-2d3", "cd_max", {2.93, 2.97}},
    {"dfg-2d3", "cl_max", {0.47, 0.49}},
}};

}  // namespace

std::optional<ReferenceBand> reference_band(std::string_view bench, std::string_view quantity) {
  for (const BandEntry& entry : kBands) {
    if (entry.bench == bench && entry.quantity == quantity) return entry.band;
  }
  return std::nullopt;
}

std::vector<Verdict> verdicts(const BenchmarkResult& result) {
  std::vector<Verdict> out;
  for (const BenchmarkQuantity& q : result.quantities) {
    if (const auto band = reference_band(result.bench, q.name)) out.push_back({q.name, q.value, *band});
  }
  return out;
}

std::string verdict_line(const Verdict& verdict) {
  char line[160];
  std::snprintf(line, sizeof line, "%s  %-10s %.6g %s the 1996 band [%.6g, %.6g]", verdict.pass() ? "PASS" : "FAIL",
                verdict.quantity.c_str(), verdict.value, verdict.pass() ? "inside" : "outside", verdict.band.lower,
                verdict.band.upper);
  return line;
}

}  // namespace cosim::fluid::app
