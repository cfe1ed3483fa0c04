# A person crosses the robot's path while the PIRs almost never fire (a cold
# day, a sensor covered by dust: paper section II reports ~10 % misses; here
# 80 %). Fusion only has the sonars: the person is an OBJECT or UNKNOWN echo,
# never a confident HUMAN, so the robot relies on obstacle avoidance, the
# obstacle stopping cap and the slow-down in UNKNOWN zones. It must still not
# touch the person.
name: pir_miss
description: a person crosses the path while the PIRs miss 80 % of the time
duration_s: 40
seed: 21
world:
  size: [8.0, 6.0]
humans:
  - start: [4.0, 5.2]
    radius: 0.25
    speed: 0.5
    waypoints: [[4.0, 0.8]]
    loop: false
    pause_s: 0.0
robot:
  start: [1.0, 3.0, 0.0]
goal: [7.0, 3.0]
sensors:
  pir:
    detection_probability: 0.2
expect:
  reach_goal: true
  max_time_s: 40
  human_contacts: 0
  min_human_clearance_m: 0.20
  max_obstacle_contacts: 0
