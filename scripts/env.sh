# Sourced by the scripts: paths of the ignored catkin workspace and the
# interpreter Debian's ROS tools need. Not meant to be run.
HFR_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HFR_WS="${HFR_WS:-$HFR_ROOT/.ws}"
# Debian's catkin, genmsg and pluginlib run on /usr/bin/python3; another
# python3 earlier on PATH cannot import them.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"
export ROS_HOME="$HFR_WS/ros_home"
export ROS_LOG_DIR="$ROS_HOME/log"
