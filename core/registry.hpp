#pragma once
// Name → factory registries, so that a YAML file selects the implementation of each plug-in
// interface (Segmenter, StretchMetric, Optimizer, Parameterizer, Packer) and its parameters.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/errors.hpp"
#include "core/options.hpp"

namespace fa {

template <class Interface>
class Registry {
 public:
  //! Builds an instance from its parameters; reads them through the OptionReader.
  using Factory = std::function<std::unique_ptr<Interface>(OptionReader& options)>;

  static Registry& instance() {
    static Registry registry;
    return registry;
  }

  void add(const std::string& name, std::string description, Factory factory) {
    entries_[name] = {std::move(description), std::move(factory)};
  }

  bool contains(const std::string& name) const { return entries_.count(name) > 0; }

  std::vector<std::string> names() const {
    std::vector<std::string> result;
    for (const auto& [name, entry] : entries_) result.push_back(name);
    return result;
  }

  std::string description(const std::string& name) const { return entries_.at(name).description; }

  //! `node` is either a plain name ("feature") or a map with a `name` key and the parameters.
  //! `kind` names the interface in messages ("segmenter"). Unknown names and keys are errors
  //! that list the valid ones.
  std::unique_ptr<Interface> create(const YAML::Node& node, const std::string& kind) const {
    std::string name;
    if (node && node.IsScalar()) {
      name = node.as<std::string>();
    } else if (node && node.IsMap() && node["name"]) {
      name = node["name"].as<std::string>();
    } else {
      throw ConfigError(kind + ": expected a name or a map with a 'name' key; valid names: " + joined_names());
    }
    const auto it = entries_.find(name);
    if (it == entries_.end())
      throw ConfigError("unknown " + kind + " '" + name + "'; valid names: " + joined_names());
    OptionReader options(node.IsMap() ? node : YAML::Node(YAML::NodeType::Map), kind + " '" + name + "'");
    options.accept("name");
    std::unique_ptr<Interface> instance = it->second.factory(options);
    options.finish();
    return instance;
  }

 private:
  struct Entry {
    std::string description;
    Factory factory;
  };

  std::string joined_names() const {
    std::string list;
    for (const auto& [name, entry] : entries_) list += (list.empty() ? "" : ", ") + name;
    return list.empty() ? "(none registered)" : list;
  }

  std::map<std::string, Entry> entries_;
};

}  // namespace fa
