// One group of a checkpoint file, read with its items checked (checkpoint_group_reader.hpp).
#include "cosim/output/checkpoint_group_reader.hpp"

namespace cosim::output {
namespace {

std::string text(const Shape& s) {
  std::string t = "(";
  for (std::size_t k = 0; k < s.size(); ++k) t += (k ? ", " : "") + std::to_string(s[k]);
  return t + ")";
}

std::vector<Eigen::Vector2d> as_vectors(const std::vector<double>& flat, std::size_t rows) {
  std::vector<Eigen::Vector2d> out(rows);
  for (std::size_t i = 0; i < rows; ++i) out[i] = {flat[2 * i], flat[2 * i + 1]};
  return out;
}

}  // namespace

void CheckpointGroupReader::fail(const std::string& what) const {
  throw OutputError(file_.path().string() + ": " + what);
}

void CheckpointGroupReader::require_attribute(std::string_view name) const {
  if (!file_.exists(group_) || !file_.has_attribute(group_, name))
    fail("checkpoint lacks attribute " + std::string(name) + " of " + group_);
}

double CheckpointGroupReader::number(std::string_view name) const {
  require_attribute(name);
  return file_.double_attribute(group_, name);
}

std::int64_t CheckpointGroupReader::integer(std::string_view name) const {
  require_attribute(name);
  return file_.int64_attribute(group_, name);
}

std::size_t CheckpointGroupReader::count(std::string_view name) const {
  const std::int64_t n = integer(name);
  if (n < 0) fail("attribute " + path(name) + " is negative");
  return static_cast<std::size_t>(n);
}

void CheckpointGroupReader::check_shape(std::string_view name, const Shape& shape) const {
  const Shape found = file_.dataset_shape(path(name));  // "missing dataset" if absent
  if (found != shape) fail(path(name) + " has shape " + text(found) + ", expected " + text(shape));
}

Shape CheckpointGroupReader::check_columns(std::string_view name, std::size_t columns) const {
  const Shape shape = file_.dataset_shape(path(name));  // "missing dataset" if absent
  const bool ok = columns == 0 ? shape.size() == 1 : shape.size() == 2 && shape[1] == columns;
  if (!ok)
    fail(path(name) + " has shape " + text(shape) + ", expected " +
         (columns ? "(rows, " + std::to_string(columns) + ")" : std::string("one dimension")));
  return shape;
}

std::vector<double> CheckpointGroupReader::doubles(std::string_view name, const Shape& shape) const {
  check_shape(name, shape);
  return file_.read_doubles(path(name));
}

std::vector<std::int64_t> CheckpointGroupReader::int64s(std::string_view name, const Shape& shape) const {
  check_shape(name, shape);
  return file_.read_int64s(path(name));
}

std::vector<double> CheckpointGroupReader::double_rows(std::string_view name, std::size_t columns,
                                                       std::size_t& rows) const {
  rows = check_columns(name, columns)[0];
  return file_.read_doubles(path(name));
}

std::vector<std::int64_t> CheckpointGroupReader::int64_rows(std::string_view name, std::size_t columns,
                                                            std::size_t& rows) const {
  rows = check_columns(name, columns)[0];
  return file_.read_int64s(path(name));
}

std::vector<Eigen::Vector2d> CheckpointGroupReader::vectors(std::string_view name, std::size_t rows) const {
  return as_vectors(doubles(name, {rows, 2}), rows);
}

std::vector<Eigen::Vector2d> CheckpointGroupReader::vectors(std::string_view name) const {
  std::size_t rows = 0;
  const std::vector<double> flat = double_rows(name, 2, rows);
  return as_vectors(flat, rows);
}

}  // namespace cosim::output
