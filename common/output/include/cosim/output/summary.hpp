#pragma once
// End-of-run summaries: one line of JSON for --json (scripts never parse prose) and one human paragraph.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace cosim::output {

struct RunSummary {
  std::string program;                       // "dem", "fluid", "coupler"
  std::int64_t steps = 0;
  double simulated_time = 0.0;               // s
  double wall_time = 0.0;                    // s
  std::optional<std::int64_t> particles;     // N
  std::optional<Eigen::Vector2d> final_com;  // m
  std::string output_path;                   // empty: no output file
  // Further figures, merged into the JSON object (e.g. {"contacts_per_second": 1.2e6, "remeshes": 3}).
  nlohmann::json extra = nlohmann::json::object();
};

// {"program":..., "version":..., "git_revision":..., "steps":..., "simulated_time_s":..., "wall_time_s":...,
//  "steps_per_second":..., "particles":..., "particle_steps_per_second":..., "final_com_m":[x,y],
//  "output":..., <extra>}
nlohmann::json summary_json(const RunSummary& summary);
// summary_json(...).dump() — one line, no trailing newline.
std::string summary_json_line(const RunSummary& summary);
// "dem: 120 particles, 100,000 steps, 1.000 s simulated in 12.3 s wall (8,130 steps/s); final centre of mass
//  (0.0300, 0.0412) m; output run.h5."
std::string summary_paragraph(const RunSummary& summary);

}  // namespace cosim::output
