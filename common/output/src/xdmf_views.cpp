// The views file of an XDMF sidecar: one HDF5 virtual dataset (VDS, HDF5 1.10) per frame and field, each mapping
// one block of a run-file dataset, so that the sidecar names whole datasets only. No data is copied: a view is a
// few hundred bytes of metadata, and reading it reads the run file.
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "cosim/output/xdmf.hpp"
#include "hdf5_support.hpp"

namespace cosim::output {
namespace {

using detail::Handle;

std::vector<hsize_t> hsizes(const std::vector<std::size_t>& values) { return {values.begin(), values.end()}; }

// The dataset-creation properties of one view: its mapping onto the source, NaN (-1) where the source is unreadable,
// and no modification times (a regenerated views file holds the same bytes).
Handle view_properties(const XdmfView& view, const std::string& source_file, hid_t view_space) {
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.get(), 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::int64_t invalid = -1;
  if (view.integer) {
    H5Pset_fill_value(dcpl.get(), H5T_NATIVE_INT64, &invalid);
  } else {
    H5Pset_fill_value(dcpl.get(), H5T_NATIVE_DOUBLE, &nan);
  }
  const Handle source_space = hdf5::make_space(view.source_dims);
  const std::vector<hsize_t> start = hsizes(view.start), count = hsizes(view.count);
  if (H5Sselect_hyperslab(source_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
      H5Pset_virtual(dcpl.get(), view_space, source_file.c_str(), view.source.c_str(), source_space.get()) < 0) {
    return Handle();
  }
  return dcpl;
}

void write_views(hid_t file, const std::string& source_file, const std::vector<XdmfView>& views,
                 const std::filesystem::path& path) {
  const Handle lcpl = hdf5::intermediate_groups();
  for (const XdmfView& view : views) {
    const Handle space = hdf5::make_space(view.dims);
    const bool empty = element_count(view.dims) == 0;
    const Handle dcpl = empty ? Handle(H5Pcreate(H5P_DATASET_CREATE), H5Pclose)
                              : view_properties(view, source_file, space.get());
    const hid_t type = view.integer ? H5T_STD_I64LE : H5T_IEEE_F64LE;
    const Handle dataset(dcpl.valid() ? H5Dcreate2(file, view.name.c_str(), type, space.get(), lcpl.get(), dcpl.get(),
                                                   H5P_DEFAULT)
                                      : -1,
                         H5Dclose);
    if (!dataset.valid()) {
      throw OutputError(path.string() + ": cannot create the view " + view.name + " of " + source_file + ":" +
                        view.source + ": " + hdf5::hdf5_reason());
    }
  }
}

}  // namespace

void write_xdmf_views(const std::filesystem::path& views_path, const std::string& source_file,
                      const std::vector<XdmfView>& views) {
  std::filesystem::path temporary = views_path;
  temporary += ".tmp" + std::to_string(::getpid());
  try {
    hdf5::QuietHdf5Errors quiet;
    Handle file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.valid()) throw OutputError(views_path.string() + ": cannot write: " + hdf5::hdf5_reason());
    write_views(file.get(), source_file, views, views_path);
    if (H5Fclose(file.get()) < 0) throw OutputError(views_path.string() + ": cannot write: " + hdf5::hdf5_reason());
    file = Handle();
  } catch (const OutputError&) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temporary, views_path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw OutputError(views_path.string() + ": cannot replace: " + error.message());
  }
}

}  // namespace cosim::output
