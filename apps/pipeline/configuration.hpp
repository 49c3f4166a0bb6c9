#pragma once
// The configuration a run uses, from where the CLI's `unwrap` and the library's façade take it: a
// YAML file, YAML text or the built-in configs/paper.yaml, then `section.key=value` overrides.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apps/pipeline/pipeline.hpp"

namespace fa {

struct ConfigurationSource {
  std::string yaml;                    //!< a whole configuration as text; empty: see `file`
  std::string file;                    //!< a YAML file; both empty: the built-in configs/paper.yaml
  std::vector<std::string> overrides;  //!< "section.key=value", applied in order
};

//! What messages call the source: the file, "configuration text", or the built-in's name.
std::string configuration_name(const ConfigurationSource& source);

//! The source's configuration with its overrides applied (not yet checked: see validate_config).
//! \throw ConfigError for a missing file, a YAML error, a bad override, or both yaml and file.
YAML::Node load_configuration(const ConfigurationSource& source);

//! UnwrapOptions for a run: the loaded configuration, the seed (`seed`, else the configuration's
//! `seed` key, else 1) and `strict`. \throw ConfigError naming the source.
UnwrapOptions make_unwrap_options(const ConfigurationSource& source, std::optional<std::uint64_t> seed, bool strict);

}  // namespace fa
