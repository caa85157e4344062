// Tests of reading a run folder and evaluating it, on a small folder written by the test.
#include "marsupial/eval/run_folder.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "marsupial/eval/evaluate.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"

namespace marsupial::eval {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A flat-ground run: the UAV rises 1 m while the UGV stays; one waypoint, reached at t = 1 s.
fs::path MakeFolder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  SaveScenario(dir / "config.yaml", Scenario{});
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = {0, 0, 3}, .tether_length = 2.0, .time_s = {}});
  SaveMission(dir / "mission.yaml", mission);
  Write(dir / "uav.csv",
        "t,x,y,z,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,target_x,target_y,target_z,waypoint,thrust,tension,"
        "airborne\n"
        "0.000,0,0,2,0,0,1,0,0,0,1,0,0,0,0,0,3,0,15,0.5,1\n"
        "0.500,0,0,2.5,0,0,1,0,0,0,1,0,0,0,0,0,3,0,15,0.5,1\n"
        "1.000,0,0,3,0,0,0,0,0,0,1,0,0,0,0,0,3,0,15,0.5,1\n");
  Write(dir / "ugv.csv",
        "t,x,y,z,yaw,vx,vy,yaw_rate,target_x,target_y,target_yaw,waypoint,tether_length,"
        "tether_rate,drum_angle,target_length,tension_uav,tension_drum,tether_contacts\n"
        "0.000,0,0,0,0,0,0,0,0,0,0,0,1.0,0,0,1.5,0,0,0\n"
        "0.500,0,0,0,0,0,0,0,0,0,0,0,1.5,0,0,1.5,0,0,0\n"
        "1.000,0,0,0,0,0,0,0,0,0,0,0,2.0,0,0,2.0,0,0,0\n"
        "1.500,0,0,0");  // a row cut short by a stopped run
  Write(dir / "tether.csv",
        "t,joint,x,y,z,tension,on_drum\n"
        "1.000,0,0,0,3,1.5,0\n"
        "1.000,1,0,0,2.5,1.4,0\n"
        "1.000,2,0,0,2.0,1.3,0\n"
        "1.000,3,0,0,1.5,1.2,0\n"
        "1.000,4,0.1,0,1.2,9.0,1\n");
  Write(dir / "events.csv",
        "t,event,waypoint,value,detail\n"
        "0.000,start,0,1.0,uav airborne\n"
        "1.000,waypoint_reached,0,0.0,\n");
  Write(dir / "summary.json",
        R"({"schema": "marsupial-summary/1", "status": "completed", "message": "",
            "sim_time": 1.0, "wall_time": 0.5, "real_time_factor": 2.0, "targets_reached": 1,
            "targets_missed": 0, "targets_total": 1, "backend": "ode", "step": 0.001,
            "steps": 1000, "tether_step_min": 0.001, "winch_mode": "ptr",
            "tracking": "waypoints"})");
  return dir;
}

TEST(LoadRunFolder, ReadsEveryFile) {
  const RunFolder run = LoadRunFolder(MakeFolder("run_read"));
  ASSERT_EQ(run.recording.uav.size(), 3u);
  ASSERT_EQ(run.recording.ugv.size(), 3u);  // the cut row is dropped
  // A summary from before tether_step_max: the tether stepped with the world.
  ASSERT_TRUE(run.summary.has_value());
  EXPECT_DOUBLE_EQ(run.summary->summary.tether_step_max_s, 0.001);
  EXPECT_DOUBLE_EQ(run.recording.uav[1].p_WA.z(), 2.5);
  EXPECT_DOUBLE_EQ(run.recording.ugv[2].tether_length, 2.0);
  ASSERT_EQ(run.recording.tether.size(), 1u);
  const TetherFrame& frame = run.recording.tether[0];
  EXPECT_EQ(frame.p_WJ.size(), 5u);
  ASSERT_TRUE(frame.p_WO.has_value());
  EXPECT_DOUBLE_EQ(frame.p_WO->z(), 1.25);  // the default outlet above the UGV
  // Joints 0..3 hang; the outlet closes the hanging part.
  EXPECT_EQ(frame.Hanging().size(), 5u);
  EXPECT_DOUBLE_EQ(frame.Hanging().back().z(), 1.25);
  ASSERT_EQ(run.recording.events.size(), 2u);
  EXPECT_EQ(run.recording.events[1].kind, sim::SimEvent::kWaypointReached);
  ASSERT_TRUE(run.summary.has_value());
  EXPECT_EQ(run.summary->summary.status, sim::SimStatus::kCompleted);
  EXPECT_EQ(run.summary->summary.backend, TetherBackend::kOde);
  EXPECT_EQ(run.summary->winch_mode, WinchMode::kPtr);
  EXPECT_DOUBLE_EQ(run.summary->summary.real_time_factor, 2.0);
  EXPECT_EQ(run.summary->build.revision, "unknown");  // a file without a build block
}

TEST(LoadRunFolder, NamesTheFileLineAndColumnOfBadInput) {
  const fs::path dir = MakeFolder("run_bad");
  Write(dir / "uav.csv",
        Read(dir / "uav.csv") + "2.0,0,0,x,0,0,0,0,0,0,1,0,0,0,0,0,3,0,15,0.5,1\n");
  try {
    LoadRunFolder(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.field(), "z");
    EXPECT_EQ(e.value(), "x");
    EXPECT_NE(e.source().find("uav.csv"), std::string::npos);
  }
  Write(dir / "events.csv", "t,event,value,detail\n");
  fs::remove(dir / "uav.csv");
  EXPECT_THROW(LoadRunFolder(dir), InputError);
}

TEST(LoadRunFolder, UnknownEventAndStatusNamesAreErrorsNamingTheFile) {
  const fs::path dir = MakeFolder("run_names");
  Write(dir / "events.csv", "t,event,waypoint,value,detail\n0.000,start,0,1.0,\n1.0,landed,0,0,\n");
  try {
    LoadRunFolder(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "event");
    EXPECT_EQ(e.value(), "landed");
  }
  MakeFolder("run_names");
  std::string summary = Read(dir / "summary.json");
  summary.replace(summary.find("\"completed\""), 11, "\"finished\"");
  Write(dir / "summary.json", summary);
  try {
    LoadRunFolder(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "status");
    EXPECT_EQ(e.value(), "finished");
    EXPECT_NE(e.source().find("summary.json"), std::string::npos);
  }
}

TEST(EvaluateRunFolder, WritesMetricsAndReport) {
  const fs::path dir = MakeFolder("run_evaluate");
  const Evaluation e = EvaluateRunFolder(dir, nullptr);
  EXPECT_TRUE(e.outcome.ok);
  EXPECT_EQ(e.metrics.paper.targets_reached, 1);
  EXPECT_DOUBLE_EQ(e.metrics.paper.sim_time, 1.0);
  EXPECT_DOUBLE_EQ(e.metrics.paper.dist_uav, 1.0);
  EXPECT_DOUBLE_EQ(e.metrics.paper.tether_released, 1.0);
  const std::string metrics = Read(dir / "metrics.json");
  EXPECT_NE(metrics.find(R"("schema": "marsupial-metrics/2")"), std::string::npos);
  EXPECT_NE(metrics.find(R"("failed_stage": null)"), std::string::npos);
  EXPECT_NE(metrics.find(R"("unit": "m")"), std::string::npos);
  const std::string report = Read(dir / "report.html");
  EXPECT_NE(report.find("marsupial-report/1"), std::string::npos);
  EXPECT_NE(report.find(R"("id":"tether_len")"), std::string::npos);
}

}  // namespace
}  // namespace marsupial::eval
