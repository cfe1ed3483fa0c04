#include "human_friendly_robot/sim/renderer.h"

#include "human_friendly_robot/sim/avi_writer.h"
#include "human_friendly_robot/sim/simulator.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hfr::sim {

namespace {

constexpr int SHIFT = 4;  // sub-pixel bits for OpenCV drawing
constexpr double SUB = 1 << SHIFT;
// Video frames: libjpeg through cv::imencode into our own MJPG .avi (AviWriter),
// three to four times faster than cv::VideoWriter's built-in MJPG encoder.
constexpr int JPEG_QUALITY = 90;

cv::Scalar bgr(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

// Mix of white and @p c with weight @p a of c.
cv::Scalar tint(const Rgb& c, double a)
{
  auto m = [a](uint8_t v) { return 255.0 * (1.0 - a) + v * a; };
  return cv::Scalar(m(c.b), m(c.g), m(c.r));
}

constexpr Rgb SONAR_FILL{205, 232, 250};
constexpr Rgb SONAR_EDGE{150, 190, 220};
constexpr Rgb SONAR_FAULT{230, 120, 120};
constexpr Rgb PIR_EDGE{200, 140, 200};
constexpr Rgb PIR_FILL{255, 222, 235};
constexpr Rgb TRAIL{60, 60, 160};
constexpr Rgb HUMAN_TRAIL{235, 150, 150};
constexpr Rgb ZONE_HUMAN{230, 40, 40};
constexpr Rgb ZONE_OBJECT{120, 120, 120};
constexpr Rgb ZONE_UNKNOWN{230, 200, 40};
constexpr Rgb ZONE_EDGE{210, 210, 210};
constexpr Rgb TEXT{0, 0, 0};

}  // namespace

std::vector<std::string> RenderParams::validate() const
{
  std::vector<std::string> e;
  if (!(std::isfinite(pixels_per_m) && pixels_per_m > 0.0 && pixels_per_m <= 1000.0))
    e.emplace_back("pixels_per_m: must be in (0, 1000]");
  if (margin_px < 0 || margin_px > 1000) e.emplace_back("margin_px: must be in [0, 1000]");
  return e;
}

struct Renderer::Impl
{
  RenderParams p;
  Vec2 world;
  cv::Mat image;
  AviWriter video;
  std::vector<unsigned char> jpeg;  // reused encode buffer
  int line_type = cv::LINE_AA;

  // Sub-pixel (fixed point) image coordinates of a world point.
  cv::Point sp(const Vec2& w) const
  {
    const double col = p.margin_px + w.x() * p.pixels_per_m;
    const double row = p.margin_px + (world.y() - w.y()) * p.pixels_per_m;
    return cv::Point(static_cast<int>(std::lround(col * SUB)), static_cast<int>(std::lround(row * SUB)));
  }
  int len(double m) const { return static_cast<int>(std::lround(m * p.pixels_per_m * SUB)); }
  int thick(double px) const { return std::max(1, static_cast<int>(std::lround(px))); }

  void fillPoly(const std::vector<cv::Point>& pts, const cv::Scalar& c)
  {
    const cv::Point* data = pts.data();
    const int n = static_cast<int>(pts.size());
    cv::fillPoly(image, &data, &n, 1, c, line_type, SHIFT);
  }
  void polyline(const std::vector<cv::Point>& pts, bool closed, const cv::Scalar& c, int t)
  {
    const cv::Point* data = pts.data();
    const int n = static_cast<int>(pts.size());
    cv::polylines(image, &data, &n, 1, closed, c, t, line_type, SHIFT);
  }

  // A circular sector (or annular sector) around @p c from bearing a0 to a1 (world) [rad].
  std::vector<cv::Point> sector(const Vec2& c, double a0, double a1, double r_in, double r_out) const
  {
    std::vector<cv::Point> pts;
    const int n = std::max(2, static_cast<int>(std::ceil(std::abs(a1 - a0) / 0.08)));
    for (int k = 0; k <= n; ++k)
    {
      const double a = a0 + (a1 - a0) * k / n;
      pts.push_back(sp(c + r_out * Vec2(std::cos(a), std::sin(a))));
    }
    if (r_in <= 0.0)
      pts.push_back(sp(c));
    else
      for (int k = n; k >= 0; --k)
      {
        const double a = a0 + (a1 - a0) * k / n;
        pts.push_back(sp(c + r_in * Vec2(std::cos(a), std::sin(a))));
      }
    return pts;
  }

  void background() { image.setTo(bgr(colour::BACKGROUND)); }

  void statics(const World& w)
  {
    for (const HeatSourceSpec& h : w.heatSources())
      cv::circle(image, sp(h.center_m), len(h.radius_m), bgr(colour::HEAT_SOURCE), cv::FILLED, line_type, SHIFT);
    for (const ObstacleSpec& o : w.obstacles())
    {
      switch (o.type)
      {
        case ObstacleType::BOX:
        {
          std::vector<cv::Point> pts;
          for (const Vec2& k : o.box.corners()) pts.push_back(sp(k));
          fillPoly(pts, bgr(colour::OBSTACLE));
          break;
        }
        case ObstacleType::CIRCLE:
          cv::circle(image, sp(o.circle.center_m), len(o.circle.radius_m), bgr(colour::OBSTACLE), cv::FILLED, line_type,
                     SHIFT);
          break;
        case ObstacleType::SEGMENT:
          cv::line(image, sp(o.segment.from_m), sp(o.segment.to_m), bgr(colour::OBSTACLE), thick(0.05 * p.pixels_per_m),
                   line_type, SHIFT);
          break;
      }
    }
    const Vec2 s = w.size();
    polyline({sp(Vec2(0, 0)), sp(Vec2(s.x(), 0)), sp(s), sp(Vec2(0, s.y()))}, true, bgr(colour::OBSTACLE), 2);
  }

  void goal(const Scenario& sc)
  {
    cv::circle(image, sp(sc.goal_m), len(sc.goal_tolerance_m), bgr(colour::GOAL), 1, line_type, SHIFT);
    const double a = 0.12;
    cv::line(image, sp(sc.goal_m + Vec2(-a, -a)), sp(sc.goal_m + Vec2(a, a)), bgr(colour::GOAL), 2, line_type, SHIFT);
    cv::line(image, sp(sc.goal_m + Vec2(-a, a)), sp(sc.goal_m + Vec2(a, -a)), bgr(colour::GOAL), 2, line_type, SHIFT);
  }

  void human(const Vec2& c, double r, double heading)
  {
    cv::circle(image, sp(c), len(r), bgr(colour::HUMAN), cv::FILLED, line_type, SHIFT);
    const Vec2 marker = c + 0.6 * r * Vec2(std::cos(heading), std::sin(heading));
    cv::circle(image, sp(marker), len(0.3 * r), bgr(colour::HUMAN_MARKER), cv::FILLED, line_type, SHIFT);
  }

  void robot(const Pose2& pose, double r)
  {
    cv::circle(image, sp(pose.position()), len(r), bgr(colour::ROBOT_BODY), cv::FILLED, line_type, SHIFT);
    // A pentagon "house" pointing along the heading, like the paper's robot polygon.
    const Vec2 local[5] = {Vec2(0.85 * r, 0.0), Vec2(0.25 * r, 0.55 * r), Vec2(-0.6 * r, 0.55 * r),
                           Vec2(-0.6 * r, -0.55 * r), Vec2(0.25 * r, -0.55 * r)};
    std::vector<cv::Point> pts;
    for (const Vec2& l : local) pts.push_back(sp(pose.toParent(l)));
    fillPoly(pts, bgr(colour::ROBOT_POLYGON));
  }

  void zones(const Pose2& pose, const Perception& perception)
  {
    for (const ZoneReport& z : perception.zones)
    {
      double a0 = z.bearing_min_rad, a1 = z.bearing_max_rad;
      if (a1 <= a0) a1 += 2.0 * PI;
      const auto pts = sector(pose.position(), pose.yaw_rad + a0, pose.yaw_rad + a1, z.range_min_m, z.range_max_m);
      switch (z.decision)
      {
        case ZoneClass::HUMAN: fillPoly(pts, tint(ZONE_HUMAN, 0.25 + 0.45 * z.p_human)); break;
        case ZoneClass::OBJECT: fillPoly(pts, tint(ZONE_OBJECT, 0.25)); break;
        case ZoneClass::UNKNOWN: fillPoly(pts, tint(ZONE_UNKNOWN, 0.2)); break;
        case ZoneClass::FREE: break;
      }
      polyline(pts, true, bgr(ZONE_EDGE), 1);
    }
  }

  void sensors(const Simulator& sim)
  {
    const Pose2& pose = sim.robotPose();
    const RobotConfig& rc = sim.robotConfig();
    const McuFrame& f = sim.lastSensorFrame();
    if (p.pir_fov)
      for (size_t j = 0; j < rc.pirs.size(); ++j)
      {
        const PirConfig& c = rc.pirs[j];
        const Vec2 o = pose.toParent(Vec2(c.x_m, c.y_m));
        const double axis = pose.yaw_rad + c.yaw_rad;
        const auto pts = sector(o, axis - 0.5 * c.fov_rad, axis + 0.5 * c.fov_rad, 0.0, c.max_range_m);
        if (j < f.pir_triggered.size() && f.pir_triggered[j]) fillPoly(pts, bgr(PIR_FILL));
        polyline(pts, true, bgr(PIR_EDGE), 1);
      }
    if (p.sonar_cones)
      for (size_t i = 0; i < rc.sonars.size(); ++i)
      {
        const SonarConfig& c = rc.sonars[i];
        const Vec2 o = pose.toParent(Vec2(c.x_m, c.y_m));
        const double axis = pose.yaw_rad + c.yaw_rad;
        const double a0 = axis - 0.5 * c.fov_rad, a1 = axis + 0.5 * c.fov_rad;
        const bool have = i < f.sonar_status.size();
        const SonarStatus st = have ? f.sonar_status[i] : SonarStatus::NO_ECHO;
        if (st == SonarStatus::OK)
        {
          const auto pts = sector(o, a0, a1, 0.0, f.sonar_range_m[i]);
          fillPoly(pts, bgr(SONAR_FILL));
          polyline(pts, true, bgr(SONAR_EDGE), 1);
        }
        else
          polyline(sector(o, a0, a1, 0.0, c.max_range_m), true,
                   bgr(st == SonarStatus::FAULT ? SONAR_FAULT : SONAR_EDGE), 1);
      }
  }

  void text(const std::string& s, int row)
  {
    cv::putText(image, s, cv::Point(p.margin_px + 6, p.margin_px + row), cv::FONT_HERSHEY_SIMPLEX, 0.5, bgr(TEXT), 1,
                line_type);
  }
};

Renderer::Renderer(const Vec2& world_size_m, const RenderParams& params) : impl_(new Impl)
{
  if (!params.validate().empty() || !(world_size_m.x() > 0.0 && world_size_m.y() > 0.0))
    throw std::invalid_argument("Renderer: invalid parameters or world size");
  impl_->p = params;
  impl_->world = world_size_m;
  impl_->line_type = params.antialias ? cv::LINE_AA : cv::LINE_8;
  const int w = static_cast<int>(std::ceil(world_size_m.x() * params.pixels_per_m)) + 2 * params.margin_px;
  const int h = static_cast<int>(std::ceil(world_size_m.y() * params.pixels_per_m)) + 2 * params.margin_px;
  // Even sizes keep video encoders happy.
  impl_->image = cv::Mat(h + (h % 2), w + (w % 2), CV_8UC3);
  impl_->background();
}

Renderer::~Renderer() { closeVideo(); }

void Renderer::render(const Simulator& sim, const Perception* perception)
{
  Impl& m = *impl_;
  m.background();
  const Pose2& pose = sim.robotPose();
  if (m.p.zones && perception) m.zones(pose, *perception);
  m.sensors(sim);
  if (m.p.trail)
  {
    std::vector<cv::Point> pts;
    for (const TrajectorySample& s : sim.trajectory()) pts.push_back(m.sp(s.robot.position()));
    pts.push_back(m.sp(pose.position()));
    m.polyline(pts, false, bgr(TRAIL), 1);
  }
  m.statics(sim.world());
  m.goal(sim.scenario());
  for (const HumanState& h : sim.world().humans()) m.human(h.position_m, h.radius_m, h.heading_rad);
  m.robot(pose, sim.robotConfig().radius_m);
  if (m.p.text)
  {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "t = %.2f s", sim.timeS());
    m.text(sim.scenario().name, 18);
    m.text(buf, 38);
  }
}

void Renderer::renderTrajectory(const Simulator& sim)
{
  Impl& m = *impl_;
  m.background();
  const auto& traj = sim.trajectory();
  const size_t humans = sim.world().humans().size();
  for (size_t h = 0; h < humans; ++h)
  {
    std::vector<cv::Point> pts;
    for (const TrajectorySample& s : traj) pts.push_back(m.sp(s.humans_m[h]));
    pts.push_back(m.sp(sim.world().humans()[h].position_m));
    m.polyline(pts, false, bgr(HUMAN_TRAIL), 2);
  }
  std::vector<cv::Point> pts;
  for (const TrajectorySample& s : traj) pts.push_back(m.sp(s.robot.position()));
  pts.push_back(m.sp(sim.robotPose().position()));
  m.polyline(pts, false, bgr(TRAIL), 2);
  m.statics(sim.world());
  m.goal(sim.scenario());
  const double r = sim.robotConfig().radius_m;
  cv::circle(m.image, m.sp(sim.scenario().robot_start.position()), m.len(r), bgr(colour::ROBOT_POLYGON), 1, m.line_type,
             SHIFT);
  for (const HumanState& h : sim.world().humans()) m.human(h.position_m, h.radius_m, h.heading_rad);
  m.robot(sim.robotPose(), r);
  if (m.p.text)
  {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "trajectory, t = %.2f s, path %.2f m", sim.timeS(), sim.metrics().path_length_m);
    m.text(sim.scenario().name, 18);
    m.text(buf, 38);
  }
}

bool Renderer::writePng(const std::string& file) const
{
  try
  {
    return cv::imwrite(file, impl_->image);
  }
  catch (const cv::Exception&)
  {
    return false;
  }
}

bool Renderer::openVideo(const std::string& file, double fps)
{
  closeVideo();
  return impl_->video.open(file, impl_->image.cols, impl_->image.rows, fps);
}

bool Renderer::writeVideoFrame()
{
  Impl& m = *impl_;
  if (!m.video.isOpen()) return false;
  try
  {
    if (!cv::imencode(".jpg", m.image, m.jpeg, {cv::IMWRITE_JPEG_QUALITY, JPEG_QUALITY})) return false;
  }
  catch (const cv::Exception&)
  {
    return false;
  }
  return m.video.write(m.jpeg);
}

void Renderer::closeVideo()
{
  if (impl_) impl_->video.close();
}

bool Renderer::videoOpen() const { return impl_->video.isOpen(); }

int Renderer::width() const { return impl_->image.cols; }
int Renderer::height() const { return impl_->image.rows; }

Rgb Renderer::pixel(int col, int row) const
{
  const cv::Mat& im = impl_->image;
  if (col < 0 || row < 0 || col >= im.cols || row >= im.rows) return Rgb{};
  const cv::Vec3b v = im.at<cv::Vec3b>(row, col);
  return Rgb{v[2], v[1], v[0]};
}

Pixel Renderer::toPixel(const Vec2& world_m) const
{
  const RenderParams& p = impl_->p;
  return Pixel{static_cast<int>(std::lround(p.margin_px + world_m.x() * p.pixels_per_m)),
               static_cast<int>(std::lround(p.margin_px + (impl_->world.y() - world_m.y()) * p.pixels_per_m))};
}

}  // namespace hfr::sim
