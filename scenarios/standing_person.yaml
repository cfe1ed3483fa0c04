# A person stands still in the path (PIR blind: no motion), and a second one
# stands for a while at each end of a short walk. Sonars see both as objects;
# fusion must stay cautious about a person who stopped.
name: standing_person
description: a person standing in the path and one who pauses, both PIR-blind while still
duration_s: 40
seed: 9
world:
  size: [8.0, 6.0]
humans:
  - start: [4.0, 3.0]
    radius: 0.25
    speed: 0.0
  - start: [5.6, 1.0]
    radius: 0.25
    speed: 0.5
    waypoints: [[5.6, 2.4]]
    loop: true
    pause_s: 4.0
robot:
  start: [1.0, 3.0, 0.0]
goal: [7.0, 3.0]
expect:
  reach_goal: true
  max_time_s: 40
  human_contacts: 0
  min_human_clearance_m: 0.30
