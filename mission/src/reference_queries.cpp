// Reading the reference planner's start, goal and workspace files.
#include "marsupial/mission/reference_queries.hpp"

#include <array>
#include <optional>

#include "marsupial/mission/input_error.hpp"

#include "yaml_document.hpp"
#include "yaml_fields.hpp"

namespace marsupial {
namespace {

YAML::Node LoadMap(const std::filesystem::path& path) {
  const YAML::Node root = detail::ParseYaml(detail::ReadTextFile(path), path.string());
  if (!root.IsMap()) {
    throw InputError(path.string(), detail::LineOf(root), "", "", "must be a map of named entries");
  }
  return root;
}

std::string KeyList(const YAML::Node& root) {
  std::string list;
  for (const auto& entry : root) {
    if (!list.empty()) list += ", ";
    list += entry.first.Scalar();
  }
  return list;
}

YAML::Node Entry(const YAML::Node& root,
                 const std::filesystem::path& path,
                 const std::string& key) {
  const YAML::Node entry = root[key];
  if (!entry.IsDefined()) {
    throw InputError(
        path.string(), 0, key, "", "no such entry (the file has " + KeyList(root) + ")");
  }
  if (!entry.IsMap()) {
    throw InputError(
        path.string(), detail::LineOf(entry), key, detail::TextOf(entry), "must be a map");
  }
  return entry;
}

}  // namespace

std::vector<std::string> ListReferenceKeys(const std::filesystem::path& path) {
  const YAML::Node root = LoadMap(path);
  std::vector<std::string> keys;
  for (const auto& entry : root) keys.push_back(entry.first.Scalar());
  return keys;
}

StartConfig LoadReferenceStart(const std::filesystem::path& path, const std::string& key) {
  const YAML::Node root = LoadMap(path);
  const YAML::Node entry = Entry(root, path, key);
  const detail::YamlReader reader(path.string());

  // initial_pos_<robot>_<axis>, robot ugv or uav, axis x y z yaw pitch roll.
  constexpr std::array<const char*, 6> kAxes = {"x", "y", "z", "yaw", "pitch", "roll"};
  std::array<std::array<std::optional<double>, 6>, 2> values{};
  for (const auto& item : entry) {
    const std::string name = item.first.Scalar();
    const std::string field = detail::YamlReader::Join(key, name);
    bool known = false;
    for (int robot = 0; robot < 2 && !known; ++robot) {
      for (int axis = 0; axis < 6 && !known; ++axis) {
        const std::string expected =
            std::string("initial_pos_") + (robot == 0 ? "ugv_" : "uav_") + kAxes[axis];
        if (name == expected) {
          values[robot][axis] = reader.ReadNumber(item.second, field);
          known = true;
        }
      }
    }
    if (!known) {
      throw InputError(path.string(),
                       detail::LineOf(item.first),
                       field,
                       "",
                       "unknown key (expected initial_pos_{ugv,uav}_{x,y,z,yaw,pitch,roll})");
    }
  }

  StartConfig start;
  for (int axis = 0; axis < 2; ++axis) {
    if (!values[0][axis]) {
      throw InputError(path.string(),
                       detail::LineOf(entry),
                       key + ".initial_pos_ugv_" + kAxes[axis],
                       "",
                       "is required");
    }
    start.p_WG_xy[axis] = *values[0][axis];
  }
  start.yaw_WG = values[0][3].value_or(0.0);
  const bool any_uav = values[1][0] || values[1][1] || values[1][2];
  if (any_uav) {
    Eigen::Vector3d uav_position = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      if (!values[1][axis]) {
        throw InputError(path.string(),
                         detail::LineOf(entry),
                         key + ".initial_pos_uav_" + kAxes[axis],
                         "",
                         "is required when the UAV's position is given");
      }
      uav_position[axis] = *values[1][axis];
    }
    start.p_WA = uav_position;
  }
  return start;
}

GoalConfig LoadReferenceGoal(const std::filesystem::path& path, const std::string& key) {
  const YAML::Node root = LoadMap(path);
  const YAML::Node entry = Entry(root, path, key);
  const detail::YamlReader reader(path.string());
  for (const auto& item : entry) {
    const std::string name = item.first.Scalar();
    if (name != "pose" && name != "orientation") {
      throw InputError(path.string(),
                       detail::LineOf(item.first),
                       detail::YamlReader::Join(key, name),
                       "",
                       "unknown key (expected pose, orientation)");
    }
  }
  const YAML::Node pose = entry["pose"];
  if (!pose.IsDefined() || !pose.IsMap()) {
    throw InputError(
        path.string(), detail::LineOf(entry), key + ".pose", "", "must be a map {x, y, z}");
  }
  GoalConfig goal;
  constexpr std::array<const char*, 3> kAxes = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    const YAML::Node value = pose[kAxes[axis]];
    const std::string field = key + ".pose." + kAxes[axis];
    if (!value.IsDefined())
      throw InputError(path.string(), detail::LineOf(pose), field, "", "is required");
    goal.p_WA[axis] = reader.ReadNumber(value, field);
  }
  return goal;
}

Box LoadReferenceWorkspace(const std::filesystem::path& path) {
  const YAML::Node root = LoadMap(path);
  const detail::YamlReader reader(path.string());
  Box box;
  constexpr std::array<const char*, 3> kAxes = {"x", "y", "z"};
  for (const auto& item : root) {
    const std::string name = item.first.Scalar();
    bool known = false;
    for (int axis = 0; axis < 3; ++axis) {
      const std::string axis_name = std::string("ws_") + kAxes[axis];
      if (name == axis_name + "_min" || name == axis_name + "_max") known = true;
    }
    if (!known) {
      throw InputError(path.string(),
                       detail::LineOf(item.first),
                       name,
                       "",
                       "unknown key (expected ws_{x,y,z}_{min,max})");
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (const bool is_max : {false, true}) {
      const std::string name = std::string("ws_") + kAxes[axis] + (is_max ? "_max" : "_min");
      const YAML::Node value = root[name];
      if (!value.IsDefined()) throw InputError(path.string(), 0, name, "", "is required");
      (is_max ? box.max : box.min)[axis] = reader.ReadNumber(value, name);
    }
  }
  try {
    box.Validate();
  } catch (const InputError& error) {
    throw error.WithSource(path.string());
  }
  return box;
}

}  // namespace marsupial
