# marsupial scenario, fully resolved (schema: docs/scenario.md)
map:
  path: ""
  traversability: ""
  obstacles: ""
  unknown_space: free
workspace:
  min: [-2, -2, -2]
  max: [3, 2, 5]
start:
  ugv_position: [0, 0]
  ugv_yaw: 0
  uav_position: ~
goal:
  uav_position: [2, 0, 2]
  tolerance: 0.15
robot:
  ugv:
    body_size: [0.8, 0.6, 1.1]
    mass: 40
    cruise_speed: 0.07
    max_speed: 0.5
    max_accel: 0.5
    max_yaw_rate: 0.5
    clearance: 0.3
  uav:
    mass: 1.5
    radius: 0.3
    cruise_speed: 0.15
    max_speed: 1
    max_accel: 1
    slow_down_distance: 0.5
    thrust_headroom: 2
    clearance: 0.4
  winch:
    drum_radius: 0.1
    max_rate: 3.14
    max_accel: 6.28
    capacity: 18.95
    outlet: [0, 0, 1.25]
    platform: [0.3, 0, 1.2]
    platform_radius: 0.5
tether:
  max_length: 18.95
  min_slack_ratio: 1.005
  linear_density: 0.06666666666666667
  element_length: 0.15
  radius: 0.004
  joint_radius: 0.009
  joint_damping: 0.05
  joint_stiffness: 0.01
  initial_free_elements: 10
  initial_free_element_length: 0.05
  coiled_elements: 123
  helix_radius: 0.14
  clearance: 0.2
  friction: 0.5
  max_tension: ~
planner:
  planner: rrtstar
  time_limit: 10
  stop_rule: converged
  iterations: 5000
  convergence_ratio: 0.01
  convergence_window: 0.5
  ugv_cost_weight: 1
  uav_cost_weight: 1
  motion_check_resolution: 0.05
  length_search_tolerance: 0.005
optimizer:
  enabled: true
  shortcut: true
  max_iterations: 100
  weights:
    ugv_equal_spacing: 1
    uav_equal_spacing: 1
    ugv_clearance: 10
    uav_clearance: 10
    ugv_traversability: 20
    ugv_smoothness: 1
    uav_smoothness: 1
    time: 0.5
    ugv_velocity: 1
    uav_velocity: 1
    ugv_acceleration: 1
    uav_acceleration: 1
    winch_rate: 1
    tether_clearance: 10
    tether_length: 10
sim:
  backend: exact
  step: 0.001
  ode_iterations: 50
  ode_joint: ball
  tracking: auto
  winch_mode: rtta
  rtta_k: 1.05
  short_length_margin: 0.02
  uav_tolerance: 0.15
  ugv_tolerance: 0.15
  tether_tolerance: 0.5
  waypoint_timeout: 120
  arrival_window: 1
  settle_time: 5
  body_contact: true
  robot_rate: 20
  tether_rate: 5
  realtime: false
  max_sim_time: 14400
  gains:
    uav:
      position: 1
      velocity: 15
      attitude: 1600
      rate: 80
      yaw: 1
      observer: 0.02
    ugv:
      position: 1
      yaw: 1
    winch:
      length: 2
eval:
  clearance_slack: 0.05
  uav_tracking_limit: 0.1
  ugv_tracking_limit: 0.1
  length_tracking_limit: 0.05
seed: 0
