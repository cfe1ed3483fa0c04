// Times one VpfController::step (median and p99 in ns) over a mix of
// perception frames: free space, an obstacle in A1, a human in A0, unknown zones.
// With --walkers N, vpf/prediction is on and N people walk round the robot
// across its sonars' cones (the tracker's fit over 3 s of echoes each frame).
// Usage: bench_vpf [iterations] [--walkers N]   (default 200000, 0)
#include "human_friendly_robot/control/vpf_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using hfr::PI;

hfr::Perception eightZones()
{
  hfr::Perception p;
  p.trusted = true;
  for (int i = 0; i < 8; ++i)
  {
    hfr::ZoneReport z;
    const double c = hfr::wrapAngle(i * PI / 4.0);
    z.bearing_min_rad = c - PI / 8.0;
    z.bearing_max_rad = c + PI / 8.0;
    z.range_min_m = 0.2;
    z.range_max_m = 3.0;
    z.bearing_rad = c;
    z.decision = hfr::ZoneClass::FREE;
    p.zones.push_back(z);
  }
  return p;
}

std::vector<hfr::Perception> frames()
{
  std::vector<hfr::Perception> f(4, eightZones());
  f[1].zones[7].decision = hfr::ZoneClass::OBJECT;  // obstacle ahead-right in A1
  f[1].zones[7].range_m = 0.7;
  f[1].zones[7].bearing_rad = -0.7;
  f[2] = f[1];
  f[2].zones[1].decision = hfr::ZoneClass::HUMAN;  // human ahead-left in A0
  f[2].zones[1].range_m = 0.4;
  f[2].zones[1].bearing_rad = 0.5;
  f[3].zones[0].decision = hfr::ZoneClass::UNKNOWN;
  f[3].zones[2].decision = hfr::ZoneClass::HUMAN;  // human on the left, outside A0
  f[3].zones[2].range_m = 1.5;
  f[3].zones[2].bearing_rad = 1.6;
  return f;
}

/// People walking round the robot (at the origin, facing +x) at 0.8 m/s on
/// circles of 1.2, 1.8, 2.4 m ...: each as fusion reports them, a HUMAN
/// echo that arrived, on the axis of the sonar whose cone their body reaches.
void addWalkers(hfr::Perception& p, const std::vector<hfr::SonarConfig>& sonars, int walkers, double t_s)
{
  constexpr double BODY_M = 0.25, SPEED_M_S = 0.8;
  for (int w = 0; w < walkers; ++w)
  {
    const double radius_m = 1.2 + 0.6 * w;
    const double bearing = hfr::wrapAngle(2.0 * w + (w % 2 ? -1.0 : 1.0) * SPEED_M_S / radius_m * t_s);
    for (size_t k = 0; k < sonars.size() && k < p.zones.size(); ++k)
    {
      const double off = std::fabs(hfr::angleDiff(bearing, sonars[k].yaw_rad));
      if (off > 0.5 * sonars[k].fov_rad + std::asin(BODY_M / radius_m)) continue;
      hfr::ZoneReport& z = p.zones[k];
      z.decision = hfr::ZoneClass::HUMAN;
      z.range_m = radius_m - BODY_M;
      z.bearing_rad = sonars[k].yaw_rad;
      z.arrived = true;
    }
  }
}

}  // namespace

int main(int argc, char** argv)
{
  long iterations = 200000L;
  int walkers = 0;
  for (int a = 1; a < argc; ++a)
  {
    if (std::string(argv[a]) == "--walkers" && a + 1 < argc)
      walkers = std::max(0, std::min(4, std::atoi(argv[++a])));
    else
      iterations = std::max(1000L, std::atol(argv[a]));
  }
  hfr::control::VpfParams params;
  params.prediction.enabled = walkers > 0;
  // Keep stuck detection running (it is part of every step) but never firing:
  // the benchmark's robot does not move, which would otherwise end in STOPPED.
  params.stuck.progress_window_s = 1e12;
  params.stuck.oscillation_window_s = 1e-3;
  const hfr::RobotConfig robot = hfr::RobotConfig::reference();
  hfr::control::VpfController controller(params, robot);
  std::vector<hfr::Perception> f = frames();
  const hfr::Vec2 goal(8.0, 3.0);

  std::vector<long long> ns(static_cast<size_t>(iterations));
  double checksum = 0.0;
  for (long i = 0; i < iterations; ++i)
  {
    const double t = 0.05 * static_cast<double>(i);
    hfr::Perception p = f[static_cast<size_t>(i % 4)];
    p.stamp_s = t;
    addWalkers(p, robot.sonars, walkers, t);
    hfr::control::RobotState s;
    s.stamp_s = t;
    s.pose.x_m = 1.0 + 1e-4 * static_cast<double>(i % 1000);
    s.pose.y_m = 2.0;
    s.pose.yaw_rad = 0.3;
    s.v_m_s = 0.2;
    const auto start = std::chrono::steady_clock::now();
    const hfr::control::VpfOutput out = controller.step(s, goal, p, t);
    const auto stop = std::chrono::steady_clock::now();
    checksum += out.v_m_s + out.omega_rad_s;
    ns[static_cast<size_t>(i)] = std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start).count();
  }
  std::sort(ns.begin(), ns.end());
  const long long median = ns[ns.size() / 2];
  const long long p99 = ns[static_cast<size_t>(static_cast<double>(ns.size() - 1) * 0.99)];
  std::printf("VpfController::step over %ld iterations%s: median %lld ns, p99 %lld ns, max %lld ns (checksum %.3f)\n",
              iterations, walkers > 0 ? (", prediction on, " + std::to_string(walkers) + " walkers").c_str() : "",
              median, p99, ns.back(), checksum);
  if (walkers == 0) std::printf("target: median <= 2000 ns -> %s\n", median <= 2000 ? "met" : "NOT met");
  return 0;
}
