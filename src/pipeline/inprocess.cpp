#include "human_friendly_robot/pipeline/inprocess.h"

#include "human_friendly_robot/config/bridge_params_yaml.h"
#include "human_friendly_robot/config/fusion_params_yaml.h"
#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/config/vpf_params_yaml.h"
#include "human_friendly_robot/sim/ground_truth.h"
#include "human_friendly_robot/sim/simulator.h"

#include <limits>

namespace hfr::pipeline {

namespace {
constexpr double INF = std::numeric_limits<double>::infinity();
}  // namespace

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
  std::vector<control::WalkerTrack> walkers;
  while (!simulator.done())
  {
    const sim::StepOutput& out = simulator.runToNextSensorFrame();
    for (const MotorState& s : out.motor_states) pipeline.onMotorState(s);
    for (const McuFrame& f : out.sensor_frames)
    {
      if (params.walker_truth)
      {
        // Odom is the start pose's frame (odometry drift aside).
        walkers.clear();
        for (const sim::HumanState& h : simulator.world().humans())
          walkers.push_back(control::WalkerTrack{scenario.robot_start.toLocal(h.position_m),
                                                 scenario.robot_start.rotateToLocal(h.velocity_m_s), -INF, INF});
        pipeline.overrideWalkers(walkers);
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
