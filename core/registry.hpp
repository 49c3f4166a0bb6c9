#pragma once
// Name → factory registries, so that a YAML file selects the implementation of each plug-in
// interface (Segmenter, StretchMetric, Optimizer, Parameterizer, Packer) and its parameters.
// A program may add its own plug-ins (examples/custom_metric) while other threads create
// instances, so every access to the map holds the registry's lock; a factory runs outside it.

#include <functional>
#include <map>
#include <memory>
#include <mutex>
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

  //! Adds (or replaces) the plug-in called `name`.
  void add(const std::string& name, std::string description, Factory factory) {
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_[name] = {std::move(description), std::move(factory)};
  }

  bool contains(const std::string& name) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return entries_.count(name) > 0;
  }

  std::vector<std::string> names() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> result;
    for (const auto& [name, entry] : entries_) result.push_back(name);
    return result;
  }

  std::string description(const std::string& name) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return entries_.at(name).description;
  }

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
      const std::lock_guard<std::mutex> lock(mutex_);
      throw ConfigError(kind + ": expected a name or a map with a 'name' key; valid names: " + joined_names());
    }
    Factory factory;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      const auto it = entries_.find(name);
      if (it == entries_.end())
        throw ConfigError("unknown " + kind + " '" + name + "'; valid names: " + joined_names());
      factory = it->second.factory;
    }
    OptionReader options(node.IsMap() ? node : YAML::Node(YAML::NodeType::Map), kind + " '" + name + "'");
    options.accept("name");
    std::unique_ptr<Interface> instance = factory(options);
    options.finish();
    return instance;
  }

 private:
  struct Entry {
    std::string description;
    Factory factory;
  };

  // \pre the lock is held.
  std::string joined_names() const {
    std::string list;
    for (const auto& [name, entry] : entries_) list += (list.empty() ? "" : ", ") + name;
    return list.empty() ? "(none registered)" : list;
  }

  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace fa
