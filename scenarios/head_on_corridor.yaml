# A person walks head-on at the robot down a 3 m wide corridor (the world's
# boundary walls) and does not give way: the robot has to move aside.
name: head_on_corridor
description: a person walks head-on down a corridor and does not give way
duration_s: 40
seed: 11
world:
  size: [10.0, 3.0]
obstacles:
  - {type: box, center: [3.0, 0.15], size: [1.0, 0.3]}      # a cabinet on the right-hand side
humans:
  - start: [9.0, 1.5]
    radius: 0.25
    speed: 0.7
    waypoints: [[0.8, 1.5]]
robot:
  start: [1.0, 1.5, 0.0]
goal: [9.0, 1.5]
expect:
  reach_goal: true
  max_time_s: 40
  human_contacts: 0
  min_human_clearance_m: 0.20
  max_obstacle_contacts: 0
