#pragma once
// XDMF (v2) sidecars: <run>.xmf next to <run>.h5 so that ParaView (its legacy "Xdmf Reader" and the Xdmf3 readers)
// opens the particles as polygons and the fluid mesh with its velocity and pressure, one grid per frame in a
// Temporal collection. The sidecar holds no data of its own. Every per-frame array is a plain DataItem naming one
// whole dataset of the views file <run>.xmf.h5, and each of those is an HDF5 virtual dataset (VDS) mapping one frame's
// block of a run-file dataset: ParaView's readers fail on HyperSlab DataItems (docs/output.md, "ParaView").
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace cosim::output {

// What the sidecar describes: the shapes of the datasets in the run file, nothing else.
struct XdmfDescription {
  std::string h5_file_name;            // as referenced from the .xmf (the file name alone: they sit side by side)
  std::vector<double> frame_times;     // s, one per committed frame
  std::size_t particle_count = 0;      // N
  std::size_t vertex_count = 0;        // M, rows of /particles/vertices and of each /frames/world_vertices frame
  std::size_t topology_length = 0;     // length of /particles/xdmf_topology (Mixed topology: 3, n, i0..in-1 per polygon)
  // First dimension of each referenced dataset as stored, by HDF5 path. After a run killed inside a flush these
  // may differ from each other and exceed the committed counts (the sidecar must declare what is stored).
  std::map<std::string, std::size_t> stored_rows;
  // Fluid (present when !fluid_frames.empty()), one entry per frame with fluid data:
  struct FluidFrameRef {
    std::int64_t mesh_version = 0;
    std::int64_t node_offset = 0;       // first row of this frame in /fluid/nodes and /fluid/velocity
    std::int64_t pressure_offset = 0;   // first row in /fluid/pressure
    std::int64_t vertex_count = 0;      // K_p of the mesh version
    std::int64_t triangle_offset = 0;   // first row of the version in /fluid/mesh/triangles
    std::int64_t triangle_count = 0;    // T of the version
  };
  std::vector<FluidFrameRef> fluid_frames;
  int nodes_per_triangle = 6;          // columns of /fluid/mesh/triangles
};

// One per-frame array of the sidecar: a virtual dataset `name` of the views file selecting the block
// [start, start + count) (stride 1) of the run-file dataset `source`, of stored shape `source_dims`.
struct XdmfView {
  std::string name;                       // e.g. "/particles/3/world_vertices"
  std::string source;                     // e.g. "/frames/world_vertices"
  std::vector<std::size_t> source_dims;
  std::vector<std::size_t> start, count;
  std::vector<std::size_t> dims;          // the view's shape: count without the frame's unit dimension
  bool integer = false;                   // int64, else float64
};

struct XdmfSidecar {
  std::string document;                   // the .xmf text
  std::vector<XdmfView> views;            // the datasets of the views file it names
};

// The XDMF document and the views it names (pure). The fluid grid is linear (Triangle over the P1 vertices, first
// three columns of the triangles), so that P1 pressure and velocity at the vertices share it.
XdmfSidecar xdmf_sidecar(const XdmfDescription& description);
inline std::string xdmf_document(const XdmfDescription& description) { return xdmf_sidecar(description).document; }

// Writes the views file atomically (a temporary file in the same folder, then rename(2)): one virtual dataset per
// view, its source in `source_file` (a name relative to the views file's folder, which HDF5 resolves there). A
// value whose source cannot be read is NaN (float) or -1 (int64), never a plausible number. Throws OutputError.
void write_xdmf_views(const std::filesystem::path& views_path, const std::string& source_file,
                      const std::vector<XdmfView>& views);

// Writes the views file, then the .xmf (each atomically) of the run file at h5_path: a reader never finds an .xmf
// naming a view the views file lacks. Throws OutputError.
void write_xdmf_files(const std::filesystem::path& h5_path, const XdmfDescription& description);

// Writes text to path atomically: a temporary file in the same folder, then rename(2). Throws OutputError.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

// What the sidecar of a run file describes: its committed frames and the stored shapes of the datasets they
// reference. Reads only. @throws OutputError for a file that is not a run file (docs/output.md's contract).
XdmfDescription xdmf_description_of(const std::filesystem::path& h5_path);

// Reads a run file and (re)writes its sidecar <run>.xmf and views file <run>.xmf.h5, e.g. for a file left by a
// killed run.
// Returns the sidecar path.
std::filesystem::path write_xdmf_sidecar(const std::filesystem::path& h5_path);

// <dir>/<stem>.xmf for <dir>/<stem>.h5.
std::filesystem::path xdmf_path_for(const std::filesystem::path& h5_path);
// <dir>/<stem>.xmf.h5 for <dir>/<stem>.h5: the views file of the sidecar.
std::filesystem::path xdmf_views_path_for(const std::filesystem::path& h5_path);

}  // namespace cosim::output
