// rostest node: watches the simulator's ground truth while the full stack runs
// a scenario, then asserts the scenario's `expect` block. Clearances and the
// goal are computed here from the poses; contacts come from the simulator's
// counters (it detects them at its 5 ms physics step).
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/sim/results.h"
#include "human_friendly_robot/sim/scenario.h"

#include <human_friendly_robot/GroundTruth.h>
#include <ros/ros.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace {

std::string g_scenario_file;
constexpr double STALL_SPEED_M_S = 0.02;  // the simulator's stall speed (SimParams)
double g_wall_timeout_s = 240.0;

struct Watcher
{
  hfr::sim::Scenario scenario;
  double robot_radius_m = hfr::RobotConfig::reference().radius_m;
  hfr::sim::RunMetrics m;
  int messages = 0;
  uint32_t missed_cycles = 0;  ///< the simulator's count (lockstep)
  double last_stamp_s = 0.0;
  bool has_last_ = false;
  double last_x = 0.0, last_y = 0.0;
  ros::WallTime last_wall;

  void onTruth(const human_friendly_robot::GroundTruthConstPtr& gt)
  {
    ++messages;
    last_wall = ros::WallTime::now();
    const double t = gt->header.stamp.toSec();
    last_stamp_s = t;
    m.sim_time_s = t;
    if (has_last_) m.path_length_m += std::hypot(gt->robot.x - last_x, gt->robot.y - last_y);
    has_last_ = true;
    last_x = gt->robot.x;
    last_y = gt->robot.y;
    for (size_t i = 0; i < gt->humans.size(); ++i)
    {
      const double gap = std::hypot(gt->humans[i].x - gt->robot.x, gt->humans[i].y - gt->robot.y) -
                         robot_radius_m - gt->human_radii_m[i];
      m.min_human_clearance_m = std::min(m.min_human_clearance_m, std::max(0.0, gap));
    }
    const double d_goal = std::hypot(scenario.goal_m.x() - gt->robot.x, scenario.goal_m.y() - gt->robot.y);
    m.min_goal_distance_m = std::min(m.min_goal_distance_m, d_goal);
    if (!m.reached_goal && d_goal <= scenario.goal_tolerance_m)
    {
      m.reached_goal = true;
      m.time_to_goal_s = t;
    }
    // Still moving during a scripted fault: how long after it began.
    const double speed = std::hypot(gt->robot_velocity.linear.x, gt->robot_velocity.linear.y);
    for (const hfr::sim::FaultSpec& f : scenario.faults)
      if (f.active(t) && speed >= STALL_SPEED_M_S) m.max_fault_stop_s = std::max(m.max_fault_stop_s, t - f.from_s);
    m.human_contacts = static_cast<int>(gt->human_contacts);
    m.obstacle_contacts = static_cast<int>(gt->obstacle_contacts);
    missed_cycles = gt->missed_cycles;
  }
};

}  // namespace

TEST(Scenario, FullStackMeetsTheExpectations)
{
  ASSERT_FALSE(g_scenario_file.empty()) << "private param ~scenario is required";
  Watcher w;
  ASSERT_NO_THROW(w.scenario = hfr::sim::loadScenario(g_scenario_file, w.robot_radius_m));
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe("ground_truth", 100, &Watcher::onTruth, &w);

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(g_wall_timeout_s);
  const double frame_s = 0.05;
  while (ros::WallTime::now() < deadline)
  {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
    if (w.messages == 0) continue;
    // The simulator stops at the goal or at duration_s; ground truth then stops.
    if (w.m.reached_goal || w.last_stamp_s >= w.scenario.duration_s - frame_s) break;
    if ((ros::WallTime::now() - w.last_wall).toSec() > 10.0) break;
  }
  ASSERT_GT(w.messages, 0) << "no ground truth: the simulator or the stack did not start";
  ROS_INFO_STREAM("scenario " << w.scenario.name << ": sim " << w.m.sim_time_s << " s, reached "
                              << w.m.reached_goal << ", min human clearance " << w.m.min_human_clearance_m
                              << " m, contacts " << w.m.human_contacts << "/" << w.m.obstacle_contacts
                              << ", missed cycles " << w.missed_cycles);
  // A missed cycle (no motor command within lockstep_timeout_s) shifts the
  // run: said with every failure, so a CI log tells a slow host from a
  // change of behaviour.
  char context[96];
  std::snprintf(context, sizeof(context), " (sim %.2f s, path %.2f m, %u missed lockstep cycles)", w.m.sim_time_s,
                w.m.path_length_m, static_cast<unsigned>(w.missed_cycles));
  for (const std::string& failure : hfr::sim::checkExpectations(w.scenario.expect, w.m))
    ADD_FAILURE() << w.scenario.name << ": " << failure << context;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "scenario_check");
  ros::NodeHandle pnh("~");
  pnh.getParam("scenario", g_scenario_file);
  pnh.getParam("wall_timeout_s", g_wall_timeout_s);
  return RUN_ALL_TESTS();
}
