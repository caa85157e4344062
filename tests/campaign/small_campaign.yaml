# The small campaign of the campaign tests: two maps (corridor solves, room does not within 400
# iterations), two configurations, the iteration stop rule under a generous time limit, one flown
# task (corridor x rrtstar).
time_limit: 60
maps:
  - {name: corridor, fly: true}
  - room
configurations:
  - name: rrtstar
    planner: rrtstar
    set: {planner.stop_rule: iterations, planner.iterations: 400}
  - name: rrtconnect
    planner: rrtconnect
    fly: false
    set: {planner.stop_rule: iterations, planner.iterations: 400, optimizer.enabled: false}
