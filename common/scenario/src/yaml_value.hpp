#pragma once
// Typed, located reading of a YAML tree (private to cosim::scenario).
//
// A Value is a YAML node together with its key path ("particles.list[3].vertices") and the place it came from;
// every read either returns a checked C++ value or throws ScenarioError naming that place:
//   "<file>:<line>:<column>: <key.path>: <message>"  for text of the scenario file (1-based line and column), or
//   "--set <key.path>: <message>"                    for a value that a --set override put into the tree.
// A map entry is located at its key (the column of `friction` in `  friction: -0.3`), a sequence item at itself.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace cosim::scenario::detail {

/// Where the nodes of the tree came from: the scenario file, or a --set override.
struct Provenance {
  std::string source_name;                        ///< the scenario file as given, for messages
  std::vector<std::string> override_paths;        ///< key paths assigned by --set, in order
  std::map<std::string, std::string> created_by;  ///< section path created by --set -> that override's path

  /// True when the node at `key_path` (or a section above it) was written by a --set override.
  bool from_override(std::string_view key_path) const;
  /// The full message for a problem at `key_path`, located at `mark` when the node came from the file.
  /// `origin_path` (default: key_path) is the node whose provenance decides file or --set: for a missing key,
  /// the section that lacks it.
  std::string message(std::string_view key_path, const YAML::Mark& mark, std::string_view what,
                      std::optional<std::string_view> origin_path = std::nullopt) const;
  [[noreturn]] void fail(std::string_view key_path, const YAML::Mark& mark, std::string_view what,
                         std::optional<std::string_view> origin_path = std::nullopt) const;
};

/// The shortest decimal text that reads back as exactly `value` (std::to_chars), e.g. "0.3", "1e-05".
std::string format_number(double value);

/// The candidate nearest to `key` by edit distance, when it is close enough to be a likely misspelling.
std::optional<std::string> nearest_key(std::string_view key, std::span<const std::string_view> candidates);

class Map;

/// One located node. Cheap to copy (YAML::Node is a handle).
class Value {
 public:
  Value(const Provenance& provenance, YAML::Node node, std::string path, YAML::Mark mark);

  const std::string& path() const { return path_; }
  const YAML::Mark& mark() const { return mark_; }
  const YAML::Node& node() const { return node_; }
  [[noreturn]] void fail(std::string_view what) const;
  /// True when this node was written by a --set override rather than read from the file.
  bool from_override() const { return provenance_->from_override(path_); }
  /// "<path>.<key>: missing required value", located at this node.
  [[noreturn]] void fail_missing(std::string_view key) const;

  double number() const;         ///< a finite floating-point number
  std::int64_t integer() const;  ///< a whole number (no fraction, no exponent)
  std::uint64_t unsigned_integer() const;
  bool boolean() const;                 ///< true/false (also yes/no, on/off)
  std::string string() const;           ///< any non-empty scalar, as written
  Eigen::Vector2d vector2() const;      ///< [x, y]
  std::vector<Value> sequence() const;  ///< items located at themselves, paths "<path>[i]"
  /// A mapping whose keys must all be among `known_keys` (else "unknown key 'x' (did you mean 'y'?)").
  Map map(std::span<const std::string_view> known_keys) const;

  /// The scalar text when the node is a scalar, for "got '<text>'" in messages.
  std::string text() const;
  /// "'abc'", "a mapping", "a sequence", "an empty value": what the node is, for "expected X, got Y".
  std::string describe() const;

 private:
  std::string scalar_or_fail(std::string_view expected) const;

  const Provenance* provenance_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
};

/// A checked mapping: keys known, unique and scalar. Lookups never modify the tree.
class Map {
 public:
  Map(Value self, std::vector<std::pair<std::string, Value>> entries);

  const Value& self() const { return self_; }
  bool has(std::string_view key) const;
  std::optional<Value> find(std::string_view key) const;
  /// The value of `key`; "<path>.<key>: missing required value" located at this map when absent.
  Value required(std::string_view key) const;
  /// The keys present, in file order.
  std::vector<std::string> keys() const;

 private:
  Value self_;
  std::vector<std::pair<std::string, Value>> entries_;
};

/// The path of `key` inside the section at `parent` ("" is the document root).
std::string child_path(std::string_view parent, std::string_view key);

}  // namespace cosim::scenario::detail
