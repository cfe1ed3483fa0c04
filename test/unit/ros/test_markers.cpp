// RViz markers of the walker tracker (ros/markers.h), without a roscore.
#include "human_friendly_robot/ros/markers.h"

#include <gtest/gtest.h>

namespace {

using visualization_msgs::Marker;

/// One HUMAN echo at @p x_m ahead of a robot at the origin, no sonars: the
/// tracker takes it as a point.
hfr::Perception echoAt(double x_m, double t_s)
{
  hfr::Perception p;
  p.stamp_s = t_s;
  p.trusted = true;
  hfr::ZoneReport z;
  z.decision = hfr::ZoneClass::HUMAN;
  z.range_m = x_m;
  z.bearing_rad = 0.0;
  p.zones.push_back(z);
  return p;
}

}  // namespace

TEST(WalkerMarkers, ABelievedTrackHasItsBodyAndVelocityTheOtherSlotsAreDeleted)
{
  hfr::control::PredictionParams params;
  params.enabled = true;
  params.fit_window_s = 0.0;  // the alpha-beta filter alone: believed once 1 s old
  hfr::control::WalkerTracker tracker(params, {});
  // Walking away at 0.5 m/s for 1.5 s.
  for (int k = 0; k <= 30; ++k) tracker.update(hfr::Pose2{}, echoAt(1.0 + 0.025 * k, 0.05 * k), 0.05 * k);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  ASSERT_TRUE(tracker.confident(tracker.tracks()[0]));

  std_msgs::Header header;
  header.frame_id = "odom";
  visualization_msgs::MarkerArray markers;
  markers.markers.resize(1);  // appends
  hfr::walkerMarkers(tracker, params.body_radius_m, header, markers);
  ASSERT_EQ(markers.markers.size(), 1u + 2u * hfr::MAX_WALKER_MARKERS);
  const Marker& body = markers.markers[1];
  const Marker& velocity = markers.markers[2];
  EXPECT_EQ(body.ns, "walkers");
  EXPECT_EQ(body.header.frame_id, "odom");
  EXPECT_EQ(body.action, Marker::ADD);
  EXPECT_EQ(body.type, Marker::CYLINDER);
  EXPECT_NEAR(body.pose.position.x, tracker.tracks()[0].position_m.x(), 1e-9);
  EXPECT_DOUBLE_EQ(body.scale.x, 2.0 * params.body_radius_m);
  EXPECT_EQ(velocity.action, Marker::ADD);
  ASSERT_EQ(velocity.points.size(), 2u);
  EXPECT_NEAR(velocity.points[1].x - velocity.points[0].x, tracker.tracks()[0].velocity_m_s.x(), 1e-9);
  EXPECT_GT(velocity.points[1].x - velocity.points[0].x, 0.2);  // walking away, +x
  for (size_t i = 3; i < markers.markers.size(); ++i)
  {
    EXPECT_EQ(markers.markers[i].action, Marker::DELETE) << i;
    EXPECT_EQ(markers.markers[i].id, static_cast<int>(i) - 1);
  }

  // A young track is drawn grey, without velocity.
  hfr::control::WalkerTracker young(params, {});
  young.update(hfr::Pose2{}, echoAt(1.0, 0.0), 0.0);
  visualization_msgs::MarkerArray y;
  hfr::walkerMarkers(young, params.body_radius_m, header, y);
  EXPECT_EQ(y.markers[0].action, Marker::ADD);
  EXPECT_LT(y.markers[0].color.a, body.color.a);
  EXPECT_EQ(y.markers[1].action, Marker::DELETE);
}
