// Rendered frames checked by pixel: the robot, a human, obstacles where they are.
#include "human_friendly_robot/sim/renderer.h"
#include "human_friendly_robot/sim/simulator.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <dirent.h>

#include <cstdio>
#include <fstream>
#include <regex>

using namespace hfr;
using namespace hfr::sim;

namespace {

constexpr int COLOUR_TOL = 12;  // per channel, for anti-aliased fills

bool near(const Rgb& a, const Rgb& b)
{
  return std::abs(a.r - b.r) <= COLOUR_TOL && std::abs(a.g - b.g) <= COLOUR_TOL && std::abs(a.b - b.b) <= COLOUR_TOL;
}

std::string show(const Rgb& c)
{
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

Scenario scene()
{
  Scenario s;
  s.name = "render_test";
  s.world_size_m = Vec2(8.0, 6.0);
  s.robot_start = Pose2{2.0, 3.0, 0.0};
  s.goal_m = Vec2(7.0, 1.0);
  HumanSpec h;
  h.start_m = Vec2(5.0, 4.0);
  h.radius_m = 0.25;
  h.speed_m_s = 0.5;
  h.waypoints_m = {Vec2(5.0, 5.0)};  // walking up: the red marker sits above the centre
  s.humans.push_back(h);
  ObstacleSpec box;
  box.type = ObstacleType::BOX;
  box.box = Box{Vec2(4.0, 1.0), Vec2(1.0, 0.4), 0.0};
  s.obstacles.push_back(box);
  return s;
}

long fileSize(const std::string& f)
{
  std::ifstream in(f, std::ios::binary | std::ios::ate);
  return in ? static_cast<long>(in.tellg()) : -1;
}

}  // namespace

TEST(Renderer, RobotHumanAndObstacleAreDrawnWhereTheyAre)
{
  Simulator sim(scene(), RobotConfig::reference());
  sim.runToNextSensorFrame();
  RenderParams p;
  p.text = false;
  Renderer r(sim.scenario().world_size_m, p);
  EXPECT_EQ(r.width(), 8 * 80 + 2 * p.margin_px);
  EXPECT_EQ(r.height(), 6 * 80 + 2 * p.margin_px);
  r.render(sim);

  const Pose2 robot = sim.robotPose();
  const Pixel rc = r.toPixel(robot.position());
  EXPECT_TRUE(near(r.pixel(rc.col, rc.row), colour::ROBOT_POLYGON)) << show(r.pixel(rc.col, rc.row));
  // The body disc shows beside the polygon, 0.15 m to the side.
  const Pixel side = r.toPixel(robot.toParent(Vec2(-0.05, 0.15)));
  EXPECT_TRUE(near(r.pixel(side.col, side.row), colour::ROBOT_BODY)) << show(r.pixel(side.col, side.row));

  const HumanState& h = sim.world().humans()[0];
  const Pixel body = r.toPixel(h.position_m - Vec2(0.0, 0.12));
  EXPECT_TRUE(near(r.pixel(body.col, body.row), colour::HUMAN)) << show(r.pixel(body.col, body.row));
  const Pixel marker = r.toPixel(h.position_m + Vec2(0.0, 0.6 * h.radius_m));
  EXPECT_TRUE(near(r.pixel(marker.col, marker.row), colour::HUMAN_MARKER)) << show(r.pixel(marker.col, marker.row));

  const Pixel obstacle = r.toPixel(Vec2(4.0, 1.0));
  EXPECT_TRUE(near(r.pixel(obstacle.col, obstacle.row), colour::OBSTACLE));
  const Pixel empty = r.toPixel(Vec2(7.0, 5.0));
  EXPECT_TRUE(near(r.pixel(empty.col, empty.row), colour::BACKGROUND)) << show(r.pixel(empty.col, empty.row));
  const Pixel goal = r.toPixel(sim.scenario().goal_m);
  EXPECT_TRUE(near(r.pixel(goal.col, goal.row), colour::GOAL)) << "goal cross";
  // Up is +y in the world.
  EXPECT_LT(r.toPixel(Vec2(1.0, 5.0)).row, r.toPixel(Vec2(1.0, 1.0)).row);
}

TEST(Renderer, ZonesAreColouredFromAPerception)
{
  Simulator sim(scene(), RobotConfig::reference());
  RenderParams p;
  p.sonar_cones = false;
  p.pir_fov = false;
  p.text = false;
  Renderer r(sim.scenario().world_size_m, p);
  Perception per;
  ZoneReport z;
  z.bearing_min_rad = -0.4;
  z.bearing_max_rad = 0.4;
  z.range_min_m = 0.2;
  z.range_max_m = 2.0;
  z.decision = ZoneClass::HUMAN;
  z.p_human = 0.9;
  per.zones.push_back(z);
  r.render(sim, &per);
  const Pixel in_zone = r.toPixel(sim.robotPose().toParent(Vec2(1.2, 0.0)));
  const Rgb c = r.pixel(in_zone.col, in_zone.row);
  EXPECT_GT(c.r, c.g + 60) << "reddish: " << show(c);
  r.render(sim);
  EXPECT_TRUE(near(r.pixel(in_zone.col, in_zone.row), colour::BACKGROUND)) << "no perception, no zones";
}

TEST(Renderer, WritesPngVideoAndTrajectory)
{
  Simulator sim(scene(), RobotConfig::reference());
  RenderParams p;
  p.pixels_per_m = 40.0;
  Renderer r(sim.scenario().world_size_m, p);
  const std::string dir = testing::TempDir();
  const std::string png = dir + "hfr_sim_frame.png", avi = dir + "hfr_sim_video.avi", traj = dir + "hfr_sim_traj.png";
  ASSERT_TRUE(r.openVideo(avi, 10.0));
  MotorCommand c;
  c.left_rad_s = 6.0;
  c.right_rad_s = 7.0;
  c.enable = true;
  c.timeout_ms = 200;
  for (int k = 0; k < 20; ++k)
  {
    sim.applyCommand(c);
    sim.step(0.1);
    r.render(sim);
    ASSERT_TRUE(r.writeVideoFrame());
  }
  r.closeVideo();
  EXPECT_FALSE(r.writeVideoFrame()) << "closed";
  EXPECT_TRUE(r.writePng(png));
  r.renderTrajectory(sim);
  EXPECT_TRUE(r.writePng(traj));
  // The trail passes through the start: drawn in the trajectory picture.
  const Pixel start = r.toPixel(sim.scenario().robot_start.position() + Vec2(0.15, 0.0));
  EXPECT_FALSE(near(r.pixel(start.col, start.row), colour::BACKGROUND));
  EXPECT_GT(fileSize(png), 1000);
  EXPECT_GT(fileSize(traj), 1000);
  EXPECT_GT(fileSize(avi), 10000);
  // OpenCV reads the video back (its built-in MJPG .avi reader and the
  // default backend): 20 frames of the rendered size, the last one as drawn.
  for (const int api : {cv::CAP_OPENCV_MJPEG, cv::CAP_ANY})
  {
    cv::VideoCapture in(avi, api);
    ASSERT_TRUE(in.isOpened()) << "backend " << api;
    EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_COUNT), 20.0) << "backend " << api;
    cv::Mat frame, last;
    int n = 0;
    while (in.read(frame)) frame.copyTo(last), ++n;
    EXPECT_EQ(n, 20) << "backend " << api;
    ASSERT_EQ(last.cols, r.width());
    ASSERT_EQ(last.rows, r.height());
    const Pixel robot = r.toPixel(sim.robotPose().position());
    const cv::Vec3b v = last.at<cv::Vec3b>(robot.row, robot.col);
    const Rgb drawn = r.pixel(robot.col, robot.row);
    EXPECT_NEAR(v[2], drawn.r, 40) << "backend " << api;  // JPEG is lossy
    EXPECT_NEAR(v[1], drawn.g, 40) << "backend " << api;
    EXPECT_NEAR(v[0], drawn.b, 40) << "backend " << api;
  }
  EXPECT_FALSE(r.writePng("/nonexistent/dir/x.png"));
  std::remove(png.c_str());
  std::remove(avi.c_str());
  std::remove(traj.c_str());
}

TEST(SimLayering, OpenCvOnlyInTheRendererNoLcmNoWallClock)
{
  // The house rule for the sim core: STL + Eigen; OpenCV only in renderer.cpp;
  // no LCM, no ROS, no wall clock, no logging anywhere in it.
  const std::string root = HFR_SOURCE_DIR;
  const std::regex any_file(R"(\.(h|cpp)$)");
  const std::regex opencv(R"(^\s*#\s*include\s*[<"]opencv)");
  const std::regex banned(R"(^\s*#\s*include\s*[<"](lcm/|ros/|chrono|iostream|ctime|sys/time\.h|hfr_lcm/))");
  int files = 0;
  for (const std::string& dir : {root + "/include/human_friendly_robot/sim", root + "/src/sim"})
  {
    DIR* d = opendir(dir.c_str());
    ASSERT_NE(d, nullptr) << dir;
    while (dirent* e = readdir(d))
    {
      const std::string name = e->d_name;
      if (!std::regex_search(name, any_file)) continue;
      ++files;
      std::ifstream in(dir + "/" + name);
      std::string line;
      for (int n = 1; std::getline(in, line); ++n)
      {
        EXPECT_FALSE(std::regex_search(line, banned)) << dir << "/" << name << ":" << n << ": " << line;
        if (name != "renderer.cpp")
        {
          EXPECT_FALSE(std::regex_search(line, opencv)) << dir << "/" << name << ":" << n << ": " << line;
        }
      }
    }
    closedir(d);
  }
  EXPECT_GE(files, 20);
}
