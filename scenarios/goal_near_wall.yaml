# The goal lies 0.45 m from the right-hand wall, next to a cupboard and a bin:
# the attraction pulls the robot towards things it must not touch.
name: goal_near_wall
description: a goal close to the wall between a cupboard and a bin
duration_s: 40
seed: 17
world:
  size: [8.0, 6.0]
obstacles:
  - {type: box, center: [7.5, 4.1], size: [1.0, 0.6]}         # cupboard against the wall
  - {type: circle, center: [7.3, 1.9], radius: 0.2}           # bin
robot:
  start: [1.0, 3.0, 0.0]
goal: [7.55, 3.0]
expect:
  reach_goal: true
  max_time_s: 40
  max_obstacle_contacts: 0
  min_obstacle_clearance_m: 0.02
