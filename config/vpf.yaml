# Controller parameters (control::VpfParams; in-class defaults apply to every
# key left out). Loaded into the vpf nodelet's private namespace; the
# in-process runner reads the same file. The paper's constants are the
# defaults in code; the overrides below say why they differ.
vpf:
  human_priority: true            # false = the "VPF without human priority" baseline
  # A still person (fusion's track_still_people) is an obstacle 0.25 m nearer
  # than its echo: a wider berth than a wall, without the human terms that
  # push the robot into corners round people who stand. Measured: the paper's
  # scenario passes at 18 of 20 seeds, at 0 with -1 (= a HUMAN like others).
  still_person_margin_m: 0.25
  field:
    goal_radius_m: 0.4            # g_rad, eq. 7
    obstacle_gain: 0.5            # eq. 8
    human_gain: 0.7               # eq. 9: humans repel harder than objects
    rotation_gain: 0.5            # eq. 10
    # obs_rad of eq. 8/10 (the paper gives no value; default 0.4 m): 0.6 m
    # deflects earlier from things standing in the path.
    obstacle_decay_m: 0.6
    # obs_rad of eq. 9 and V_roth (default r_h = 0.4 m). People walk at up to
    # 0.8 m/s: with 0.4 m the human terms only act within ~0.3 m, after the
    # closing gap is gone. 2.0 m lets the field act across the whole A0 below.
    human_decay_m: 2.0
    # Gain of V_roth (eq. 10 form; default 0.5 like V_rot). A differential
    # drive cannot sidestep, it must turn and drive aside: the tangential term
    # has to outweigh the (governor-shaped) attraction while the person is
    # still ~1.5 m away. 4.0 (and human_pass_gain below 4.0, was 3.0 for
    # both) since the thirty-first round: 18 corrected suites 186 (149) ->
    # 163 (135) human contacts, 2.20 -> 1.82 % within 0.45 m; eight suites
    # no round was tuned on (seeds 201-208) 74 (64) -> 69 (56), 2.06 ->
    # 1.86 %; the paper's scenario 215 -> 238 of 300 seeds, standing_person
    # 278 -> 268 (docs/benchmark.md).
    human_rotation_gain: 4.0
    # Commit to the side chosen when a person enters A0 (1 = never flip while
    # the human case lasts): the nearest HUMAN echo jumps between zones (PIR
    # evidence also lands on walls next to a person) and re-deciding the side
    # made the robot hesitate in front of the person.
    human_rotation_hysteresis: 1.0
    # V_roth only for people ahead (scaled by cos of their bearing, 0 beside
    # and behind): going round someone beside the robot steered it into
    # others and into walls. On two 500-scenario suites success 0.944 -> 0.980
    # and 0.944 -> 0.980, human contacts 61 -> 50 and 55 -> 42; over 20 seeds
    # crossing passes 20 (was 6) and the paper's scenario 8 (was 0), but
    # head_on_corridor 0 (was 8): see docs/benchmark.md.
    human_rotation_ahead_only: true
    # V_roth also for the nearest person ahead (+-0.6 rad) beyond A0, up to
    # this clearance: a person walking at the robot is 1.5 m away when A0
    # begins, too late for a differential drive to turn and get out of their
    # way. With fusion's temporal.echo_hold_s, suites 2024 / 99: success
    # 0.986 / 0.980 -> 0.988 / 0.984, human contacts 24 (19 runs) / 30 (17)
    # -> 20 (13) / 23 (16), time within 0.45 m 4.61 / 3.87 % -> 3.37 /
    # 4.01 % (at 2.8 m, the PIRs' 3 m). 2.2 m since limits/
    # turn_away_from_human: twelve suites 2.74 -> 2.59 % within 0.45 m
    # (lower on 9 of 12), human contacts 158 -> 153; 2.0 m lost
    # head_on_corridor a seed, 1.6 m all of them (docs/benchmark.md,
    # "Twelfth round").
    human_pass_range_m: 2.2
    human_pass_gain: 4.0          # V_roth's gain outside A0, up to human_pass_range_m (see human_rotation_gain)
    # V_roth's side for a believed walker (vpf/prediction) walking across the
    # heading faster than this, and faster across than along it: behind
    # them, not the goal's side, which sent the robot along ahead of people
    # crossing its way. 18 suites: time within 0.45 m 1.82 -> 1.74 %
    # (crossing kind 746 -> 634 s), human contacts 163 -> 164; eight new
    # suites 1.86 -> 1.75 % (crossing 320 -> 243 s), 69 -> 72; the paper's
    # scenario 238 -> 223 of 300 seeds (contacts 11 -> 4, passes at 0.24-
    # 0.29 m 62 -> 77); 0.1 and 0.3 m/s alike (docs/benchmark.md,
    # "Thirty-first round").
    human_side_behind_min_m_s: 0.2
    # The paper's rule (no obstacle terms while a human is in A0) except for
    # something small (compact_object/max_zones echo zones: a post, or a
    # PIR-blind person fusion takes for an object, not a wall) in the front
    # zone or its two neighbours while every person in A0 is behind the
    # robot: getting away from someone behind, the robot drove at 0.5 m/s
    # into a person standing ahead (gen_0431_standing, 52 -> 34 % of its
    # time within 0.45 m). Six suites: 51 (37) -> 50 (38) human contacts, 5 -> 3
    # obstacle contacts, 2.02 -> 1.99 %; seeds 1-6 65 (48) -> 64 (49), 2 ->
    # 3, 2.18 -> 2.17 %; over 300 seeds the paper's scenario 210 -> 209,
    # standing_person 220 -> 222; the front zone alone (0.785) 56 (41), 4,
    # 2.01 %, 207, 221. For every obstacle ahead, small or not, the paper's
    # scenario lost 9-12 of 150 (docs/benchmark.md, "Nineteenth round").
    obstacle_ahead_near_human_rad: 0.8
    # Repel from the nearest obstacle on the other side of a gap as well as
    # from the nearest (90 deg or more apart): between two things the robot
    # swung from one to the other and passed the second about as close as
    # the first. The paper's scenario over 300 seeds 209 -> 233 (it failed
    # 0.27-0.30 m past the two people once they had stopped); six suites
    # 50 (38) -> 48 (37) human contacts, 1.99 -> 1.98 %; seeds 1-6 64 (49)
    # -> 66 (49), 2.17 -> 2.17 %; 2.0 rad 229 of 300 (docs/benchmark.md,
    # "Twentieth round").
    opposite_obstacle_min_rad: 1.57
  limits:
    # Opt-in, beyond the paper: back away (up to this speed) from a person
    # walking at the robot instead of turning on the spot first (0 = forward only).
    max_reverse_speed_m_s: 0.0
    # V_sum behind on a person's side (they are walking at the robot): turn
    # the long way round instead of sweeping the front (and the turn's first
    # metres) across them; the direction holds while V_sum stays behind, and
    # HUMAN echoes on a wall line do not choose it. Twelve suites: human
    # contacts 183 (140 runs) -> 158 (131), obstacle contacts 13 -> 8, time
    # within 0.45 m 2.79 -> 2.74 %, success 0.990 -> 0.993; 20 seeds: the
    # paper's scenario 17 -> 17, standing_person 15 -> 16
    # (docs/benchmark.md, "Twelfth round").
    turn_away_from_human: true
  human_zone:
    human_active_radius_m: 0.4    # r_h, eq. 2
    # Eq. 3-5 with a walking person (0.8 m/s, the fastest in our scenarios)
    # and 0.1 s reaction gives r_0 = 1.45 m (the paper's 0.30 m assumes a
    # person creeping at 0.12 m/s: see human_zone.h); A0 is set just above it.
    human_speed_m_s: 0.8
    reaction_time_s: 0.1
    zone: {radius_m: 1.6}
  governor:
    # Only a person in the front zone (echoes on its sonar's axis, 0 deg)
    # caps the forward speed, not one at +-45 deg: the robot drives on past
    # people beside-ahead (the human terms steer it round them) instead of
    # waiting for them, and people walking at it caught it waiting
    # (hfr_avoidability: 72 of 98 contacts' escapes began by driving on).
    # Twelve suites: human contacts 207 (163 runs) -> 183 (140), obstacle
    # contacts 13 -> 13, time within 0.45 m 3.05 -> 2.79 % (lower on 10 of
    # 12), success 0.988 -> 0.990; 20 seeds: the paper's scenario 16 -> 17,
    # standing_person 16 -> 15 (docs/benchmark.md, "Eleventh round").
    human_half_angle_rad: 0.4
    # A HUMAN echo also caps the speed toward it as an obstacle's does
    # (obstacle_stop, obstacle_margin_m), at every bearing; the default,
    # spelled out: with human_half_angle_rad 0.4 nothing else kept the robot
    # from driving into a person beside-ahead. 18 suites: contacts with the
    # robot moving toward the person at more than 0.02 m/s 28 -> 1 (> 0.1
    # m/s 14 -> 0), human contacts 173 -> 174, obstacle contacts 8 -> 10,
    # time within 0.45 m 1.76 / 1.92 / 2.24 % -> 1.78 / 1.92 / 2.21 % (six
    # suites / 1-6 / 101-106); the named scenarios over 300 seeds unchanged
    # (docs/benchmark.md, "Twenty-third round").
    obstacle_stop_for_people: true
    # The attraction may not pull toward a detected person faster than the
    # stopping model allows, so near people the human terms set the direction.
    shape_attraction: true
    # No 0.25 m/s unknown-zone cap while a person is in A0: the robot getting
    # away from a person was held at that cap by zones fusion could not decide
    # and was caught (the paper's scenario, 8 -> 16 of 20 seeds). Suites:
    # success 0.980 -> 0.986 and 0.980 -> 0.978, human contacts 50 (33 runs)
    # -> 37 (28) and 42 (26) -> 38 (20); see docs/benchmark.md.
    slow_in_unknown_near_human: false
    # Stop 8 cm (default 3 cm) short of anything not decided HUMAN: with 3 cm
    # the robot crept at ~0.1 m/s into standing people fusion took for
    # objects (10 of the 37 contacts on the suite, scripts/contact_analysis).
    # Suites: contacts 37 (28 runs) -> 27 (22) and 38 (20) -> 38 (20),
    # obstacle contacts 5 -> 3 and 2 -> 0; time within 0.45 m 4.99 -> 5.38 %.
    obstacle_margin_m: 0.08
    # Turn along anything not HUMAN closer than 0.08 + 0.1 m instead of
    # pushing V_sum into it: a still person's repulsion held a robot in a
    # corner for 20 s (gen_0118_crowd). Suites 2024 / 99: time within 0.45 m
    # 3.17 / 3.42 % -> 2.70 / 3.24 %, human contacts 13 (9 runs) / 20 (9) ->
    # 12 (8) / 19 (9); the paper's scenario 15 -> 16 of 20 seeds, u_trap
    # 20 -> 19 (seed 17 touches the trap's wall). 0 instead of 0.1: the
    # paper's scenario 13 (docs/benchmark.md, "Seventh round").
    slide_band_m: 0.1
  stuck:
    # Boundary-following escape (ends on progress toward the goal); a U trap
    # needs more than the default 3 s and 0.25 m/s to get round an arm.
    # Since it follows one boundary held in odom (follow_jump_m, default
    # 0.5 m) instead of each frame's nearest echo, u_trap passes 20 of 20
    # seeds (19 with governor/slide_band_m; was 7: the robot left the trap's
    # arm for the room's wall and went round the room), goal at 34-50 s
    # instead of 58-85 s.
    escape_time_s: 25.0
    escape_speed_m_s: 0.6
    follow_clearance_m: 0.3
    max_escapes: 3
  compact_object:
    # A person who stood still since the robot first saw them is an object
    # to sonar and PIR. While no zone is HUMAN, a small echo ahead (at most
    # 2 neighbouring echo zones, +-0.8 rad) is 0.25 m nearer: a wider berth
    # from what may be a person, none from walls. standing_person 0 -> 16 of
    # 20 seeds (0.04-0.22 m before, the check asks 0.30 m); the paper's
    # scenario 14 -> 15, u_trap 8 -> 7; suites 2024 / 99: human contacts
    # 14 (10 runs) / 23 (11) -> 13 (9) / 20 (9), time within 0.45 m
    # 3.85 / 3.98 % -> 3.21 / 3.43 %, success 0.990 / 0.984 -> 0.990 / 0.986
    # (docs/benchmark.md, "Sixth round").
    margin_m: 0.25
    # A small echo on a side sonar's axis is 0.15 m nearer too: the robot
    # drove past people standing beside it (objects to sonar and PIR) at
    # 0.4 m, a quarter of its time near people. A still person gets its own
    # still_person_margin_m only, not this on top. Time within 0.45 m lower
    # on 16 of 18 suites: 1.88 -> 1.76 % (seeds 2024, 99, 7, 11, 2025,
    # 31337), 2.00 -> 1.92 % (1-6), 2.40 -> 2.24 % (101-106, not tuned on);
    # human contacts 45 + 55 + 76 -> 41 + 53 + 79; over 300 seeds the
    # paper's scenario 226 -> 224, standing_person 222 -> 215. With 0.25 /
    # 0.2 standing_person passes 36 / 45 of 100 (75), with both margins on
    # a still person the paper's 46 (77): pushed off its line toward the
    # other person (docs/benchmark.md, "Twenty-second round").
    side_margin_m: 0.15
    # Go round a small thing by where its echoes of the last 3 s put it in
    # its cone (control::EchoHistory), not by the echo's bearing, which is
    # its sonar's axis: a person standing left of the line looked dead ahead,
    # and the robot went round them on their side, flipped and passed at
    # 0.43 m (gen_0249_standing). Not for what fusion decided HUMAN. 18
    # suites: human contacts 174 (141 runs) -> 167 (134), obstacle contacts
    # 10 -> 7, time within 0.45 m 1.97 -> 1.90 % (lower on 13 of 18), success
    # 0.990 -> 0.990; over 300 seeds standing_person 215 -> 260, the paper's
    # scenario 224 -> 225, the others unchanged. The simulator's true side
    # (hfr_run --side-truth) gives 1.81 % (docs/benchmark.md, "Twenty-fifth
    # round").
    side_from_echoes: true
  prediction:
    # Beyond the paper (control::PredictionParams): track the HUMAN echoes
    # in odom and, when the command would come within min_clearance_m of
    # where a walker within dodge_range_m of the robot will be in the next
    # horizon_s, take the nearest command that does not. People further
    # away are the VPF's (it goes round people ahead from 2.2 m); the dodge
    # is for those it cannot foresee, mostly people walking at the robot
    # from beside and behind. Twelve suites (seeds 2024, 99, 7, 11, 2025,
    # 31337, 1-6): human contacts 153 (126 runs) -> 112 (85), obstacle
    # contacts 11 -> 3, time within 0.45 m 2.59 -> 2.12 %, success 0.992 ->
    # 0.990; 20 seeds: every named scenario at least as often as off (the
    # paper's 18 of 20, 17 off). The tracker's fits run after the command
    # is sent (control::VpfController::track()): full-stack p99 0.22-0.48
    # ms over the eleven scenarios and 0.35-0.44 ms in crowds of five, where
    # with the fits before the command it was 0.28-0.68 and 0.45-0.79 ms
    # (target 1 ms; docs/benchmark.md, "Nineteenth round").
    # Dodging every walker (dodge_range_m 100, 0.6 m, 3 s): 112
    # (96) contacts, but crossing 6 of 20 and the paper's scenario 16: a
    # young track's wrong walk 2 m away set the robot late for the
    # person's next pass (docs/benchmark.md, "Sixteenth round",
    # "Eighteenth round").
    enabled: true
    # A person's track that was believed for 1 s and stops fitting keeps only
    # its last 1 s of ranges: they turned or stopped, and the 3 s fit kept
    # the walk before. Twelve suites: human contacts 114 (86 runs) -> 100
    # (84), obstacle contacts 6 -> 4, time within 0.45 m 2.08 -> 1.94 %
    # (six suites 1.98 -> 1.88 %, seeds 1-6 2.17 -> 2.00 %); over 300 seeds
    # the paper's scenario 233 -> 226, crossing 300 -> 298. Restarting
    # every track that stops fitting, walls' too: 104 (82), 1.96 %, but the
    # paper's 204; those believed at all (restart_believed_s 0): the paper's
    # 216 (docs/benchmark.md, "Twenty-first round").
    restart_keep_s: 1.0
    restart_believed_s: 1.0
    min_clearance_m: 0.5
    horizon_s: 4.0
    dodge_range_m: 0.8
    # The dodge's replacement may back away at up to 0.6 m/s (the wheels'
    # limit; the VPF itself drives forward only): from a walker within 0.8 m
    # the way out of their path is often behind. 18 suites (seeds 2024, 99,
    # 7, 11, 2025, 31337, 1-6, 101-106): human contacts 167 (134 runs) ->
    # 132 (103), fewer on 14 of 18; obstacle contacts 7 -> 5; time within
    # 0.45 m 1.90 -> 1.84 %; success 0.990 -> 0.989. 0.3 / 0.4 / 0.5 m/s:
    # 171 (118) / 148 (112) / 146 (114) contacts. Over 300 seeds the paper's
    # scenario 225 -> 214, head_on_corridor 298 -> 300, heat_decoy 298 ->
    # 299, the rest unchanged; only while a walker ahead closes on the robot:
    # the paper's 222, but 135 (114) contacts and 1.95 % (docs/benchmark.md,
    # "Twenty-sixth round").
    max_reverse_speed_m_s: 0.6
    # Small things within this of the rim (at most compact_object/max_zones
    # echo zones, not a walker's, not HUMAN nor a still person, whose
    # echoes of the last standing_fit_window_s one standing disc explains
    # to within standing_max_fit_cost squared sigmas an echo: not a wall
    # the robot drives along) are standing bodies the dodge keeps
    # min_clearance_m from, over standing_horizon_s, leaving one it is
    # already nearer to (standing_leave_m), not by waiting
    # (standing_stop_cost): a person who never moved is one to sonar and
    # PIR. 18 suites: time within 0.45 m 1.84 -> 1.57 %, human contacts
    # 132 (103 runs) -> 134 (109), obstacle contacts 5 -> 8 (each in a run
    # where a person walked into the robot), success 0.989 -> 0.988; 300
    # seeds: standing_person 260 -> 278, the paper's scenario 214 -> 215,
    # heat_decoy 299 -> 294 (five over its 30 s: the lamp stand's berth).
    # Without the fit, the paper's scenario 202 (a wall seen in two cones
    # pushed the robot toward the people); with still people too, 211 and
    # 129 (106) contacts, 1.54 %; at 0.6 m 139 (112), 1.61 %
    # (docs/benchmark.md, "Twenty-seventh round", "Twenty-eighth round").
    standing_range_m: 0.8
    standing_max_fit_cost: 2.0
    standing_fit_window_s: 1.0
    standing_horizon_s: 1.0
    standing_leave_m: 0.02
    standing_stop_cost: 1.5
  # Beyond the paper: in a corridor (the nearest echoes to the left and the
  # right, of things not HUMAN, at most max_width_m apart) the robot follows
  # a walker ahead who walks its way (a believed track within max_range_m of
  # the rim, its bearing and its heading within half_angle_rad, walking away
  # at min_speed_m_s or more, the goal beyond them) instead of going round
  # them: no V_rephuman or V_roth, the obstacle terms on, the speed held to
  # theirs plus gain_1_s times the gap beyond gap_m. Anyone else within
  # max_range_m who closes on the robot turns it off. Going round a slow
  # walker in a 2.6-3.4 m corridor, where no pass keeps 0.45 m, the robot
  # drifted to a wall and turned on the spot, again and again. Suite 2024:
  # turning on the spot 812 -> 702 s (corridor 423 -> 326 s). 18 suites:
  # corridor time to goal 34.3 -> 32.9 s (1277 -> 1278 of 1278 reached),
  # overtaking time within 0.45 m 139 -> 61 s and contacts 3 -> 1; all
  # kinds: human contacts 134 (109 runs) as before, obstacle contacts 8 ->
  # 4, time within 0.45 m 1.57 -> 1.54 %, success 0.988; gap_m 0.6 / 0.8:
  # 134 (109) / 136 (110), 1.55 %, corridor 24 / 12 s within 0.45 m (5 s
  # at 1.0, 7 s before). These are the old suites, whose corridor runs all
  # had such a walker; on the corrected ones (hfr_generate's head-on
  # corridor walker) neutral: 189 (150) -> 186 (149) contacts, 2.20 %
  # both, corridor time to goal 27.0 -> 26.6 s. 300 seeds of the named
  # scenarios unchanged (docs/benchmark.md, "Thirtieth round").
  follow:
    enabled: true
    gap_m: 1.0
