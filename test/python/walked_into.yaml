# A corridor 0.9 m wide: a person walks from behind at 0.8 m/s, faster than
# the robot can drive, and does not give way. A contact nothing can prevent,
# for test_contact_analysis.py.
name: walked_into
description: a person overtakes the robot in a corridor too narrow to pass
duration_s: 20
seed: 1
world:
  size: [10.0, 0.9]
humans:
  - start: [0.5, 0.45]
    radius: 0.2
    speed: 0.8
    waypoints: [[9.5, 0.45]]
robot:
  start: [2.0, 0.45, 0.0]
goal: [9.0, 0.45]
expect:
  human_contacts: 0
