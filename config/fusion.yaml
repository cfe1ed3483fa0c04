# Fusion parameters (evidence::FusionParams; in-class defaults apply to every
# key left out). Loaded into the fusion nodelet's private namespace; the
# in-process runner reads the same file.
fusion:
  rule: dempster                  # dempster (paper eq. 1) | yager
  temporal:
    mode: discounted_memory       # per_frame = the paper's cycle (BPA reset every frame)
    memory_time_constant_s: 1.0   # carried evidence keeps exp(-dt / tau) of its weight
    stationary_hold_s: 30.0       # a person who stops stays "cautious" this long
    # A person who walked somewhere and stopped stays HUMAN (ZoneReport::
    # still_person) while the robot drives round them, in odom (needs
    # odometry). Measured (docs/benchmark.md): a person who stops in the path
    # (scenarios/person_stops_in_path.yaml) is passed at >= 0.30 m in 20 of
    # 20 seeds, 0 without; suite 2024 human contacts 27 -> 24, time near
    # people 5.38 -> 4.61 %; suite 99 contacts 38 -> 30, success 0.978 -> 0.980.
    track_still_people: true
    # A zone that stays HUMAN but whose sonar lost its echo for a frame, or
    # whose person is between two 30 deg beams, reports its last echo for up
    # to 0.3 s, not "no echo", which the controller must place at the zone's
    # inner edge (0 m away: a violent swerve). Together with vpf's
    # field.human_pass_range_m, suites 2024 / 99: human contacts 24 / 30 ->
    # 20 / 23 (docs/benchmark.md, "Fourth round").
    echo_hold_s: 0.3
  pir:
    reliability: 0.9              # the paper: PIRs miss about 10 % of the time
    # Which echo a triggered PIR's evidence goes to (its 100 deg view often
    # holds a wall beside the person): not to three neighbouring echoes one
    # straight wall explains (to 5 cm); to the echoes that began at most
    # 0.5 s before the PIR began firing, if any (a walker enters the sonars'
    # and PIRs' 3 m together); else only to a zone in view decided HUMAN
    # last frame, if any (the person already known explains the firing).
    # Without them a person ahead in a corridor made the walls at +-45 deg
    # the nearest "human", and in the paper's scenario the box's end. Measured
    # (docs/benchmark.md, "Fifth round"): head_on_corridor 1 -> 20 of 20
    # seeds, the paper's scenario 16 -> 14; suites 2024 / 99 human contacts
    # 20 (13 runs) / 23 (16) -> 14 (10) / 23 (11), time within 0.45 m
    # 3.37 / 4.01 % -> 3.85 / 3.98 %.
    planar_tolerance_m: 0.05
    new_echo_margin_s: 0.5
    explain_by_known_human: true
  decision:
    human_threshold: 0.6          # the paper's "setting value" on BetP(human)
    conflict_threshold: 0.3       # PIR vs free sonar (a heat source): UNKNOWN, never HUMAN
  motion:
    # Opt-in: a triggered PIR's evidence goes to the echoes that moved into
    # space seen free before (evidence::MotionCueParams has the measurements).
    enabled: false
