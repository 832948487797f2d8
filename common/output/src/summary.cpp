// End-of-run summaries (--json line and the human paragraph).
#include "cosim/output/summary.hpp"

#include <cstdio>

#include "cosim/output/progress.hpp"
#include "cosim/version.hpp"

namespace cosim::output {

nlohmann::json summary_json(const RunSummary& s) {
  nlohmann::json out;
  out["program"] = s.program;
  out["version"] = kVersion;
  out["git_revision"] = kGitRevision;
  out["steps"] = s.steps;
  out["simulated_time_s"] = s.simulated_time;
  out["wall_time_s"] = s.wall_time;
  out["steps_per_second"] = s.wall_time > 0 ? static_cast<double>(s.steps) / s.wall_time : 0.0;
  if (s.particles) {
    out["particles"] = *s.particles;
    out["particle_steps_per_second"] =
        s.wall_time > 0 ? static_cast<double>(s.steps) * static_cast<double>(*s.particles) / s.wall_time : 0.0;
  }
  if (s.final_com) out["final_com_m"] = {s.final_com->x(), s.final_com->y()};
  out["output"] = s.output_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.output_path);
  if (s.extra.is_object()) out.update(s.extra);
  return out;
}

std::string summary_json_line(const RunSummary& summary) { return summary_json(summary).dump(); }

std::string summary_paragraph(const RunSummary& s) {
  std::string text = s.program + ": ";
  if (s.particles) text += std::to_string(*s.particles) + " particles, ";
  const double rate = s.wall_time > 0 ? static_cast<double>(s.steps) / s.wall_time : 0.0;
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%s steps, %.6g s simulated in %.3g s wall (%s steps/s)",
                format_rate(static_cast<double>(s.steps)).c_str(), s.simulated_time, s.wall_time,
                format_rate(rate).c_str());
  text += buffer;
  if (s.final_com) {
    std::snprintf(buffer, sizeof buffer, "; final centre of mass (%.6g, %.6g) m", s.final_com->x(),
                  s.final_com->y());
    text += buffer;
  }
  text += s.output_path.empty() ? "; no output file." : "; output " + s.output_path + ".";
  return text;
}

}  // namespace cosim::output
