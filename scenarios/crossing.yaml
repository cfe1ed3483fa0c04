# Two people cross the robot's path at right angles: one walks back and forth
# blindly, the other (reactive) gives way to the robot.
name: crossing
description: two people cross the robot's path, one scripted back and forth, one reactive
duration_s: 45
seed: 3
world:
  size: [8.0, 6.0]
obstacles:
  - {type: circle, center: [6.0, 4.6], radius: 0.3}         # a pillar
humans:
  - start: [3.5, 5.5]
    radius: 0.25
    speed: 0.8
    waypoints: [[3.5, 0.5]]
    loop: true
    pause_s: 1.0
  - start: [5.2, 0.5]
    radius: 0.25
    speed: 0.7
    waypoints: [[5.2, 5.5]]
    reactive: true
robot:
  start: [1.0, 3.0, 0.0]
goal: [7.0, 3.0]
expect:
  reach_goal: true
  max_time_s: 45
  human_contacts: 0
  min_human_clearance_m: 0.20
  max_obstacle_contacts: 0
