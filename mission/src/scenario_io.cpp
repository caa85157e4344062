// Scenario files: parsing with file references and path resolution, validation, formatting.
#include "marsupial/mission/scenario_io.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/reference_queries.hpp"

#include "yaml_document.hpp"
#include "yaml_fields.hpp"

namespace marsupial {
namespace {

namespace fs = std::filesystem;

/// A `file` (and `key`) reference inside block `block`, removed from the node once read.
struct Reference {
  fs::path file;
  std::string key;
  YAML::Node key_node;
};

std::optional<Reference> TakeReference(YAML::Node block,
                                       const std::string& block_name,
                                       bool needs_key,
                                       const fs::path& base_dir,
                                       detail::YamlReader& reader) {
  if (!block.IsMap()) return std::nullopt;
  const YAML::Node file = block["file"];
  const YAML::Node key = block["key"];
  if (!file.IsDefined() && !key.IsDefined()) return std::nullopt;
  if (!needs_key && key.IsDefined()) {
    reader.Fail(key, block_name + ".key", "unknown key (the workspace file has one box)");
  }
  if (!file.IsDefined()) reader.Fail(key, block_name + ".key", "needs " + block_name + ".file");
  if (!file.IsScalar() || file.Scalar().empty()) {
    reader.Fail(file, block_name + ".file", "must be a file path");
  }
  if (needs_key && !key.IsDefined()) {
    reader.Fail(file, block_name + ".file", "needs " + block_name + ".key");
  }
  if (needs_key && (!key.IsScalar() || key.Scalar().empty())) {
    reader.Fail(key, block_name + ".key", "must be an entry name");
  }
  Reference reference;
  reference.file = detail::ResolvePath(base_dir, file.Scalar());
  reader.RecordLine(block_name + ".file", detail::LineOf(file));
  if (needs_key) {
    reference.key = key.Scalar();
    reference.key_node = key;
    const std::vector<std::string> keys = ListReferenceKeys(reference.file);
    if (std::find(keys.begin(), keys.end(), reference.key) == keys.end()) {
      std::string list;
      for (const std::string& name : keys) list += (list.empty() ? "" : ", ") + name;
      reader.Fail(
          key, block_name + ".key", "not in " + reference.file.string() + " (" + list + ")");
    }
  }
  block.remove("file");
  block.remove("key");
  return reference;
}

void ResolveMapPath(const fs::path& base_dir, std::string& path, bool may_be_builtin) {
  if (path.empty()) return;
  if (may_be_builtin && path.starts_with(MapConfig::kBuiltinPrefix)) return;
  path = detail::ResolvePath(base_dir, path).string();
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const fs::path& source) {
  const std::string source_name = source.string();
  YAML::Node root = detail::ParseYaml(yaml_text, source_name);
  detail::YamlReader reader(source_name);
  const fs::path base_dir = source.parent_path();

  Scenario scenario;
  if (!root.IsNull() && !root.IsMap()) reader.Fail(root, "(document)", "must be a map of blocks");
  if (root.IsMap()) {
    // Start, goal and workspace may come from the reference query files; keys given in the
    // block override the file's values.
    if (const auto start = TakeReference(root["start"], "start", true, base_dir, reader)) {
      scenario.start = LoadReferenceStart(start->file, start->key);
    }
    if (const auto goal = TakeReference(root["goal"], "goal", true, base_dir, reader)) {
      scenario.goal.p_WA = LoadReferenceGoal(goal->file, goal->key).p_WA;
    }
    if (const auto workspace =
            TakeReference(root["workspace"], "workspace", false, base_dir, reader)) {
      scenario.workspace = LoadReferenceWorkspace(workspace->file);
    }
    reader.ReadStruct(root, "", scenario);
  }

  ResolveMapPath(base_dir, scenario.map.path, true);
  ResolveMapPath(base_dir, scenario.map.traversability_path, false);
  ResolveMapPath(base_dir, scenario.map.obstacles_path, false);

  try {
    scenario.Validate();
  } catch (const InputError& error) {
    throw error.WithSource(source_name, reader.LineOfField(error.field()));
  }
  return scenario;
}

Scenario LoadScenario(const fs::path& path) {
  return ParseScenario(detail::ReadTextFile(path), path);
}

std::string FormatScenario(const Scenario& scenario) {
  YAML::Emitter out;
  out.SetIndent(2);
  detail::YamlWriter(out).WriteStruct(scenario);
  return "# marsupial scenario, fully resolved (schema: docs/scenario.md)\n" +
         std::string(out.c_str()) + "\n";
}

void SetScenarioField(Scenario& scenario, const std::string& path, const std::string& value_yaml) {
  YAML::Node value;
  try {
    value = YAML::Load(value_yaml);
  } catch (const YAML::Exception& error) {
    throw InputError(path, value_yaml, "invalid YAML: " + error.msg);
  }
  // The dotted path as nested maps around the value, read as a scenario file would be.
  std::vector<std::string> parts;
  for (std::size_t begin = 0;;) {
    const std::size_t dot = path.find('.', begin);
    parts.push_back(path.substr(begin, dot - begin));
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  YAML::Node node = value;
  for (auto part = parts.rbegin(); part != parts.rend(); ++part) {
    YAML::Node block(YAML::NodeType::Map);
    block[*part] = node;
    node = block;
  }
  detail::YamlReader("").ReadStruct(node, "", scenario);
}

void SaveScenario(const fs::path& path, const Scenario& scenario) {
  WriteFileAtomically(path, FormatScenario(scenario));
}

}  // namespace marsupial
