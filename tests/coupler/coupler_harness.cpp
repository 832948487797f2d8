#include "coupler_harness.hpp"

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace cosim::coupler::testing {

std::filesystem::path binary(const std::string& name) { return std::filesystem::path(COSIM_BINARY_DIR) / "bin" / name; }

TempFolder::TempFolder(const std::string& tag)
    : path_(std::filesystem::temp_directory_path() / ("cosim-coupler-" + tag + "-" + std::to_string(::getpid()))) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempFolder::~TempFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::filesystem::path TempFolder::write(const std::string& name, const std::string& text) const {
  const auto file = path_ / name;
  std::ofstream(file) << text;
  return file;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CoupledResult run_coupler(const std::vector<std::string>& args, const TempFolder& folder,
                          std::chrono::milliseconds limit) {
  const auto out = folder.path() / "coupler.stdout";
  const auto err = folder.path() / "coupler.stderr";
  const auto t0 = std::chrono::steady_clock::now();
  auto process = SolverProcess::spawn(binary("coupler"), args, "coupler", {out, err});
  auto status = process.wait_for(limit);
  CoupledResult r;
  r.status = status ? *status : process.terminate();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

std::string one_square_scenario(double side, double x, double y, double dt, double end, double output_interval) {
  const double h = side / 2;
  std::ostringstream s;
  s.precision(17);
  s << "time: {end: " << end << ", dt: " << dt << "}\n"
    << "box: {width: 1.0, height: 1.0}\n"
    << "gravity: [0.0, -9.81]\n"
    << "material: {density: 2000, young: 1.0e6}\n"
    << "particles:\n  list:\n    - {vertices: [[" << -h << ", " << -h << "], [" << h << ", " << -h << "], [" << h
    << ", " << h << "], [" << -h << ", " << h << "]], position: [" << x << ", " << y << "]}\n"
    << "output: {interval: " << output_interval << ", xdmf: false}\n";
  return s.str();
}

}  // namespace cosim::coupler::testing
