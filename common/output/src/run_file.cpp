// RunFile: the writer of the run-file contract (docs/output.md) on top of H5File.
//
// Commit protocol (what makes a killed run readable with every finished row): an output step first appends its
// rows to every dataset and flushes, then raises the committed count (/series@rows, /frames@count) and flushes
// again. A reader trusts the count, so rows half-written by a process killed between the two flushes are ignored,
// and a file killed at any other moment holds exactly the rows of the last commit.
#include "cosim/output/run_file.hpp"

#include <Eigen/Geometry>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <deque>

#include "cosim/output/run_paths.hpp"
#include "cosim/output/xdmf.hpp"
#include "cosim/output/provenance.hpp"
#include "cosim/version.hpp"

namespace cosim::output {
namespace {

constexpr std::string_view kSeriesCount = "rows";   // attribute of /series: committed series rows
constexpr std::string_view kFramesCount = "count";  // attribute of /frames: committed frames

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::span<const double> flat(std::span<const Eigen::Vector2d> points) {
  return {points.empty() ? nullptr : points.data()->data(), 2 * points.size()};
}
std::span<const double> one(const double& value) { return {&value, 1}; }
std::span<const std::int64_t> one(const std::int64_t& value) { return {&value, 1}; }

std::string join_path(std::string_view group, std::string_view name) {
  std::string path(group);
  if (path.empty() || path.back() != '/') path += '/';
  path += name;
  return path;
}

}  // namespace

// ---------------------------------------------------------------------------------------------- RaggedDataset
RaggedDataset::RaggedDataset(AppendableDataset values, AppendableDataset offsets)
    : values_(std::move(values)), offsets_(std::move(offsets)) {
  offsets_.append(one(total_rows_));  // offsets start at 0
}

void RaggedDataset::append_frame(std::span<const double> values) {
  if (!values.empty()) values_.append(values);
  total_rows_ += static_cast<std::int64_t>(values.size() / values_.row_size());
  offsets_.append(one(total_rows_));
}
void RaggedDataset::append_frame(std::span<const std::int64_t> values) {
  if (!values.empty()) values_.append(values);
  total_rows_ += static_cast<std::int64_t>(values.size() / values_.row_size());
  offsets_.append(one(total_rows_));
}

// ---------------------------------------------------------------------------------------------- RunFile::State
struct RunFile::State {
  State(H5File created, const RunFileOptions& run_options)
      : file(std::move(created)), options(run_options), file_name(file.path().string()) {}

  H5File file;
  RunFileOptions options;
  std::string file_name;  // for messages

  // /series: the contract columns, then the registered extras (deque: references stay valid).
  std::optional<AppendableDataset> series_time, series_step, series_com, series_kinetic, series_potential;
  std::deque<AppendableDataset> series_extra;
  std::size_t series_rows = 0;

  // /frames (created by write_particles, which fixes N).
  std::optional<ParticleShapes> shapes;
  std::optional<AppendableDataset> frame_time, frame_step, position, angle, velocity, angular_velocity,
      world_vertices;
  std::deque<AppendableDataset> frame_extra;
  std::deque<RaggedDataset> frame_ragged;
  std::size_t frames = 0;

  // /fluid
  struct Fluid {
    std::size_t hole_count = 0;
    std::optional<RaggedDataset> mesh_nodes, mesh_triangles;
    std::optional<AppendableDataset> mesh_vertex_count;
    int nodes_per_triangle = 0;
    struct Version {
      std::int64_t node_count, vertex_count, triangle_offset, triangle_count;
    };
    std::vector<Version> versions;
    AppendableDataset* frame_mesh = nullptr;
    RaggedDataset* nodes = nullptr;
    RaggedDataset* velocity = nullptr;
    RaggedDataset* pressure = nullptr;
    AppendableDataset *force = nullptr, *force_pressure = nullptr, *force_viscous = nullptr, *torque = nullptr;
    AppendableDataset *torque_pressure = nullptr, *torque_viscous = nullptr;
    std::int64_t node_rows = 0, pressure_rows = 0;
  };
  std::optional<Fluid> fluid;

  // The XDMF sidecar.
  XdmfDescription xdmf;
  std::chrono::steady_clock::time_point last_xdmf_write{};
  std::chrono::duration<double> xdmf_wait{0.0};  // from the last rewrite to the next one
  bool closed = false;

  std::string where(std::string_view what) const { return file_name + ": " + std::string(what); }

  AppendableDataset make(std::string_view path, ElementType type, const Shape& row_shape, std::string_view units) {
    AppendableDataset dataset = file.create_appendable(path, type, row_shape, options.append);
    file.set_attribute(path, "units", units);
    return dataset;
  }

  RaggedDataset make_ragged(std::string_view path, ElementType type, const Shape& row_shape,
                            std::string_view units) {
    const std::string offsets_path = std::string(path) + "_offsets";
    RaggedDataset ragged(make(path, type, row_shape, units), make(offsets_path, ElementType::kInt64, {}, "1"));
    file.set_attribute(offsets_path, "description",
                       std::string("frame f owns the rows [offsets[f], offsets[f+1]) of ") + std::string(path));
    return ragged;
  }

  // Two-phase commit (see the top of this file).
  void commit(std::string_view group, std::string_view count_name, std::size_t count) {
    file.flush();
    file.set_attribute(group, count_name, static_cast<std::int64_t>(count));
    file.flush();
  }

  void write_xdmf() {
    xdmf.frame_times.resize(frames);
    for (const char* path : {"/frames/world_vertices", "/frames/velocity", "/frames/angle", "/frames/angular_velocity"}) {
      xdmf.stored_rows[path] = frames;
    }
    if (fluid) {
      xdmf.stored_rows["/fluid/nodes"] = xdmf.stored_rows["/fluid/velocity"] = static_cast<std::size_t>(fluid->node_rows);
      xdmf.stored_rows["/fluid/pressure"] = static_cast<std::size_t>(fluid->pressure_rows);
      xdmf.stored_rows["/fluid/mesh/triangles"] = fluid->mesh_triangles ? fluid->mesh_triangles->values().rows() : 0;
    }
    const auto start = std::chrono::steady_clock::now();
    write_xdmf_files(file.path(), xdmf);
    last_xdmf_write = std::chrono::steady_clock::now();
    // The sidecar grows with the frames: keep its rewrites under ~5 % of the run's wall time.
    xdmf_wait = std::max<std::chrono::duration<double>>(options.xdmf_rewrite_interval, 20 * (last_xdmf_write - start));
  }
};

// ---------------------------------------------------------------------------------------------- RunFile
RunFile::RunFile(std::unique_ptr<State> state) : state_(std::move(state)) {}
RunFile::RunFile(RunFile&&) noexcept = default;
RunFile& RunFile::operator=(RunFile&&) noexcept = default;

RunFile::~RunFile() {
  if (!state_) return;
  try {
    close();
  } catch (const std::exception& error) {
    spdlog::error("{}", error.what());
  }
}

RunFile RunFile::create(const std::filesystem::path& path, std::string_view program, std::string_view scenario_yaml,
                        const RunFileOptions& options) {
  // The file and its sidecar are distinct, and neither replaces what it must not (the drivers check every file
  // of the run the same way, with its inputs and checkpoint).
  check_run_paths({.output = {"", path}, .sidecar = options.xdmf, .checkpoint = {}, .inputs = {}}, options.overwrite);
  auto state = std::make_unique<State>(H5File::create(path, options.overwrite), options);
  H5File& file = state->file;
  file.set_attribute("/", "program", program);
  file.set_attribute("/", "version", kVersion);
  file.set_attribute("/", "git_revision", kGitRevision);
  file.set_attribute("/", "created", utc_now_iso8601());
  const Provenance provenance = current_provenance();
  file.create_group("/provenance");
  file.set_attribute("/provenance", "command_line", provenance.command_line);
  file.set_attribute("/provenance", "host", provenance.host);
  file.set_attribute("/provenance", "working_directory", provenance.working_directory);
  file.set_attribute("/provenance", "compiler", provenance.compiler);
  for (const auto& [library, version] : provenance.libraries) file.set_attribute("/provenance", library, version);
  file.write_string_dataset("/scenario", scenario_yaml);
  file.set_attribute("/scenario", "description", "the resolved scenario (after --set overrides), YAML");

  file.create_group("/series");
  state->series_time = state->make("/series/time", ElementType::kFloat64, {}, "s");
  state->series_step = state->make("/series/step", ElementType::kInt64, {}, "1");
  state->series_com = state->make("/series/com", ElementType::kFloat64, {2}, "m");
  state->series_kinetic = state->make("/series/kinetic_energy", ElementType::kFloat64, {}, "J/m");
  state->series_potential = state->make("/series/potential_energy", ElementType::kFloat64, {}, "J/m");
  file.set_attribute("/series", kSeriesCount, std::int64_t{0});

  file.create_group("/frames");
  state->frame_time = state->make("/frames/time", ElementType::kFloat64, {}, "s");
  state->frame_step = state->make("/frames/step", ElementType::kInt64, {}, "1");
  file.set_attribute("/frames", kFramesCount, std::int64_t{0});
  file.create_group("/particles");

  state->xdmf.h5_file_name = path.filename().string();
  file.flush();
  return RunFile(std::move(state));
}

const std::filesystem::path& RunFile::path() const { return state_->file.path(); }
std::filesystem::path RunFile::xdmf_path() const { return xdmf_path_for(state_->file.path()); }
std::size_t RunFile::series_rows() const { return state_->series_rows; }
std::size_t RunFile::frame_count() const { return state_->frames; }
H5File& RunFile::hdf5() { return state_->file; }

void RunFile::write_particles(const ParticleShapes& shapes) {
  State& s = *state_;
  if (s.shapes) throw OutputError(s.where("/particles written twice"));
  if (s.frames > 0) throw OutputError(s.where("/particles must be written before the first frame"));
  const std::size_t n = shapes.mass.size();
  const auto bad = [&](const std::string& what) { return OutputError(s.where("/particles: " + what)); };
  if (shapes.offsets.size() != n + 1 || shapes.inertia.size() != n) {
    throw bad("offsets must have N + 1 entries and inertia N (N = " + std::to_string(n) + " masses)");
  }
  if (shapes.offsets.front() != 0 ||
      shapes.offsets.back() != static_cast<std::int64_t>(shapes.vertices.size())) {
    throw bad("offsets must run from 0 to the number of vertices");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (shapes.offsets[i + 1] - shapes.offsets[i] < 3) {
      throw bad("particle " + std::to_string(i) + " has fewer than 3 vertices");
    }
  }
  H5File& file = s.file;
  const std::size_t m = shapes.vertices.size();
  file.write_dataset("/particles/vertices", flat(shapes.vertices), {m, 2});
  file.set_attribute("/particles/vertices", "units", "m");
  file.set_attribute("/particles/vertices", "frame", "body frame, about the centroid; CCW per particle");
  file.write_dataset("/particles/offsets", std::span<const std::int64_t>(shapes.offsets), {n + 1});
  file.set_attribute("/particles/offsets", "units", "1");
  file.write_dataset("/particles/mass", std::span<const double>(shapes.mass), {n});
  file.set_attribute("/particles/mass", "units", "kg/m");
  file.write_dataset("/particles/inertia", std::span<const double>(shapes.inertia), {n});
  file.set_attribute("/particles/inertia", "units", "kg m^2/m");

  if (n > 0) {
    s.position = s.make("/frames/position", ElementType::kFloat64, {n, 2}, "m");
    s.angle = s.make("/frames/angle", ElementType::kFloat64, {n}, "rad");
    s.velocity = s.make("/frames/velocity", ElementType::kFloat64, {n, 2}, "m/s");
    s.angular_velocity = s.make("/frames/angular_velocity", ElementType::kFloat64, {n}, "rad/s");
    if (s.options.xdmf) {
      s.world_vertices = s.make("/frames/world_vertices", ElementType::kFloat64, {m, 2}, "m");
      // XDMF Mixed topology: per polygon the type 3 (Polygon), its vertex count, then its vertex indices.
      std::vector<std::int64_t> topology;
      topology.reserve(2 * n + m);
      for (std::size_t i = 0; i < n; ++i) {
        topology.push_back(3);
        topology.push_back(shapes.offsets[i + 1] - shapes.offsets[i]);
        for (std::int64_t v = shapes.offsets[i]; v < shapes.offsets[i + 1]; ++v) topology.push_back(v);
      }
      file.write_dataset("/particles/xdmf_topology", std::span<const std::int64_t>(topology), {topology.size()});
      file.set_attribute("/particles/xdmf_topology", "units", "1");
      s.xdmf.topology_length = topology.size();
    }
  }
  s.xdmf.particle_count = n;
  s.xdmf.vertex_count = m;
  s.shapes = shapes;
  file.flush();
}

void RunFile::set_attribute(std::string_view group, std::string_view name, double value, std::string_view units) {
  state_->file.create_group(group);
  state_->file.set_attribute(group, name, value);
  if (!units.empty()) state_->file.set_attribute(group, std::string(name) + "_units", units);
}
void RunFile::set_attribute(std::string_view group, std::string_view name, std::int64_t value) {
  state_->file.create_group(group);
  state_->file.set_attribute(group, name, value);
}
void RunFile::set_attribute(std::string_view group, std::string_view name, std::string_view value) {
  state_->file.create_group(group);
  state_->file.set_attribute(group, name, value);
}

AppendableDataset& RunFile::add_series_column(std::string_view name, ElementType type, const Shape& row_shape,
                                              std::string_view units) {
  State& s = *state_;
  if (s.series_rows > 0) throw OutputError(s.where("series column " + std::string(name) + " added after row 0"));
  return s.series_extra.emplace_back(s.make(join_path("/series", name), type, row_shape, units));
}

AppendableDataset& RunFile::add_frame_dataset(std::string_view path, ElementType type, const Shape& row_shape,
                                              std::string_view units) {
  State& s = *state_;
  if (s.frames > 0) throw OutputError(s.where("frame dataset " + std::string(path) + " added after frame 0"));
  return s.frame_extra.emplace_back(s.make(path, type, row_shape, units));
}

RaggedDataset& RunFile::add_ragged_frame_dataset(std::string_view path, ElementType type, const Shape& row_shape,
                                                 std::string_view units) {
  State& s = *state_;
  if (s.frames > 0) throw OutputError(s.where("frame dataset " + std::string(path) + " added after frame 0"));
  return s.frame_ragged.emplace_back(s.make_ragged(path, type, row_shape, units));
}

void RunFile::append_series(const SeriesSample& sample) {
  State& s = *state_;
  for (const AppendableDataset& column : s.series_extra) {
    if (column.rows() != s.series_rows + 1) {
      throw OutputError(s.where(column.path() + ": has " + std::to_string(column.rows()) + " rows at series row " +
                                std::to_string(s.series_rows) + " (append exactly one row before append_series)"));
    }
  }
  s.series_time->append(one(sample.time));
  s.series_step->append(one(sample.step));
  s.series_com->append(std::span<const double>(sample.com.data(), 2));
  s.series_kinetic->append(one(sample.kinetic_energy));
  s.series_potential->append(one(sample.potential_energy));
  ++s.series_rows;
  s.commit("/series", kSeriesCount, s.series_rows);
}

void RunFile::append_frame(const ParticleFrame& frame) {
  State& s = *state_;
  if (!s.shapes) write_particles({{}, {0}, {}, {}});  // a run without particles (e.g. a fluid benchmark)
  const std::size_t n = s.shapes->mass.size();
  if (frame.position.size() != n || frame.angle.size() != n || frame.velocity.size() != n ||
      frame.angular_velocity.size() != n) {
    throw OutputError(s.where("frame " + std::to_string(s.frames) + ": position, angle, velocity and " +
                              "angular_velocity must each have one entry per particle (N = " + std::to_string(n) +
                              ")"));
  }
  for (const AppendableDataset& dataset : s.frame_extra) {
    if (dataset.rows() != s.frames + 1) {
      throw OutputError(s.where(dataset.path() + ": has " + std::to_string(dataset.rows()) + " rows at frame " +
                                std::to_string(s.frames) + " (append exactly one row before append_frame)"));
    }
  }
  for (const RaggedDataset& dataset : s.frame_ragged) {
    if (dataset.frames() != s.frames + 1) {
      throw OutputError(s.where(dataset.values().path() + ": has " + std::to_string(dataset.frames()) +
                                " frames at frame " + std::to_string(s.frames) +
                                " (append exactly one frame before append_frame)"));
    }
  }
  s.frame_time->append(one(frame.time));
  s.frame_step->append(one(frame.step));
  if (n > 0) {
    s.position->append(flat(frame.position));
    s.angle->append(frame.angle);
    s.velocity->append(flat(frame.velocity));
    s.angular_velocity->append(frame.angular_velocity);
    if (s.world_vertices) s.world_vertices->append(flat(world_vertices(*s.shapes, frame.position, frame.angle)));
  }
  ++s.frames;
  s.xdmf.frame_times.push_back(frame.time);
  s.commit("/frames", kFramesCount, s.frames);
  if (s.options.xdmf &&
      (s.frames == 1 || std::chrono::steady_clock::now() - s.last_xdmf_write >= s.xdmf_wait)) {
    s.write_xdmf();
  }
}

// ---------------------------------------------------------------------------------------------- fluid
void RunFile::enable_fluid(std::size_t hole_count) {
  State& s = *state_;
  if (s.fluid) throw OutputError(s.where("enable_fluid called twice"));
  if (s.frames > 0) throw OutputError(s.where("enable_fluid must come before the first frame"));
  State::Fluid fluid;
  fluid.hole_count = hole_count;
  s.file.create_group("/fluid/mesh");
  fluid.frame_mesh = &s.frame_extra.emplace_back(s.make("/fluid/frame_mesh", ElementType::kInt64, {}, "1"));
  fluid.nodes = &s.frame_ragged.emplace_back(s.make_ragged("/fluid/nodes", ElementType::kFloat64, {2}, "m"));
  fluid.velocity = &s.frame_ragged.emplace_back(s.make_ragged("/fluid/velocity", ElementType::kFloat64, {2}, "m/s"));
  fluid.pressure = &s.frame_ragged.emplace_back(s.make_ragged("/fluid/pressure", ElementType::kFloat64, {}, "Pa"));
  if (hole_count > 0) {
    const std::size_t h = hole_count;
    fluid.force = &s.frame_extra.emplace_back(s.make("/fluid/force", ElementType::kFloat64, {h, 2}, "N/m"));
    fluid.force_pressure =
        &s.frame_extra.emplace_back(s.make("/fluid/force_pressure", ElementType::kFloat64, {h, 2}, "N/m"));
    fluid.force_viscous =
        &s.frame_extra.emplace_back(s.make("/fluid/force_viscous", ElementType::kFloat64, {h, 2}, "N/m"));
    fluid.torque = &s.frame_extra.emplace_back(s.make("/fluid/torque", ElementType::kFloat64, {h}, "N m/m"));
    fluid.torque_pressure =
        &s.frame_extra.emplace_back(s.make("/fluid/torque_pressure", ElementType::kFloat64, {h}, "N m/m"));
    fluid.torque_viscous =
        &s.frame_extra.emplace_back(s.make("/fluid/torque_viscous", ElementType::kFloat64, {h}, "N m/m"));
  }
  s.fluid = std::move(fluid);
}

std::int64_t RunFile::write_fluid_mesh(const FluidMesh& mesh) {
  State& s = *state_;
  if (!s.fluid) throw OutputError(s.where("write_fluid_mesh before enable_fluid"));
  State::Fluid& fluid = *s.fluid;
  const auto bad = [&](const std::string& what) { return OutputError(s.where("/fluid/mesh: " + what)); };
  if (mesh.nodes_per_triangle != 3 && mesh.nodes_per_triangle != 6) throw bad("nodes_per_triangle must be 3 or 6");
  if (fluid.nodes_per_triangle != 0 && fluid.nodes_per_triangle != mesh.nodes_per_triangle) {
    throw bad("nodes_per_triangle changed between mesh versions");
  }
  const auto npt = static_cast<std::size_t>(mesh.nodes_per_triangle);
  const auto node_count = static_cast<std::int64_t>(mesh.nodes.size());
  if (mesh.triangles.empty() || mesh.triangles.size() % npt != 0) {
    throw bad("triangles must hold a non-zero multiple of " + std::to_string(npt) + " indices");
  }
  if (mesh.vertex_count <= 0 || mesh.vertex_count > node_count) throw bad("vertex_count must be in [1, K]");
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const std::int64_t index = mesh.triangles[i];
    const bool corner = i % npt < 3;
    if (index < 0 || index >= (corner ? mesh.vertex_count : node_count)) {
      throw bad("triangle " + std::to_string(i / npt) + " node " + std::to_string(i % npt) + " = " +
                std::to_string(index) + " is out of range" + (corner ? " (corners must be vertices)" : ""));
    }
  }
  if (fluid.nodes_per_triangle == 0) {
    fluid.nodes_per_triangle = mesh.nodes_per_triangle;
    fluid.mesh_nodes = s.make_ragged("/fluid/mesh/nodes", ElementType::kFloat64, {2}, "m");
    fluid.mesh_triangles = s.make_ragged("/fluid/mesh/triangles", ElementType::kInt64, {npt}, "1");
    fluid.mesh_vertex_count = s.make("/fluid/mesh/vertex_count", ElementType::kInt64, {}, "1");
    s.file.set_attribute("/fluid/mesh", "nodes_per_triangle", static_cast<std::int64_t>(npt));
    s.file.set_attribute("/fluid/mesh/triangles", "node_order",
                         npt == 6 ? "VTK Triangle_6: corners CCW, then midpoints of edges (0,1), (1,2), (2,0)"
                                  : "corners CCW");
    s.xdmf.nodes_per_triangle = mesh.nodes_per_triangle;
  }
  const std::int64_t triangle_offset = fluid.mesh_triangles->values().rows();
  fluid.mesh_nodes->append_frame(flat(mesh.nodes));
  fluid.mesh_triangles->append_frame(mesh.triangles);
  fluid.mesh_vertex_count->append(one(mesh.vertex_count));
  fluid.versions.push_back({node_count, mesh.vertex_count, triangle_offset,
                            static_cast<std::int64_t>(mesh.triangles.size() / npt)});
  s.file.flush();  // a mesh is metadata of the frames after it; no count to commit
  return static_cast<std::int64_t>(fluid.versions.size()) - 1;
}

void RunFile::append_fluid_frame(const FluidFrame& frame) {
  State& s = *state_;
  if (!s.fluid) throw OutputError(s.where("append_fluid_frame before enable_fluid"));
  State::Fluid& fluid = *s.fluid;
  const auto bad = [&](const std::string& what) {
    return OutputError(s.where("fluid frame " + std::to_string(s.frames) + ": " + what));
  };
  if (frame.mesh_version < 0 || frame.mesh_version >= static_cast<std::int64_t>(fluid.versions.size())) {
    throw bad("mesh_version " + std::to_string(frame.mesh_version) + " was not written");
  }
  const State::Fluid::Version& version = fluid.versions[static_cast<std::size_t>(frame.mesh_version)];
  if (static_cast<std::int64_t>(frame.nodes.size()) != version.node_count ||
      static_cast<std::int64_t>(frame.velocity.size()) != version.node_count) {
    throw bad("nodes and velocity need " + std::to_string(version.node_count) + " entries (K of the mesh)");
  }
  if (static_cast<std::int64_t>(frame.pressure.size()) != version.vertex_count) {
    throw bad("pressure needs " + std::to_string(version.vertex_count) + " entries (K_p of the mesh)");
  }
  const std::size_t h = fluid.hole_count;
  if (frame.force.size() != h || frame.force_pressure.size() != h || frame.force_viscous.size() != h ||
      frame.torque.size() != h || frame.torque_pressure.size() != h || frame.torque_viscous.size() != h) {
    throw bad("force, force_pressure, force_viscous, torque, torque_pressure and torque_viscous need one entry per "
              "hole (" + std::to_string(h) + ")");
  }
  if (fluid.frame_mesh->rows() != s.frames) throw bad("appended twice before append_frame");
  s.xdmf.fluid_frames.push_back({frame.mesh_version, fluid.node_rows, fluid.pressure_rows, version.vertex_count,
                                 version.triangle_offset, version.triangle_count});
  fluid.frame_mesh->append(one(frame.mesh_version));
  fluid.nodes->append_frame(flat(frame.nodes));
  fluid.velocity->append_frame(flat(frame.velocity));
  fluid.pressure->append_frame(frame.pressure);
  fluid.node_rows += version.node_count;
  fluid.pressure_rows += version.vertex_count;
  if (h > 0) {
    fluid.force->append(flat(frame.force));
    fluid.force_pressure->append(flat(frame.force_pressure));
    fluid.force_viscous->append(flat(frame.force_viscous));
    fluid.torque->append(frame.torque);
    fluid.torque_pressure->append(frame.torque_pressure);
    fluid.torque_viscous->append(frame.torque_viscous);
  }
}

void RunFile::close() {
  if (!state_ || state_->closed) return;
  State& s = *state_;
  s.closed = true;
  // After a failed write the disk keeps the file as it was then (every step committed before it) and nothing more is
  // written: no flush, no sidecar (the last one written stays; write_xdmf_sidecar regenerates it from the file).
  if (!s.file.write_failed()) {
    if (!s.shapes) write_particles({{}, {0}, {}, {}});  // the contract holds for a run that wrote no particles
    s.file.flush();  // before the datasets close: their chunks are written here, where a failure is handled
    if (s.options.xdmf) {
      s.xdmf.fluid_frames.resize(std::min(s.xdmf.fluid_frames.size(), s.frames));
      s.write_xdmf();
    }
  }
  // Datasets first, so that the file really closes here.
  s.series_time.reset(), s.series_step.reset(), s.series_com.reset(), s.series_kinetic.reset();
  s.series_potential.reset(), s.series_extra.clear();
  s.frame_time.reset(), s.frame_step.reset(), s.position.reset(), s.angle.reset(), s.velocity.reset();
  s.angular_velocity.reset(), s.world_vertices.reset(), s.frame_extra.clear(), s.frame_ragged.clear();
  s.fluid.reset();
  s.file.close();
}

// ---------------------------------------------------------------------------------------------- pure helpers
std::vector<Eigen::Vector2d> world_vertices(const ParticleShapes& shapes, std::span<const Eigen::Vector2d> position,
                                            std::span<const double> angle) {
  std::vector<Eigen::Vector2d> world(shapes.vertices.size());
  for (std::size_t i = 0; i + 1 < shapes.offsets.size(); ++i) {
    const Eigen::Rotation2Dd rotation(angle[i]);  // CCW body→world
    for (auto v = static_cast<std::size_t>(shapes.offsets[i]); v < static_cast<std::size_t>(shapes.offsets[i + 1]);
         ++v) {
      world[v] = position[i] + rotation * shapes.vertices[v];
    }
  }
  return world;
}

}  // namespace cosim::output
