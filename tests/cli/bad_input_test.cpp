// The real executable on bad input of every kind: scenario, mission and map files, run folders and
// flags. Each case must give exit status 2 (or the expected failure's 1), exactly one stderr line
// `marsupial: error: ...` naming the file or flag, the field and the rule, and leave no file in
// its output folder. The bad inputs are made here from good ones.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_marsupial.hpp"
#include "uav_mission.hpp"
#include "wall_world.hpp"

namespace {

namespace fs = std::filesystem;
using marsupial::testing::ProcessResult;
using marsupial::testing::RunShell;

fs::path Scratch() { return marsupial::testing::ScratchDir("cli_bad_input"); }
fs::path Inputs() { return Scratch() / "inputs"; }
const fs::path kData = MARSUPIAL_SHARED_DATA_DIR;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// `text` with the first occurrence of `from` replaced by `to`; fails the test when absent.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Line `n` (1-based) of `text` replaced by `line`.
std::string ReplaceLine(const std::string& text, int n, const std::string& line) {
  std::istringstream in(text);
  std::string out;
  std::string current;
  for (int k = 1; std::getline(in, current); ++k) out += (k == n ? line : current) + "\n";
  return out;
}

// `text` with cell `column` (0-based) of line `n` (1-based) replaced by `value`.
std::string WithCell(const std::string& text, int n, int column, const std::string& value) {
  std::istringstream in(text);
  std::string out;
  std::string current;
  for (int k = 1; std::getline(in, current); ++k) {
    if (k == n) {
      std::vector<std::string> cells;
      std::istringstream row(current);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
      cells.at(static_cast<std::size_t>(column)) = value;
      current.clear();
      for (std::size_t i = 0; i < cells.size(); ++i) current += (i ? "," : "") + cells[i];
    }
    out += current + "\n";
  }
  return out;
}

// The good inputs and, from them, every bad one, written once.
class BadInputs final : public ::testing::Environment {
 public:
  void SetUp() override {
    const fs::path in = Inputs();
    fs::remove_all(in);
    fs::create_directories(in);
    const std::string mission = ReadText(marsupial::testing::WriteUavMission(
        in / "good_mission.yaml", {{{0.3, 0.0, 2.0}, 2.5}, {{0.3, 1.0, 2.0}, 2.6}}));
    WriteMissions(in, mission);
    WriteScenarios(in);
    WriteMaps(in);
    WriteRunFolders(in);
    WriteText(in / "a_file", "not a folder\n");
  }

 private:
  static void WriteMissions(const fs::path& in, const std::string& m) {
    WriteText(in / "m_type.yaml", Replace(m, "x: 0.3", "x: [0.3]"));
    const auto uav_z = m.find("z: 2", m.find("marsupial_uav"));
    WriteText(in / "m_missing.yaml",
              m.substr(0, m.rfind('\n', uav_z) + 1) + m.substr(m.find('\n', uav_z) + 1));
    WriteText(in / "m_unknown.yaml", m + "extra: 1\n");
    WriteText(in / "m_inf.yaml", Replace(m, "x: 0.3", "x: .inf"));
    WriteText(in / "m_nan.yaml", Replace(m, "x: 0.3", "x: .nan"));
    WriteText(in / "m_negative.yaml", Replace(m, "length: 2.5", "length: -1"));
    WriteText(in / "m_zero.yaml", Replace(m, "length: 2.5", "length: 0"));
    const std::string uav_pose1 = m.substr(m.find("  poses1:", m.find("marsupial_uav")));
    WriteText(in / "m_count_uav.yaml",
              Replace(Replace(m, uav_pose1.substr(0, uav_pose1.find("  size:")), ""),
                      "size: 2\ntether",
                      "size: 1\ntether"));
    WriteText(in / "m_count_tether.yaml", m.substr(0, m.find("  length1:")) + "  size: 1\n");
    WriteText(in / "m_count_time.yaml", m + "time:\n  time0: {time: 0}\n  size: 1\n");
    WriteText(in / "m_size.yaml", Replace(m, "  size: 2", "  size: 9"));
    WriteText(in / "m_empty.yaml",
              "marsupial_ugv: {size: 0}\nmarsupial_uav: {size: 0}\ntether: {size: 0}\n");
    WriteText(in / "m_blank.yaml", "");
    WriteText(in / "m_yaml.yaml", Replace(m, "x: 0.3", "x: [0.3"));
  }

  static void WriteScenarios(const fs::path& in) {
    marsupial::testing::WriteWallMap(in / "wall.bt", 1.0);
    const std::string s =
        "map: {path: wall.bt}\n"
        "workspace: {min: [-6, -3, 0], max: [4, 3, 5]}\n"
        "start: {ugv_position: [-2.5, 0], ugv_yaw: 0}\n"
        "goal: {uav_position: [-2, 0, 2]}\n"
        "planner: {stop_rule: iterations, iterations: 300}\n"
        "seed: 3\n";
    WriteText(in / "s_good.yaml", s);
    WriteText(in / "s_type.yaml", s + "tether: {max_length: [1]}\n");
    WriteText(in / "s_unknown.yaml", s + "tether: {max_lenght: 10}\n");
    WriteText(in / "s_nan.yaml", s + "tether: {max_length: .nan}\n");
    WriteText(in / "s_negative.yaml", s + "tether: {max_length: -1}\n");
    WriteText(in / "s_zero.yaml", s + "tether: {radius: 0}\n");
    WriteText(in / "s_element.yaml", s + "tether: {element_length: 0.25}\n");
    WriteText(in / "s_drum.yaml", s + "tether: {max_length: 40}\n");
    WriteText(in / "s_bool.yaml", s + "sim: {realtime: maybe}\n");
    WriteText(in / "s_enum.yaml", Replace(s, "stop_rule: iterations", "stop_rule: sometimes"));
    WriteText(in / "s_yaml.yaml", s + "tether: {max_length: 1\n");
    WriteText(in / "s_map_missing.yaml", Replace(s, "wall.bt", "no_such_map.bt"));
    WriteText(in / "s_map_truncated.yaml", Replace(s, "wall.bt", "truncated.bt"));
    WriteText(in / "s_no_ground.yaml",
              "map: {path: wall.bt}\nworkspace: {min: [20, 20, 0], max: [30, 30, 5]}\n"
              "start: {ugv_position: [25, 25], ugv_yaw: 0}\ngoal: {uav_position: [26, 25, 2]}\n");
    WriteText(in / "s_start_off.yaml",
              Replace(s, "ugv_position: [-2.5, 0]", "ugv_position: [-5, 0]"));
    // The reference query files: a start reference without its key (a required field).
    const fs::path starts = kData / "scenarios" / "stage_1_starts.yaml";
    WriteText(
        in / "s_reference_key.yaml",
        Replace(s, "goal: {uav_position: [-2, 0, 2]}", "goal: {file: " + starts.string() + "}"));
    WriteText(in / "s_reference_missing.yaml",
              Replace(s,
                      "start: {ugv_position: [-2.5, 0], ugv_yaw: 0}",
                      "start: {file: " + starts.string() + ", key: no_such_start}"));
    // Campaign data folders: the reference query files of stage_1, one broken at a time.
    for (const std::string name : {"campaign_ws", "campaign_starts"}) {
      fs::create_directories(in / name / "scenarios");
      for (const char* kind : {"workspace", "starts", "goals"}) {
        const std::string file = std::string("stage_1_") + kind + ".yaml";
        if (fs::exists(kData / "scenarios" / file)) {
          fs::copy_file(kData / "scenarios" / file, in / name / "scenarios" / file);
        }
      }
    }
    if (fs::exists(kData / "scenarios")) {
      const fs::path ws = in / "campaign_ws" / "scenarios" / "stage_1_workspace.yaml";
      WriteText(ws, Replace(ReadText(ws), "ws_x_max: 5", "ws_x_max: five"));
      const fs::path st = in / "campaign_starts" / "scenarios" / "stage_1_starts.yaml";
      WriteText(st, Replace(ReadText(st), "initial_pos_ugv_x:", "initial_pos_ugv_q:"));
      for (const char* name : {"campaign_ws", "campaign_starts"}) {
        fs::create_directories(in / name / "maps");
        fs::create_symlink(kData / "maps" / "stage_1.bt", in / name / "maps" / "stage_1.bt");
      }
    }
    WriteText(in / "c_stage_1.yaml",
              "maps: [stage_1]\nconfigurations: [{name: a, planner: rrtstar}]\n");
    WriteText(in / "c_stage_9.yaml",
              "maps: [stage_9]\nconfigurations: [{name: a, planner: rrtstar}]\n");
    WriteText(
        in / "s_fifo_reference.yaml",
        Replace(
            s, "start: {ugv_position: [-2.5, 0], ugv_yaw: 0}", "start: {file: /dev/zero, key: a}"));
  }

  static void WriteMaps(const fs::path& in) {
    const std::string bt = ReadText(in / "wall.bt");
    WriteText(in / "truncated.bt", bt.substr(0, bt.size() / 2));
    WriteText(in / "trailing.bt", bt + "xyz");
    WriteText(in / "not_octree.bt", "hello, I am not an octree\n");
    WriteText(in / "empty.bt", "");
    WriteText(in / "bad_res.bt", Replace(bt, "res 0.1", "res -1"));
    WriteText(in / "bad_size.bt", Replace(bt, "size ", "size 1"));
    WriteText(in / "no_data.bt", bt.substr(0, bt.find("data\n")));
    // The full (.ot) format: a header and a node cut short.
    WriteText(in / "truncated.ot",
              std::string("# Octomap OcTree file\nid OcTree\nsize 1\nres 0.1\ndata\n") +
                  std::string("\x00\x00", 2));
    WriteText(in / "corrupt.ot",
              std::string("# Octomap OcTree file\nid OcTree\nsize 1\nres 0.1\ndata\n") +
                  std::string("\x00\x00\xc0\x7f\x00", 5));  // a NaN log-odds
  }

  static void WriteRunFolders(const fs::path& in) {
    const fs::path good = in / "run_good";
    const ProcessResult run = marsupial::testing::RunMarsupial(
        "simulate " + (in / "good_mission.yaml").string() + " -o " + good.string(), true);
    ASSERT_EQ(run.status, 0) << run.out;
    const auto variant =
        [&](const std::string& name, const std::string& file, const std::string& text) {
          const fs::path dir = in / name;
          fs::copy(good, dir, fs::copy_options::recursive);
          fs::remove(dir / "metrics.json");
          fs::remove(dir / "report.html");
          if (!file.empty()) WriteText(dir / file, text);
          return dir;
        };
    const std::string uav = ReadText(good / "uav.csv");
    const std::string ugv = ReadText(good / "ugv.csv");
    const std::string events = ReadText(good / "events.csv");
    const std::string tether = ReadText(good / "tether.csv");
    const std::string summary = ReadText(good / "summary.json");
    variant("r_cells", "uav.csv", ReplaceLine(uav, 5, "0.2,1,2"));
    variant("r_number", "ugv.csv", WithCell(ugv, 5, 0, "zz"));
    variant("r_time_nan", "uav.csv", WithCell(uav, 2, 0, "nan"));
    variant("r_waypoint", "events.csv", WithCell(events, 2, 2, "77"));
    variant("r_joint", "tether.csv", WithCell(tether, 3, 1, "1.5"));
    variant("r_column", "ugv.csv", Replace(ugv, "tether_length", "tether_len"));
    variant("r_event", "events.csv", WithCell(events, 2, 1, "begin"));
    variant("r_header", "tether.csv", "");
    variant("r_summary_count",
            "summary.json",
            std::regex_replace(
                summary, std::regex("\"targets_total\": [0-9]+"), "\"targets_total\": 1e300"));
    variant("r_summary_json", "summary.json", summary.substr(0, summary.size() / 2));
    variant("r_summary_status", "summary.json", Replace(summary, "\"completed\"", "\"done\""));
    variant("r_config",
            "config.yaml",
            std::regex_replace(ReadText(good / "config.yaml"),
                               std::regex("element_length: [0-9.]+"),
                               "element_length: 0.3"));
    variant("r_mission",
            "mission.yaml",
            Replace(ReadText(good / "mission.yaml"), "length: 2.5", "length: -2.5"));
    const fs::path missing = variant("r_missing", "", "");
    fs::remove(missing / "events.csv");
    // A killed run: the last row of uav.csv cut in the middle (no line end).
    variant("r_partial", "uav.csv", uav.substr(0, uav.size() - 25));
  }
};

const ::testing::Environment* const kInputs =
    ::testing::AddGlobalTestEnvironment(new BadInputs);  // NOLINT(cppcoreguidelines-owning-memory)

struct Case {
  std::string name;
  std::string arguments;  // {in}: the inputs folder, {out}: the case's output folder
  std::string pattern;    // regex the whole error line must match after "marsupial: error: "
  int status = 2;
  bool needs_data = false;  // reads ../shared/data
};

std::string Expand(std::string text, const std::string& key, const std::string& value) {
  for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size())) {
    text.replace(at, key.size(), value);
  }
  return text;
}

// Files left in the output folder (none must be there after bad input).
std::vector<std::string> FilesIn(const fs::path& dir) {
  std::vector<std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    files.push_back(entry.path().filename().string());
  }
  return files;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, PrintsOneLineAndWritesNothing) {
  const Case& c = GetParam();
  if (c.needs_data && !fs::exists(kData / "scenarios")) GTEST_SKIP() << "no " << kData;
  const fs::path out = Scratch() / "out" / c.name;
  fs::remove_all(out);
  fs::create_directories(out.parent_path());
  const fs::path err = Scratch() / "out" / (c.name + ".stderr");
  const std::string arguments =
      Expand(Expand(c.arguments, "{in}", Inputs().string()), "{out}", out.string());
  const ProcessResult run =
      RunShell("cd " + Inputs().string() +
               " && timeout -s KILL 120 " MARSUPIAL_BINARY_DIR "/cli/marsupial " + arguments +
               " 2>" + err.string());
  const std::string stderr_text = ReadText(err);
  EXPECT_EQ(run.status, c.status) << arguments << "\n" << stderr_text << run.out;
  if (c.status == 2) {
    ASSERT_FALSE(stderr_text.empty()) << arguments;
    EXPECT_EQ(stderr_text.find('\n'), stderr_text.size() - 1) << "more than one line:\n"
                                                              << stderr_text;
    const std::string line = stderr_text.substr(0, stderr_text.find('\n'));
    EXPECT_TRUE(std::regex_match(line, std::regex("marsupial: error: " + c.pattern)))
        << line << "\ndoes not match\nmarsupial: error: " << c.pattern;
  } else {
    EXPECT_TRUE(std::regex_search(run.out, std::regex(c.pattern))) << run.out;
  }
  if (c.status == 2) {
    EXPECT_EQ(FilesIn(out), std::vector<std::string>{}) << "left in " << out;
  }
}

// A run folder variant evaluated: it must be left without metrics.json or report.html.
TEST_P(BadInput, LeavesRunFoldersUnwritten) {
  const Case& c = GetParam();
  const std::string prefix = "evaluate {in}/r_";
  if (c.arguments.rfind(prefix, 0) != 0) return;
  const fs::path dir = Inputs() / c.arguments.substr(prefix.size() - 2);
  EXPECT_FALSE(fs::exists(dir / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

const std::vector<Case> kCases = {
    // Mission files (simulate, verify).
    {"mission_wrong_type",
     "simulate m_type.yaml -o {out}",
     R"(m_type\.yaml:\d+: marsupial_uav\.poses0\.pose\.position\.x = \[0\.3\]: must be a number)"},
    {"mission_missing_field",
     "simulate m_missing.yaml -o {out}",
     R"(m_missing\.yaml:\d+: marsupial_uav\.poses0\.pose\.position\.z: is required)"},
    {"mission_unknown_key",
     "simulate m_unknown.yaml -o {out}",
     R"(m_unknown\.yaml:\d+: extra: unknown key .*)"},
    {"mission_infinite",
     "simulate m_inf.yaml -o {out}",
     R"(m_inf\.yaml:\d+: marsupial_uav\.poses0\.pose\.position\.x = \.inf: must be a finite number)"},
    {"mission_nan",
     "verify m_nan.yaml --map wall.bt",
     R"(m_nan\.yaml:\d+: marsupial_uav\.poses0\.pose\.position\.x = \.nan: must be a finite number)"},
    {"mission_negative_length",
     "simulate m_negative.yaml -o {out}",
     R"(m_negative\.yaml:\d+: tether\.length0\.length = -1: must be > 0)"},
    {"mission_zero_length",
     "simulate m_zero.yaml -o {out}",
     R"(m_zero\.yaml:\d+: tether\.length0\.length = 0: must be > 0)"},
    {"mission_count_uav",
     "simulate m_count_uav.yaml -o {out}",
     R"(m_count_uav\.yaml(:\d+)?: marsupial_uav = 1 entries: must match the 2 entries of marsupial_ugv)"},
    {"mission_count_tether",
     "simulate m_count_tether.yaml -o {out}",
     R"(m_count_tether\.yaml(:\d+)?: tether = 1 entries: must match the 2 entries of marsupial_ugv)"},
    {"mission_count_time",
     "simulate m_count_time.yaml -o {out}",
     R"(m_count_time\.yaml(:\d+)?: time = 1 entries: must match the 2 entries of marsupial_ugv)"},
    {"mission_size",
     "simulate m_size.yaml -o {out}",
     R"(m_size\.yaml:\d+: marsupial_ugv\.size = 9: must equal the number of posesK entries \(2\))"},
    {"mission_empty",
     "simulate m_empty.yaml -o {out}",
     R"(m_empty\.yaml:\d+: marsupial_ugv: must hold at least one pose)"},
    {"mission_blank_file",
     "simulate m_blank.yaml -o {out}",
     R"(m_blank\.yaml: \(document\) = null: must be a map .*)"},
    {"mission_bad_yaml", "simulate m_yaml.yaml -o {out}", R"(m_yaml\.yaml:\d+: invalid YAML: .*)"},
    {"mission_missing_file",
     "simulate no_such.yaml -o {out}",
     R"(no_such\.yaml: cannot open the file)"},
    {"mission_device", "simulate /dev/zero -o {out}", R"(/dev/zero: is not a regular file)"},
    {"mission_folder", "simulate {in} -o {out}", R"(.*/inputs: is a folder, not a file)"},
    // Scenario files (plan, run, simulate --config).
    {"scenario_wrong_type",
     "plan s_type.yaml -o {out}",
     R"(s_type\.yaml:\d+: tether\.max_length = \[1\]: must be a number)"},
    {"scenario_unknown_key",
     "plan s_unknown.yaml -o {out}",
     R"(s_unknown\.yaml:\d+: tether\.max_lenght: unknown key \(expected one of .*\))"},
    {"scenario_nan",
     "run s_nan.yaml -o {out}",
     R"(s_nan\.yaml:\d+: tether\.max_length = \.nan: must be a finite number)"},
    {"scenario_negative_length",
     "plan s_negative.yaml -o {out}",
     R"(s_negative\.yaml:\d+: tether\.max_length = -1: must be > 0)"},
    {"scenario_zero_length",
     "simulate good_mission.yaml --config s_zero.yaml -o {out}",
     R"(s_zero\.yaml:\d+: tether\.radius = 0: must be > 0)"},
    {"scenario_element_length",
     "run s_element.yaml -o {out}",
     R"(s_element\.yaml:\d+: tether\.element_length = 0\.25: must be > 0 and <= 0\.2)"},
    {"scenario_tether_longer_than_drum",
     "plan s_drum.yaml -o {out}",
     R"(s_drum\.yaml:\d+: tether\.max_length = 40: must be <= robot\.winch\.capacity = .*)"},
    {"scenario_wrong_bool",
     "simulate good_mission.yaml --config s_bool.yaml -o {out}",
     R"(s_bool\.yaml:\d+: sim\.realtime = maybe: must be true or false)"},
    {"scenario_unknown_name",
     "plan s_enum.yaml -o {out}",
     R"(s_enum\.yaml:\d+: planner\.stop_rule = sometimes: must be one of .*)"},
    {"scenario_bad_yaml", "plan s_yaml.yaml -o {out}", R"(s_yaml\.yaml:\d+: invalid YAML: .*)"},
    {"scenario_missing_key",
     "plan s_reference_key.yaml -o {out}",
     R"(s_reference_key\.yaml:\d+: goal\.file = .*stage_1_starts\.yaml: needs goal\.key)",
     2,
     true},
    {"scenario_reference_entry",
     "plan s_reference_missing.yaml -o {out}",
     R"(s_reference_missing\.yaml:\d+: start\.key = no_such_start: not in .*stage_1_starts\.yaml .*)",
     2,
     true},
    {"scenario_device_reference",
     "plan s_fifo_reference.yaml -o {out}",
     R"(/dev/zero: is not a regular file)"},
    {"scenario_map_missing",
     "plan s_map_missing.yaml -o {out}",
     R"(.*no_such_map\.bt: file: does not exist)"},
    {"scenario_map_truncated",
     "run s_map_truncated.yaml -o {out}",
     R"(.*truncated\.bt: data = byte \d+: truncated: .*)"},
    {"scenario_no_drivable_ground",
     "plan s_no_ground.yaml -o {out}",
     R"(.*wall\.bt: ground = \d+ drivable cells, none inside the workspace: .*)"},
    {"scenario_start_not_drivable", "plan s_start_off.yaml -o {out}/plan", "start_not_drivable", 1},
    // The reference query files of a campaign's data folder.
    {"campaign_wrong_type",
     "campaign list c_stage_1.yaml --data campaign_ws",
     R"(campaign_ws/scenarios/stage_1_workspace\.yaml:\d+: ws_x_max = five: must be a number)",
     2,
     true},
    {"campaign_unknown_key",
     "campaign list c_stage_1.yaml --data campaign_starts",
     R"(campaign_starts/scenarios/stage_1_starts\.yaml:\d+: test_1\.initial_pos_ugv_q: unknown key .*)",
     2,
     true},
    {"campaign_missing_folder",
     "campaign list c_stage_1.yaml --data {in}",
     R"(--data = .*/inputs: has no scenarios/ folder)"},
    // Octree files (map, simulate --map, verify --map).
    {"octree_truncated",
     "map info truncated.bt",
     R"(truncated\.bt: data = byte \d+: truncated: the tree's bit stream ends early)"},
    {"octree_trailing_bytes",
     "map distance trailing.bt --at 0,0,1",
     R"(trailing\.bt: data = 3 bytes: trailing bytes after the tree \(corrupt\))"},
    {"octree_not_an_octree",
     "simulate good_mission.yaml --map not_octree.bt -o {out}",
     R"(not_octree\.bt: header = hello, I am not an octree: is not an OctoMap octree .*)"},
    {"octree_empty_file", "map info empty.bt", R"(empty\.bt: file = 0 bytes: is empty, .*)"},
    {"octree_bad_resolution",
     "verify good_mission.yaml --map bad_res.bt",
     R"(bad_res\.bt: header\.res = -1: must be a resolution in \(0, 1000\] m)"},
    {"octree_bad_size",
     "map info bad_size.bt",
     R"(bad_size\.bt: header\.size = 1\d+: does not match the \d+ nodes in the data \(corrupt\))"},
    {"octree_no_data",
     "map info no_data.bt",
     R"(no_data\.bt: header: ends without a "data" line \(truncated\?\))"},
    {"octree_full_truncated",
     "map info truncated.ot",
     R"(truncated\.ot: data = byte \d+: truncated: the tree's data ends early)"},
    {"octree_full_corrupt",
     "map info corrupt.ot",
     R"(corrupt\.ot: data = byte \d+: corrupt: log-odds not finite)"},
    // Run folders (evaluate).
    {"run_folder_cells",
     "evaluate {in}/r_cells",
     R"(.*r_cells/uav\.csv:5: row = 3 cells: must have the header's 21 cells)"},
    {"run_folder_not_a_number",
     "evaluate {in}/r_number",
     R"(.*r_number/ugv\.csv:5: t = zz: must be a number)"},
    {"run_folder_time_not_finite",
     "evaluate {in}/r_time_nan",
     R"(.*r_time_nan/uav\.csv:2: t = nan: must be finite)"},
    {"run_folder_waypoint_range",
     "evaluate {in}/r_waypoint",
     R"(.*r_waypoint/events\.csv:2: waypoint = 77: must be a whole number from -1 to 2)"},
    {"run_folder_joint_not_whole",
     "evaluate {in}/r_joint",
     R"(.*r_joint/tether\.csv:3: joint = 1\.5: must be a whole number from 0 to \d+)"},
    {"run_folder_column_missing",
     "evaluate {in}/r_column",
     R"(.*r_column/ugv\.csv:1: header = tether_length: column missing)"},
    {"run_folder_unknown_event",
     "evaluate {in}/r_event",
     R"(.*r_event/events\.csv:2: event = begin: must be one of .*)"},
    {"run_folder_no_header",
     "evaluate {in}/r_header",
     R"(.*r_header/tether\.csv:1: header: must name the columns)"},
    {"run_folder_summary_count",
     "evaluate {in}/r_summary_count",
     R"(.*r_summary_count/summary\.json: targets_total = 1e\+?300: must be a whole number .*)"},
    {"run_folder_summary_not_json",
     "evaluate {in}/r_summary_json",
     R"(.*r_summary_json/summary\.json: file = summary\.json: is not JSON)"},
    {"run_folder_summary_status",
     "evaluate {in}/r_summary_status",
     R"(.*r_summary_status/summary\.json: status = done: must be one of .*)"},
    {"run_folder_config",
     "evaluate {in}/r_config",
     R"(.*r_config/config\.yaml:\d+: tether\.element_length = 0\.3: must be > 0 and <= 0\.2)"},
    {"run_folder_mission",
     "evaluate {in}/r_mission",
     R"(.*r_mission/mission\.yaml:\d+: tether\.length0\.length = -2\.5: must be > 0)"},
    {"run_folder_file_missing",
     "evaluate {in}/r_missing",
     R"(.*r_missing/events\.csv: file = events\.csv: missing from the run folder)"},
    {"run_folder_not_a_folder",
     "evaluate a_file",
     R"(a_file: folder = a_file: must be a run folder)"},
    // Flags.
    {"flag_count_not_a_number",
     "simulate good_mission.yaml --waypoints abc -o {out}",
     R"(--waypoints = abc: must be a whole number >= 0)"},
    {"flag_count_negative",
     "simulate good_mission.yaml --waypoints -1 -o {out}",
     R"(--waypoints = -1: must be a whole number >= 0)"},
    {"flag_unknown_backend",
     "simulate good_mission.yaml --backend bullet -o {out}",
     R"(--backend = bullet: must be one of .*)"},
    {"flag_winch_with_trajectory",
     "run s_good.yaml --tracking trajectory --winch ptr -o {out}",
     R"(--winch = ptr: applies to waypoint tracking only .*)"},
    {"flag_time_limit_nan",
     "plan s_good.yaml --time-limit nan -o {out}",
     R"(--time-limit = nan: must be a finite number)"},
    {"flag_time_limit_negative",
     "plan s_good.yaml --time-limit -3 -o {out}",
     R"(--time-limit = -3: must be > 0)"},
    {"flag_seed_negative",
     "plan s_good.yaml --seed -1 -o {out}",
     R"(--seed = -1: must be a non-negative integer)"},
    {"flag_unknown_planner",
     "plan s_good.yaml --planner astar -o {out}",
     R"(--planner = astar: must be one of .*)"},
    {"flag_negative_length",
     "catenary --from 0,0,0 --to 1,0,0 --length=-2",
     R"(--length = -2: must be > 0)"},
    {"flag_vector",
     "catenary --from 0,0 --to 1,0,0 --length 2",
     R"(--from = 0,0: must be three finite numbers X,Y,Z)"},
    {"flag_missing_required", "catenary --from 0,0,0 --to 1,0,0", R"(--length: is required)"},
    {"flag_unknown",
     "simulate good_mission.yaml --speed 3 -o {out}",
     R"(--speed: unknown flag \(see --help\))"},
    {"flag_extra_argument",
     "map info wall.bt other.bt",
     R"(other\.bt: unexpected argument \(see --help\))"},
    {"flag_format", "evaluate {in}/run_good --format xml", R"(--format = xml: must be one of .*)"},
    {"flag_paper_row", "evaluate {in}/run_good --paper table9", R"(--paper = table9: must be .*)"},
    {"campaign_unknown_map",
     "campaign list c_stage_9.yaml --data campaign_ws",
     R"(c_stage_9\.yaml:1: maps\[0\] = stage_9: is not a built-in world nor a map of .*)"},
    {"flag_workspace",
     "map distance wall.bt --at 0,0,1 --workspace 1,2,3",
     R"(--workspace = 1,2,3: .*)"},
    {"flag_clearance_negative",
     "verify good_mission.yaml --map wall.bt --uav-clearance=-1",
     R"(--uav-clearance = -1: must be >= 0)"},
    {"flag_commands_missing",
     "simulate good_mission.yaml --commands /no/such/fifo -o {out}",
     R"(--commands = /no/such/fifo: cannot be opened)"},
    {"flag_output_under_a_file",
     "simulate good_mission.yaml -o {in}/a_file/run",
     R"(--output = .*a_file/run: cannot be created: .*a_file is not a folder)"},
    {"flag_output_is_a_file",
     "plan s_good.yaml -o {in}/a_file",
     R"(--output = .*a_file: is not a folder)"},
    {"flag_output_run",
     "run s_good.yaml -o {in}/a_file/x/y",
     R"(--output = .*a_file/x/y: cannot be created: .*a_file is not a folder)"},
};

INSTANTIATE_TEST_SUITE_P(Table,
                         BadInput,
                         ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

// A killed run: the CSV's cut-short last row is dropped with a note, the rest evaluated.
TEST(BadInputRunFolder, PartialLastRowIsEvaluatedWithANote) {
  const fs::path dir = Inputs() / "r_partial";
  const fs::path err = Scratch() / "partial.stderr";
  const int whole_status = RunShell(MARSUPIAL_BINARY_DIR "/cli/marsupial evaluate " +
                                    (Inputs() / "run_good").string() + " >/dev/null 2>&1")
                               .status;
  const ProcessResult run = RunShell(MARSUPIAL_BINARY_DIR "/cli/marsupial evaluate " +
                                     dir.string() + " --format json 2>" + err.string());
  EXPECT_EQ(run.status, whole_status) << ReadText(err);
  const std::string uav = ReadText(Inputs() / "run_good" / "uav.csv");
  EXPECT_EQ(ReadText(err),
            "marsupial: note: uav.csv: line " +
                std::to_string(std::count(uav.begin(), uav.end(), '\n')) +
                " cut short (a stopped run): read up to the last whole row\n");
  EXPECT_TRUE(fs::exists(dir / "metrics.json"));
}

}  // namespace
