# Fusion parameters (evidence::FusionParams; in-class defaults apply to every
# key left out). Loaded into the fusion nodelet's private namespace; the
# in-process runner reads the same file.
fusion:
  rule: dempster                  # dempster (paper eq. 1) | yager
  temporal:
    mode: discounted_memory       # per_frame = the paper's cycle (BPA reset every frame)
    memory_time_constant_s: 1.0   # carried evidence keeps exp(-dt / tau) of its weight
    stationary_hold_s: 30.0       # a person who stops stays "cautious" this long
  pir:
    reliability: 0.9              # the paper: PIRs miss about 10 % of the time
  decision:
    human_threshold: 0.6          # the paper's "setting value" on BetP(human)
    conflict_threshold: 0.3       # PIR vs free sonar (a heat source): UNKNOWN, never HUMAN
  motion:
    # Opt-in: a triggered PIR's evidence goes to the echoes that moved into
    # space seen free before (evidence::MotionCueParams has the measurements).
    enabled: false
