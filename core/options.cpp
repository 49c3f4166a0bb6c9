#include "core/options.hpp"

#include <algorithm>
#include <filesystem>

namespace fa {

OptionReader::OptionReader(YAML::Node node, std::string where)
    : node_(std::move(node)), where_(std::move(where)) {}

YAML::Node OptionReader::child(const std::string& key) {
  known_.push_back(key);
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return node_[key];
}

void OptionReader::finish() const {
  if (!node_ || node_.IsNull()) return;
  if (!node_.IsMap()) throw ConfigError(where_ + ": expected a map of options");
  for (const auto& entry : node_) {
    // YAML allows a map or a list as a key ("? [a, b]: 1"); as<std::string> would throw
    // YAML::TypedBadConversion, which no caller expects (found by the configuration fuzzer).
    if (!entry.first.IsScalar()) throw ConfigError(where_ + ": a key must be a name, not a map or a list");
    const std::string key = entry.first.as<std::string>();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::vector<std::string> valid = known_;
    std::sort(valid.begin(), valid.end());
    valid.erase(std::unique(valid.begin(), valid.end()), valid.end());
    std::string list;
    for (const std::string& k : valid) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError(where_ + ": unknown key '" + key + "'; valid keys: " + (list.empty() ? "(none)" : list));
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError(path + ": no such file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": YAML parse error: " + e.what());
  }
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment + "': expected key=value, e.g. segmenter.alpha=1.3");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set '" + assignment + "': value is not valid YAML: " + e.what());
  }
  std::vector<std::string> keys;
  for (size_t start = 0;;) {
    const size_t dot = path.find('.', start);
    keys.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // yaml-cpp's operator[] on a non-const node creates missing keys; walk with explicit copies so
  // that the assignment lands in `root` itself.
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next = chain.back()[keys[i]];
    if (next && next.IsScalar())
      throw ConfigError("--set '" + assignment + "': '" + keys[i] + "' is a value, not a section");
    chain.push_back(next);
  }
  YAML::Node& section = chain.back();
  // A new plug-in name starts its section afresh: the old plug-in's parameters mean nothing to the
  // new one (and its strict reader would reject them).
  if (keys.back() == "name" && keys.size() > 1 && section.IsMap()) {
    const YAML::Node old_name = static_cast<const YAML::Node&>(section)["name"];
    if (old_name && old_name.IsScalar() && value.IsScalar() && old_name.Scalar() != value.Scalar()) {
      std::vector<std::string> stale;
      for (const auto& entry : section) stale.push_back(entry.first.as<std::string>());
      for (const std::string& key : stale) section.remove(key);
    }
  }
  section[keys.back()] = value;
}

YAML::Node clone_yaml(const YAML::Node& node) { return YAML::Clone(node); }

}  // namespace fa
