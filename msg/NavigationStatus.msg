# State of the controller (published on `navigation_status` with every cmd_vel).
Header header
uint8 state
uint8 reason              # why, when state is STOPPED
string message            # human-readable detail
string vpf_case           # eq. 11 case in force: ATTRACTION_ONLY | HUMAN | OBSTACLE
geometry_msgs/PoseStamped goal   # in the odom frame; frame_id empty without a goal
float32 distance_to_goal_m       # eq. 6; NaN without a usable goal
float32 speed_cap_m_s            # speed-and-separation cap in force; +inf = none

uint8 IDLE=0
uint8 MOVING=1
uint8 GOAL_REACHED=2
uint8 STOPPED=3

uint8 REASON_NONE=0
uint8 REASON_STALE_INPUT=1           # odom or human_zones older than vpf/max_input_age_s
uint8 REASON_UNTRUSTED_PERCEPTION=2  # fusion cannot vouch for the surroundings
uint8 REASON_INVALID_GOAL=3          # NaN/inf goal or a frame tf cannot transform
uint8 REASON_INVALID_STATE=4         # odometry or time with NaN/inf
uint8 REASON_STUCK=5                 # no progress after the escape manoeuvres
