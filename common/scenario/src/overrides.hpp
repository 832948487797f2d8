#pragma once
// --set key.path=value overrides, applied to the YAML tree before validation (private to cosim::scenario).

#include <span>
#include <string>

#include <yaml-cpp/yaml.h>

#include "yaml_value.hpp"

namespace cosim::scenario::detail {

/// Applies each "key.path=value" in order to `root` (a mapping or null document). The path is keys separated
/// by '.', each optionally followed by [index] items of an existing sequence ("particles.list[2].angle");
/// the value is one YAML flow value. Missing sections on the way are created (and recorded in
/// `provenance.created_by`); every assigned path is added to `provenance.override_paths`, so that later
/// errors in those nodes read "--set <key.path>: ...". Whether the keys are known is checked by validation.
/// @throws ScenarioError "--set <text>: ..." for a malformed override, a value that is not YAML, a path that
///         runs through a value that is not a section, or an index out of range.
void apply_overrides(YAML::Node& root, std::span<const std::string> overrides, Provenance& provenance);

}  // namespace cosim::scenario::detail
