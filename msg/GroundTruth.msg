# Simulator ground truth, published on `ground_truth` with every sensor frame,
# in the world frame of the scenario (`map`: origin at the lower-left corner).
Header header
geometry_msgs/Pose2D robot                 # true pose of base_link [m, m, rad]
geometry_msgs/Twist robot_velocity         # true body velocity in base_link
geometry_msgs/Pose2D[] humans              # centre and walking heading of each human
geometry_msgs/Vector3[] human_velocities   # [m/s] in map
float32[] human_radii_m                    # body radii [m]
uint32 human_contacts                      # contact events so far
uint32 obstacle_contacts
float32 min_human_clearance_m              # body surface to body surface, so far [m]
bool goal_reached
uint32 missed_cycles                       # lockstep frames the stack did not answer in time, so far
