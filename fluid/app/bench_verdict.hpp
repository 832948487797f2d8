// `fluid bench` verdicts: each DFG quantity against the bounds of Schäfer & Turek (1996) that the benchmark's
// participants' results fell in (../shared/reference/benchmarks.md). Other cases have exact or order references
// and no band: their table's relative error is the measure.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/fluid/benchmarks.hpp"

namespace cosim::fluid::app {

/// [lower, upper] of a quantity, inclusive.
struct ReferenceBand {
  double lower = 0, upper = 0;
  bool contains(double value) const { return lower <= value && value <= upper; }
};

/// The 1996 band of `quantity` of benchmark `bench` ("dfg-2d2", "cd_max"); none for a quantity without one.
std::optional<ReferenceBand> reference_band(std::string_view bench, std::string_view quantity);

struct Verdict {
  std::string quantity;
  double value = 0;
  ReferenceBand band;
  bool pass() const { return band.contains(value); }
};

/// One verdict per quantity of `result` that has a band, in the result's order.
std::vector<Verdict> verdicts(const BenchmarkResult& result);

/// "PASS  cd_max  3.2274 inside the 1996 band [3.22, 3.24]" (FAIL ... outside ...).
std::string verdict_line(const Verdict& verdict);

}  // namespace cosim::fluid::app
