// Typed, located reading of a YAML tree: numbers, strings, vectors, sequences and checked mappings.
#include "yaml_value.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>

#include "cosim/scenario/error.hpp"

namespace cosim::scenario::detail {

namespace {

bool starts_section(std::string_view path, std::string_view prefix) {
  if (path.size() < prefix.size() || path.substr(0, prefix.size()) != prefix) return false;
  if (path.size() == prefix.size()) return true;
  const char next = path[prefix.size()];
  return next == '.' || next == '[';
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string join_quoted(std::span<const std::string_view> words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    out += (i == 0 ? "'" : ", '");
    out += words[i];
    out += "'";
  }
  return out;
}

// YAML allows a leading '+', std::from_chars does not.
std::string_view without_plus(std::string_view text) {
  return (text.size() > 1 && text.front() == '+' && text[1] != '-') ? text.substr(1) : text;
}

}  // namespace

bool Provenance::from_override(std::string_view key_path) const {
  for (const std::string& assigned : override_paths) {
    if (starts_section(key_path, assigned)) return true;
  }
  return created_by.contains(std::string(key_path));
}

std::string Provenance::message(std::string_view key_path, const YAML::Mark& mark, std::string_view what,
                                std::optional<std::string_view> origin_path) const {
  const std::string path = key_path.empty() ? std::string("(document)") : std::string(key_path);
  const std::string origin(origin_path.value_or(key_path));
  if (from_override(origin)) {
    std::string text = "--set " + path + ": " + std::string(what);
    const auto created = created_by.find(origin);
    if (origin_path && created != created_by.end()) {  // a key missing in a section that --set created
      text += " (section '" + created->first + "' was created by --set " + created->second + ")";
    }
    return text;
  }
  const int line = mark.is_null() ? 1 : mark.line + 1;  // yaml-cpp marks are 0-based
  const int column = mark.is_null() ? 1 : mark.column + 1;
  return source_name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + path + ": " +
         std::string(what);
}

void Provenance::fail(std::string_view key_path, const YAML::Mark& mark, std::string_view what,
                      std::optional<std::string_view> origin_path) const {
  throw ScenarioError(message(key_path, mark, what, origin_path));
}

std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::optional<std::string> nearest_key(std::string_view key, std::span<const std::string_view> candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const std::string_view candidate : candidates) {
    const std::size_t distance = edit_distance(key, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = std::string(candidate);
    }
  }
  return best;
}

std::string child_path(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : std::string(parent) + "." + std::string(key);
}

Value::Value(const Provenance& provenance, YAML::Node node, std::string path, YAML::Mark mark)
    : provenance_(&provenance), node_(std::move(node)), path_(std::move(path)), mark_(mark) {}

void Value::fail(std::string_view what) const {
  provenance_->fail(path_, mark_, what);
}

std::string Value::text() const {
  return node_.IsScalar() ? node_.Scalar() : std::string();
}

std::string Value::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "an empty value";
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return "a sequence";
  return "'" + node_.Scalar() + "'";
}

void Value::fail_missing(std::string_view key) const {
  provenance_->fail(child_path(path_, key), mark_, "missing required value", path_);
}

std::string Value::scalar_or_fail(std::string_view expected) const {
  if (!node_.IsScalar()) fail("expected " + std::string(expected) + ", got " + describe());
  return node_.Scalar();
}

double Value::number() const {
  const std::string text = scalar_or_fail("a number");
  const std::string_view digits = without_plus(text);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range && end == digits.data() + digits.size()) {
    fail("is out of the range of a double, got '" + text + "'");
  }
  if (error != std::errc() || end != digits.data() + digits.size()) {
    // YAML's own spellings of infinity and not-a-number are numbers, only not finite ones.
    static constexpr std::string_view kNonFinite[] = {".inf", "-.inf", "+.inf", ".Inf", "-.Inf",
                                                      ".INF", "-.INF", ".nan",  ".NaN", ".NAN"};
    if (std::find(std::begin(kNonFinite), std::end(kNonFinite), text) != std::end(kNonFinite)) {
      fail("must be a finite number, got '" + text + "'");
    }
    fail("expected a number, got '" + text + "'");
  }
  if (!std::isfinite(value)) fail("must be a finite number, got '" + text + "'");
  return value;
}

std::int64_t Value::integer() const {
  const std::string text = scalar_or_fail("an integer");
  const std::string_view digits = without_plus(text);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) fail("integer out of range, got '" + text + "'");
  if (error != std::errc() || end != digits.data() + digits.size()) {
    fail("expected an integer, got '" + text + "'");
  }
  return value;
}

std::uint64_t Value::unsigned_integer() const {
  const std::string text = scalar_or_fail("a non-negative integer");
  const std::string_view digits = without_plus(text);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) fail("integer out of range, got '" + text + "'");
  if (error != std::errc() || end != digits.data() + digits.size()) {
    fail("expected a non-negative integer, got '" + text + "'");
  }
  return value;
}

bool Value::boolean() const {
  const std::string text = scalar_or_fail("true or false");
  bool value = false;
  if (!YAML::convert<bool>::decode(node_, value)) fail("expected true or false, got '" + text + "'");
  return value;
}

std::string Value::string() const {
  std::string text = scalar_or_fail("a string");
  if (text.empty()) fail("must not be empty");
  return text;
}

Eigen::Vector2d Value::vector2() const {
  if (!node_.IsSequence() || node_.size() != 2) {
    const std::string got =
        node_.IsSequence() ? "a sequence of " + std::to_string(node_.size()) + " items" : describe();
    fail("expected [x, y], got " + got);
  }
  const std::vector<Value> items = sequence();
  return {items[0].number(), items[1].number()};
}

std::vector<Value> Value::sequence() const {
  if (!node_.IsSequence()) fail("expected a sequence, got " + describe());
  std::vector<Value> items;
  items.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    items.emplace_back(*provenance_, item, path_ + "[" + std::to_string(i) + "]", item.Mark());
  }
  return items;
}

Map Value::map(std::span<const std::string_view> known_keys) const {
  if (!node_.IsMap()) fail("expected a mapping (a section of keys), got " + describe());
  std::vector<std::pair<std::string, Value>> entries;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) fail("expected a key, got " + Value(*provenance_, key, path_, key.Mark()).describe());
    const std::string name = key.Scalar();
    const std::string path = child_path(path_, name);
    if (std::find(known_keys.begin(), known_keys.end(), name) == known_keys.end()) {
      std::string what = "unknown key '" + name + "'";
      if (const auto suggestion = nearest_key(name, known_keys)) {
        what += " (did you mean '" + *suggestion + "'?)";
      } else {
        what += " (known keys: " + join_quoted(known_keys) + ")";
      }
      provenance_->fail(path, key.Mark(), what);
    }
    for (const auto& [earlier, value] : entries) {
      if (earlier == name) {
        provenance_->fail(
            path, key.Mark(),
            "duplicate key '" + name + "' (first given at line " + std::to_string(value.mark().line + 1) + ")");
      }
    }
    entries.emplace_back(name, Value(*provenance_, it->second, path, key.Mark()));
  }
  return Map(*this, std::move(entries));
}

Map::Map(Value self, std::vector<std::pair<std::string, Value>> entries)
    : self_(std::move(self)), entries_(std::move(entries)) {}

bool Map::has(std::string_view key) const {
  return find(key).has_value();
}

std::optional<Value> Map::find(std::string_view key) const {
  for (const auto& [name, value] : entries_) {
    if (name == key) return value;
  }
  return std::nullopt;
}

Value Map::required(std::string_view key) const {
  if (auto value = find(key)) return *value;
  // A missing key is located at the section that lacks it, and comes from where that section came from.
  self_.fail_missing(key);
}

std::vector<std::string> Map::keys() const {
  std::vector<std::string> names;
  for (const auto& entry : entries_) names.push_back(entry.first);
  return names;
}

}  // namespace cosim::scenario::detail
