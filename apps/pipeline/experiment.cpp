#include "apps/pipeline/experiment.hpp"

#include <fnmatch.h>
#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "apps/pipeline/default_config.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/errors.hpp"
#include "core/options.hpp"

namespace fa {
namespace {

//! A YAML scalar becomes a JSON number, boolean or null when it reads as one, a string otherwise.
nlohmann::json yaml_to_json(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& entry : node) object[entry.first.as<std::string>()] = yaml_to_json(entry.second);
    return object;
  }
  if (node.IsSequence()) {
    nlohmann::json array = nlohmann::json::array();
    for (const YAML::Node& item : node) array.push_back(yaml_to_json(item));
    return array;
  }
  if (!node.IsScalar()) return nullptr;
  const nlohmann::json parsed = nlohmann::json::parse(node.Scalar(), nullptr, /*allow_exceptions=*/false);
  return parsed.is_discarded() || parsed.is_object() || parsed.is_array() ? nlohmann::json(node.Scalar()) : parsed;
}

namespace fs = std::filesystem;

bool is_glob(const std::string& pattern) {
  return pattern.find_first_of("*?[{") != std::string::npos;
}

std::string resolve(const fs::path& base_dir, const std::string& path) {
  const fs::path p(path);
  return (p.is_absolute() ? p : base_dir / p).lexically_normal().string();
}

//! The files a `meshes` entry names: a glob must match at least one regular file, a plain path
//! must exist.
std::vector<std::string> expand_mesh_entry(const std::string& where, const fs::path& base_dir,
                                           const std::string& entry) {
  const std::string pattern = resolve(base_dir, entry);
  std::vector<std::string> files;
  // The error_code overloads: a name the system refuses (too long, say) is not a file, rather than
  // a filesystem_error no caller expects (found by the experiment fuzzer).
  std::error_code error;
  if (!is_glob(entry)) {
    if (!fs::is_regular_file(pattern, error))
      throw ConfigError(where + ": mesh '" + entry + "' (" + pattern + ") is not a file");
    files.push_back(pattern);
    return files;
  }
  glob_t matches{};
  const int status = glob(pattern.c_str(), GLOB_BRACE | GLOB_TILDE, nullptr, &matches);
  if (status == 0) {
    for (size_t i = 0; i < matches.gl_pathc; ++i)
      if (fs::is_regular_file(matches.gl_pathv[i], error)) files.emplace_back(matches.gl_pathv[i]);
  }
  globfree(&matches);
  if (status != 0 && status != GLOB_NOMATCH)
    throw ConfigError(where + ": mesh pattern '" + entry + "' could not be expanded (" + pattern + ")");
  if (files.empty())
    throw ConfigError(where + ": mesh pattern '" + entry + "' matches no file (" + pattern + ")");
  return files;
}

std::vector<std::string> read_string_list(const YAML::Node& node, const std::string& where) {
  std::vector<std::string> list;
  if (!node) return list;
  if (node.IsScalar()) return {node.as<std::string>()};
  if (!node.IsSequence()) throw ConfigError(where + ": expected a string or a list of strings");
  for (const YAML::Node& item : node) {
    if (!item.IsScalar()) throw ConfigError(where + ": expected a string or a list of strings");
    list.push_back(item.as<std::string>());
  }
  return list;
}

//! `value` as one line of YAML, so that it can go through apply_override's "key=value" form.
std::string yaml_one_line(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

void check_override_key(const std::string& key, const std::string& where) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos)
    throw ConfigError(where + ": '" + key + "' is not a dotted configuration key");
  if (key == "seed") throw ConfigError(where + ": 'seed' is set per run; list the seeds under 'seeds'");
}

std::vector<std::pair<std::string, YAML::Node>> read_overrides(const YAML::Node& node,
                                                               const std::string& where) {
  std::vector<std::pair<std::string, YAML::Node>> overrides;
  if (!node || node.IsNull()) return overrides;
  if (!node.IsMap()) throw ConfigError(where + ": expected a map of dotted keys to values");
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    check_override_key(key, where);
    overrides.emplace_back(key, entry.second);
  }
  return overrides;
}

//! A plug-in given by its name alone ("packer: grid") becomes {name: grid} when a dotted key
//! reaches into it ("packer.gutter"), as the registries read either form.
void expand_named_sections(YAML::Node& config, const std::string& key) {
  YAML::Node node = config;
  for (size_t start = 0, dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
    const std::string section = key.substr(start, dot - start);
    if (!node.IsMap()) return;
    const YAML::Node& lookup = node;  // const: a lookup must not add the key
    YAML::Node child = lookup[section];
    if (!child) return;  // apply_override creates the missing sections
    if (child.IsScalar()) {
      YAML::Node named(YAML::NodeType::Map);
      named["name"] = child.Scalar();
      node[section] = named;
      child.reset(named);
    }
    node.reset(child);
  }
}

void apply_overrides(YAML::Node& config, const std::vector<std::pair<std::string, YAML::Node>>& overrides,
                     const std::string& where) {
  for (const auto& [key, value] : overrides) {
    expand_named_sections(config, key);
    try {
      apply_override(config, key + "=" + yaml_one_line(value));
    } catch (const ConfigError& e) {
      throw ConfigError(where + ": " + e.what());
    }
  }
}

//! A `sweep` entry: one variant per combination of the listed values, keys in file order.
std::vector<ExperimentVariant> expand_sweep(const YAML::Node& sweep, const std::string& where) {
  if (!sweep.IsMap() || sweep.size() == 0)
    throw ConfigError(where + ": 'sweep' expects a map of dotted keys to lists of values");
  std::vector<ExperimentVariant> variants{ExperimentVariant{}};
  for (const auto& entry : sweep) {
    const std::string key = entry.first.as<std::string>();
    check_override_key(key, where);
    if (!entry.second.IsSequence() || entry.second.size() == 0)
      throw ConfigError(where + ": sweep key '" + key + "' needs a non-empty list of values");
    std::vector<ExperimentVariant> next;
    for (const ExperimentVariant& partial : variants) {
      for (const YAML::Node& value : entry.second) {
        ExperimentVariant variant = partial;
        variant.name += (variant.name.empty() ? "" : ",") + key + "=" + yaml_one_line(value);
        variant.overrides.emplace_back(key, value);
        next.push_back(std::move(variant));
      }
    }
    variants = std::move(next);
  }
  return variants;
}

std::vector<ExperimentVariant> read_variants(const YAML::Node& node, const std::string& where) {
  if (!node) return {ExperimentVariant{"base", {}}};
  if (!node.IsSequence() || node.size() == 0)
    throw ConfigError(where + ": 'variants' expects a non-empty list");
  std::vector<ExperimentVariant> variants;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string item_where = where + ": variants[" + std::to_string(i) + "]";
    OptionReader item(node[i], item_where);
    std::string name;
    item.read("name", name);
    const YAML::Node set = item.child("set");
    const YAML::Node sweep = item.child("sweep");
    item.finish();
    if (sweep) {
      if (!name.empty() || set) throw ConfigError(item_where + ": a 'sweep' entry takes no 'name' or 'set'");
      for (ExperimentVariant& variant : expand_sweep(sweep, item_where))
        variants.push_back(std::move(variant));
      continue;
    }
    if (name.empty()) throw ConfigError(item_where + ": a variant needs a 'name' (or is a 'sweep')");
    variants.push_back({name, read_overrides(set, item_where + " 'set'")});
  }
  std::set<std::string> names;
  for (const ExperimentVariant& variant : variants) {
    if (variant.name.find('|') != std::string::npos)
      throw ConfigError(where + ": variant name '" + variant.name + "' contains '|'");
    if (!names.insert(variant.name).second)
      throw ConfigError(where + ": two variants are named '" + variant.name + "'");
  }
  return variants;
}

}  // namespace

Experiment load_experiment(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const fs::path base_dir = fs::absolute(fs::path(path)).parent_path();
  Experiment experiment;
  experiment.path = path;
  experiment.name = fs::path(path).stem().string();

  OptionReader reader(root, path);
  reader.read("name", experiment.name);
  reader.read("description", experiment.description);
  std::string config;
  reader.read("config", config);
  const YAML::Node set = reader.child("set");
  const YAML::Node meshes = reader.child("meshes");
  const YAML::Node exclude = reader.child("exclude");
  const YAML::Node variants = reader.child("variants");
  const YAML::Node seeds = reader.child("seeds");
  reader.read("repetitions", experiment.repetitions);
  reader.read("timeout", experiment.timeout_seconds);
  reader.read("layout", experiment.layout);
  reader.finish();

  if (!config.empty()) experiment.config_path = resolve(base_dir, config);
  try {
    experiment.base_config =
        clone_yaml(experiment.config_path.empty() ? YAML::Load(std::string(kDefaultConfigYaml))
                                                  : load_yaml_file(experiment.config_path));
  } catch (const ConfigError& e) {
    // The base configuration's own message names only that file; say which experiment wants it.
    throw ConfigError(path + ": 'config': " + e.what());
  }
  apply_overrides(experiment.base_config, read_overrides(set, path + ": 'set'"), path + ": 'set'");

  if (!meshes) throw ConfigError(path + ": 'meshes' is missing (a list of mesh files or globs)");
  const std::vector<std::string> entries = read_string_list(meshes, path + ": 'meshes'");
  if (entries.empty()) throw ConfigError(path + ": 'meshes' is empty");
  const std::vector<std::string> excluded = read_string_list(exclude, path + ": 'exclude'");
  std::set<std::string> files;
  for (size_t i = 0; i < entries.size(); ++i) {
    for (const std::string& file :
         expand_mesh_entry(path + ": meshes[" + std::to_string(i) + "]", base_dir, entries[i])) {
      const std::string name = fs::path(file).filename().string();
      const bool drop = std::any_of(excluded.begin(), excluded.end(), [&](const std::string& pattern) {
        return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
      });
      if (!drop) files.insert(file);
    }
  }
  if (files.empty()) throw ConfigError(path + ": 'exclude' drops every mesh");
  experiment.meshes.assign(files.begin(), files.end());

  experiment.variants = read_variants(variants, path);
  if (!seeds) {
    experiment.seeds = {1};
  } else {
    try {
      experiment.seeds = seeds.IsSequence() ? seeds.as<std::vector<std::uint64_t>>()
                                            : std::vector<std::uint64_t>{seeds.as<std::uint64_t>()};
    } catch (const YAML::Exception&) {
      throw ConfigError(path + ": 'seeds' expects a list of non-negative integers");
    }
    if (experiment.seeds.empty()) throw ConfigError(path + ": 'seeds' is empty");
  }
  if (experiment.repetitions < 1) throw ConfigError(path + ": 'repetitions' must be at least 1");
  if (experiment.timeout_seconds < 0) throw ConfigError(path + ": 'timeout' must not be negative");

  for (const ExperimentVariant& variant : experiment.variants) {
    const std::string where = path + ": variant '" + variant.name + "'";
    YAML::Node config_of_variant = clone_yaml(experiment.base_config);
    apply_overrides(config_of_variant, variant.overrides, where);
    try {
      validate_config(config_of_variant);
    } catch (const ConfigError& e) {
      throw ConfigError(where + ": " + e.what());
    }
  }
  return experiment;
}

std::vector<ExperimentRun> expand_runs(const Experiment& experiment) {
  const fs::path base_dir = fs::absolute(fs::path(experiment.path)).parent_path();
  std::vector<ExperimentRun> runs;
  for (const std::string& mesh : experiment.meshes) {
    const std::string label = fs::path(mesh).lexically_relative(base_dir).string();
    for (int v = 0; v < static_cast<int>(experiment.variants.size()); ++v)
      for (const std::uint64_t seed : experiment.seeds)
        for (int r = 0; r < experiment.repetitions; ++r) {
          ExperimentRun run;
          run.index = static_cast<int>(runs.size());
          run.mesh = mesh;
          run.variant = v;
          run.seed = seed;
          run.repetition = r;
          run.id = label + "|" + experiment.variants[v].name + "|seed=" + std::to_string(seed) +
                   "|rep=" + std::to_string(r);
          runs.push_back(std::move(run));
        }
  }
  return runs;
}

std::vector<ExperimentRun> select_shard(const std::vector<ExperimentRun>& runs, int shard, int count) {
  if (count < 1 || shard < 0 || shard >= count)
    throw ConfigError("shard " + std::to_string(shard) + "/" + std::to_string(count) +
                      ": expected i/n with 0 <= i < n");
  std::vector<ExperimentRun> selected;
  for (size_t k = static_cast<size_t>(shard); k < runs.size(); k += static_cast<size_t>(count))
    selected.push_back(runs[k]);
  return selected;
}

YAML::Node run_config(const Experiment& experiment, const ExperimentRun& run) {
  YAML::Node config = clone_yaml(experiment.base_config);
  const ExperimentVariant& variant = experiment.variants.at(static_cast<size_t>(run.variant));
  apply_overrides(config, variant.overrides, experiment.path + ": variant '" + variant.name + "'");
  config["seed"] = run.seed;
  return config;
}

nlohmann::json run_description(const Experiment& experiment, const ExperimentRun& run) {
  const ExperimentVariant& variant = experiment.variants.at(static_cast<size_t>(run.variant));
  nlohmann::json overrides = nlohmann::json::object();
  for (const auto& [key, value] : variant.overrides) overrides[key] = yaml_to_json(value);
  return {{"experiment", experiment.name},
          {"run", run.id},
          {"index", run.index},
          {"mesh", run.mesh},
          {"model", std::filesystem::path(run.mesh).stem().string()},
          {"variant", variant.name},
          {"layout", experiment.layout},
          {"overrides", overrides},
          {"seed", run.seed},
          {"repetition", run.repetition},
          {"version", FEATUREATLAS_VERSION}};
}

}  // namespace fa
