workspace: {min: [-1, -2, 0], max: [4, 2, 3.5]}
start: {ugv_position: [0, 0], ugv_yaw: 0, uav_position: [0, 0, 0.5]}
goal: {uav_position: [2.5, 0.5, 2.0], tolerance: 0.15}
planner: {planner: rrtstar, stop_rule: iterations, iterations: 300}
tether: {max_length: 10, max_tension: 20}
sim: {backend: exact, tracking: waypoints, winch_mode: ptr}
seed: 3
