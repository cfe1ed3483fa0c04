# Open floor: the robot's sensors are dark all run, so it stands still, and a
# person walks straight through where it stands, not giving way. A contact
# that driving a metre forward in time would have avoided, for
# test_avoidability.py (walked_into.yaml is the one nothing can prevent).
name: walked_through
description: a person walks through a robot stopped by a sensor dropout
duration_s: 12
seed: 1
world:
  size: [6.0, 6.0]
humans:
  - start: [3.0, 0.5]
    radius: 0.25
    speed: 0.6
    waypoints: [[3.0, 5.5]]
robot:
  start: [3.0, 3.0, 0.0]
goal: [5.0, 3.0]
faults:
  - {type: sensor_dropout, from_s: 0.0, to_s: 12.0}
expect:
  human_contacts: 0
