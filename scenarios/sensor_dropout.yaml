# The sensor MCU goes silent for 2 s in the middle of an open run: the bridge's
# sensor watchdog (3 frames) and fusion's stale check must stop the robot
# quickly, and it must resume and reach the goal once frames return.
name: sensor_dropout
description: sensor frames stop for 2 s mid-run; the robot stops safely and resumes
duration_s: 40
seed: 21
world:
  size: [8.0, 4.0]
obstacles: []
heat_sources: []
humans: []
robot:
  start: [1.0, 2.0, 0.0]
goal: [7.0, 2.0]
faults:
  - {type: sensor_dropout, from_s: 4.0, to_s: 6.0}
expect:
  reach_goal: true
  max_time_s: 40
  human_contacts: 0
  max_obstacle_contacts: 0
  max_fault_stop_s: 1.0            # 0.15 s watchdog + braking from 0.5 m/s
