#pragma once
// Reads one group of a checkpoint file (the DEM's /dem, the fluid's /fluid, the coupler's /coupler): required
// attributes and datasets of a checked shape, each failure an OutputError "<file>: <what>" naming the item
// ("checkpoint lacks attribute time of /dem", "missing dataset /dem/nordsieck",
// "/dem/position has shape (59, 2), expected (60, 2)").
#include "cosim/output/h5_file.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace cosim::output {

class CheckpointGroupReader {
 public:
  /// `file` must outlive the reader.
  CheckpointGroupReader(const H5File& file, std::string_view group) : file_(file), group_(group) {}

  const std::string& group() const { return group_; }
  /// "<group>/<name>"
  std::string path(std::string_view name) const { return group_ + "/" + std::string(name); }

  /// A required attribute.
  double number(std::string_view name) const;
  std::int64_t integer(std::string_view name) const;
  /// A required attribute >= 0.
  std::size_t count(std::string_view name) const;

  /// A dataset of exactly this shape.
  std::vector<double> doubles(std::string_view name, const Shape& shape) const;
  std::vector<std::int64_t> int64s(std::string_view name, const Shape& shape) const;
  /// A dataset of any row count and these trailing columns (0: one-dimensional); its rows in `rows`.
  std::vector<double> double_rows(std::string_view name, std::size_t columns, std::size_t& rows) const;
  std::vector<std::int64_t> int64_rows(std::string_view name, std::size_t columns, std::size_t& rows) const;
  /// rows × 2 doubles as vectors: of exactly `rows` rows, or of any count.
  std::vector<Eigen::Vector2d> vectors(std::string_view name, std::size_t rows) const;
  std::vector<Eigen::Vector2d> vectors(std::string_view name) const;

  [[noreturn]] void fail(const std::string& what) const;

 private:
  void require_attribute(std::string_view name) const;
  void check_shape(std::string_view name, const Shape& shape) const;
  Shape check_columns(std::string_view name, std::size_t columns) const;

  const H5File& file_;
  std::string group_;
};

}  // namespace cosim::output
