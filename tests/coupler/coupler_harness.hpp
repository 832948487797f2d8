// Runs the `coupler` executable from tests: scenario files in a fresh temporary folder, stdout and stderr
// captured, wall time measured.
#pragma once

#include "cosim/coupler/solver_process.hpp"

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace cosim::coupler::testing {

/// build/bin/<name>
std::filesystem::path binary(const std::string& name);

/// A fresh folder for one test, removed on destruction.
class TempFolder {
 public:
  explicit TempFolder(const std::string& tag);
  ~TempFolder();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

struct CoupledResult {
  ExitStatus status;
  std::string out;   // stdout
  std::string err;   // stderr
  double seconds = 0.0;
};

/// Runs `coupler <args>` to completion (killed after `limit`), in `folder`.
CoupledResult run_coupler(const std::vector<std::string>& args, const TempFolder& folder,
                          std::chrono::milliseconds limit = std::chrono::seconds(60));

/// YAML of a box with one square particle of side `side` centred at (x, y), falling under gravity (0, -9.81).
std::string one_square_scenario(double side, double x, double y, double dt, double end, double output_interval);

std::string read_text(const std::filesystem::path& file);

}  // namespace cosim::coupler::testing
