#pragma once
// Reading plug-in parameters from YAML with strict keys: every option struct is filled through an
// OptionReader, and a key nobody read is an error that lists the valid ones. This keeps typos in
// experiment files from silently running the defaults.

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/errors.hpp"

namespace fa {

class OptionReader {
 public:
  //! `where` names the section in messages, e.g. "segmenter 'feature'".
  OptionReader(YAML::Node node, std::string where);

  //! Reads `key` into `value` when present; a value of the wrong type is a ConfigError.
  template <class T>
  void read(const std::string& key, T& value) {
    known_.push_back(key);
    if (!node_.IsMap() || !node_[key]) return;
    try {
      value = node_[key].as<T>();
    } catch (const YAML::Exception&) {
      throw ConfigError(where_ + ": key '" + key + "' has a value of the wrong type");
    }
  }

  //! Reads `key`, a name from `choices` (name → value), into `value` when present; any other name
  //! is a ConfigError that lists the valid ones.
  template <class T>
  void read_choice(const std::string& key, T& value, std::initializer_list<std::pair<const char*, T>> choices) {
    std::string name;
    read(key, name);
    if (!node_.IsMap() || !node_[key]) return;
    std::string valid;
    for (const auto& [choice, choice_value] : choices) {
      if (name == choice) {
        value = choice_value;
        return;
      }
      valid += (valid.empty() ? "" : ", ") + std::string(choice);
    }
    throw ConfigError(where_ + ": " + key + " must be one of " + valid + "; got '" + name + "'");
  }

  //! A nested section (possibly undefined) that is read by someone else, e.g. a sub-plug-in.
  YAML::Node child(const std::string& key);

  //! Marks a key as known without reading it here.
  void accept(const std::string& key) { known_.push_back(key); }

  //! Throws ConfigError if the node is not a map or has keys that were never read or accepted.
  void finish() const;

  const std::string& where() const { return where_; }

 private:
  YAML::Node node_;
  std::string where_;
  std::vector<std::string> known_;
};

//! Loads a YAML file; a missing file or a parse error is a ConfigError naming the file.
YAML::Node load_yaml_file(const std::string& path);

//! Applies "a.b.c=value" to `root` (value parsed as YAML), creating maps on the way. Setting a
//! section's `name` to a different plug-in clears the section's other keys first, so parameters
//! for the new plug-in go after its name ("packer.name=shelf" then "packer.gutter=4").
void apply_override(YAML::Node& root, const std::string& assignment);

//! A deep copy of `node` (yaml-cpp nodes alias by default).
YAML::Node clone_yaml(const YAML::Node& node);

}  // namespace fa
