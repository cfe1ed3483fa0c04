# Each scenario in process over `seeds` seeds (its own seed and the ones
# after it, as `hfr_run --seeds N`) with the shipped config: the SeedSweep
# test (test/unit/pipeline/test_seed_sweep.cpp) fails when a scenario passes
# its expect block for fewer seeds than listed here, or has no entry. The
# rostest scenario checks run one seed each through the full stack; this
# shows how much of a pass is the seed. Raise a floor when a change earns it.
# Measured 2026-12-12, standing_person, two_humans_one_wall and u_trap 2026-12-17.
# u_trap after the escape followed one boundary (control/boundary_follower.h),
# u_trap and two_humans_one_wall again with governor/slide_band_m,
# standing_person and two_humans_one_wall again with governor/human_half_angle_rad,
# standing_person again with limits/turn_away_from_human, two_humans_one_wall with vpf/prediction.
seeds: 20
min_passed:
  command_loss: 20
  crossing: 20
  goal_near_wall: 20
  head_on_corridor: 20    # 0.24-0.28 m; 1 of 20 before fusion picked which echo a PIR firing is (pir.* in config/fusion.yaml): walls decided HUMAN
  heat_decoy: 20
  person_stops_in_path: 20 # 0 without fusion's still-person memory
  pir_miss: 20
  sensor_dropout: 20
  standing_person: 16     # 0 before vpf/compact_object (a person who never moved is an object to sonar and PIR); 15 before limits/turn_away_from_human, 16 before governor/human_half_angle_rad (seed 23 0.37 -> 0.20 m); the others at 0.05-0.22 m
  two_humans_one_wall: 18 # the paper's scenario (17 with limits/turn_away_from_human at other seeds: 9, 12, 16 fail; 18 with vpf/prediction: 8 and 21 fail at 0.28 / 0.2998 m; 16 before governor/human_half_angle_rad, 15 before governor/slide_band_m, 16 before the pir.* rules, 14 before vpf/compact_object)
  u_trap: 19              # 7 when the escape followed each frame's nearest echo (round the room, seeds flipping both ways); 20 before governor/slide_band_m (seed 17 touches the wall)
