// Simulation: builds the ODE world of a run and steps it under the mission tracker.
#include "marsupial/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include <ode/ode.h>

#include "marsupial/maps/ugv_body.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/time_law.hpp"
#include "marsupial/sim/hanging_start.hpp"

#include "body_contact.hpp"
#include "contact_geometry.hpp"
#include "tether_physics.hpp"
#include "ugv_contact.hpp"
#include "watchdogs.hpp"

namespace marsupial::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTakeoffClimb = 0.5;  // [m] vertical climb off the platform first.
constexpr double kMaxUavSpeed = 50.0;  // [m/s] faster is divergence.
constexpr int kStopPollSteps = 100;
constexpr int kDivergencePollSteps = 10;
constexpr double kObstacleQueryRange = 1.0;  // [m]
constexpr double kMaxGroundStep = 0.1;       // [m] larger height changes are holes in the map.
constexpr double kEpisodeHold = 0.5;         // [s] a condition false this long ends its episode.
// A time law starts once every robot is within this share of its tolerance at waypoint 0.
constexpr double kLawStartTolerance = 0.1;
constexpr double kUgvContact = 0.01;       // [m] a UGV body this near an obstacle touches it.
constexpr double kUgvGradientStep = 0.01;  // [m] finite differences of the UGV's clearance.
// The UGV body's clearance is measured only this near an obstacle [m].
constexpr double kUgvClearanceRange = 0.3;

Eigen::Vector3d ToEigen(const dReal* v) { return {v[0], v[1], v[2]}; }

Eigen::Matrix3d RotationOf(dBodyID body) {
  const dReal* r = dBodyGetRotation(body);
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

// ODE is initialised once per process and never closed: worlds come and go.
void InitOdeOnce() {
  static const bool done = [] {
    dInitODE2(0);
    return true;
  }();
  (void)done;
}

enum class Phase { kOnPlatform, kTakeoff, kTracking, kDone };

// A condition reported once per episode: it begins when the condition turns true and ends once it
// has stayed false for kEpisodeHold, so a condition that flickers makes one event, not many.
class Episode {
 public:
  enum class Edge { kNone, kBegin, kEnd };
  Edge Update(bool now, double t) {
    if (now) {
      last_true_ = t;
      if (active_) return Edge::kNone;
      active_ = true;
      return Edge::kBegin;
    }
    if (active_ && t - last_true_ >= kEpisodeHold) {
      active_ = false;
      return Edge::kEnd;
    }
    return Edge::kNone;
  }

 private:
  bool active_ = false;
  double last_true_ = 0.0;
};

// The tracking a run uses: kAuto resolved by whether the mission has times.
TrackingMode ResolveTracking(TrackingMode mode, const Mission& mission) {
  if (mode == TrackingMode::kAuto) {
    return mission.HasTimes() ? TrackingMode::kTrajectory : TrackingMode::kWaypoints;
  }
  if (mode == TrackingMode::kTrajectory && !mission.HasTimes()) {
    throw InputError("sim.tracking", "trajectory", "needs a mission with a time at every waypoint");
  }
  return mode;
}

// The box of the mission's UAV and UGV waypoints and the UAV's start [m].
Box MissionBounds(const Mission& mission, const Eigen::Vector3d& p_WA_start) {
  Box box = Box::Empty().Including(p_WA_start);
  for (const Waypoint& w : mission.waypoints) box = box.Including(w.p_WA).Including(w.p_WG);
  return box;
}

// Steps between recorded rows at `rate_hz` [Hz] with steps of `step_s` [s].
long long RecordEvery(double rate_hz, double step_s) {
  return std::max(1LL, std::llround(1.0 / (rate_hz * step_s)));
}

}  // namespace

std::string_view SimStatusName(SimStatus status) { return EnumName(status); }

namespace {

// The event that ends a run with status `s`.
SimEvent FinishEvent(SimStatus s) {
  switch (s) {
    case SimStatus::kTimedOut:
      return SimEvent::kTimedOut;
    case SimStatus::kDiverged:
      return SimEvent::kDiverged;
    case SimStatus::kInterrupted:
      return SimEvent::kInterrupted;
    case SimStatus::kRunning:
    case SimStatus::kCompleted:
      break;
  }
  return SimEvent::kCompleted;
}

}  // namespace

// NOLINTNEXTLINE(clang-analyzer-optin.performance.Padding): members in build order; one per run.
struct Simulation::Impl {
  Impl(const Model& m, const Mission& mission, SimulationOptions opts);
  ~Impl();

  void Step();
  void UpdateTargets();
  void ControlUgv(double dt);
  void ControlWinch(double dt);
  void ControlUav(double dt);
  void ReadState(double dt);
  void CheckDivergence();
  std::string Watch();
  double DepthBelowGround(const Eigen::Vector3d& p) const;
  void Track();
  void TrackLaw();
  void JudgeWaypoints(bool final);
  bool Within(double e_uav, double e_ugv, double e_len) const;
  bool ServeLiveCommand();
  void ResolveUavContact();
  Eigen::Vector2d HeldOutOfObstacles(const Eigen::Vector2d& v, double step);
  double UgvBodyClearance(const Eigen::Vector3d& p_WG, double yaw) const;
  void PollCommands();
  void CheckContacts();
  void Emit(SimEvent event, int wp, double value, const std::string& detail = "");
  void Finish(SimStatus s, const std::string& message);
  Eigen::Vector3d Outlet() const {
    return UgvPointInWorld(ugv.p_WG, ugv.yaw, model.robot.winch.p_GO);
  }
  Eigen::Vector3d Platform() const {
    return UgvPointInWorld(ugv.p_WG, ugv.yaw, model.robot.winch.p_GP);
  }
  double GroundBelow(double x, double y, double z) const {
    if (model.world == nullptr) return 0.0;
    return model.world->ground.HeightBelow(x, y, z).value_or(z);
  }

  const Model& model;
  Mission mission;
  SimulationOptions options;
  double dt = 0.001;
  long long robot_every = 1;
  // Owns the ODE world (and so its bodies and joints), also when the constructor throws;
  // declared before the tether, which goes first.
  struct OdeWorld {
    dWorldID id = nullptr;
    ~OdeWorld() {
      if (id) dWorldDestroy(id);
    }
  } ode;
  dWorldID world = nullptr;
  dBodyID ugv_body = nullptr;
  dBodyID uav_body = nullptr;
  dJointID landed = nullptr;
  std::unique_ptr<ContactGeometry> contacts;
  std::unique_ptr<TetherPhysics> tether;
  std::unique_ptr<UavController> uav_controller;
  std::unique_ptr<UgvController> ugv_controller;
  std::unique_ptr<WinchController> winch_controller;

  SimStatus status = SimStatus::kRunning;
  std::string message;
  double t = 0.0;
  long long steps = 0;
  Phase phase = Phase::kOnPlatform;
  int wp = 0;
  double wp_start = 0.0;
  int reached = 0;
  int missed = 0;
  Episode raised;
  Episode clamped;

  UgvState ugv;
  UgvMotion ugv_motion;
  UgvCommand ugv_command;
  UavState uav;
  UavCommand uav_command;
  UavActuation actuation;
  double max_thrust = 0.0;
  WinchState winch;
  double initial_length = 0.0;
  double min_length = 0.0;
  double max_length = 0.0;
  double target_length = 0.0;
  double yaw_uav = 0.0;

  std::optional<Eigen::Vector3d> live_uav;
  std::optional<Eigen::Vector2d> live_ugv;
  std::optional<double> live_length;
  double live_start = 0.0;

  // Trajectory tracking: the law, its clock (paused while a live command is served and until
  // the robots are back where the law paused) and its reference now.
  TrackingMode tracking = TrackingMode::kWaypoints;
  std::optional<TimeLaw> law;
  bool law_running = false;
  bool law_paused = false;
  double law_t = 0.0;
  double live_end = 0.0;  // When the last live command ended [s].
  MissionState ref;
  double target_rate = 0.0;

  ContactCache uav_cache;
  bool uav_touched = false;
  bool ugv_touched = false;
  double ugv_clearance = 0.0;              // Body clearance when last measured [m].
  double ugv_travel = kUgvClearanceRange;  // Distance driven since [m].

  Episode uav_contact;
  Episode ugv_contact;
  Episode tether_contact;
  Episode ground_gap;
  std::vector<EventRow> events;

  std::optional<Watchdogs> watchdogs;
  std::optional<double> takeoff_began;
  double takeoff_climb = kTakeoffClimb;  // [m] above the platform before tracking.
  std::vector<TetherJointState> joint_states;
  std::vector<Eigen::Vector3d> p_W_joints;
};

Simulation::Impl::Impl(const Model& m, const Mission& mission_in, SimulationOptions opts)
    : model(m),
      mission(mission_in),
      options(std::move(opts)),
      dt(m.sim.step_s),
      robot_every(RecordEvery(m.sim.robot_rate_hz, m.sim.step_s)) {
  mission.Validate();
  tracking = ResolveTracking(model.sim.tracking, mission);
  if (tracking == TrackingMode::kTrajectory) law.emplace(mission);
  InitOdeOnce();
  // QuickStep reorders constraints with ODE's global random generator: seed it per run.
  dRandSetSeed(0);
  ode.id = dWorldCreate();
  world = ode.id;
  dWorldSetGravity(world, 0.0, 0.0, -kGravity);
  dWorldSetAutoDisableFlag(world, 0);

  // UGV: a kinematic body at waypoint 0 on the ground.
  const Waypoint& first = mission.waypoints.front();
  ugv.p_WG = first.p_WG;
  if (model.world == nullptr) {
    ugv.p_WG.z() = 0.0;
  } else {
    ugv.p_WG.z() = GroundBelow(first.p_WG.x(), first.p_WG.y(), first.p_WG.z() + 0.2);
  }
  ugv.yaw = first.yaw_WG;
  ugv_body = dBodyCreate(world);
  dMass ugv_mass;
  const Eigen::Vector3d size = model.robot.ugv.body_size;
  dMassSetBoxTotal(&ugv_mass, model.robot.ugv.mass, size.x(), size.y(), size.z());
  dBodySetMass(ugv_body, &ugv_mass);
  dBodySetKinematic(ugv_body);
  dBodySetPosition(ugv_body, ugv.p_WG.x(), ugv.p_WG.y(), ugv.p_WG.z());
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0.0, 0.0, 1.0, ugv.yaw);
  dBodySetRotation(ugv_body, R);

  // UAV: a rigid body on the platform, or where the options put it.
  const Eigen::Vector3d platform = Platform();
  uav.p_WA = options.uav_start.value_or(platform);
  const bool on_platform = (uav.p_WA - platform).norm() <= model.robot.winch.platform_radius;
  if (on_platform) uav.p_WA = platform;
  // A mission that starts with the UAV on the platform plans its own take-off: no climb first.
  if ((mission.waypoints.front().p_WA - platform).norm() <= model.robot.winch.platform_radius) {
    takeoff_climb = 0.0;
  }
  yaw_uav = ugv.yaw;
  uav.q_WA = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_uav, Eigen::Vector3d::UnitZ()));
  uav_body = dBodyCreate(world);
  dMass uav_mass;
  const Eigen::Vector3d I = UavInertia(model.robot.uav.mass, model.robot.uav.radius);
  dMassSetParameters(&uav_mass, model.robot.uav.mass, 0, 0, 0, I.x(), I.y(), I.z(), 0, 0, 0);
  dBodySetMass(uav_body, &uav_mass);
  dBodySetPosition(uav_body, uav.p_WA.x(), uav.p_WA.y(), uav.p_WA.z());
  dBodySetRotation(uav_body, R);
  if (on_platform) {
    landed = dJointCreateFixed(world, nullptr);
    dJointAttach(landed, uav_body, ugv_body);
    dJointSetFixed(landed);
    phase = Phase::kOnPlatform;
  } else {
    phase = Phase::kTracking;
  }

  // Winch and tether.
  const TetherLayout& layout = model.layout;
  const int free = std::min<int>(model.tether.initial_free_elements,
                                 static_cast<int>(layout.element_lengths.size()));
  const double distance = (uav.p_WA - Outlet()).norm();
  // A UAV airborne at the start of a time law holds the law's first length (when it reaches).
  const bool law_length = law && !on_platform && first.tether_length >= distance &&
                          first.tether_length >= layout.joint_arc[free];
  initial_length = options.deployed_length.value_or(
      law_length ? first.tether_length
                 : std::max(layout.joint_arc[free], model.sim.rtta_k * distance));
  max_length =
      std::min({model.tether.max_length, model.robot.winch.capacity, layout.total_length()});
  min_length = std::min(layout.joint_arc[free], initial_length);
  if (initial_length < distance - 1e-9 || initial_length > layout.total_length() + 1e-9) {
    throw InputError("tether",
                     std::to_string(initial_length),
                     "the initial hanging length must lie between the outlet-to-UAV distance and "
                     "the tether's total length");
  }
  initial_length = std::min(initial_length, layout.total_length());
  winch.length = initial_length;
  target_length = initial_length;
  contacts = std::make_unique<ContactGeometry>(model);
  TetherInit init;
  init.model = &model;
  init.world = world;
  init.uav = {uav_body, Eigen::Vector3d::Zero()};
  init.drum = {ugv_body, model.robot.winch.p_GO};
  init.deployed_length = initial_length;
  std::optional<HangingStart> hanging;
  if (!on_platform) {
    std::optional<double> ground_z;
    if (model.world != nullptr) {
      ground_z = ugv.p_WG.z();
    } else if (model.ground_plane) {
      ground_z = 0.0;
    }
    hanging = CatenaryStart(
        layout, model.tether.linear_density, uav.p_WA, Outlet(), initial_length, ground_z);
  }
  if (options.initial_joints) {
    init.p_W_joints = *options.initial_joints;
    const std::size_t expected = layout.LastHangingJoint(initial_length) + 2;
    if (init.p_W_joints.size() != expected || (init.p_W_joints.front() - uav.p_WA).norm() > 1e-6 ||
        (init.p_W_joints.back() - Outlet()).norm() > 1e-6) {
      throw InputError("initial_joints",
                       std::to_string(init.p_W_joints.size()) + " points",
                       "the start shape needs " + std::to_string(expected) +
                           " points from the UAV's start to the outlet");
    }
  } else if (hanging) {
    init.p_W_joints = hanging->p_W_joints;
  } else {
    init.p_W_joints = VShapeJoints(layout, uav.p_WA, Outlet(), initial_length);
  }
  init.contacts = contacts.get();
  init.sync_steps = {robot_every, RecordEvery(model.sim.tether_rate_hz, dt)};
  tether = MakeTetherPhysics(model.sim.backend, init);
  if (!tether) {
    throw InputError("sim.backend",
                     std::string(EnumName(model.sim.backend)),
                     "this build has no such tether backend");
  }

  uav_controller = options.uav_controller ? std::move(options.uav_controller)
                                          : MakeUavController(model.robot.uav, model.sim.gains.uav);
  ugv_controller = options.ugv_controller ? std::move(options.ugv_controller)
                                          : MakeUgvController(model.robot.ugv, model.sim.gains.ugv);
  winch_controller = options.winch_controller
                         ? std::move(options.winch_controller)
                         : MakeWinchController(model.robot.winch, model.sim.gains.winch);
  if (hanging) {
    // Already holding: the controller knows the pull, and the UAV is tilted so that its thrust
    // balances its weight and the pull.
    uav_controller->StartHolding(hanging->f_W_uav);
    const Eigen::Vector3d z_d =
        (model.robot.uav.mass * kGravity * Eigen::Vector3d::UnitZ() - hanging->f_W_uav)
            .normalized();
    const Eigen::Vector3d y_d =
        z_d.cross(Eigen::Vector3d(std::cos(yaw_uav), std::sin(yaw_uav), 0.0)).normalized();
    Eigen::Matrix3d R_d;
    R_d << y_d.cross(z_d), y_d, z_d;
    uav.q_WA = Eigen::Quaterniond(R_d);
    const dQuaternion q = {uav.q_WA.w(), uav.q_WA.x(), uav.q_WA.y(), uav.q_WA.z()};
    dBodySetQuaternion(uav_body, q);
  }
  uav_command.yaw = yaw_uav;
  uav_command.speed = model.robot.uav.cruise_speed;
  uav_command.p_WA = uav.p_WA;
  ugv_command.speed = model.robot.ugv.cruise_speed;
  ugv_command.p_WG = ugv.p_WG.head<2>();
  ugv_command.yaw = ugv.yaw;
  watchdogs.emplace(
      model.sim,
      model.world != nullptr ? model.world->workspace : MissionBounds(mission, uav.p_WA),
      [this](const Eigen::Vector3d& p) { return DepthBelowGround(p); });
  Emit(SimEvent::kStart, 0, initial_length, on_platform ? "uav on the platform" : "uav airborne");
}

Simulation::Impl::~Impl() {
  // The tether's ODE objects go before the world that holds them.
  tether.reset();
}

void Simulation::Impl::Emit(SimEvent event, int waypoint, double value, const std::string& detail) {
  events.push_back({t, event, waypoint, value, detail});
}

void Simulation::Impl::Finish(SimStatus s, const std::string& why) {
  if (status != SimStatus::kRunning) return;
  status = s;
  message = why;
  phase = Phase::kDone;
  Emit(FinishEvent(s), wp, t, why);
}

void Simulation::Impl::UpdateTargets() {
  const int n = static_cast<int>(mission.waypoints.size());
  const Waypoint& w = mission.waypoints[std::min(wp, n - 1)];
  if (phase == Phase::kTakeoff || phase == Phase::kOnPlatform) {
    const Eigen::Vector3d p = Platform();
    uav_command.p_WA = p + Eigen::Vector3d(0.0, 0.0, takeoff_climb);
  } else {
    uav_command.p_WA = live_uav.value_or(w.p_WA);
  }
  ugv_command.p_WG = live_ugv.value_or(w.p_WG.head<2>());
  ugv_command.yaw = live_ugv ? ugv.yaw : w.yaw_WG;
  // On the law: its reference, its velocity and acceleration fed forward (held while paused).
  const bool on_law = law_running && !live_uav && !live_ugv && !live_length;
  if (law_running) {
    ref = law->At(law_t);
    if (law_paused) {
      ref.v_WG.setZero();
      ref.a_WG.setZero();
      ref.yaw_rate_WG = 0.0;
      ref.v_WA.setZero();
      ref.a_WA.setZero();
      ref.tether_rate = 0.0;
    }
  }
  if (law_running && !on_law) {
    // Serving a live command: what it does not move holds the law's paused state.
    uav_command.p_WA = live_uav.value_or(ref.p_WA);
    ugv_command.p_WG = live_ugv.value_or(ref.p_WG.head<2>());
    ugv_command.yaw = live_ugv ? ugv.yaw : ref.yaw_WG;
  }
  if (on_law) {
    uav_command.mode = UavMode::kTrajectory;
    uav_command.p_WA = ref.p_WA;
    uav_command.v_WA = ref.v_WA;
    uav_command.a_WA = ref.a_WA;
    ugv_command.mode = UgvMode::kTrajectory;
    ugv_command.p_WG = ref.p_WG.head<2>();
    ugv_command.yaw = ref.yaw_WG;
    ugv_command.v_WG = ref.v_WG.head<2>();
    ugv_command.yaw_rate = ref.yaw_rate_WG;
  } else {
    uav_command.mode = UavMode::kPosition;
    ugv_command.mode = UgvMode::kPosition;
  }

  // Winch target: rtta k x distance or the planned length, never shorter than the straight
  // distance plus the margin, and within what the drum holds. A planned length must also
  // reach the UAV's target: an inextensible tether would otherwise hold the UAV short of it.
  const double distance = (uav.p_WA - Outlet()).norm();
  const bool rtta = tracking == TrackingMode::kWaypoints &&
                    model.sim.winch_mode == WinchMode::kRtta && !live_length;
  const double needed = rtta ? distance : std::max(distance, (uav_command.p_WA - Outlet()).norm());
  double target =
      rtta ? model.sim.rtta_k * distance : (law_running ? ref.tether_length : w.tether_length);
  target_rate = 0.0;
  if (on_law) {
    target = ref.tether_length;
    target_rate = ref.tether_rate;
  }
  if (live_length) target = *live_length;
  const bool short_target = target < needed;
  if (short_target) {
    target = needed * (1.0 + model.sim.short_length_margin);
    target_rate = 0.0;
  }
  if (raised.Update(short_target, t) == Episode::Edge::kBegin) {
    Emit(SimEvent::kLengthRaised, wp, target, "target shorter than the outlet-to-UAV distance");
  }
  // On the platform and during take-off the tether rests at its shortest hanging length: a
  // target below it is the resting state, not a clamp.
  const bool resting = phase == Phase::kOnPlatform || phase == Phase::kTakeoff;
  const bool outside = target < min_length || target > max_length;
  if (outside) target = std::clamp(target, min_length, max_length);
  if (clamped.Update(outside && !resting, t) == Episode::Edge::kBegin) {
    Emit(SimEvent::kLengthClamped, wp, target, "target outside the winch's range");
  }
  target_length = target;
}

void Simulation::Impl::ControlUgv(double step) {
  const UgvMotion wanted = ugv_controller->Update(ugv, ugv_command, step);
  // Speed, acceleration and turn-rate limits of the base.
  Eigen::Vector2d v = wanted.v_WG;
  if (v.norm() > model.robot.ugv.max_speed) v *= model.robot.ugv.max_speed / v.norm();
  Eigen::Vector2d dv = v - ugv_motion.v_WG;
  const double max_dv = model.robot.ugv.max_accel * step;
  if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
  ugv_motion.v_WG += dv;
  ugv_motion.v_WG = HeldOutOfObstacles(ugv_motion.v_WG, step);
  ugv_motion.yaw_rate =
      std::clamp(wanted.yaw_rate, -model.robot.ugv.max_yaw_rate, model.robot.ugv.max_yaw_rate);
  const Eigen::Vector2d next = ugv.p_WG.head<2>() + ugv_motion.v_WG * step;
  // Follow the ground, but not into holes of the map: a height change larger than a step the
  // UGV can climb keeps the current height, and the vertical speed stays within the limit.
  double z_next = GroundBelow(next.x(), next.y(), ugv.p_WG.z());
  const bool gap = std::abs(z_next - ugv.p_WG.z()) > kMaxGroundStep;
  if (ground_gap.Update(gap, t) == Episode::Edge::kBegin) {
    Emit(SimEvent::kGroundGap, wp, z_next - ugv.p_WG.z(), "UGV keeps its height");
  }
  if (gap) z_next = ugv.p_WG.z();
  const double max_vz = model.robot.ugv.max_speed;
  const double vz = std::clamp((z_next - ugv.p_WG.z()) / step, -max_vz, max_vz);
  dBodySetLinearVel(ugv_body, ugv_motion.v_WG.x(), ugv_motion.v_WG.y(), vz);
  dBodySetAngularVel(ugv_body, 0.0, 0.0, ugv_motion.yaw_rate);
}

Eigen::Vector2d Simulation::Impl::HeldOutOfObstacles(const Eigen::Vector2d& v, double step) {
  if (!model.sim.body_contact || model.world == nullptr) return v;
  // The clearance changes at most by the distance driven: measure it only when it may be near.
  ugv_travel += v.norm() * step;
  if (ugv_clearance - ugv_travel > kUgvContact + kUgvGradientStep) return v;
  const UgvClearance clearance = [&](const Eigen::Vector2d& p) {
    return UgvBodyClearance(Eigen::Vector3d(p.x(), p.y(), ugv.p_WG.z()), ugv.yaw);
  };
  bool touching = false;
  Eigen::Vector2d out = WithoutInwardVelocity(
      clearance, ugv.p_WG.head<2>(), v, kUgvContact, kUgvGradientStep, &touching);
  ugv_clearance = clearance(ugv.p_WG.head<2>());
  ugv_travel = 0.0;
  if (touching) ugv_touched = true;
  return out;
}

double Simulation::Impl::UgvBodyClearance(const Eigen::Vector3d& p_WG, double yaw) const {
  return maps::UgvBodyClearance(
      model.world->voxels, maps::UgvBody::Of(model.robot.ugv), p_WG, yaw, kUgvClearanceRange);
}

void Simulation::Impl::ControlWinch(double step) {
  const WinchConfig& w = model.robot.winch;
  double rate = tracking == TrackingMode::kTrajectory
                    ? winch_controller->Track(winch, target_length, target_rate, step)
                    : winch_controller->Update(winch, target_length, step);
  rate = std::clamp(rate, -w.MaxPayoutRate(), w.MaxPayoutRate());
  const double max_change = w.drum_radius * w.max_accel * step;
  rate = std::clamp(rate, winch.rate - max_change, winch.rate + max_change);
  double length = winch.length + rate * step;
  if (length < min_length || length > max_length) {
    length = std::clamp(length, min_length, max_length);
    rate = (length - winch.length) / step;
  }
  winch.rate = rate;
  winch.length = length;
  winch.drum_angle = (length - initial_length) / w.drum_radius;
  tether->SetDeployedLength(length);
}

void Simulation::Impl::ControlUav(double step) {
  const double hanging_mass = model.tether.linear_density * winch.length;
  max_thrust = model.robot.uav.thrust_headroom * (model.robot.uav.mass + hanging_mass) * kGravity;
  if (phase == Phase::kOnPlatform) {
    actuation = {};
    return;
  }
  actuation = uav_controller->Update(uav, uav_command, max_thrust, step);
  actuation.thrust = std::clamp(actuation.thrust, 0.0, max_thrust);
  dBodyAddRelForce(uav_body, 0.0, 0.0, actuation.thrust);
  dBodyAddRelTorque(
      uav_body, actuation.torque_A.x(), actuation.torque_A.y(), actuation.torque_A.z());
}

void Simulation::Impl::ReadState(double step) {
  const Eigen::Vector3d v_prev = uav.v_WA;
  uav.p_WA = ToEigen(dBodyGetPosition(uav_body));
  uav.v_WA = ToEigen(dBodyGetLinearVel(uav_body));
  uav.a_WA = (uav.v_WA - v_prev) / step;
  const dReal* q = dBodyGetQuaternion(uav_body);
  uav.q_WA = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  uav.w_A = RotationOf(uav_body).transpose() * ToEigen(dBodyGetAngularVel(uav_body));

  const Eigen::Vector3d p = ToEigen(dBodyGetPosition(ugv_body));
  const Eigen::Matrix3d R = RotationOf(ugv_body);
  ugv.p_WG = p;
  ugv.yaw = std::atan2(R(1, 0), R(0, 0));
  ugv.v_WG = ugv_motion.v_WG;
  ugv.yaw_rate = ugv_motion.yaw_rate;
}

void Simulation::Impl::ResolveUavContact() {
  if (!model.sim.body_contact || !contacts->has_map() || landed != nullptr) return;
  Eigen::Vector3d p = ToEigen(dBodyGetPosition(uav_body));
  Eigen::Vector3d v = ToEigen(dBodyGetLinearVel(uav_body));
  if (!p.allFinite() || !v.allFinite()) return;
  if (!PushSphereOut(*contacts, model.robot.uav.radius, &uav_cache, &p, &v)) return;
  uav_touched = true;
  dBodySetPosition(uav_body, p.x(), p.y(), p.z());
  dBodySetLinearVel(uav_body, v.x(), v.y(), v.z());
}

void Simulation::Impl::CheckDivergence() {
  std::string why;
  if (!uav.p_WA.allFinite() || !uav.v_WA.allFinite() || !uav.q_WA.coeffs().allFinite()) {
    why = "the UAV's state is not finite";
  } else if (uav.v_WA.norm() > kMaxUavSpeed) {
    std::ostringstream s;
    s << "the UAV moves at " << uav.v_WA.norm() << " m/s";
    why = s.str();
  } else if (steps % kDivergencePollSteps == 0) {
    why = tether->Divergence();
    if (why.empty()) why = Watch();
  }
  if (!why.empty()) {
    std::ostringstream s;
    s << "step " << steps << ": " << why;
    Finish(SimStatus::kDiverged, s.str());
  }
}

std::string Simulation::Impl::Watch() {
  tether->HangingJoints(&joint_states);
  p_W_joints.clear();
  for (const TetherJointState& j : joint_states) p_W_joints.push_back(j.p_W);
  WatchdogState state;
  state.t = t;
  state.takeoff_began_s = takeoff_began;
  state.p_WA = uav.p_WA;
  state.p_WG = ugv.p_WG;
  state.uav_target = uav_command.p_WA;
  state.ugv_target = Eigen::Vector3d(ugv_command.p_WG.x(), ugv_command.p_WG.y(), 0.0);
  state.p_W_joints = &p_W_joints;
  return watchdogs->Check(state);
}

// Flat worlds: below z = 0; map worlds: below the column's lowest surface, where it has one.
double Simulation::Impl::DepthBelowGround(const Eigen::Vector3d& p) const {
  constexpr double kAbove = -std::numeric_limits<double>::infinity();
  if (model.world == nullptr) return model.ground_plane ? -p.z() : kAbove;
  const std::optional<double> lowest = model.world->ground.LowestAt(p.x(), p.y());
  return lowest ? *lowest - p.z() : kAbove;
}

void Simulation::Impl::Track() {
  const int n = static_cast<int>(mission.waypoints.size());
  if (phase == Phase::kOnPlatform) {
    dJointDestroy(landed);
    landed = nullptr;
    phase = Phase::kTakeoff;
    takeoff_began = t;
    Emit(SimEvent::kTakeoff, wp, 0.0);
    return;
  }
  if (phase == Phase::kTakeoff) {
    if ((uav.p_WA - uav_command.p_WA).norm() <= model.sim.uav_tolerance) {
      phase = Phase::kTracking;
      takeoff_began.reset();
      Emit(SimEvent::kAirborne, wp, uav.p_WA.z());
      wp_start = t;
    }
    return;
  }
  if (phase != Phase::kTracking) return;
  if (law_running) {
    TrackLaw();
    return;
  }
  if (ServeLiveCommand()) return;
  const double e_uav = (uav.p_WA - uav_command.p_WA).norm();
  const double e_ugv = (ugv.p_WG.head<2>() - ugv_command.p_WG).norm();
  const double e_len = std::abs(winch.length - target_length);
  // A time law starts from its first waypoint closely held, not from the edge of its tolerance.
  const double scale = law && wp == 0 ? 1.0 / kLawStartTolerance : 1.0;
  if (Within(scale * e_uav, scale * e_ugv, scale * e_len)) {
    Emit(SimEvent::kWaypointReached, wp, e_uav);
    ++reached;
  } else if (t - wp_start > model.sim.waypoint_timeout_s) {
    std::ostringstream s;
    s << "uav " << e_uav << " m, ugv " << e_ugv << " m, tether " << e_len << " m from target";
    Emit(SimEvent::kWaypointMissed, wp, e_uav, s.str());
    ++missed;
  } else {
    return;
  }
  ++wp;
  wp_start = t;
  if (law && wp == 1) {
    // Waypoint 0 reached or missed: the law's time starts here.
    law_running = true;
    law_t = law->start_s();
    Emit(SimEvent::kLawStart, wp, law_t);
    return;
  }
  if (wp >= n) Finish(SimStatus::kCompleted, "");
}

bool Simulation::Impl::Within(double e_uav, double e_ugv, double e_len) const {
  return e_uav <= model.sim.uav_tolerance && e_ugv <= model.sim.ugv_tolerance &&
         e_len <= model.sim.tether_tolerance;
}

// Tracks a live command while there is one: true then; once it is reached or timed out it ends.
bool Simulation::Impl::ServeLiveCommand() {
  if (!live_uav && !live_ugv && !live_length) return false;
  const double e_uav = (uav.p_WA - uav_command.p_WA).norm();
  const bool at_target = Within(e_uav,
                                (ugv.p_WG.head<2>() - ugv_command.p_WG).norm(),
                                std::abs(winch.length - target_length));
  if (at_target || t - live_start > model.sim.waypoint_timeout_s) {
    Emit(at_target ? SimEvent::kLiveTargetReached : SimEvent::kLiveTargetMissed, wp, e_uav);
    live_uav.reset();
    live_ugv.reset();
    live_length.reset();
    live_end = t;
    wp_start = t;
  }
  return true;
}

void Simulation::Impl::JudgeWaypoints(bool final) {
  const int n = static_cast<int>(mission.waypoints.size());
  const double half = 0.5 * model.sim.arrival_window_s;
  while (wp < n) {
    const Waypoint& w = mission.waypoints[wp];
    if (!final && law_t < *w.time_s - half) return;
    const double e_uav = (uav.p_WA - w.p_WA).norm();
    const double e_ugv = (ugv.p_WG.head<2>() - w.p_WG.head<2>()).norm();
    const double e_len = std::abs(winch.length - w.tether_length);
    if (Within(e_uav, e_ugv, e_len)) {
      Emit(SimEvent::kWaypointReached, wp, e_uav);
      ++reached;
    } else if (final || law_t > *w.time_s + half) {
      std::ostringstream s;
      s << "uav " << e_uav << " m, ugv " << e_ugv << " m, tether " << e_len
        << " m from the waypoint inside its arrival window";
      Emit(SimEvent::kWaypointMissed, wp, e_uav, s.str());
      ++missed;
    } else {
      return;
    }
    ++wp;
  }
}

void Simulation::Impl::TrackLaw() {
  if ((live_uav || live_ugv || live_length) && !law_paused) {
    law_paused = true;
    Emit(SimEvent::kLawPaused, wp, law_t);
  }
  if (ServeLiveCommand()) return;
  if (law_paused) {
    // Back to where the law paused, then on from there.
    const bool back = Within((uav.p_WA - ref.p_WA).norm(),
                             (ugv.p_WG.head<2>() - ref.p_WG.head<2>()).norm(),
                             std::abs(winch.length - ref.tether_length));
    if (!back && t - live_end <= model.sim.waypoint_timeout_s) return;
    law_paused = false;
    Emit(SimEvent::kLawResumed, wp, law_t);
    return;
  }
  JudgeWaypoints(false);
  law_t += dt;
  if (law_t >= law->end_s() + model.sim.settle_time_s) {
    JudgeWaypoints(true);
    Finish(SimStatus::kCompleted, "");
  }
}

void Simulation::Impl::PollCommands() {
  if (options.commands == nullptr) return;
  CommandPoll poll = options.commands->Poll();
  for (const std::string& error : poll.errors) Emit(SimEvent::kCommandRejected, wp, 0.0, error);
  for (const LiveCommand& c : poll.commands) {
    if (c.p_WA) live_uav = c.p_WA;
    if (c.p_WG) live_ugv = c.p_WG;
    if (c.tether_length) live_length = c.tether_length;
    live_start = t;
    Emit(SimEvent::kCommandReceived, wp, 0.0);
  }
}

void Simulation::Impl::CheckContacts() {
  auto edge = [&](bool now, Episode* episode, SimEvent begin, SimEvent end) {
    const Episode::Edge e = episode->Update(now, t);
    if (e != Episode::Edge::kNone) Emit(e == Episode::Edge::kBegin ? begin : end, wp, 0.0);
  };
  edge(tether->contact_count() > 0,
       &tether_contact,
       SimEvent::kTetherContactBegin,
       SimEvent::kTetherContactEnd);
  if (model.world == nullptr) return;
  const maps::CollisionChecker& collision = model.world->collision;
  // With body contact the UAV is held out of the voxels: its contacts are the pushes.
  const bool uav_hit =
      model.sim.body_contact
          ? uav_touched
          : collision.Sphere(uav.p_WA, model.robot.uav.radius, kObstacleQueryRange).collides;
  uav_touched = false;
  edge(uav_hit, &uav_contact, SimEvent::kUavContactBegin, SimEvent::kUavContactEnd);
  // With body contact the UGV is held out of the obstacles: its contacts are the touches.
  const bool ugv_hit =
      model.sim.body_contact ? ugv_touched : UgvBodyClearance(ugv.p_WG, ugv.yaw) <= 0.0;
  ugv_touched = false;
  edge(ugv_hit, &ugv_contact, SimEvent::kUgvContactBegin, SimEvent::kUgvContactEnd);
}

void Simulation::Impl::Step() {
  if (status != SimStatus::kRunning) return;
  if (options.should_stop && steps % kStopPollSteps == 0 && options.should_stop()) {
    Finish(SimStatus::kInterrupted, "stop requested");
    return;
  }
  UpdateTargets();
  ControlUgv(dt);
  ControlWinch(dt);
  ControlUav(dt);
  tether->Step(dt);
  ResolveUavContact();
  ++steps;
  t = static_cast<double>(steps) * dt;
  ReadState(dt);
  CheckDivergence();
  if (status != SimStatus::kRunning) return;
  Track();
  if (steps % robot_every == 0) {
    CheckContacts();
    PollCommands();
  }
  if (status == SimStatus::kRunning && t >= model.sim.max_sim_time_s) {
    Finish(SimStatus::kTimedOut, "simulated time limit reached");
  }
}

Simulation::Simulation(const Model& model, const Mission& mission, SimulationOptions options)
    : impl_(std::make_unique<Impl>(model, mission, std::move(options))) {}

Simulation::~Simulation() = default;

SimStatus Simulation::Step() {
  impl_->Step();
  return impl_->status;
}

void Simulation::Interrupt() { impl_->Finish(SimStatus::kInterrupted, "stop requested"); }

SimStatus Simulation::status() const { return impl_->status; }
double Simulation::time() const { return impl_->t; }
long long Simulation::steps() const { return impl_->steps; }
UavState Simulation::uav() const { return impl_->uav; }
UgvState Simulation::ugv() const { return impl_->ugv; }
WinchState Simulation::winch() const { return impl_->winch; }
int Simulation::waypoint() const { return impl_->wp; }
TrackingMode Simulation::tracking() const { return impl_->tracking; }
std::optional<double> Simulation::law_time() const {
  if (!impl_->law_running) return std::nullopt;
  return impl_->law_t;
}

UavRow Simulation::uav_row() const {
  const Impl& s = *impl_;
  UavRow row;
  row.t = s.t;
  row.p_WA = s.uav.p_WA;
  row.v_WA = s.uav.v_WA;
  row.a_WA = s.uav.a_WA;
  row.q_WA = s.uav.q_WA;
  row.target = s.uav_command.p_WA;
  row.waypoint = s.wp;
  row.thrust = s.actuation.thrust;
  row.tension = s.tether->UavEndForce().norm();
  row.airborne = s.phase != Phase::kOnPlatform;
  return row;
}

UgvRow Simulation::ugv_row() const {
  const Impl& s = *impl_;
  UgvRow row;
  row.t = s.t;
  row.p_WG = s.ugv.p_WG;
  row.yaw = s.ugv.yaw;
  row.v_WG = s.ugv.v_WG;
  row.yaw_rate = s.ugv.yaw_rate;
  row.target = s.ugv_command.p_WG;
  row.target_yaw = s.ugv_command.yaw;
  row.waypoint = s.wp;
  row.tether_length = s.winch.length;
  row.tether_rate = s.winch.rate;
  row.drum_angle = s.winch.drum_angle;
  row.target_length = s.target_length;
  row.tension_uav = s.tether->UavEndForce().norm();
  row.tension_drum = s.tether->DrumEndForce().norm();
  row.tether_contacts = s.tether->contact_count();
  return row;
}

void Simulation::TetherJoints(std::vector<TetherJointRow>* joints) const {
  const Impl& s = *impl_;
  std::vector<TetherJointState> hanging;
  s.tether->HangingJoints(&hanging);
  joints->clear();
  for (const TetherJointState& j : hanging) {
    joints->push_back({j.p_W, j.tension, false, j.rest_length});
  }
  // The coiled rest: a helix about the drum axis (the UGV's y axis) below the outlet.
  const TetherLayout& layout = s.model.layout;
  const double radius = s.model.tether.helix_radius;
  const double pitch = 2.0 * s.model.tether.joint_radius;
  const Eigen::Vector3d centre_G = s.model.robot.winch.p_GO - Eigen::Vector3d(0.0, 0.0, radius);
  for (std::size_t k = hanging.size(); k < layout.joint_arc.size(); ++k) {
    const double along = layout.joint_arc[k] - s.winch.length;
    const double angle = along / radius;
    const Eigen::Vector3d p_G = centre_G + Eigen::Vector3d(-radius * std::sin(angle),
                                                           pitch * angle / (2.0 * kPi),
                                                           radius * std::cos(angle));
    const double rest = k + 1 < layout.joint_arc.size() ? layout.element_lengths[k] : 0.0;
    joints->push_back({UgvPointInWorld(s.ugv.p_WG, s.ugv.yaw, p_G), 0.0, true, rest});
  }
}

std::vector<EventRow> Simulation::TakeEvents() {
  std::vector<EventRow> out;
  out.swap(impl_->events);
  return out;
}

SimSummary Simulation::summary() const {
  const Impl& s = *impl_;
  SimSummary summary;
  summary.status = s.status;
  summary.sim_time_s = s.t;
  summary.targets_total = static_cast<int>(s.mission.waypoints.size());
  summary.targets_reached = s.reached;
  summary.targets_missed = s.missed;
  summary.backend = s.model.sim.backend;
  summary.tracking = s.tracking;
  summary.step_s = s.dt;
  summary.steps = s.steps;
  summary.tether_step_min_s = std::min(s.dt, s.tether->min_step_s());
  summary.tether_step_max_s = std::max(s.dt, s.tether->max_step_s());
  summary.message = s.message;
  return summary;
}

SimSummary Simulate(const Model& model,
                    const Mission& mission,
                    SimulationOptions options,
                    Recorder* recorder) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  Simulation sim(model, mission, std::move(options));
  const long long robot_every = RecordEvery(model.sim.robot_rate_hz, model.sim.step_s);
  const long long tether_every = RecordEvery(model.sim.tether_rate_hz, model.sim.step_s);
  std::vector<TetherJointRow> joints;
  auto record = [&] {
    if (recorder == nullptr) return;
    for (const EventRow& e : sim.TakeEvents()) recorder->Event(e);
    const long long n = sim.steps();
    if (n % robot_every == 0) {
      recorder->Uav(sim.uav_row());
      recorder->Ugv(sim.ugv_row());
    }
    if (n % tether_every == 0) {
      sim.TetherJoints(&joints);
      recorder->Tether(sim.time(), joints);
    }
  };
  record();
  while (sim.Step() == SimStatus::kRunning) {
    record();
    if (model.sim.realtime && sim.steps() % robot_every == 0) {
      std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(sim.time()));
    }
  }
  // The last state, whatever the period, then the closing events.
  if (recorder != nullptr) {
    recorder->Uav(sim.uav_row());
    recorder->Ugv(sim.ugv_row());
    sim.TetherJoints(&joints);
    recorder->Tether(sim.time(), joints);
    for (const EventRow& e : sim.TakeEvents()) recorder->Event(e);
    recorder->Flush();
  }
  SimSummary summary = sim.summary();
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  summary.real_time_factor =
      summary.wall_time_s > 0.0 ? summary.sim_time_s / summary.wall_time_s : 0.0;
  return summary;
}

}  // namespace marsupial::sim
