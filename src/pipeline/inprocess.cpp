#include "human_friendly_robot/pipeline/inprocess.h"

#include "human_friendly_robot/common/wire.h"
#include "human_friendly_robot/config/bridge_params_yaml.h"
#include "human_friendly_robot/config/fusion_params_yaml.h"
#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/config/vpf_params_yaml.h"
#include "human_friendly_robot/control/vpf_terms.h"
#include "human_friendly_robot/sim/ground_truth.h"
#include "human_friendly_robot/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hfr::pipeline {

namespace {

constexpr double INF = std::numeric_limits<double>::infinity();

/// The sources that correct the tracker's own tracks.
bool correctsTracks(WalkerTruth::Source s)
{
  using Source = WalkerTruth::Source;
  return s == Source::MATCHED || s == Source::MATCHED_VELOCITY || s == Source::MATCHED_STATE;
}

/// The simulator's people as the VPF's walkers (PipelineParams::walker_truth).
class TruthWalkers
{
public:
  TruthWalkers(const WalkerTruth& truth, const control::PredictionParams& prediction, double robot_radius_m)
    : truth_(truth), prediction_(prediction), robot_radius_m_(robot_radius_m)
  {
  }

  /// The walkers, in odom (the start pose's frame, drift aside), for the
  /// frame the simulator is at; @p seen is fusion's last perception.
  const std::vector<control::WalkerTrack>& update(const sim::Simulator& sim, const Pose2& robot_start,
                                                  const Perception& seen)
  {
    const std::vector<sim::HumanState>& humans = sim.world().humans();
    const double now_s = sim.timeS();
    first_s_.resize(humans.size(), INF);
    last_s_.resize(humans.size(), -INF);
    tracks_.clear();
    person_.clear();
    for (std::size_t i = 0; i < humans.size(); ++i)
    {
      const sim::HumanState& h = humans[i];
      if (truth_.seenOnly())
      {
        if (seenNow(sim, seen, h))
        {
          if (now_s - last_s_[i] > prediction_.coast_s) first_s_[i] = now_s;
          last_s_[i] = now_s;
        }
        if (now_s - last_s_[i] > prediction_.coast_s || now_s - first_s_[i] < truth_.delay_s) continue;
      }
      person_.push_back(i);
      tracks_.push_back(control::WalkerTrack{robot_start.toLocal(h.position_m),
                                             robot_start.rotateToLocal(h.velocity_m_s), -INF, INF});
    }
    if (truth_.withPaths()) addPaths(sim, robot_start);
    return tracks_;
  }

private:
  /// Each person's path over the prediction's horizon: the simulator's
  /// people walked on in a copy of its world (the robot held where it is),
  /// for known_s, then on at their last velocity.
  void addPaths(const sim::Simulator& sim, const Pose2& robot_start)
  {
    const double dt = prediction_.step_s;
    const int steps = static_cast<int>(std::ceil(prediction_.horizon_s / dt - 1e-9));
    const int known = static_cast<int>(std::min<double>(steps, std::floor(truth_.known_s / dt + 1e-9)));
    sim::World world = sim.world();
    for (int k = 0; k < known; ++k)
    {
      world.stepHumans(dt, sim.robotPose().position(), robot_radius_m_);
      for (std::size_t i = 0; i < tracks_.size(); ++i)
        tracks_[i].path_m.push_back(robot_start.toLocal(world.humans()[person_[i]].position_m));
    }
    for (control::WalkerTrack& t : tracks_)
    {
      const std::size_t n = t.path_m.size();
      const Vec2 last = n > 0 ? t.path_m[n - 1] : t.position_m;
      const Vec2 v = n > 0 ? Vec2((last - (n > 1 ? t.path_m[n - 2] : t.position_m)) / dt) : t.velocity_m_s;
      for (int k = known; k < steps; ++k) t.path_m.push_back(last + ((k + 1 - known) * dt) * v);
    }
  }

  bool seenNow(const sim::Simulator& sim, const Perception& seen, const sim::HumanState& h) const
  {
    for (const ZoneReport& z : seen.zones)
    {
      if (z.decision != ZoneClass::HUMAN) continue;
      if (truth_.source == WalkerTruth::Source::TRACKABLE && (!z.arrived || z.planar)) continue;
      if (echoNearPerson(z, sim.robotPose(), h)) return true;
    }
    return false;
  }

  WalkerTruth truth_;
  control::PredictionParams prediction_;
  double robot_radius_m_;
  std::vector<double> first_s_, last_s_;  ///< per person: the current sighting's start, the last sighting [s]
  std::vector<control::WalkerTrack> tracks_;
  std::vector<std::size_t> person_;  ///< per track: its person's index in the simulator's world
};

}  // namespace

std::vector<control::WalkerTrack> matchedTracks(const std::vector<control::WalkerTrack>& tracks,
                                                WalkerTruth::Source source,
                                                const std::vector<sim::HumanState>& humans,
                                                const Pose2& odom_origin, double ahead_s)
{
  using Source = WalkerTruth::Source;
  if (!correctsTracks(source)) return tracks;
  std::vector<control::WalkerTrack> out;
  for (control::WalkerTrack t : tracks)
  {
    t.position_m += ahead_s * t.velocity_m_s;
    const Vec2 world_m = odom_origin.toParent(t.position_m);
    const sim::HumanState* nearest = nullptr;
    double gap_m = NEAR_PERSON_M;
    for (const sim::HumanState& h : humans)
    {
      const double g = (h.position_m - world_m).norm() - h.radius_m;
      if (g <= gap_m)
      {
        gap_m = g;
        nearest = &h;
      }
    }
    if (!nearest) continue;  // a false track
    if (source != Source::MATCHED) t.velocity_m_s = odom_origin.rotateToLocal(nearest->velocity_m_s);
    if (source == Source::MATCHED_STATE) t.position_m = odom_origin.toLocal(nearest->position_m);
    out.push_back(t);
  }
  return out;
}

bool echoNearPerson(const ZoneReport& zone, const Pose2& robot_pose, const sim::HumanState& person)
{
  if (!std::isfinite(zone.range_m)) return false;
  const Vec2 echo = robot_pose.toParent(zone.range_m * control::bearingUnit(zone.bearing_rad));
  return (echo - person.position_m).norm() - person.radius_m <= NEAR_PERSON_M;
}

PipelineParams loadPipelineParams(const std::string& dir)
{
  PipelineParams p;
  p.robot = config::loadRobotConfig(config::loadFileOrThrow(dir + "/robot.yaml"), dir + "/robot.yaml");
  p.fusion = config::loadFusionParams(config::loadFileOrThrow(dir + "/fusion.yaml"), dir + "/fusion.yaml");
  p.vpf = config::loadVpfParams(config::loadFileOrThrow(dir + "/vpf.yaml"), dir + "/vpf.yaml", p.robot);
  config::ReadErrors errors{dir + "/bridge.yaml", {}};
  config::YamlReader top(config::loadFileOrThrow(dir + "/bridge.yaml"), "", errors);
  config::YamlReader b = top.child("bridge");
  config::read(b, p.bridge);
  if (!errors.empty()) throw config::ConfigError(errors.items);
  return p;
}

sim::RunResult runInProcess(const sim::Scenario& scenario, const PipelineParams& params,
                            const FrameObserver& observer, SingleSensorDetection* single)
{
  sim::Simulator simulator(scenario, params.robot);
  Pipeline pipeline(params);
  pipeline.setGoal(scenario.robot_start.toLocal(scenario.goal_m));
  sim::DetectionCounts detection;
  TruthWalkers truth(params.walker_truth, params.vpf.prediction, params.robot.radius_m);
  const bool matched = correctsTracks(params.walker_truth.source);
  std::vector<control::WalkerTrack> confident;
  std::vector<Vec2> side_people;
  while (!simulator.done())
  {
    const sim::StepOutput& out = simulator.runToNextSensorFrame();
    for (const MotorState& s : out.motor_states) pipeline.onMotorState(s);
    for (const McuFrame& f : out.sensor_frames)
    {
      if (matched)
      {
        // The tracker's confident tracks after the last frame, corrected.
        confident.clear();
        const control::WalkerTracker& tracker = pipeline.vpf().walkers();
        for (const control::WalkerTrack& t : tracker.tracks())
          if (tracker.confident(t)) confident.push_back(t);
        const double ahead_s = std::max(0.0, peerStampSeconds(f.utime) - tracker.stampS());
        pipeline.overrideWalkers(matchedTracks(confident, params.walker_truth.source, simulator.world().humans(),
                                               scenario.robot_start, ahead_s));
      }
      else if (params.walker_truth.source != WalkerTruth::Source::TRACKER)
        pipeline.overrideWalkers(truth.update(simulator, scenario.robot_start, pipeline.fusion().perception));
      if (params.walker_truth.obstacle_side)
      {
        side_people.clear();
        for (const sim::HumanState& h : simulator.world().humans())
          side_people.push_back(scenario.robot_start.toLocal(h.position_m));
        pipeline.overrideObstacleSide(side_people);
      }
      if (const std::optional<MotorCommand> c = pipeline.onSensorFrame(f)) simulator.applyCommand(*c);
      const Perception& p = pipeline.fusion().perception;
      if (!p.trusted) continue;
      const std::vector<bool> present =
          sim::humansInZones(simulator.world(), simulator.robotPose(), sim::sectorsOf(p));
      for (size_t i = 0; i < present.size() && i < p.zones.size(); ++i)
      {
        detection.add(present[i], p.zones[i].decision == ZoneClass::HUMAN);
        if (!single) continue;
        bool pir = false;
        for (const evidence::PirFootprint& fp : pipeline.fusionCycle().zoneSensors(i).pirs)
          pir = pir || (static_cast<size_t>(fp.pir) < f.pir_triggered.size() && f.pir_triggered[fp.pir]);
        single->pir_only.add(present[i], pir);
        single->sonar_only.add(present[i], p.zones[i].range_m < std::numeric_limits<double>::infinity());
      }
    }
    if (observer) observer(simulator, pipeline);
  }
  sim::RunResult result = simulator.result();
  result.mode = "inprocess";
  result.detection = detection;
  return result;
}

}  // namespace hfr::pipeline
