# A U-shaped obstacle open towards the robot sits between it and the goal: the
# classic local minimum of potential fields (Koren & Borenstein 1991). The
# robot must notice it is stuck and get out.
name: u_trap
description: a U-shaped trap open towards the robot between it and the goal
duration_s: 90
seed: 13
world:
  size: [9.0, 6.0]
obstacles:
  - {type: box, center: [5.0, 3.0], size: [0.2, 2.4]}            # bottom of the U
  - {type: segment, from: [3.4, 4.2], to: [5.0, 4.2]}            # upper arm
  - {type: segment, from: [3.4, 1.8], to: [5.0, 1.8]}            # lower arm
robot:
  start: [1.0, 3.0, 0.0]
goal: [7.5, 3.0]
expect:
  reach_goal: true
  max_time_s: 90
  max_obstacle_contacts: 0
