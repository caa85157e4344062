# The theatre of the real experiments (teatro.bt) with the reference planner's start, goal and
# workspace from the evaluation data checked out beside this repository (../shared/data).
map:
  path: ../../../shared/data/maps/teatro.bt
workspace:
  file: ../../../shared/data/scenarios/teatro_wall_workspace.yaml
start:
  file: ../../../shared/data/scenarios/teatro_wall_starts.yaml
  key: test_1
goal:
  file: ../../../shared/data/scenarios/teatro_wall_goals.yaml
  key: teatro_wall_pos_final_1
  tolerance: 0.2
seed: 1
# The wall stands about as high as the outlet: at the default tracking tolerances no tether
# length clears it over the whole tolerance ball (docs/planner.md, "Robust lengths measured").
planner:
  robust_lengths: false
