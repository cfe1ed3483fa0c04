# State of the controller (published on `navigation_status` at every command).
Header header
uint8 state
uint8 reason              # why, when state is STOPPED
string message            # human-readable detail
geometry_msgs/PoseStamped goal
float32 distance_to_goal_m

uint8 IDLE=0
uint8 MOVING=1
uint8 GOAL_REACHED=2
uint8 STOPPED=3

uint8 REASON_NONE=0
uint8 REASON_STALE_INPUT=1
uint8 REASON_UNTRUSTED_PERCEPTION=2
uint8 REASON_INVALID_GOAL=3
uint8 REASON_STUCK=4
uint8 REASON_HUMAN_TOO_CLOSE=5
