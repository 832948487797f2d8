// XDMF v2 sidecars. Each frame is a Uniform grid inside a Temporal collection; each per-frame array is a plain
// DataItem naming a virtual dataset of the views file, which maps one frame's block of a run-file dataset: the
// sidecar stays small and never duplicates data, and no reader has to evaluate a HyperSlab.
#include "cosim/output/xdmf.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cosim/output/run_file.hpp"

namespace cosim::output {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string join(const std::vector<std::size_t>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += ' ';
    text += std::to_string(values[i]);
  }
  return text;
}

struct Hdf5Array {
  std::string path;                  // HDF5 dataset
  std::vector<std::size_t> dims;     // its stored shape
  bool integer = false;
};

// Builds the document and its views together, so that every DataItem names a view that is written.
class SidecarBuilder {
 public:
  explicit SidecarBuilder(const XdmfDescription& d) : d_(d), views_file_(xdmf_views_path_for(d.h5_file_name).string()) {}

  // A plain DataItem naming the view `name` = the block start/count (stride 1) of `array`, of shape `result`.
  void view(const std::string& name, const Hdf5Array& array, const std::vector<std::size_t>& start,
            const std::vector<std::size_t>& count, const std::vector<std::size_t>& result, const std::string& indent) {
    out_ << indent << "<DataItem Dimensions=\"" << join(result) << "\" NumberType=\"" << (array.integer ? "Int" : "Float")
         << "\" Precision=\"8\" Format=\"HDF\">" << views_file_ << ":" << name << "</DataItem>\n";
    sidecar_.views.push_back({name, array.path, array.dims, start, count, result, array.integer});
  }

  std::size_t rows_of(const std::string& path) const {
    const auto found = d_.stored_rows.find(path);
    if (found == d_.stored_rows.end()) throw OutputError(d_.h5_file_name + ": " + path + ": no stored row count for XDMF");
    return found->second;
  }

  void particle_grid(std::size_t frame);
  void fluid_grid(std::size_t frame);
  XdmfSidecar build();

 private:
  const XdmfDescription& d_;
  std::string views_file_;
  std::ostringstream out_;
  XdmfSidecar sidecar_;
};

void SidecarBuilder::particle_grid(std::size_t frame) {
  const std::size_t n = d_.particle_count;
  const std::size_t m = d_.vertex_count;
  const std::string group = "/particles/" + std::to_string(frame) + "/";
  const std::string in = "          ";
  out_ << "      <Grid Name=\"particles\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << number(d_.frame_times[frame]) << "\"/>\n"
       << "        <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << n << "\">\n"
       << "          <DataItem Dimensions=\"" << d_.topology_length
       << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << d_.h5_file_name
       << ":/particles/xdmf_topology</DataItem>\n"
       << "        </Topology>\n"
       << "        <Geometry GeometryType=\"XY\">\n";
  view(group + "world_vertices", {"/frames/world_vertices", {rows_of("/frames/world_vertices"), m, 2}}, {frame, 0, 0},
       {1, m, 2}, {m, 2}, in);
  out_ << "        </Geometry>\n"
       << "        <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Cell\">\n";
  view(group + "velocity", {"/frames/velocity", {rows_of("/frames/velocity"), n, 2}}, {frame, 0, 0}, {1, n, 2}, {n, 2}, in);
  out_ << "        </Attribute>\n";
  for (const std::string scalar : {"angle", "angular_velocity"}) {
    out_ << "        <Attribute Name=\"" << scalar << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
    view(group + scalar, {"/frames/" + scalar, {rows_of("/frames/" + scalar), n}}, {frame, 0}, {1, n}, {n}, in);
    out_ << "        </Attribute>\n";
  }
  out_ << "      </Grid>\n";
}

void SidecarBuilder::fluid_grid(std::size_t frame) {
  const XdmfDescription::FluidFrameRef& f = d_.fluid_frames[frame];
  const auto kp = static_cast<std::size_t>(f.vertex_count);
  const auto t = static_cast<std::size_t>(f.triangle_count);
  const auto npt = static_cast<std::size_t>(d_.nodes_per_triangle);
  const auto node_offset = static_cast<std::size_t>(f.node_offset);
  const std::string group = "/fluid/" + std::to_string(frame) + "/";
  const std::string in = "          ";
  out_ << "      <Grid Name=\"fluid\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << number(d_.frame_times[frame]) << "\"/>\n"
       << "        <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << t << "\">\n";
  view(group + "triangles", {"/fluid/mesh/triangles", {rows_of("/fluid/mesh/triangles"), npt}, true},
       {static_cast<std::size_t>(f.triangle_offset), 0}, {t, 3}, {t, 3}, in);
  out_ << "        </Topology>\n"
       << "        <Geometry GeometryType=\"XY\">\n";
  view(group + "nodes", {"/fluid/nodes", {rows_of("/fluid/nodes"), 2}}, {node_offset, 0}, {kp, 2}, {kp, 2}, in);
  out_ << "        </Geometry>\n"
       << "        <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
  view(group + "velocity", {"/fluid/velocity", {rows_of("/fluid/velocity"), 2}}, {node_offset, 0}, {kp, 2}, {kp, 2}, in);
  out_ << "        </Attribute>\n"
       << "        <Attribute Name=\"pressure\" AttributeType=\"Scalar\" Center=\"Node\">\n";
  view(group + "pressure", {"/fluid/pressure", {rows_of("/fluid/pressure")}}, {static_cast<std::size_t>(f.pressure_offset)},
       {kp}, {kp}, in);
  out_ << "        </Attribute>\n"
       << "      </Grid>\n";
}

XdmfSidecar SidecarBuilder::build() {
  out_ << "<?xml version=\"1.0\" ?>\n"
       << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
       << "<!-- Written by cosim-granular next to " << d_.h5_file_name << " and " << views_file_
       << "; every array lives in those files (docs/output.md). -->\n"
       << "<Xdmf Version=\"2.0\">\n"
       << "  <Domain>\n";
  const std::size_t frames = d_.frame_times.size();
  if (d_.particle_count > 0 && d_.topology_length > 0) {
    out_ << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t f = 0; f < frames; ++f) particle_grid(f);
    out_ << "    </Grid>\n";
  }
  const std::size_t fluid_frames = std::min(frames, d_.fluid_frames.size());
  if (fluid_frames > 0) {
    out_ << "    <Grid Name=\"fluid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t f = 0; f < fluid_frames; ++f) fluid_grid(f);
    out_ << "    </Grid>\n";
  }
  out_ << "  </Domain>\n"
       << "</Xdmf>\n";
  sidecar_.document = out_.str();
  return std::move(sidecar_);
}

}  // namespace

XdmfSidecar xdmf_sidecar(const XdmfDescription& d) { return SidecarBuilder(d).build(); }

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      const int error = errno;
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw OutputError(path.string() + ": cannot write: " + std::strerror(error) + " (errno " + std::to_string(error) +
                        "); the previous version is kept");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw OutputError(path.string() + ": cannot replace: " + error.message());
  }
}

std::filesystem::path xdmf_path_for(const std::filesystem::path& h5_path) {
  std::filesystem::path xmf = h5_path;
  xmf.replace_extension(".xmf");
  return xmf;
}

std::filesystem::path xdmf_views_path_for(const std::filesystem::path& h5_path) {
  std::filesystem::path views = h5_path;
  views.replace_extension(".xmf.h5");
  return views;
}

void write_xdmf_files(const std::filesystem::path& h5_path, const XdmfDescription& description) {
  const XdmfSidecar sidecar = xdmf_sidecar(description);
  write_xdmf_views(xdmf_views_path_for(h5_path), description.h5_file_name, sidecar.views);
  write_file_atomically(xdmf_path_for(h5_path), sidecar.document);
}

XdmfDescription xdmf_description_of(const std::filesystem::path& h5_path) {
  const RunFileReader reader(h5_path);
  const H5File& file = reader.file();
  XdmfDescription d;
  d.h5_file_name = h5_path.filename().string();
  const std::size_t frames = reader.frame_count();
  d.frame_times = frames > 0 ? file.read_double_rows("/frames/time", 0, frames) : std::vector<double>{};
  d.particle_count = reader.particle_count();
  if (d.particle_count > 0 && file.is_dataset("/particles/xdmf_topology") &&
      file.is_dataset("/frames/world_vertices")) {
    d.vertex_count = file.dataset_shape("/particles/vertices").at(0);
    d.topology_length = file.dataset_shape("/particles/xdmf_topology").at(0);
    for (const char* path : {"/frames/world_vertices", "/frames/velocity", "/frames/angle", "/frames/angular_velocity"}) {
      d.stored_rows[path] = file.dataset_shape(path).at(0);
    }
  }
  if (file.is_dataset("/fluid/frame_mesh") && file.is_dataset("/fluid/mesh/triangles") && frames > 0) {
    const std::vector<std::int64_t> frame_mesh = file.read_int64_rows("/fluid/frame_mesh", 0, frames);
    const std::vector<std::int64_t> node_offsets = file.read_int64_rows("/fluid/nodes_offsets", 0, frames);
    const std::vector<std::int64_t> pressure_offsets = file.read_int64_rows("/fluid/pressure_offsets", 0, frames);
    const std::vector<std::int64_t> triangle_offsets = file.read_int64s("/fluid/mesh/triangles_offsets");
    const std::vector<std::int64_t> vertex_counts = file.read_int64s("/fluid/mesh/vertex_count");
    d.nodes_per_triangle = static_cast<int>(file.dataset_shape("/fluid/mesh/triangles").at(1));
    for (const char* path : {"/fluid/nodes", "/fluid/velocity", "/fluid/pressure", "/fluid/mesh/triangles"}) {
      d.stored_rows[path] = file.dataset_shape(path).at(0);
    }
    for (std::size_t f = 0; f < frames; ++f) {
      const auto version = static_cast<std::size_t>(frame_mesh[f]);
      if (frame_mesh[f] < 0 || version >= vertex_counts.size() || version + 1 >= triangle_offsets.size()) {
        throw OutputError(h5_path.string() + ": /fluid/frame_mesh[" + std::to_string(f) + "] = " +
                          std::to_string(frame_mesh[f]) + " names no stored mesh version");
      }
      d.fluid_frames.push_back({frame_mesh[f], node_offsets[f], pressure_offsets[f], vertex_counts[version],
                                triangle_offsets[version], triangle_offsets[version + 1] - triangle_offsets[version]});
    }
  }
  return d;
}

std::filesystem::path write_xdmf_sidecar(const std::filesystem::path& h5_path) {
  write_xdmf_files(h5_path, xdmf_description_of(h5_path));
  return xdmf_path_for(h5_path);
}

}  // namespace cosim::output
