#include "bench_command.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cosim/fluid/benchmarks.hpp"

namespace cosim::fluid::app {

namespace {

struct BenchArguments {
  std::string name;
  int level = -1;
  std::string out;
  bool json = false;
  std::string linearization = "newton";
  double end_time = -1;
  double time_step = -1;
};

void print_table(const BenchmarkResult& r) {
  std::printf("fluid bench %s --level %d: %d DOFs, %d Newton iterations", r.bench.c_str(), r.level, r.dofs,
              r.newton_iterations);
  if (r.time_steps > 0) std::printf(", %d time steps", r.time_steps);
  std::printf("\n\n  %-26s %16s %16s %12s\n", "quantity", "reference", "ours", "rel. error");
  for (const BenchmarkQuantity& q : r.quantities) {
    std::printf("  %-26s %16.10g %16.10g %12.3e\n", q.name.c_str(), q.reference, q.value, q.relative_error());
  }
  std::printf("\n  seconds: mesh %.3f  assemble %.3f  factor %.3f  solve %.3f  total %.3f\n", r.seconds.mesh,
              r.seconds.assemble, r.seconds.factor, r.seconds.solve, r.seconds.total);
  for (const std::string& note : r.notes) std::printf("  %s\n", note.c_str());
}

nlohmann::json to_json(const BenchmarkResult& r) {
  nlohmann::json quantities = nlohmann::json::object();
  for (const BenchmarkQuantity& q : r.quantities) {
    quantities[q.name] = {{"value", q.value}, {"reference", q.reference}, {"rel_error", q.relative_error()}};
  }
  nlohmann::json j = {{"bench", r.bench},
                      {"level", r.level},
                      {"dofs", r.dofs},
                      {"quantities", quantities},
                      {"newton_iterations", r.newton_iterations},
                      {"seconds",
                       {{"mesh", r.seconds.mesh},
                        {"assemble", r.seconds.assemble},
                        {"factor", r.seconds.factor},
                        {"solve", r.seconds.solve},
                        {"total", r.seconds.total}}}};
  if (r.time_steps > 0) j["time_steps"] = r.time_steps;
  if (!r.notes.empty()) j["notes"] = r.notes;
  return j;
}

void run(const BenchArguments& args) {
  BenchmarkOptions options;
  options.level = args.level;
  options.linearization = args.linearization == "semi-implicit" ? Linearization::SemiImplicit : Linearization::Newton;
  options.end_time = args.end_time;
  options.time_step = args.time_step;
  const BenchmarkResult result = run_benchmark(args.name, options);
  if (args.json) {
    std::printf("%s\n", to_json(result).dump().c_str());
  } else {
    print_table(result);
  }
}

}  // namespace

void register_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArguments>();
  CLI::App* bench = app.add_subcommand("bench", "run a standard benchmark and compare with its reference values");
  bench->add_option("name", args->name, "poiseuille, hydrostatic, kovasznay, cavity, dfg-2d1, dfg-2d2, dfg-2d3")
      ->required()
      ->check(CLI::IsMember(benchmark_names()));
  bench->add_option("--level", args->level, "mesh level (default: the benchmark's own)");
  bench->add_option("--out", args->out, "write the fields and forces to this HDF5 run file (+ XDMF)");
  bench->add_flag("--json", args->json, "print one JSON object instead of the table");
  bench->add_option("--linearization", args->linearization, "newton (default) or semi-implicit (unsteady cases)")
      ->check(CLI::IsMember({"newton", "semi-implicit"}));
  bench->add_option("--end-time", args->end_time, "unsteady cases: end time, s");
  bench->add_option("--dt", args->time_step, "unsteady cases: time step, s");
  bench->callback([args] { run(*args); });
}

}  // namespace cosim::fluid::app
