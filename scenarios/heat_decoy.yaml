# Warm things that are not people: a radiator on a wall and a lamp on a stand
# next to the path. PIRs fire on them (false triggers) while the sonars see a
# small object or nothing: fusion must not call them human, and the robot goes on.
name: heat_decoy
description: heat sources beside the path make the PIRs fire; no human is there
duration_s: 40
seed: 5
world:
  size: [8.0, 6.0]
obstacles:
  - {type: box, center: [4.0, 1.9], size: [1.2, 0.2]}        # radiator
  - {type: circle, center: [5.6, 4.0], radius: 0.12}         # lamp stand
heat_sources:
  - {center: [4.0, 2.1], radius: 0.15}
  - {center: [5.6, 4.0], radius: 0.12}
robot:
  start: [1.0, 3.0, 0.0]
goal: [7.0, 3.0]
sensors:
  pir:
    heat_trigger_probability: 0.3
expect:
  reach_goal: true
  max_time_s: 30
  max_obstacle_contacts: 0
