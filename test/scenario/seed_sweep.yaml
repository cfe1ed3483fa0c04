# Each scenario in process over `seeds` seeds (its own seed and the ones
# after it, as `hfr_run --seeds N`) with the shipped config: the SeedSweep
# test (test/unit/pipeline/test_seed_sweep.cpp) fails when a scenario passes
# its expect block for fewer seeds than listed here, or has no entry. The
# rostest scenario checks run one seed each through the full stack; this
# shows how much of a pass is the seed. Raise a floor when a change earns it.
# 60 seeds since 2026-12-21 (sixth session; 20 before): on 20, the paper's
# scenario passed 18 with the tracker before the command and 14 with it
# after, but 108 and 106 of 150, so a floor of 20 seeds measured mostly
# which seeds a change moved. The history in the comments is of 20 seeds.
seeds: 60
min_passed:
  command_loss: 60
  crossing: 60
  goal_near_wall: 60
  head_on_corridor: 60    # 0.24-0.28 m; 1 of 20 before fusion picked which echo a PIR firing is (pir.* in config/fusion.yaml): walls decided HUMAN
  heat_decoy: 59          # 59 with prediction/standing_range_m (294 of 300; 299 before: five reach the goal after its 30 s, going round the lamp stand's berth)
  person_stops_in_path: 60 # 0 of 20 without fusion's still-person memory
  pir_miss: 60
  sensor_dropout: 60
  standing_person: 54     # 54 with field/human_rotation_gain and human_pass_gain 4.0 (268 of 300; a trade: 18 suites 186 -> 163 human contacts); 56 with prediction/standing_range_m (278 of 300); 53 with compact_object/side_from_echoes (260 of 300; 215 before); 47 with compact_object/side_margin_m (215 of 300; 222 before); 48 with the tracker before the command; of 20: 0 before vpf/compact_object (a person who never moved is an object to sonar and PIR), 15 before limits/turn_away_from_human, 16 before governor/human_half_angle_rad; the failures pass at 0.05-0.29 m (the check asks 0.30 m)
  two_humans_one_wall: 43 # the paper's scenario; 43 with field/human_side_behind_min_m_s (223 of 300: contacts 11 -> 4, passes at 0.24-0.29 m 62 -> 77; 18 suites 1.82 -> 1.74 % near people); 48 with field/human_rotation_gain and human_pass_gain 4.0 (238 of 300); 46 with prediction/standing_range_m (215 of 300; without its fit 202); 46 with prediction/max_reverse_speed_m_s (214 of 300; 18 suites 167 -> 132 human contacts); 48 with compact_object/side_margin_m (224 of 300); 48 with prediction/restart_keep_s (226 of 300), 45 before field/opposite_obstacle_min_rad (233 / 209 of 300), 49 with the tracker before the command (106 / 108 of 150); of 20: 18 with vpf/prediction, 17 with limits/turn_away_from_human, 16 before governor/human_half_angle_rad, 15 before governor/slide_band_m, 14 before vpf/compact_object; the failures are at 0.15-0.30 m (the check asks 0.30 m)
  u_trap: 59              # 60 with compact_object/side_margin_m (299 of 300); of 20: 7 when the escape followed each frame's nearest echo (round the room), 20 before governor/slide_band_m (seed 17 touches the wall)
