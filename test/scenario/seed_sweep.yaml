# Each scenario in process over `seeds` seeds (its own seed and the ones
# after it, as `hfr_run --seeds N`) with the shipped config: the SeedSweep
# test (test/unit/pipeline/test_seed_sweep.cpp) fails when a scenario passes
# its expect block for fewer seeds than listed here, or has no entry. The
# rostest scenario checks run one seed each through the full stack; this
# shows how much of a pass is the seed. Raise a floor when a change earns it.
# Measured 2026-12-12.
seeds: 20
min_passed:
  command_loss: 20
  crossing: 20
  goal_near_wall: 20
  head_on_corridor: 1     # seed 30 only (0.23 m); the others 0.15-0.19 m < 0.20 m: walls decided HUMAN (docs/benchmark.md)
  heat_decoy: 20
  person_stops_in_path: 20 # 0 without fusion's still-person memory
  pir_miss: 20
  sensor_dropout: 20
  standing_person: 0      # not passed: a person who never moved is an object to sonar and PIR (0.14-0.17 m < 0.30 m)
  two_humans_one_wall: 16 # the paper's scenario; the 4 others miss the 0.30 m clearance by 0.01-0.06 m
  u_trap: 8
