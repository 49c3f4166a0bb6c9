#include "apps/pipeline/configuration.hpp"

#include "apps/pipeline/default_config.hpp"
#include "core/errors.hpp"
#include "core/options.hpp"

namespace fa {

std::string configuration_name(const ConfigurationSource& source) {
  if (!source.file.empty()) return source.file;
  if (!source.yaml.empty()) return "configuration text";
  return std::string(kDefaultConfigName);
}

YAML::Node load_configuration(const ConfigurationSource& source) {
  if (!source.yaml.empty() && !source.file.empty())
    throw ConfigError("give the configuration as text or as a file, not both (file: " + source.file + ")");
  YAML::Node config;
  if (!source.file.empty()) {
    config = load_yaml_file(source.file);
  } else {
    try {
      config = YAML::Load(source.yaml.empty() ? std::string(kDefaultConfigYaml) : source.yaml);
    } catch (const YAML::Exception& e) {
      throw ConfigError(configuration_name(source) + ": YAML parse error: " + e.what());
    }
  }
  for (const std::string& assignment : source.overrides) apply_override(config, assignment);
  return config;
}

UnwrapOptions make_unwrap_options(const ConfigurationSource& source, std::optional<std::uint64_t> seed, bool strict) {
  UnwrapOptions options;
  options.strict = strict;
  options.config = load_configuration(source);
  try {
    if (seed) {
      options.seed = *seed;
    } else if (options.config.IsMap() && options.config["seed"]) {
      options.seed = options.config["seed"].as<std::uint64_t>();
    }
  } catch (const YAML::Exception& e) {
    throw ConfigError(configuration_name(source) + ": seed: " + e.what());
  }
  return options;
}

}  // namespace fa
