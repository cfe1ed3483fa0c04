# A person walks into the robot's path and stops there for good (PIR blind
# after the pause); a second one stands for a while at each end of a short
# walk. The robot must keep treating both as people while it drives round
# them, although only their echoes remain (fusion's still-person memory).
# standing_person.yaml is the harder case of a person who never moved.
name: person_stops_in_path
description: a person walks into the path and stops, PIR-blind from then on; a second one pauses
duration_s: 40
seed: 9
world:
  size: [8.0, 6.0]
humans:
  - start: [4.0, 1.0]
    radius: 0.25
    speed: 0.6
    waypoints: [[4.0, 3.0]]       # in the path at 3.3 s, then still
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
