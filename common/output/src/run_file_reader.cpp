// RunFileReader: read access to the run-file contract for tools and tests. Row counts are the writer's committed
// counts (/series@rows, /frames@count), so a file left by a killed run reads as the run up to its last commit.
#include <algorithm>
#include <limits>

#include "cosim/output/run_file.hpp"

namespace cosim::output {
namespace {

std::vector<Eigen::Vector2d> to_points(const std::vector<double>& flat) {
  std::vector<Eigen::Vector2d> points(flat.size() / 2);
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {flat[2 * i], flat[2 * i + 1]};
  return points;
}

// The committed count of a group's rows: its count attribute, never more than the rows every listed dataset has
// (files written by other tools have no count attribute: then the smallest first dimension).
std::size_t committed_rows(const H5File& file, std::string_view group, std::string_view count_name,
                           const std::vector<std::string>& datasets) {
  std::size_t rows = std::numeric_limits<std::size_t>::max();
  for (const std::string& path : datasets) {
    if (!file.is_dataset(path)) continue;
    const Shape shape = file.dataset_shape(path);
    rows = std::min(rows, shape.empty() ? std::size_t{1} : shape[0]);
  }
  if (file.has_attribute(group, count_name)) {
    const std::int64_t count = file.int64_attribute(group, count_name);
    if (count < 0) throw OutputError(file.path().string() + ": " + std::string(group) + "@count is negative");
    rows = std::min(rows, static_cast<std::size_t>(count));
  }
  return rows == std::numeric_limits<std::size_t>::max() ? 0 : rows;
}

}  // namespace

RunFileReader::RunFileReader(const std::filesystem::path& path) : file_(H5File::open_read(path)) {
  const auto require = [&](const std::string& dataset) {
    if (!file_.is_dataset(dataset)) throw OutputError(path.string() + ": missing dataset " + dataset);
  };
  for (const char* name : {"program", "version", "git_revision", "created"}) {
    if (!file_.has_attribute("/", name)) {
      throw OutputError(path.string() + ": missing root attribute " + std::string(name) + " (not a cosim run file)");
    }
  }
  for (const char* dataset : {"/scenario", "/series/time", "/series/com", "/series/kinetic_energy",
                              "/series/potential_energy", "/frames/time", "/particles/offsets"}) {
    require(dataset);
  }
  std::vector<std::string> frame_datasets{"/frames/time"};
  if (particle_count() > 0) {
    for (const char* dataset : {"/frames/position", "/frames/angle", "/frames/velocity", "/frames/angular_velocity",
                                "/particles/vertices", "/particles/mass", "/particles/inertia"}) {
      require(dataset);
    }
    frame_datasets.insert(frame_datasets.end(),
                          {"/frames/position", "/frames/angle", "/frames/velocity", "/frames/angular_velocity"});
  }
  series_rows_ = committed_rows(file_, "/series", "rows",
                                {"/series/time", "/series/com", "/series/kinetic_energy", "/series/potential_energy"});
  frame_count_ = committed_rows(file_, "/frames", "count", frame_datasets);
}

std::string RunFileReader::program() const { return file_.string_attribute("/", "program"); }
std::string RunFileReader::version() const { return file_.string_attribute("/", "version"); }
std::string RunFileReader::git_revision() const { return file_.string_attribute("/", "git_revision"); }
std::string RunFileReader::created() const { return file_.string_attribute("/", "created"); }
std::string RunFileReader::scenario_yaml() const { return file_.read_string_dataset("/scenario"); }

std::size_t RunFileReader::particle_count() const {
  const Shape shape = file_.dataset_shape("/particles/offsets");
  return shape.empty() || shape[0] == 0 ? 0 : shape[0] - 1;
}
std::size_t RunFileReader::series_rows() const { return series_rows_; }
std::size_t RunFileReader::frame_count() const { return frame_count_; }

std::vector<double> RunFileReader::series(std::string_view name) const {
  return file_.read_double_rows("/series/" + std::string(name), 0, series_rows_);
}
std::vector<std::int64_t> RunFileReader::series_int64(std::string_view name) const {
  return file_.read_int64_rows("/series/" + std::string(name), 0, series_rows_);
}
std::vector<Eigen::Vector2d> RunFileReader::series_com() const { return to_points(series("com")); }

ParticleFrameData RunFileReader::frame(std::size_t index) const {
  if (index >= frame_count_) {
    throw OutputError(file_.path().string() + ": frame " + std::to_string(index) + " does not exist (" +
                      std::to_string(frame_count_) + " frames)");
  }
  ParticleFrameData frame;
  frame.time = file_.read_double_rows("/frames/time", index, 1).at(0);
  if (file_.is_dataset("/frames/step")) frame.step = file_.read_int64_rows("/frames/step", index, 1).at(0);
  if (particle_count() > 0) {
    frame.position = to_points(file_.read_double_rows("/frames/position", index, 1));
    frame.angle = file_.read_double_rows("/frames/angle", index, 1);
    frame.velocity = to_points(file_.read_double_rows("/frames/velocity", index, 1));
    frame.angular_velocity = file_.read_double_rows("/frames/angular_velocity", index, 1);
  }
  return frame;
}

std::vector<double> RunFileReader::frame_row(std::string_view path, std::size_t index) const {
  if (index >= frame_count_) {
    throw OutputError(file_.path().string() + ": " + std::string(path) + ": frame " + std::to_string(index) +
                      " does not exist (" + std::to_string(frame_count_) + " frames)");
  }
  return file_.read_double_rows(path, index, 1);
}

std::vector<double> RunFileReader::ragged_frame(std::string_view path, std::size_t index) const {
  if (index >= frame_count_) {
    throw OutputError(file_.path().string() + ": " + std::string(path) + ": frame " + std::to_string(index) +
                      " does not exist (" + std::to_string(frame_count_) + " frames)");
  }
  const std::vector<std::int64_t> bounds = file_.read_int64_rows(std::string(path) + "_offsets", index, 2);
  if (bounds[1] < bounds[0]) throw OutputError(file_.path().string() + ": " + std::string(path) + "_offsets decrease");
  const std::size_t rows = static_cast<std::size_t>(bounds[1] - bounds[0]);
  if (rows == 0) return {};
  return file_.read_double_rows(path, static_cast<std::size_t>(bounds[0]), rows);
}

ParticleShapes RunFileReader::particles() const {
  ParticleShapes shapes;
  shapes.offsets = file_.read_int64s("/particles/offsets");
  if (particle_count() == 0) return shapes;
  shapes.vertices = to_points(file_.read_doubles("/particles/vertices"));
  shapes.mass = file_.read_doubles("/particles/mass");
  shapes.inertia = file_.read_doubles("/particles/inertia");
  // A file from elsewhere (particles.from) is checked before anyone indexes with it.
  const std::size_t n = shapes.offsets.size() - 1;
  const auto bad = [&](const std::string& what) { return OutputError(file_.path().string() + ": /particles/" + what); };
  if (file_.dataset_shape("/particles/vertices") != Shape{shapes.vertices.size(), 2}) {
    throw bad("vertices must have shape M×2");
  }
  if (shapes.mass.size() != n || shapes.inertia.size() != n) throw bad("mass and inertia need N = offsets - 1 entries");
  if (shapes.offsets.front() != 0 || shapes.offsets.back() != static_cast<std::int64_t>(shapes.vertices.size())) {
    throw bad("offsets must run from 0 to the number of vertices (" + std::to_string(shapes.vertices.size()) + ")");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (shapes.offsets[i + 1] - shapes.offsets[i] < 3) {
      throw bad("offsets: particle " + std::to_string(i) + " has fewer than 3 vertices");
    }
  }
  return shapes;
}

}  // namespace cosim::output
