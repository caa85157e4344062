// `marsupial map`: facts about an octree map and distances to its occupied voxels.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/maps/distance_field.hpp"
#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::cli {
namespace {

struct MapInfoFlags {
  std::string map;
  std::string format = "text";
};

struct MapDistanceFlags {
  std::string map;
  std::vector<std::string> at;
  std::string points;
  std::string workspace;
  std::string margin = "2";
  std::string unknown = "free";
  std::string format = "text";
};

// A map file, or "builtin:<name>" for a built-in world (written on first use).
std::filesystem::path ResolveMap(const std::string& map) {
  const std::string prefix = "builtin:";
  if (map.rfind(prefix, 0) != 0) return map;
  return maps::MakeBuiltinWorld(map.substr(prefix.size()), maps::DefaultBuiltinWorldDir()).map_path;
}

nlohmann::json Json(const Eigen::Vector3d& p) {
  return nlohmann::json::array({p.x(), p.y(), p.z()});
}

nlohmann::json Json(const Box& box) { return {{"min", Json(box.min)}, {"max", Json(box.max)}}; }

std::string Text(const Box& box) {
  return fmt::format("x {:.6g}..{:.6g}, y {:.6g}..{:.6g}, z {:.6g}..{:.6g} m",
                     box.min.x(),
                     box.max.x(),
                     box.min.y(),
                     box.max.y(),
                     box.min.z(),
                     box.max.z());
}

void RunInfo(const MapInfoFlags& flags) {
  const OutputFormat format =
      ParseFormat("--format", flags.format, {OutputFormat::kText, OutputFormat::kJson});
  const maps::OccupancyMap map = maps::OccupancyMap::Load(ResolveMap(flags.map));
  const maps::MapInfo info = map.Info();
  if (format == OutputFormat::kJson) {
    const nlohmann::json out = {{"map", flags.map},
                                {"resolution", info.resolution},
                                {"occupied_leaves", info.occupied_leaves},
                                {"free_leaves", info.free_leaves},
                                {"occupied_bounds", Json(info.occupied_bounds)},
                                {"known_bounds", Json(info.known_bounds)},
                                {"occupied_volume", info.occupied_volume},
                                {"free_volume", info.free_volume}};
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << fmt::format("map:             {}\n", flags.map)
            << fmt::format("resolution:      {:.6g} m\n", info.resolution)
            << fmt::format(
                   "occupied leaves: {} ({:.6g} m^3)\n", info.occupied_leaves, info.occupied_volume)
            << fmt::format("free leaves:     {} ({:.6g} m^3)\n", info.free_leaves, info.free_volume)
            << fmt::format("occupied bounds: {}\n", Text(info.occupied_bounds))
            << fmt::format("known bounds:    {}\n", Text(info.known_bounds));
}

// x,y,z per line; blank lines, lines starting with '#' and a first line "x,y,z" are skipped.
std::vector<Eigen::Vector3d> ReadPoints(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", "", "cannot be opened for reading");
  std::vector<Eigen::Vector3d> points;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (number == 1 && line.find_first_of("xX") != std::string::npos) continue;
    try {
      points.push_back(ParseVector3("point", line));
    } catch (const InputError& e) {
      throw InputError(path, number, "point", line, "must be three finite numbers x,y,z");
    }
  }
  if (points.empty()) throw InputError(path, 0, "points", "none", "the file lists no point");
  return points;
}

Box ParseWorkspace(const std::string& text) {
  std::vector<double> values;
  std::string::size_type begin = 0;
  const std::string rule = "must be six finite numbers XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX";
  while (true) {
    const auto comma = text.find(',', begin);
    try {
      values.push_back(ParseFinite("--workspace", text.substr(begin, comma - begin)));
    } catch (const InputError&) {
      throw InputError("--workspace", text, rule);
    }
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (values.size() != 6) throw InputError("--workspace", text, rule);
  Box box{{values[0], values[1], values[2]}, {values[3], values[4], values[5]}};
  if (box.IsEmpty()) throw InputError("--workspace", text, "min must not exceed max on any axis");
  return box;
}

const char* CellName(maps::OccupancyMap::Cell cell) {
  switch (cell) {
    case maps::OccupancyMap::Cell::kFree:
      return "free";
    case maps::OccupancyMap::Cell::kOccupied:
      return "occupied";
    case maps::OccupancyMap::Cell::kUnknown:
      return "unknown";
  }
  return "";
}

// Distance [m] from `p` inside `box` to the box's nearest face.
double DistanceToBoundary(const Box& box, const Eigen::Vector3d& p) {
  return std::min((p - box.min).minCoeff(), (box.max - p).minCoeff());
}

// The field over `box`, grown until no voxel outside it can be nearer to any of the points than
// the one the field sees (the field's value plus its interpolation error stays inside the box),
// or until it holds every occupied voxel: its distances at the points are then the true ones.
maps::DistanceField FieldSeeingTheNearestVoxels(const maps::OccupancyMap& map,
                                                Box box,
                                                const std::vector<Eigen::Vector3d>& points) {
  const Box occupied = map.Info().occupied_bounds;
  const bool unknown_is_free = map.options().unknown == UnknownSpace::kFree;
  for (;;) {
    maps::DistanceField field = maps::DistanceField::Build(map, box, {.margin = 0.0});
    const Box& seen = field.bounds();
    const double error = 2.0 * field.resolution();
    const bool holds_every_voxel =
        unknown_is_free &&
        (occupied.IsEmpty() || (seen.Contains(occupied.min) && seen.Contains(occupied.max)));
    if (holds_every_voxel || std::all_of(points.begin(), points.end(), [&](const auto& p) {
          return field.Distance(p) + error <= DistanceToBoundary(seen, p);
        })) {
      return field;
    }
    box = box.Inflated(std::max(2.0, box.Size().maxCoeff()));
  }
}

void RunDistance(const MapDistanceFlags& flags) {
  const OutputFormat format = ParseFormat(
      "--format", flags.format, {OutputFormat::kText, OutputFormat::kJson, OutputFormat::kCsv});
  maps::MapOptions options;
  if (flags.unknown == "occupied") {
    options.unknown = UnknownSpace::kOccupied;
  } else if (flags.unknown != "free") {
    throw InputError("--unknown", flags.unknown, "must be free or occupied");
  }
  const double margin = ParseFinite("--margin", flags.margin);
  if (margin < 0.0) throw InputError("--margin", flags.margin, "must be >= 0");
  if (flags.at.empty() == flags.points.empty()) {
    throw InputError("--at", "", "give either --at X,Y,Z (repeatable) or --points FILE.csv");
  }
  std::vector<Eigen::Vector3d> points;
  for (const std::string& at : flags.at) points.push_back(ParseVector3("--at", at));
  if (!flags.points.empty()) points = ReadPoints(flags.points);
  Box box = Box::Empty();
  if (flags.workspace.empty()) {
    for (const Eigen::Vector3d& p : points) box = box.Including(p);
    box = box.Inflated(margin);
  } else {
    box = ParseWorkspace(flags.workspace);
    for (const Eigen::Vector3d& p : points) box = box.Including(p);
  }

  const maps::OccupancyMap map = maps::OccupancyMap::Load(ResolveMap(flags.map), options);
  const maps::DistanceField field = FieldSeeingTheNearestVoxels(map, box, points);

  nlohmann::json list = nlohmann::json::array();
  if (format == OutputFormat::kCsv) std::cout << "x,y,z,distance,gx,gy,gz,cell\n";
  for (const Eigen::Vector3d& p : points) {
    Eigen::Vector3d gradient;
    const double d = field.Distance(p, &gradient);
    const char* cell = CellName(map.Query(p));
    switch (format) {
      case OutputFormat::kText:
        std::cout << fmt::format(
            "{:.6g},{:.6g},{:.6g}: {:.6g} m ({})\n", p.x(), p.y(), p.z(), d, cell);
        break;
      case OutputFormat::kCsv:
        std::cout << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n",
                                 p.x(),
                                 p.y(),
                                 p.z(),
                                 d,
                                 gradient.x(),
                                 gradient.y(),
                                 gradient.z(),
                                 cell);
        break;
      case OutputFormat::kJson:
        list.push_back(
            {{"at", Json(p)}, {"distance", d}, {"gradient", Json(gradient)}, {"cell", cell}});
        break;
    }
  }
  if (format == OutputFormat::kJson) {
    const nlohmann::json out = {{"map", flags.map},
                                {"field_bounds", Json(field.bounds())},
                                {"resolution", field.resolution()},
                                {"points", std::move(list)}};
    std::cout << out.dump() << "\n";
  }
}

}  // namespace

void AddMapCommand(CLI::App& app, CommandStatus& status) {
  CLI::App* command = app.add_subcommand("map", "Facts about an OctoMap map and distances in it");
  command->require_subcommand(1);

  auto info = std::make_shared<MapInfoFlags>();
  CLI::App* info_command =
      command->add_subcommand("info", "Resolution, leaf counts and bounding boxes of a map");
  info_command->add_option("map", info->map, "Octree file (.bt/.ot) or builtin:<name>")->required();
  info_command->add_option("--format", info->format, "text|json")->capture_default_str();
  info_command->callback([info, &status] {
    RunInfo(*info);
    status.code = ExitCode::kSuccess;
  });

  auto distance = std::make_shared<MapDistanceFlags>();
  CLI::App* distance_command = command->add_subcommand(
      "distance", "Distance [m] from points to the nearest occupied voxel's surface");
  distance_command->add_option("map", distance->map, "Octree file (.bt/.ot) or builtin:<name>")
      ->required();
  distance_command->add_option("--at", distance->at, "A point X,Y,Z [m]; repeatable");
  distance_command->add_option("--points", distance->points, "CSV file of x,y,z lines [m]");
  distance_command->add_option("--workspace",
                               distance->workspace,
                               "Field box XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX [m]; default: around the "
                               "points");
  distance_command
      ->add_option("--margin", distance->margin, "Box around the points when no --workspace [m]")
      ->capture_default_str();
  distance_command->add_option("--unknown", distance->unknown, "Unknown space: free|occupied")
      ->capture_default_str();
  distance_command->add_option("--format", distance->format, "text|json|csv")
      ->capture_default_str();
  distance_command->callback([distance, &status] {
    RunDistance(*distance);
    status.code = ExitCode::kSuccess;
  });
}

}  // namespace marsupial::cli
