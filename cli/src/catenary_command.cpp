// `marsupial catenary`: the tether hanging between two points, as text, JSON or CSV.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::cli {
namespace {

constexpr int kMaxPoints = 1000000;

struct CatenaryFlags {
  std::string from;
  std::string to;
  std::string length;
  std::string weight = "0.654";
  std::string ground;
  std::string points = "21";
  std::string format = "text";
};

double ParsePositive(const std::string& flag, const std::string& text) {
  const double value = ParseFinite(flag, text);
  if (!(value > 0.0)) throw InputError(flag, text, "must be > 0");
  return value;
}

int ParsePointCount(const std::string& flag, const std::string& text) {
  const std::string rule = "must be an integer from 2 to " + std::to_string(kMaxPoints);
  double value = 0.0;
  try {
    value = ParseFinite(flag, text);
  } catch (const InputError&) {
    throw InputError(flag, text, rule);
  }
  if (value != std::floor(value) || value < 2.0 || value > kMaxPoints) {
    throw InputError(flag, text, rule);
  }
  return static_cast<int>(value);
}

nlohmann::json Json(const Eigen::Vector3d& p) {
  return nlohmann::json::array({p.x(), p.y(), p.z()});
}

void PrintJson(const catenary::Catenary& c, const std::vector<Eigen::Vector3d>& points) {
  nlohmann::json out;
  out["status"] = catenary::ToString(c.status);
  // Undetermined values of a taut tether (a and tensions, +inf) are written as null.
  out["a"] = c.a;
  out["sag"] = c.sag;
  out["length"] = c.length;
  out["lying_length"] = c.lying_length;
  out["lowest_point"] = Json(c.lowest_point);
  out["horizontal_tension"] = c.horizontal_tension;
  out["tension_from"] = c.tension_O;
  out["tension_to"] = c.tension_A;
  nlohmann::json list = nlohmann::json::array();
  for (const Eigen::Vector3d& p : points) list.push_back(Json(p));
  out["points"] = std::move(list);
  std::cout << out.dump() << "\n";
}

void PrintCsv(const std::vector<Eigen::Vector3d>& points) {
  std::cout << "x,y,z\n";
  for (const Eigen::Vector3d& p : points) {
    std::cout << fmt::format("{:.17g},{:.17g},{:.17g}\n", p.x(), p.y(), p.z());
  }
}

void PrintText(const catenary::Catenary& c, const catenary::CatenaryProblem& problem) {
  const Eigen::Vector3d& low = c.lowest_point;
  std::cout << fmt::format("status:             {}\n", catenary::ToString(c.status))
            << fmt::format("length:             {:.6g} m (straight distance {:.6g} m)\n",
                           problem.length,
                           (problem.p_WA - problem.p_WO).norm())
            << fmt::format("catenary parameter: {:.6g} m\n", c.a)
            << fmt::format("sag:                {:.6g} m\n", c.sag)
            << fmt::format(
                   "lowest point:       {:.6g}, {:.6g}, {:.6g} m\n", low.x(), low.y(), low.z())
            << fmt::format("horizontal tension: {:.6g} N\n", c.horizontal_tension)
            << fmt::format("tension at --from:  {:.6g} N\n", c.tension_O)
            << fmt::format("tension at --to:    {:.6g} N\n", c.tension_A);
  if (c.status == catenary::CatenaryStatus::kTouchesGround) {
    std::cout << fmt::format("lying on ground:    {:.6g} m\n", c.lying_length);
  }
  if (c.status == catenary::CatenaryStatus::kTaut) {
    std::cout << "(taut: the straight segment; a and the tensions are undetermined)\n";
  }
}

void RunCatenary(const CatenaryFlags& flags) {
  catenary::CatenaryProblem problem;
  problem.p_WO = ParseVector3("--from", flags.from);
  problem.p_WA = ParseVector3("--to", flags.to);
  problem.length = ParsePositive("--length", flags.length);
  problem.weight_per_length = ParsePositive("--weight", flags.weight);
  if (!flags.ground.empty()) {
    const double ground = ParseFinite("--ground", flags.ground);
    if (ground > std::min(problem.p_WO.z(), problem.p_WA.z())) {
      throw InputError("--ground", flags.ground, "must not be above --from or --to");
    }
    problem.ground_z = ground;
  }
  const int point_count = ParsePointCount("--points", flags.points);
  const OutputFormat format = ParseFormat(
      "--format", flags.format, {OutputFormat::kText, OutputFormat::kJson, OutputFormat::kCsv});

  const catenary::Catenary c = catenary::SolveCatenary(problem);
  switch (format) {
    case OutputFormat::kText:
      PrintText(c, problem);
      break;
    case OutputFormat::kJson:
      PrintJson(c, catenary::SamplePoints(c, point_count));
      break;
    case OutputFormat::kCsv:
      PrintCsv(catenary::SamplePoints(c, point_count));
      break;
  }
}

}  // namespace

void AddCatenaryCommand(CLI::App& app, CommandStatus& status) {
  auto flags = std::make_shared<CatenaryFlags>();
  CLI::App* command = app.add_subcommand(
      "catenary", "Shape, sag and tensions of a tether hanging between two points");
  command
      ->add_option(
          "--from", flags->from, "Winch outlet X,Y,Z [m] (write --from=-1,2,3 for a leading minus)")
      ->required();
  command->add_option("--to", flags->to, "UAV attachment X,Y,Z [m]")->required();
  command->add_option("--length", flags->length, "Tether length [m], > 0")->required();
  command->add_option("--weight", flags->weight, "Weight per length [N/m], > 0")
      ->capture_default_str();
  command->add_option("--ground", flags->ground, "Height of flat ground the tether may lie on [m]");
  command->add_option("--points", flags->points, "Number of points listed by json and csv, >= 2")
      ->capture_default_str();
  command->add_option("--format", flags->format, "text|json|csv")->capture_default_str();
  command->callback([flags, &status] {
    RunCatenary(*flags);
    status.code = ExitCode::kSuccess;
  });
}

}  // namespace marsupial::cli
