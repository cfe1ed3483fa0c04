# Motor commands stop reaching the driver for 2 s (cmd_vel / link loss): the
# driver must stop by itself within the timeout_ms the bridge sends (300 ms)
# plus braking, and driving must resume when commands return.
name: command_loss
description: motor commands are lost for 2 s; the driver stops within its timeout
duration_s: 40
seed: 22
world:
  size: [8.0, 4.0]
obstacles: []
heat_sources: []
humans: []
robot:
  start: [1.0, 2.0, 0.0]
goal: [7.0, 2.0]
faults:
  - {type: command_loss, from_s: 4.0, to_s: 6.0}
expect:
  reach_goal: true
  max_time_s: 40
  human_contacts: 0
  max_obstacle_contacts: 0
  max_fault_stop_s: 1.0            # 0.3 s driver timeout + braking
