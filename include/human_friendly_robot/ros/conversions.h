/// @file conversions.h
/// The one place where ROS messages and core types meet (toMsg / fromMsg).
#pragma once

#include "human_friendly_robot/bridge/diff_drive.h"
#include "human_friendly_robot/bridge/frame_validator.h"
#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/common/wire.h"
#include "human_friendly_robot/evidence/fusion_cycle.h"
#include "human_friendly_robot/evidence/sensor_frame.h"

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <human_friendly_robot/HumanZones.h>
#include <human_friendly_robot/PirState.h>
#include <human_friendly_robot/SensorFrame.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Header.h>

namespace hfr {

/// Bridge frame -> fusion input, reusing @p out's storage. Stamp from the
/// header [s]. A sonar with STATUS_FAULT becomes invalid (range NaN),
/// STATUS_NO_ECHO becomes +inf. A frame the bridge marked invalid becomes a
/// frame whose every sensor is invalid, so that fusion reports every zone
/// UNKNOWN and untrusted instead of using any of it.
void fromMsg(const human_friendly_robot::SensorFrame& msg, evidence::SensorFrame& out);

/// Fusion output -> human_zones, with @p header (stamp of the sensor frame,
/// frame_id base_link) and every mass of each zone.
void toMsg(const evidence::FusionOutput& fusion, const std_msgs::Header& header,
           human_friendly_robot::HumanZones& msg);

/// human_zones -> the controller's input (the masses are not needed there).
/// Stamp from the header [s].
Perception fromMsg(const human_friendly_robot::HumanZones& msg);

/// Fusion input (bridge::toFusionInput) -> sensor_frame, losslessly: a valid
/// finite range is STATUS_OK, valid +inf is STATUS_NO_ECHO, invalid is
/// STATUS_FAULT with NaN; fromMsg() gives @p in back. @p check supplies
/// valid / invalid_reason, @p mcu_status the MCU flags.
void toMsg(const evidence::SensorFrame& in, const bridge::FrameCheck& check, int32_t mcu_status,
           const std_msgs::Header& header, human_friendly_robot::SensorFrame& msg);

/// One sonar reading as REP 117 Range: +inf for no echo, NaN for a fault or a
/// refused reading; frame_id, field of view and limits from @p sonar.
void toMsg(const SonarConfig& sonar, SonarStatus status, float range_m, bool usable, const ros::Time& stamp,
           double fov_margin, sensor_msgs::Range& msg);

/// PIR flags with their frame ids.
void toMsg(const McuFrame& frame, const RobotConfig& robot, const std_msgs::Header& header,
           human_friendly_robot::PirState& msg);

/// Wheel odometry -> nav_msgs/Odometry (pose in odom, twist in base_link)
/// and the matching odom -> base_link transform.
void toMsg(const Pose2& pose, const bridge::BodyTwist& twist, const RobotConfig& robot, const ros::Time& stamp,
           nav_msgs::Odometry& odom, geometry_msgs::TransformStamped& tf);

/// Static transform base_link -> a sensor frame at (x, y, yaw).
geometry_msgs::TransformStamped sensorTransform(const RobotConfig& robot, const std::string& frame_id, double x_m,
                                                double y_m, double yaw_rad);

/// cmd_vel -> body twist (planar part only).
bridge::BodyTwist fromMsg(const geometry_msgs::Twist& msg);

}  // namespace hfr
