#include "human_friendly_robot/pipeline/inprocess.h"

#include "human_friendly_robot/sim/ground_truth.h"
#include "human_friendly_robot/sim/simulator.h"

namespace hfr::pipeline {

sim::RunResult runInProcess(const sim::Scenario& scenario, const PipelineParams& params,
                            const FrameObserver& observer)
{
  sim::Simulator simulator(scenario, params.robot);
  Pipeline pipeline(params);
  pipeline.setGoal(scenario.robot_start.toLocal(scenario.goal_m));
  sim::DetectionCounts detection;
  while (!simulator.done())
  {
    const sim::StepOutput& out = simulator.runToNextSensorFrame();
    for (const MotorState& s : out.motor_states) pipeline.onMotorState(s);
    for (const McuFrame& f : out.sensor_frames)
    {
      if (const std::optional<MotorCommand> c = pipeline.onSensorFrame(f)) simulator.applyCommand(*c);
      const Perception& p = pipeline.fusion().perception;
      if (!p.trusted) continue;
      const std::vector<bool> present =
          sim::humansInZones(simulator.world(), simulator.robotPose(), sim::sectorsOf(p));
      for (size_t i = 0; i < present.size() && i < p.zones.size(); ++i)
        detection.add(present[i], p.zones[i].decision == ZoneClass::HUMAN);
    }
    if (observer) observer(simulator, pipeline);
  }
  sim::RunResult result = simulator.result();
  result.mode = "inprocess";
  result.detection = detection;
  return result;
}

}  // namespace hfr::pipeline
