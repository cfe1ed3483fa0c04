# Controller parameters (control::VpfParams; in-class defaults apply to every
# key left out). Loaded into the vpf nodelet's private namespace; the
# in-process runner reads the same file. The paper's constants are the defaults.
vpf:
  field:
    goal_radius_m: 0.4            # g_rad, eq. 7
    obstacle_gain: 0.5            # eq. 8
    human_gain: 0.7               # eq. 9: humans repel harder than objects
    rotation_gain: 0.5            # eq. 10
  human_zone:
    human_active_radius_m: 0.4    # r_h, eq. 2
