// Campaign files: the top-level keys, the base blocks, the maps and the configurations.
#include "marsupial/campaign/campaign_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/reference_queries.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/builtin_scenario.hpp"

namespace marsupial::campaign {
namespace {

// "a.b", or "b" when `a` is empty.
std::string Dotted(const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  std::string out = a;
  out += '.';
  out += b;
  return out;
}

namespace fs = std::filesystem;

constexpr std::uint64_t kMinMemoryMib = 64;

int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string TextOf(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsNull()) return "null";
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::string List(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

// Names that are also folder names: letters, digits, '_', '-' and '.'.
bool IsFolderName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.';
  });
}

// Reads the campaign document, failing with the file, line, field, value and rule.
class Reader {
 public:
  Reader(std::string source, fs::path data_dir)
      : source_(std::move(source)), data_dir_(std::move(data_dir)) {}

  Campaign Read(const YAML::Node& root) {
    Campaign campaign;
    campaign.source = source_;
    if (root.IsNull()) Fail(root, "(document)", "must be a map with configurations");
    if (!root.IsMap()) Fail(root, "(document)", "must be a map of keys");
    CheckKeys(root,
              "",
              {"base", "configurations", "fly", "keep", "limits", "maps", "seeds", "time_limit"});
    if (root["time_limit"]) {
      campaign.time_limit_s = Number(root["time_limit"], "time_limit");
      if (campaign.time_limit_s <= 0.0) Fail(root["time_limit"], "time_limit", "must be > 0");
    }
    if (root["fly"]) campaign.fly = Bool(root["fly"], "fly");
    if (root["keep"]) campaign.keep = Named<Keep>(root["keep"], "keep");
    if (root["seeds"]) campaign.seeds = Seeds(root["seeds"]);
    if (root["limits"]) campaign.limits = Limits(root["limits"]);
    if (root["base"]) campaign.base = Base(root["base"]);
    campaign.base.planner.time_limit_s = campaign.time_limit_s;
    campaign.maps = root["maps"] ? Maps(root["maps"]) : DefaultMaps();
    if (!root["configurations"]) {
      throw InputError(source_, 0, "configurations", "", "is required (at least one)");
    }
    campaign.configurations = Configurations(root["configurations"], campaign.base);
    return campaign;
  }

 private:
  [[noreturn]] void Fail(const YAML::Node& node,
                         const std::string& field,
                         const std::string& rule) const {
    throw InputError(source_, LineOf(node), field, TextOf(node), rule);
  }

  void CheckKeys(const YAML::Node& map,
                 const std::string& prefix,
                 const std::set<std::string>& known) {
    std::set<std::string> seen;
    for (const auto& entry : map) {
      const std::string key = TextOf(entry.first);
      const std::string field = Dotted(prefix, key);
      if (!seen.insert(key).second) {
        throw InputError(source_, LineOf(entry.first), field, "", "is given twice");
      }
      if (!known.contains(key)) {
        throw InputError(source_,
                         LineOf(entry.first),
                         field,
                         "",
                         "unknown key (expected one of " +
                             List(std::vector<std::string>(known.begin(), known.end())) + ")");
      }
    }
  }

  double Number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(node, field, "must be a number");
    const std::string& text = node.Scalar();
    double value = 0.0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
      Fail(node, field, "must be a number");
    }
    if (!std::isfinite(value)) Fail(node, field, "must be a finite number");
    return value;
  }

  std::uint64_t Whole(const YAML::Node& node, const std::string& field) const {
    std::uint64_t value = 0;
    const std::string text = node.IsScalar() ? node.Scalar() : std::string();
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size()) {
      Fail(node, field, "must be an integer >= 0");
    }
    return value;
  }

  bool Bool(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar() || (node.Scalar() != "true" && node.Scalar() != "false")) {
      Fail(node, field, "must be true or false");
    }
    return node.Scalar() == "true";
  }

  std::string Name(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar() || !IsFolderName(node.Scalar())) {
      Fail(node, field, "must be a name of letters, digits, '_', '-' and '.'");
    }
    return node.Scalar();
  }

  template <class E>
  E Named(const YAML::Node& node, const std::string& field) const {
    const std::optional<E> value =
        node.IsScalar() ? EnumFromName<E>(node.Scalar()) : std::optional<E>();
    if (!value) Fail(node, field, EnumRule<E>());
    return *value;
  }

  std::vector<std::uint64_t> Seeds(const YAML::Node& node) {
    if (!node.IsSequence() || node.size() == 0) {
      Fail(node, "seeds", "must be a non-empty list of integers >= 0");
    }
    std::vector<std::uint64_t> seeds;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string field = "seeds[" + std::to_string(i) + "]";
      const std::uint64_t seed = Whole(node[i], field);
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) {
        Fail(node[i], field, "is given twice");
      }
      seeds.push_back(seed);
    }
    return seeds;
  }

  TaskLimits Limits(const YAML::Node& node) {
    if (!node.IsMap()) Fail(node, "limits", "must be a map of task_time, memory");
    CheckKeys(node, "limits", {"memory", "task_time"});
    TaskLimits limits;
    if (node["task_time"]) {
      limits.wall_time_s = Number(node["task_time"], "limits.task_time");
      if (limits.wall_time_s < 0.0) Fail(node["task_time"], "limits.task_time", "must be >= 0");
    }
    if (node["memory"]) {
      limits.memory_mib = Whole(node["memory"], "limits.memory");
      if (limits.memory_mib < kMinMemoryMib) {
        Fail(node["memory"], "limits.memory", "must be >= " + std::to_string(kMinMemoryMib));
      }
    }
    return limits;
  }

  // Every scalar or sequence below `node` as a dotted key and its YAML value, with its line.
  void Flatten(const YAML::Node& node,
               const std::string& prefix,
               std::vector<std::pair<std::string, YAML::Node>>& leaves) {
    if (!node.IsMap()) {
      leaves.emplace_back(prefix, node);
      return;
    }
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string key = TextOf(entry.first);
      const std::string path = Dotted(prefix, key);
      if (!seen.insert(key).second) {
        throw InputError(source_, LineOf(entry.first), path, "", "is given twice");
      }
      Flatten(entry.second, path, leaves);
    }
  }

  // Applies `leaves` to `scenario`, errors naming `field_prefix` and each leaf's line.
  void Apply(const std::vector<std::pair<std::string, YAML::Node>>& leaves,
             const std::string& field_prefix,
             Scenario& scenario) {
    for (const auto& [path, node] : leaves) {
      try {
        SetScenarioField(scenario, path, YAML::Dump(node));
      } catch (const InputError& error) {
        throw error.WithFieldPrefix(field_prefix).WithSource(source_, LineOf(node));
      }
    }
  }

  // Validates `scenario`, naming the line of the leaf (or its enclosing block) that set a field.
  void Validate(const Scenario& scenario,
                const std::vector<std::pair<std::string, YAML::Node>>& leaves,
                const std::string& field_prefix,
                int fallback_line) {
    try {
      scenario.Validate();
    } catch (const InputError& error) {
      int line = fallback_line;
      for (const auto& [path, node] : leaves) {
        if (path == error.field() || error.field().starts_with(path + ".")) line = LineOf(node);
      }
      throw error.WithFieldPrefix(field_prefix).WithSource(source_, line);
    }
  }

  Scenario Base(const YAML::Node& node) {
    if (!node.IsMap()) Fail(node, "base", "must be a map of scenario blocks");
    CheckKeys(node, "base", {"eval", "optimizer", "planner", "robot", "sim", "tether"});
    std::vector<std::pair<std::string, YAML::Node>> leaves;
    Flatten(node, "", leaves);
    Scenario base;
    for (const auto& [path, value] : leaves) {
      if (path == "planner.time_limit") {
        Fail(value, "base.planner.time_limit", "is set by the campaign's time_limit");
      }
    }
    Apply(leaves, "base", base);
    Validate(base, leaves, "base", LineOf(node));
    return base;
  }

  std::vector<CampaignMap> DefaultMaps() {
    std::vector<CampaignMap> maps;
    if (!data_dir_.empty()) maps = DataFolderMaps(data_dir_);
    for (const std::string& name : maps::BuiltinWorldNames()) maps.push_back(BuiltinMap(name));
    return maps;
  }

  static CampaignMap BuiltinMap(const std::string& name) {
    CampaignMap map;
    map.name = name;
    map.scenario = pipeline::BuiltinScenario(name);
    map.queries.push_back(
        {.name = "builtin", .start = map.scenario.start, .goal = map.scenario.goal});
    return map;
  }

  CampaignMap NamedMap(const YAML::Node& node, const std::string& field) {
    const std::string name = Name(node, field);
    const std::vector<std::string> builtins = maps::BuiltinWorldNames();
    if (std::find(builtins.begin(), builtins.end(), name) != builtins.end()) {
      return BuiltinMap(name);
    }
    if (data_dir_.empty()) {
      Fail(node,
           field,
           "is not a built-in world (" + List(builtins) + ") and no data folder was given");
    }
    std::vector<std::string> names = builtins;
    for (const std::string& data_map : DataFolderMapNames(data_dir_)) {
      if (data_map == name) return LoadDataFolderMap(data_dir_, name);
      names.push_back(data_map);
    }
    Fail(node,
         field,
         "is not a built-in world nor a map of " + data_dir_.string() + " (" + List(names) + ")");
  }

  CampaignMap MapEntry(const YAML::Node& node, const std::string& field) {
    if (node.IsScalar()) return NamedMap(node, field);
    if (!node.IsMap()) Fail(node, field, "must be a map name or a map of name, fly, queries");
    CheckKeys(node, field, {"fly", "name", "queries"});
    if (!node["name"]) Fail(node, field + ".name", "is required");
    CampaignMap map = NamedMap(node["name"], field + ".name");
    if (node["fly"]) map.fly = Bool(node["fly"], field + ".fly");
    if (const YAML::Node queries = node["queries"]) {
      if (!queries.IsSequence() || queries.size() == 0) {
        Fail(queries, field + ".queries", "must be a non-empty list of query names");
      }
      std::vector<Query> chosen;
      for (std::size_t i = 0; i < queries.size(); ++i) {
        const std::string item = field + ".queries[" + std::to_string(i) + "]";
        const std::string name = Name(queries[i], item);
        const auto found = std::find_if(
            map.queries.begin(), map.queries.end(), [&](const Query& q) { return q.name == name; });
        if (found == map.queries.end()) {
          std::vector<std::string> names;
          for (const Query& q : map.queries) names.push_back(q.name);
          Fail(queries[i], item, "is not a query of " + map.name + " (" + List(names) + ")");
        }
        if (std::any_of(
                chosen.begin(), chosen.end(), [&](const Query& q) { return q.name == name; })) {
          Fail(queries[i], item, "is given twice");
        }
        chosen.push_back(*found);
      }
      map.queries = std::move(chosen);
    }
    return map;
  }

  std::vector<CampaignMap> Maps(const YAML::Node& node) {
    if (!node.IsSequence() || node.size() == 0) Fail(node, "maps", "must be a non-empty list");
    std::vector<CampaignMap> maps;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string field = "maps[" + std::to_string(i) + "]";
      CampaignMap map = MapEntry(node[i], field);
      if (std::any_of(
              maps.begin(), maps.end(), [&](const CampaignMap& m) { return m.name == map.name; })) {
        Fail(node[i], field, "is given twice");
      }
      maps.push_back(std::move(map));
    }
    return maps;
  }

  PlannerSetup Configuration(const YAML::Node& node, const std::string& field, Scenario scenario) {
    if (!node.IsMap()) Fail(node, field, "must be a map of name, planner, set, fly");
    CheckKeys(node, field, {"fly", "name", "planner", "set"});
    if (!node["name"]) Fail(node, field + ".name", "is required");
    if (!node["planner"]) Fail(node, field + ".planner", "is required");
    PlannerSetup setup;
    setup.name = Name(node["name"], field + ".name");
    setup.planner = Named<PlannerKind>(node["planner"], field + ".planner");
    if (node["fly"]) setup.fly = Bool(node["fly"], field + ".fly");
    scenario.planner.planner = setup.planner;
    std::vector<std::pair<std::string, YAML::Node>> leaves;
    if (const YAML::Node set = node["set"]) {
      if (!set.IsMap())
        Fail(set, field + ".set", "must be a map of planner.* and optimizer.* keys");
      Flatten(set, "", leaves);
      for (const auto& [path, value] : leaves) {
        const std::string key = Dotted(Dotted(field, "set"), path);
        if (!path.starts_with("planner.") && !path.starts_with("optimizer.")) {
          Fail(value, key, "only planner.* and optimizer.* keys may be set");
        }
        if (path == "planner.planner") Fail(value, key, "is set by " + field + ".planner");
        if (path == "planner.time_limit") Fail(value, key, "is set by the campaign's time_limit");
        setup.overrides.emplace_back(path, TextOf(value));
      }
      Apply(leaves, field + ".set", scenario);
    }
    Validate(scenario, leaves, field + ".set", LineOf(node));
    setup.planner_config = scenario.planner;
    setup.optimizer_config = scenario.optimizer;
    return setup;
  }

  std::vector<PlannerSetup> Configurations(const YAML::Node& node, const Scenario& base) {
    if (!node.IsSequence() || node.size() == 0) {
      Fail(node, "configurations", "must be a non-empty list");
    }
    std::vector<PlannerSetup> setups;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string field = "configurations[" + std::to_string(i) + "]";
      PlannerSetup setup = Configuration(node[i], field, base);
      if (std::any_of(setups.begin(), setups.end(), [&](const PlannerSetup& s) {
            return s.name == setup.name;
          })) {
        Fail(node[i]["name"], field + ".name", "is given twice (names must be unique)");
      }
      setups.push_back(std::move(setup));
    }
    return setups;
  }

  std::string source_;
  fs::path data_dir_;
};

std::string ReadText(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path.string(), 0, "", "", "is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The map file of data map `name`: maps/<name>.bt or of its longest '_'-prefix that has one.
std::optional<fs::path> DataMapFile(const fs::path& data_dir, std::string name) {
  while (true) {
    const fs::path file = data_dir / "maps" / (name + ".bt");
    if (fs::is_regular_file(file)) return file;
    const auto underscore = name.rfind('_');
    if (underscore == std::string::npos) return std::nullopt;
    name.resize(underscore);
  }
}

}  // namespace

std::vector<std::string> DataFolderMapNames(const fs::path& data_dir) {
  const fs::path scenarios = data_dir / "scenarios";
  std::error_code ec;
  if (!fs::is_directory(scenarios, ec)) {
    throw InputError("--data", data_dir.string(), "has no scenarios/ folder");
  }
  std::vector<std::string> names;
  constexpr std::string_view kStarts = "_starts.yaml";
  for (const fs::directory_entry& entry : fs::directory_iterator(scenarios)) {
    const std::string file = entry.path().filename().string();
    if (!file.ends_with(kStarts)) continue;
    const std::string name = file.substr(0, file.size() - kStarts.size());
    if (fs::is_regular_file(scenarios / (name + "_goals.yaml")) &&
        fs::is_regular_file(scenarios / (name + "_workspace.yaml")) &&
        DataMapFile(data_dir, name)) {
      names.push_back(name);
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

CampaignMap LoadDataFolderMap(const fs::path& data_dir, const std::string& name) {
  const fs::path scenarios = data_dir / "scenarios";
  CampaignMap map;
  map.name = name;
  map.scenario.map.path = fs::absolute(*DataMapFile(data_dir, name)).lexically_normal().string();
  map.scenario.workspace = LoadReferenceWorkspace(scenarios / (name + "_workspace.yaml"));
  const fs::path starts = scenarios / (name + "_starts.yaml");
  const fs::path goals = scenarios / (name + "_goals.yaml");
  for (const std::string& start : ListReferenceKeys(starts)) {
    for (const std::string& goal : ListReferenceKeys(goals)) {
      const std::string goal_name =
          goal.starts_with(name + "_") ? goal.substr(name.size() + 1) : goal;
      map.queries.push_back({.name = Dotted(start, goal_name),
                             .start = LoadReferenceStart(starts, start),
                             .goal = LoadReferenceGoal(goals, goal)});
    }
  }
  return map;
}

std::vector<CampaignMap> DataFolderMaps(const fs::path& data_dir) {
  std::vector<CampaignMap> maps;
  for (const std::string& name : DataFolderMapNames(data_dir)) {
    maps.push_back(LoadDataFolderMap(data_dir, name));
  }
  return maps;
}

Campaign ParseCampaign(const std::string& yaml_text,
                       const std::string& source,
                       const fs::path& data_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    const int line = error.mark.line >= 0 ? error.mark.line + 1 : 0;
    throw InputError(source, line, "", "", "invalid YAML: " + error.msg);
  }
  return Reader(source, data_dir).Read(root);
}

Campaign LoadCampaign(const fs::path& path, const fs::path& data_dir) {
  return ParseCampaign(ReadText(path), path.string(), data_dir);
}

}  // namespace marsupial::campaign
