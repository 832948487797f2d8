#pragma once

#include <stdexcept>
#include <string>

namespace cosim::scenario {

/// A problem with a scenario file or a --set override. what() is the whole user-facing message,
/// "<file>:<line>:<column>: <key.path>: <message>" (1-based line and column) or "--set <key.path>: <message>".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cosim::scenario
