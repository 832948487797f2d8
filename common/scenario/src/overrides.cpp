// --set key.path=value: parse the override, then write its value into the YAML tree.
#include "overrides.hpp"

#include <cctype>
#include <charconv>
#include <variant>
#include <vector>

#include "cosim/scenario/error.hpp"

namespace cosim::scenario::detail {

namespace {

using Step = std::variant<std::string, std::size_t>;  // a key of a section, or an index of a sequence

struct Override {
  std::string path;  // as written, e.g. "particles.list[2].angle"
  std::vector<Step> steps;
  YAML::Node value;
};

[[noreturn]] void fail(std::string_view where, std::string_view what) {
  throw ScenarioError("--set " + std::string(where) + ": " + std::string(what));
}

bool is_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

std::vector<Step> parse_path(std::string_view path, std::string_view text) {
  std::vector<Step> steps;
  std::size_t i = 0;
  const auto malformed = [&] {
    fail(text,
         "expected key.path=value with keys separated by '.' and optional [index], e.g. "
         "material.friction=0.1 or particles.list[0].angle=0.5");
  };
  while (i < path.size()) {
    const std::size_t begin = i;
    while (i < path.size() && is_key_char(path[i])) ++i;
    if (i == begin) malformed();
    steps.emplace_back(std::string(path.substr(begin, i - begin)));
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos) malformed();
      std::size_t index = 0;
      const auto [end, error] = std::from_chars(path.data() + i + 1, path.data() + close, index);
      if (error != std::errc() || end != path.data() + close || close == i + 1) malformed();
      steps.emplace_back(index);
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.' || i + 1 == path.size()) malformed();
      ++i;
    }
  }
  if (steps.empty()) malformed();
  return steps;
}

Override parse_override(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    fail(text, "expected key.path=value (e.g. --set material.friction=0.1)");
  }
  Override parsed;
  parsed.steps = parse_path(std::string_view(text).substr(0, equals), text);
  for (const Step& step : parsed.steps) {  // the canonical spelling, as validation writes key paths
    if (const auto* key = std::get_if<std::string>(&step)) {
      parsed.path = child_path(parsed.path, *key);
    } else {
      parsed.path.append("[").append(std::to_string(std::get<std::size_t>(step))).append("]");
    }
  }
  const std::string value_text = text.substr(equals + 1);
  try {
    parsed.value = YAML::Load(value_text);
  } catch (const YAML::Exception& error) {
    fail(parsed.path, "cannot read the value '" + value_text + "' as YAML: " + error.msg);
  }
  return parsed;
}

std::string describe_kind(const YAML::Node& node) {
  if (node.IsSequence()) return "a sequence";
  if (node.IsScalar()) return "a value ('" + node.Scalar() + "')";
  return "not a section";
}

// Writes `value` at steps[i..] below `node`, whose key path is `here`.
void assign(YAML::Node node, const Override& entry, std::size_t i, const std::string& here, Provenance& provenance) {
  const Step& step = entry.steps[i];
  const bool last = i + 1 == entry.steps.size();
  if (const auto* key = std::get_if<std::string>(&step)) {
    if (!node.IsMap() && !node.IsNull()) {
      const std::string what = here.empty() ? std::string("the document") : "'" + here + "'";
      fail(entry.path, what + " is " + describe_kind(node) + ", not a section with keys");
    }
    const std::string path = child_path(here, *key);
    if (last) {
      node[*key] = entry.value;
      return;
    }
    if (!node[*key].IsDefined() || node[*key].IsNull()) {
      node[*key] = YAML::Node(YAML::NodeType::Map);
      provenance.created_by.emplace(path, entry.path);
    }
    assign(node[*key], entry, i + 1, path, provenance);
    return;
  }
  const std::size_t index = std::get<std::size_t>(step);
  const std::string path = here + "[" + std::to_string(index) + "]";
  if (!node.IsSequence()) {
    fail(entry.path, "'" + here + "' is not a sequence, so it has no item [" + std::to_string(index) + "]");
  }
  if (index >= node.size()) {
    fail(entry.path, "index " + std::to_string(index) + " out of range ('" + here + "' has " +
                         std::to_string(node.size()) + " items)");
  }
  if (last) {
    node[index] = entry.value;
    return;
  }
  assign(node[index], entry, i + 1, path, provenance);
}

}  // namespace

void apply_overrides(YAML::Node& root, std::span<const std::string> overrides, Provenance& provenance) {
  for (const std::string& text : overrides) {
    const Override entry = parse_override(text);
    assign(root, entry, 0, "", provenance);
    provenance.override_paths.push_back(entry.path);
  }
}

}  // namespace cosim::scenario::detail
