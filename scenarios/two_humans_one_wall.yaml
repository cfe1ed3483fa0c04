# The paper's Fig. 4/5 situation (sections V-VI): the robot starts on the left
# heading for a goal on the right, behind two humans who approach it from the
# front and from the left, with a wall on its right. It must give way to the
# humans first (human gain 0.7 over obstacle gain 0.5), even towards the wall,
# and only then avoid the wall and go on to the goal.
name: two_humans_one_wall
description: two humans approach from the front and the left, a wall on the right (paper Fig. 4/5)
duration_s: 40
seed: 7
world:
  size: [8.0, 6.0]
obstacles:
  - {type: box, center: [3.6, 2.1], size: [4.2, 0.15], yaw: 0.0}   # the wall on the robot's right
heat_sources: []
humans:
  - start: [5.6, 3.0]              # in front, walking straight at the robot
    radius: 0.25
    speed: 0.6
    waypoints: [[1.0, 3.0]]
    loop: false
    pause_s: 0.0
  - start: [2.4, 5.4]              # from the left, crossing towards the robot
    radius: 0.25
    speed: 0.5
    waypoints: [[2.8, 3.5], [0.8, 4.8]]
    loop: false
    pause_s: 0.0
robot:
  start: [1.0, 3.0, 0.0]
goal: [7.0, 3.0]
expect:
  reach_goal: true
  max_time_s: 40
  human_contacts: 0
  min_human_clearance_m: 0.30
  max_obstacle_contacts: 0
