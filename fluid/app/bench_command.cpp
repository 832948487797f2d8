#include "bench_command.hpp"
#include "bench_verdict.hpp"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cosim/fluid/benchmarks.hpp"
#include "cosim/output/progress.hpp"
#include "cosim/output/run_file.hpp"

namespace cosim::fluid::app {

namespace {

struct BenchArguments {
  std::string name;
  int level = -1;
  std::string out;
  bool force = false;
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
  const std::vector<Verdict> checked = verdicts(r);
  if (checked.empty()) return;
  std::printf("\n");
  int passed = 0;
  for (const Verdict& v : checked) {
    std::printf("  %s\n", verdict_line(v).c_str());
    passed += v.pass() ? 1 : 0;
  }
  std::printf("  %s: %d of %zu inside the 1996 bands\n", passed == static_cast<int>(checked.size()) ? "PASS" : "FAIL",
              passed, checked.size());
}

nlohmann::json to_json(const BenchmarkResult& r) {
  nlohmann::json quantities = nlohmann::json::object();
  for (const BenchmarkQuantity& q : r.quantities) {
    quantities[q.name] = {{"value", q.value}, {"reference", q.reference}, {"rel_error", q.relative_error()}};
  }
  for (const Verdict& v : verdicts(r)) {
    quantities[v.quantity]["band"] = {v.band.lower, v.band.upper};
    quantities[v.quantity]["pass"] = v.pass();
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

output::RunFileOptions file_options(bool force) {
  output::RunFileOptions options;
  options.overwrite = force ? output::OverwritePolicy::kOverwrite : output::OverwritePolicy::kRefuse;
  return options;
}

/// Writes the fields and per-hole forces of each observed frame to an HDF5 run file (docs/output.md "/fluid").
class BenchRunWriter {
 public:
  BenchRunWriter(const std::string& path, const std::string& bench, bool force)
      : run_(output::RunFile::create(path, "fluid", "# fluid bench " + bench + "\n", file_options(force))) {}

  void write(const NavierStokesSolver& solver, const std::vector<int>& hole_markers) {
    const TaylorHoodSpace& space = solver.space();
    if (mesh_version_ < 0) {
      run_.enable_fluid(hole_markers.size());
      std::vector<std::int64_t> triangles;
      for (int t = 0; t < space.triangle_count(); ++t) {
        for (int node : space.element_nodes(t)) triangles.push_back(node);
      }
      mesh_version_ = run_.write_fluid_mesh({space.p2_nodes(), triangles, 6, space.vertex_count()});
    }
    const FlowState state = solver.state();
    std::vector<Eigen::Vector2d> force, force_pressure, force_viscous;
    std::vector<double> torque, torque_pressure, torque_viscous;
    for (int marker : hole_markers) {
      const SurfaceForces f = solver.surface_forces(marker, hole_centroid(space, marker));
      force.push_back(f.applied_force());
      force_pressure.push_back(f.pressure);
      force_viscous.push_back(f.viscous);
      torque.push_back(f.applied_torque());
      torque_pressure.push_back(f.torque_pressure);
      torque_viscous.push_back(f.torque_viscous);
    }
    run_.append_fluid_frame({mesh_version_, space.p2_nodes(), state.velocity, state.pressure, force, force_pressure,
                             force_viscous, torque, torque_pressure, torque_viscous});
    run_.append_frame({solver.time(), frame_++, {}, {}, {}, {}});
  }

  void close() { run_.close(); }

 private:
  /// Centroid of the region enclosed by a hole's boundary edges (the polygon formula; the edges run clockwise
  /// around a hole, which flips the sign of both the area and the first moments alike).
  static Eigen::Vector2d hole_centroid(const TaylorHoodSpace& space, int marker) {
    double area = 0;
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    for (const P2BoundaryEdge& e : space.boundary_edges()) {
      if (e.marker != marker) continue;
      const Eigen::Vector2d a = space.p2_nodes()[static_cast<std::size_t>(e.nodes[0])];
      const Eigen::Vector2d b = space.p2_nodes()[static_cast<std::size_t>(e.nodes[1])];
      const double cross = a.x() * b.y() - a.y() * b.x();
      area += 0.5 * cross;
      moment += cross * (a + b) / 6.0;
    }
    return area != 0 ? Eigen::Vector2d(moment / area) : Eigen::Vector2d::Zero();
  }

  output::RunFile run_;
  std::int64_t mesh_version_ = -1;
  std::int64_t frame_ = 0;
};

void run(const BenchArguments& args) {
  BenchmarkOptions options;
  options.level = args.level;
  options.linearization = args.linearization == "semi-implicit" ? Linearization::SemiImplicit : Linearization::Newton;
  options.end_time = args.end_time;
  options.time_step = args.time_step;
  std::unique_ptr<BenchRunWriter> writer;
  if (!args.out.empty()) {
    writer = std::make_unique<BenchRunWriter>(args.out, args.name, args.force);
    options.observer = [&writer](const NavierStokesSolver& solver, const std::vector<int>& holes) {
      writer->write(solver, holes);
    };
  }
  // Unsteady cases take minutes to an hour: a progress line on stderr (stdout stays the table or the JSON). One
  // step costs at least a factorization or a solve, so the clock is read after every step.
  std::unique_ptr<output::ProgressReporter> progress;
  std::int64_t steps = 0;
  double reached = 0;
  output::ProgressOptions every_step;
  every_step.check_every = 1;
  options.progress = [&](double time, double end_time) {
    if (!progress) progress = std::make_unique<output::ProgressReporter>(end_time, every_step);
    progress->update(time, ++steps);
    reached = time;
  };
  BenchmarkResult result;
  try {
    result = run_benchmark(args.name, options);
    if (progress) progress->finish(reached, steps);
  } catch (const FlowBlowUp&) {
    if (writer) writer->close();  // the frames observed before the blow-up stay readable
    throw;                        // main: "fluid: error: <bench>: step N: ... flow blow-up at t = ...", exit 1
  }
  if (writer) writer->close();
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
  bench->add_flag("--force", args->force, "replace an existing --out file");
  bench->add_flag("--json", args->json, "print one JSON object instead of the table");
  bench->add_option("--linearization", args->linearization, "newton (default) or semi-implicit (unsteady cases)")
      ->check(CLI::IsMember({"newton", "semi-implicit"}));
  bench->add_option("--end-time", args->end_time, "unsteady cases: end time, s");
  bench->add_option("--dt", args->time_step, "unsteady cases: time step, s");
  bench->callback([args] { run(*args); });
}

}  // namespace cosim::fluid::app
