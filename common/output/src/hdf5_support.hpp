#pragma once
// Internal to cosim_output: the small helpers shared by h5_file.cpp and appendable_dataset.cpp. Not installed.
#include <hdf5.h>

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/output/h5_file.hpp"

namespace cosim::output::hdf5 {

// Silences HDF5's automatic error printing on this thread for the guard's lifetime.
class QuietHdf5Errors {
 public:
  QuietHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

// The innermost descriptions on HDF5's error stack, e.g. "truncated file: eof = 1024, ...".
inline std::string hdf5_reason() {
  std::vector<std::string> descriptions;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* error, void* out) -> herr_t {
        if (error->desc != nullptr && error->desc[0] != '\0') {
          static_cast<std::vector<std::string>*>(out)->emplace_back(error->desc);
        }
        return 0;
      },
      &descriptions);
  H5Eclear2(H5E_DEFAULT);
  if (descriptions.empty()) return "unknown HDF5 error";
  return descriptions.front();
}

inline hid_t memory_type(ElementType type) { return type == ElementType::kFloat64 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64; }
inline hid_t file_type(ElementType type) { return type == ElementType::kFloat64 ? H5T_IEEE_F64LE : H5T_STD_I64LE; }
inline const char* type_name(ElementType type) { return type == ElementType::kFloat64 ? "float64" : "int64"; }

// The UTF-8 variable-length string type (what h5py writes for Python str); caller owns the handle.
inline detail::Handle utf8_string_type() {
  detail::Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

inline std::vector<hsize_t> to_hsize(const Shape& shape) { return {shape.begin(), shape.end()}; }

inline detail::Handle make_space(const Shape& shape) {
  if (shape.empty()) return detail::Handle(H5Screate(H5S_SCALAR), H5Sclose);
  const auto dims = to_hsize(shape);
  return detail::Handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
}

// Splits "/a/b/c" into {"/a", "/a/b", "/a/b/c"}.
inline std::vector<std::string> path_prefixes(std::string_view path) {
  std::vector<std::string> prefixes;
  std::size_t start = 0;
  while (start < path.size()) {
    const std::size_t slash = path.find('/', start + 1);
    const std::size_t end = slash == std::string_view::npos ? path.size() : slash;
    if (end > start + 1) prefixes.emplace_back(path.substr(0, end));
    start = end;
  }
  return prefixes;
}

inline Shape shape_of_space(hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

// Reads a scalar string (variable or fixed length) from an attribute or dataset.
template <typename ReadFn>
std::string read_string(hid_t stored_type, ReadFn read) {
  if (H5Tget_class(stored_type) != H5T_STRING) return {};
  if (H5Tis_variable_str(stored_type) > 0) {
    detail::Handle type = utf8_string_type();
    char* text = nullptr;
    if (read(type.get(), &text) < 0) return {};
    std::string result = text != nullptr ? text : "";
    H5free_memory(text);
    return result;
  }
  const std::size_t size = H5Tget_size(stored_type);
  detail::Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), size + 1);
  std::string buffer(size + 1, '\0');
  if (read(type.get(), buffer.data()) < 0) return {};
  buffer.resize(std::char_traits<char>::length(buffer.c_str()));
  return buffer;
}


// Link-creation properties that create missing parent groups.
inline detail::Handle intermediate_groups() {
  detail::Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return lcpl;
}

}  // namespace cosim::output::hdf5
