// XDMF sidecars: well-formed XML whose every reference names a whole dataset with the declared shape, each per-frame
// one a view of the views file mapping one frame's block of a run-file dataset (checked by check_xdmf.py with
// Python's xml module and h5py), rewritten atomically, and regenerated from the file alone identically. That
// ParaView's readers open them and show the run file's values is tests/visualisation/test_paraview.py.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "cosim/output/run_file.hpp"
#include "cosim/output/run_paths.hpp"
#include "cosim/output/xdmf.hpp"
#include "run_fixture.hpp"
#include "test_support.hpp"

namespace cosim::output {
namespace {

using ::testing::HasSubstr;
using testing::scratch_folder;

bool python_h5py_available() { return std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") == 0; }

int check_xdmf(const std::filesystem::path& xmf, std::size_t frames) {
  const std::string command = std::string("/usr/bin/python3 ") + COSIM_CHECK_XDMF + " " +
                              xmf.string() + " " + std::to_string(frames);
  return std::system(command.c_str());
}

// Four frames of the two particles, with a fluid mesh (P2 unit square) that is re-meshed before frame 2.
std::filesystem::path write_coupled_run(const std::filesystem::path& folder) {
  const auto path = folder / "coupled.h5";
  const std::vector<Eigen::Vector2d> nodes_a{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0},
                                             {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 0.5}};
  const std::vector<std::int64_t> triangles_a{0, 1, 2, 4, 5, 6, 0, 2, 3, 6, 7, 8};
  const std::vector<Eigen::Vector2d> nodes_b{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {0.75, 0.25},
                                             {0.25, 0.25}, {1, 0.5}, {0.75, 0.75}, {0.5, 1}, {0.25, 0.75}, {0, 0.5}};
  const std::vector<std::int64_t> triangles_b{0, 1, 4, 5, 6, 7, 1, 2, 4, 8, 9, 6,
                                              2, 3, 4, 10, 11, 9, 3, 0, 4, 12, 7, 11};
  const std::vector<Eigen::Vector2d> zero2(2, Eigen::Vector2d::Zero());
  const std::vector<double> zero1(2, 0.0);
  RunFile run = RunFile::create(path, "coupler", "fluid: {viscosity: 1.0}\n");
  run.write_particles(testing::two_particles());
  run.enable_fluid(2);
  run.write_fluid_mesh({nodes_a, triangles_a, 6, 4});
  for (int f = 0; f < 4; ++f) {
    if (f == 2) run.write_fluid_mesh({nodes_b, triangles_b, 6, 5});
    const auto& nodes = f < 2 ? nodes_a : nodes_b;
    const std::vector<Eigen::Vector2d> velocity(nodes.size(), Eigen::Vector2d(f, 1));
    const std::vector<double> pressure(f < 2 ? 4 : 5, 100.0 * f);
    run.append_fluid_frame({f < 2 ? 0 : 1, nodes, velocity, pressure, zero2, zero2, zero2, zero1, zero1, zero1});
    run.append_frame(testing::frame_state(f).view());
  }
  return path;
}

TEST(Xdmf, SidecarIsWellFormedAndReferencesExistingDatasetsWithTheirShapes) {
  if (!python_h5py_available()) GTEST_SKIP() << "/usr/bin/python3 with h5py (python3-h5py) is not installed";
  const auto path = write_coupled_run(scratch_folder());
  const auto xmf = xdmf_path_for(path);
  EXPECT_EQ(xmf.filename(), "coupled.xmf");
  ASSERT_TRUE(std::filesystem::exists(xmf));
  EXPECT_EQ(check_xdmf(xmf, 4), 0);
  const std::string text = testing::file_bytes(xmf);
  EXPECT_THAT(text, HasSubstr("TopologyType=\"Mixed\" NumberOfElements=\"2\""));
  EXPECT_THAT(text, HasSubstr("coupled.h5:/particles/xdmf_topology"));
  EXPECT_THAT(text, HasSubstr(">coupled.xmf.h5:/particles/3/world_vertices</DataItem>"));
  EXPECT_THAT(text, HasSubstr(">coupled.xmf.h5:/fluid/2/pressure</DataItem>"));
  EXPECT_THAT(text, HasSubstr("TopologyType=\"Triangle\" NumberOfElements=\"4\""));  // the re-meshed frames
  EXPECT_EQ(text.find("HyperSlab"), std::string::npos);  // ParaView's readers fail on HyperSlab DataItems
  // The checker must catch a wrong reference (a test that cannot fail is no test).
  std::string broken = text;
  broken.replace(broken.find("/particles/1/velocity"), 21, "/particles/1/velocitx");
  testing::write_bytes(path.parent_path() / "broken.xmf", broken);
  EXPECT_NE(check_xdmf(path.parent_path() / "broken.xmf", 4), 0);
}

TEST(Xdmf, RegeneratedFromTheFileAloneTheSidecarIsTheSame) {
  const auto path = write_coupled_run(scratch_folder());
  const std::string written = testing::file_bytes(xdmf_path_for(path));
  const std::string views = testing::file_bytes(xdmf_views_path_for(path));
  std::filesystem::remove(xdmf_path_for(path));
  std::filesystem::remove(xdmf_views_path_for(path));
  EXPECT_EQ(write_xdmf_sidecar(path), xdmf_path_for(path));
  EXPECT_EQ(testing::file_bytes(xdmf_path_for(path)), written);
  EXPECT_EQ(testing::file_bytes(xdmf_views_path_for(path)), views);  // no modification times in the views
}

// Copies every dataset of `from` into `to` (as a writer killed inside a flush would leave it: /frames/velocity with
// one row more than the committed frames).
void copy_with_an_uncommitted_velocity_row(const H5File& from, H5File& to, const std::string& group = "/") {
  for (const std::string& name : from.children(group)) {
    const std::string path = (group == "/" ? "/" : group + "/") + name;
    if (!from.is_dataset(path)) {
      copy_with_an_uncommitted_velocity_row(from, to, path);
    } else if (path == "/scenario") {
      to.write_string_dataset(path, from.read_string_dataset(path));
    } else if (from.dataset_type(path) == ElementType::kInt64) {
      to.write_dataset(path, from.read_int64s(path), from.dataset_shape(path));
    } else {
      std::vector<double> values = from.read_doubles(path);
      Shape shape = from.dataset_shape(path);
      if (path == "/frames/velocity") {
        values.resize(values.size() + values.size() / shape[0], -1.0);
        ++shape[0];
      }
      to.write_dataset(path, values, shape);
    }
  }
}

TEST(Xdmf, SidecarOfAFileKilledInsideAFlushDeclaresTheStoredShapes) {
  if (!python_h5py_available()) GTEST_SKIP() << "/usr/bin/python3 with h5py (python3-h5py) is not installed";
  const auto path = write_coupled_run(scratch_folder());
  const auto killed = path.parent_path() / "killed.h5";
  {
    const RunFileReader reader(path);
    H5File copy = H5File::create(killed, OverwritePolicy::kRefuse);
    copy_with_an_uncommitted_velocity_row(reader.file(), copy);
    for (const char* name : {"program", "version", "git_revision", "created"}) {
      copy.set_attribute("/", name, reader.file().string_attribute("/", name));
    }
    copy.set_attribute("/frames", "count", std::int64_t{4});
    copy.set_attribute("/series", "rows", std::int64_t{0});
  }
  const RunFileReader reader(killed);
  EXPECT_EQ(reader.frame_count(), 4U);
  EXPECT_EQ(reader.file().dataset_shape("/frames/velocity"), (Shape{5, 2, 2}));
  EXPECT_EQ(check_xdmf(write_xdmf_sidecar(killed), 4), 0);
}

TEST(Xdmf, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
  const auto folder = scratch_folder();
  write_file_atomically(folder / "a.xmf", "first");
  write_file_atomically(folder / "a.xmf", "second");
  EXPECT_EQ(testing::file_bytes(folder / "a.xmf"), "second");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++files;
  EXPECT_EQ(files, 1U);
  EXPECT_THAT(testing::error_of([&] { write_file_atomically(folder / "no" / "b.xmf", "x"); }), HasSubstr("cannot write"));
}

TEST(Xdmf, ParticlesOnlyDocumentHasOneCollectionWithOneGridPerFrame) {
  XdmfDescription d;
  d.h5_file_name = "run.h5";
  d.frame_times = {0.0, 0.5, 1.0};
  d.particle_count = 2;
  d.vertex_count = 7;
  d.topology_length = 11;
  for (const char* path : {"/frames/world_vertices", "/frames/velocity", "/frames/angle", "/frames/angular_velocity"}) {
    d.stored_rows[path] = 3;
  }
  const std::string text = xdmf_document(d);
  std::size_t grids = 0;
  for (std::size_t at = text.find("<Grid Name=\"particles\" GridType=\"Uniform\">"); at != std::string::npos;
       at = text.find("<Grid Name=\"particles\" GridType=\"Uniform\">", at + 1)) {
    ++grids;
  }
  EXPECT_EQ(grids, 3U);
  EXPECT_THAT(text, HasSubstr("<Time Value=\"0.5\"/>"));
  EXPECT_THAT(text, HasSubstr("<DataItem Dimensions=\"7 2\" NumberType=\"Float\" Precision=\"8\" "
                              "Format=\"HDF\">run.xmf.h5:/particles/2/world_vertices</DataItem>"));
  EXPECT_EQ(text.find("Name=\"fluid\""), std::string::npos);
  // Four views per frame; frame 2's outline is row 2 of /frames/world_vertices (3 x 7 x 2).
  const XdmfSidecar sidecar = xdmf_sidecar(d);
  ASSERT_EQ(sidecar.views.size(), 12U);
  const XdmfView& outline = sidecar.views[8];
  EXPECT_EQ(outline.name, "/particles/2/world_vertices");
  EXPECT_EQ(outline.source, "/frames/world_vertices");
  EXPECT_EQ(outline.source_dims, (std::vector<std::size_t>{3, 7, 2}));
  EXPECT_EQ(outline.start, (std::vector<std::size_t>{2, 0, 0}));
  EXPECT_EQ(outline.count, (std::vector<std::size_t>{1, 7, 2}));
  EXPECT_EQ(outline.dims, (std::vector<std::size_t>{7, 2}));
}

TEST(Xdmf, AViewOfAMissingRunFileReadsNaNNotAPlausibleNumber) {
  const auto folder = scratch_folder();
  const auto views = folder / "gone.xmf.h5";
  write_xdmf_views(views, "gone.h5", {{"/particles/0/angle", "/frames/angle", {1, 2}, {0, 0}, {1, 2}, {2}, false}});
  const H5File file = H5File::open_read(views);
  const std::vector<double> values = file.read_doubles("/particles/0/angle");
  ASSERT_EQ(values.size(), 2U);
  EXPECT_TRUE(std::isnan(values[0]) && std::isnan(values[1]));
}

TEST(Xdmf, AnExistingViewsFileIsReplacedOnlyWithForceAndOnlyWhenItIsHdf5) {
  const auto path = write_coupled_run(scratch_folder());
  std::filesystem::remove(xdmf_path_for(path));
  const auto views = xdmf_views_path_for(path);
  EXPECT_EQ(views.filename(), "coupled.xmf.h5");
  EXPECT_THAT(testing::error_of([&] { check_sidecar_replaceable(path, OverwritePolicy::kRefuse); }),
              HasSubstr("coupled.xmf.h5: exists (the XDMF sidecar's views of"));
  EXPECT_EQ(testing::error_of([&] { check_sidecar_replaceable(path, OverwritePolicy::kOverwrite); }), "");
  testing::write_bytes(views, "my notes");
  EXPECT_THAT(testing::error_of([&] { check_sidecar_replaceable(path, OverwritePolicy::kOverwrite); }),
              HasSubstr("exists and is not an HDF5 file (a file of 8 bytes)"));
  EXPECT_EQ(testing::file_bytes(views), "my notes");
}

}  // namespace
}  // namespace cosim::output
