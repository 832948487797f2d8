#pragma once
// Writing a Scenario back as YAML: the resolved scenario stored in every output file.

#include <string>

#include "cosim/scenario/scenario.hpp"

namespace cosim::scenario {

/// The whole scenario as YAML text, every default written out, in the key order of scenarios/README.md.
/// Numbers are written in their shortest exact form, so parsing the text gives back the same values bit for
/// bit. particles.from is written as the resolved absolute path; source_path and resolved_yaml are not written.
std::string to_yaml(const Scenario& scenario);

}  // namespace cosim::scenario
