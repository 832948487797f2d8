#pragma once
// Reading a scenario: YAML text -> validated Scenario. Validation is complete before anything runs, so a
// program can load its scenario first and touch no output file when the scenario is wrong.

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "cosim/scenario/error.hpp"
#include "cosim/scenario/scenario.hpp"

namespace cosim::scenario {

/// Reads, overrides and validates the scenario file `file`.
/// @param overrides strings "key.path=value" (from the executables' repeatable `--set`), applied in order
///        before validation; the value is a YAML flow value (`gravity=[0,-1]`, `tapping.walls=all`).
/// @throws ScenarioError on anything wrong, with "<file>:<line>:<column>: <key.path>: <message>" or, for a value
///         that came from an override, "--set <key.path>: <message>". A file that cannot be read is a
///         ScenarioError "<file>: cannot read: <reason>".
Scenario load_scenario(const std::filesystem::path& file, std::span<const std::string> overrides = {});

/// As load_scenario, from text. `source_name` is used in messages, as Scenario::source_path, for the default
/// output file ("<stem>.h5"), and its folder resolves relative `particles.from` paths (relative to the current
/// directory when it has no folder).
Scenario parse_scenario(std::string_view yaml_text, std::string_view source_name,
                        std::span<const std::string> overrides = {});

}  // namespace cosim::scenario
