// Mission files in the reference simulator's format: parsing with line-numbered errors, writing.
#include "marsupial/mission/mission_io.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/input_error.hpp"

#include "field_check.hpp"
#include "yaml_document.hpp"
#include "yaml_fields.hpp"

namespace marsupial {
namespace {

using detail::LineOf;

bool IsMetadataKey(const std::string& key) {
  return key == "header" || key == "seq" || key == "frame_id" || key == "stamp";
}

/// The numbered entries (`posesK`, `lengthK`, `timeK`) of one block, checked against its `size`.
class BlockReader {
 public:
  BlockReader(detail::YamlReader& reader,
              const YAML::Node& block,
              std::string block_name,
              std::string entry_prefix)
      : reader_(reader),
        block_name_(std::move(block_name)),
        entry_prefix_(std::move(entry_prefix)) {
    if (!block.IsMap()) reader_.Fail(block, block_name_, "must be a map of " + entry_prefix_ + "K");
    line_ = LineOf(block);
    reader_.RecordLine(block_name_, line_);
    std::optional<YAML::Node> size;
    for (const auto& item : block) {
      const std::string key = item.first.Scalar();
      if (key == "size") {
        size = item.second;
        continue;
      }
      if (IsMetadataKey(key)) continue;
      std::size_t index = 0;
      const std::string digits = key.substr(std::min(key.size(), entry_prefix_.size()));
      const auto parsed = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (!key.starts_with(entry_prefix_) || digits.empty() || parsed.ec != std::errc() ||
          parsed.ptr != digits.data() + digits.size()) {
        throw InputError(
            reader_.source(),
            LineOf(item.first),
            block_name_ + "." + key,
            "",
            "unknown key (expected " + entry_prefix_ + "K, size, header, seq, frame_id, stamp)");
      }
      if (!entries_.emplace(index, item.second).second) {
        throw InputError(reader_.source(),
                         LineOf(item.first),
                         block_name_ + "." + key,
                         "",
                         "repeats index " + std::to_string(index));
      }
    }
    for (std::size_t k = 0; k < entries_.size(); ++k) {
      if (!entries_.contains(k)) {
        throw InputError(reader_.source(),
                         line_,
                         block_name_ + "." + entry_prefix_ + std::to_string(k),
                         "",
                         "is missing: the " + std::to_string(entries_.size()) +
                             " entries must be numbered from 0");
      }
    }
    if (size) {
      const std::string field = block_name_ + ".size";
      const double value = reader_.ReadNumber(*size, field);
      if (value != static_cast<double>(entries_.size())) {
        reader_.Fail(*size,
                     field,
                     "must equal the number of " + entry_prefix_ + "K entries (" +
                         std::to_string(entries_.size()) + ")");
      }
    }
  }

  std::size_t count() const { return entries_.size(); }
  int line() const { return line_; }
  const std::string& name() const { return block_name_; }
  const YAML::Node& entry(std::size_t k) const { return entries_.at(k); }
  std::string EntryName(std::size_t k) const {
    return block_name_ + "." + entry_prefix_ + std::to_string(k);
  }

  /// The child `key` of entry `k`, which holds only `allowed` keys and the metadata keys.
  YAML::Node Child(std::size_t k,
                   const std::string& key,
                   const std::vector<std::string>& allowed) const {
    const YAML::Node& node = entries_.at(k);
    const std::string name = EntryName(k);
    return RequiredChild(node, name, key, allowed, true);
  }

  /// Child `key` of `node` (field path `name`), rejecting keys outside `allowed` (and the
  /// metadata keys when `metadata`).
  YAML::Node RequiredChild(const YAML::Node& node,
                           const std::string& name,
                           const std::string& key,
                           const std::vector<std::string>& allowed,
                           bool metadata) const {
    if (!node.IsMap()) reader_.Fail(node, name, "must be a map");
    std::set<std::string> seen;
    for (const auto& item : node) {
      const std::string child = item.first.Scalar();
      if (!seen.insert(child).second) {
        throw InputError(reader_.source(),
                         LineOf(item.first),
                         detail::YamlReader::Join(name, child),
                         "",
                         "is given twice");
      }
      const bool known = (metadata && IsMetadataKey(child)) ||
                         std::find(allowed.begin(), allowed.end(), child) != allowed.end();
      if (!known) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        if (metadata) list += ", header, seq, frame_id, stamp";
        throw InputError(reader_.source(),
                         LineOf(item.first),
                         detail::YamlReader::Join(name, child),
                         "",
                         "unknown key (expected " + list + ")");
      }
    }
    const YAML::Node child = node[key];
    if (!child.IsDefined()) {
      throw InputError(reader_.source(), LineOf(node), name + "." + key, "", "is required");
    }
    return child;
  }

  /// A finite number at `node`, recording its line under `field`.
  double Number(const YAML::Node& node, const std::string& field) const {
    reader_.RecordLine(field, LineOf(node));
    return reader_.ReadNumber(node, field);
  }

  /// position {x, y, z} of pose entry k.
  Eigen::Vector3d Position(std::size_t k, YAML::Node* pose_out) const {
    const YAML::Node pose = Child(k, "pose", {"pose"});
    const std::string pose_name = EntryName(k) + ".pose";
    const YAML::Node position =
        RequiredChild(pose, pose_name, "position", {"position", "orientation"}, false);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    static constexpr const char* kAxes[] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
      const YAML::Node value =
          RequiredChild(position, pose_name + ".position", kAxes[axis], {"x", "y", "z"}, false);
      p[axis] = Number(value, pose_name + ".position." + kAxes[axis]);
    }
    if (pose_out) *pose_out = pose;
    return p;
  }

  /// Heading about z of the orientation quaternion of pose entry k.
  double Yaw(std::size_t k, const YAML::Node& pose) const {
    const std::string name = EntryName(k) + ".pose";
    const YAML::Node orientation =
        RequiredChild(pose, name, "orientation", {"position", "orientation"}, false);
    double q[4] = {0, 0, 0, 0};
    static constexpr const char* kParts[] = {"x", "y", "z", "w"};
    for (int i = 0; i < 4; ++i) {
      const YAML::Node value =
          RequiredChild(orientation, name + ".orientation", kParts[i], {"x", "y", "z", "w"}, false);
      q[i] = Number(value, name + ".orientation." + kParts[i]);
    }
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    if (x == 0.0 && y == 0.0 && z == 0.0 && w == 0.0) {
      reader_.Fail(orientation, name + ".orientation", "must not be the zero quaternion");
    }
    // Heading of the rotated x axis; the formula is invariant to the quaternion's scale.
    return std::atan2(2.0 * (w * z + x * y), w * w + x * x - y * y - z * z);
  }

 private:
  detail::YamlReader& reader_;
  std::string block_name_;
  std::string entry_prefix_;
  int line_ = 0;
  std::map<std::size_t, YAML::Node> entries_;
};

void RequireSameCount(const BlockReader& block, const BlockReader& reference) {
  if (block.count() != reference.count()) {
    throw InputError(
        block.name(),
        std::to_string(block.count()) + " entries",
        "must match the " + std::to_string(reference.count()) + " entries of " + reference.name());
  }
}

}  // namespace

Mission ParseMission(const std::string& yaml_text, const std::filesystem::path& source) {
  const std::string source_name = source.string();
  const YAML::Node root = detail::ParseYaml(yaml_text, source_name);
  detail::YamlReader reader(source_name);
  if (!root.IsMap()) {
    reader.Fail(root, "(document)", "must be a map with marsupial_ugv, marsupial_uav and tether");
  }
  for (const auto& item : root) {
    const std::string key = item.first.Scalar();
    if (key != "size" && key != "marsupial_ugv" && key != "marsupial_uav" && key != "tether" &&
        key != "time") {
      throw InputError(source_name,
                       LineOf(item.first),
                       key,
                       "",
                       "unknown key (expected marsupial_ugv, marsupial_uav, tether, time, size)");
    }
  }
  for (const char* required : {"marsupial_ugv", "marsupial_uav", "tether"}) {
    if (!root[required].IsDefined()) {
      throw InputError(source_name, 0, required, "", "is required");
    }
  }

  try {
    const BlockReader ugv(reader, root["marsupial_ugv"], "marsupial_ugv", "poses");
    const BlockReader uav(reader, root["marsupial_uav"], "marsupial_uav", "poses");
    const BlockReader tether(reader, root["tether"], "tether", "length");
    std::optional<BlockReader> time;
    if (root["time"].IsDefined()) time.emplace(reader, root["time"], "time", "time");
    if (ugv.count() == 0) {
      throw InputError(source_name, ugv.line(), "marsupial_ugv", "", "must hold at least one pose");
    }
    RequireSameCount(uav, ugv);
    RequireSameCount(tether, ugv);
    if (time) RequireSameCount(*time, ugv);

    Mission mission;
    mission.waypoints.resize(ugv.count());
    for (std::size_t k = 0; k < ugv.count(); ++k) {
      Waypoint& waypoint = mission.waypoints[k];
      YAML::Node ugv_pose;
      waypoint.p_WG = ugv.Position(k, &ugv_pose);
      waypoint.yaw_WG = ugv.Yaw(k, ugv_pose);
      waypoint.p_WA = uav.Position(k, nullptr);
      waypoint.tether_length =
          tether.Number(tether.Child(k, "length", {"length"}), tether.EntryName(k) + ".length");
      if (time) {
        waypoint.time_s =
            time->Number(time->Child(k, "time", {"time"}), time->EntryName(k) + ".time");
      }
    }
    mission.Validate();
    return mission;
  } catch (const InputError& error) {
    if (!error.source().empty()) throw;
    throw error.WithSource(source_name, reader.LineOfField(error.field()));
  }
}

Mission LoadMission(const std::filesystem::path& path) {
  return ParseMission(detail::ReadTextFile(path), path);
}

std::string FormatMission(const Mission& mission) {
  using detail::FormatNumber;
  const std::size_t n = mission.waypoints.size();
  const std::string size = std::to_string(n);
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::BeginMap << YAML::Key << "size" << YAML::Value << size;

  const auto write_poses = [&](const char* block, const char* robot, bool is_ugv) {
    out << YAML::Key << block << YAML::Value << YAML::BeginMap;
    for (std::size_t k = 0; k < n; ++k) {
      const Waypoint& waypoint = mission.waypoints[k];
      const Eigen::Vector3d& p = is_ugv ? waypoint.p_WG : waypoint.p_WA;
      const double half_yaw = is_ugv ? 0.5 * waypoint.yaw_WG : 0.0;
      out << YAML::Key << "poses" + std::to_string(k) << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "header" << YAML::Value << robot + std::to_string(k);
      out << YAML::Key << "seq" << YAML::Value << std::to_string(k);
      out << YAML::Key << "frame_id" << YAML::Value << robot;
      out << YAML::Key << "pose" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "position" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "x" << YAML::Value << FormatNumber(p.x());
      out << YAML::Key << "y" << YAML::Value << FormatNumber(p.y());
      out << YAML::Key << "z" << YAML::Value << FormatNumber(p.z());
      out << YAML::EndMap;
      out << YAML::Key << "orientation" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "x" << YAML::Value << "0";
      out << YAML::Key << "y" << YAML::Value << "0";
      out << YAML::Key << "z" << YAML::Value << FormatNumber(std::sin(half_yaw));
      out << YAML::Key << "w" << YAML::Value << FormatNumber(std::cos(half_yaw));
      out << YAML::EndMap << YAML::EndMap << YAML::EndMap;
    }
    out << YAML::Key << "size" << YAML::Value << size << YAML::EndMap;
  };
  write_poses("marsupial_ugv", "ugv", true);
  write_poses("marsupial_uav", "uav", false);

  out << YAML::Key << "tether" << YAML::Value << YAML::BeginMap;
  for (std::size_t k = 0; k < n; ++k) {
    out << YAML::Key << "length" + std::to_string(k) << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "header" << YAML::Value << "tether" + std::to_string(k);
    out << YAML::Key << "seq" << YAML::Value << std::to_string(k);
    out << YAML::Key << "frame_id" << YAML::Value << "tether_length";
    out << YAML::Key << "length" << YAML::Value << FormatNumber(mission.waypoints[k].tether_length);
    out << YAML::EndMap;
  }
  out << YAML::Key << "size" << YAML::Value << size << YAML::EndMap;

  if (mission.HasTimes()) {
    out << YAML::Key << "time" << YAML::Value << YAML::BeginMap;
    for (std::size_t k = 0; k < n; ++k) {
      out << YAML::Key << "time" + std::to_string(k) << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "time" << YAML::Value << FormatNumber(*mission.waypoints[k].time_s);
      out << YAML::EndMap;
    }
    out << YAML::Key << "size" << YAML::Value << size << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void SaveMission(const std::filesystem::path& path, const Mission& mission) {
  WriteFileAtomically(path, FormatMission(mission));
}

}  // namespace marsupial
