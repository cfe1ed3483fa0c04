// The shipped config/ files as pipeline parameters, for the pipeline tests.
#pragma once

#include "human_friendly_robot/config/fusion_params_yaml.h"
#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/config/vpf_params_yaml.h"
#include "human_friendly_robot/pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <string>

namespace hfr::test {

inline const std::string ROOT = HFR_SOURCE_DIR;

/// @p file parsed; a read or syntax error fails the calling test.
inline YAML::Node loadYaml(const std::string& file)
{
  config::ReadErrors errors{file, {}};
  YAML::Node n = config::loadFile(file, errors);
  EXPECT_TRUE(errors.empty()) << errors.joined();
  return n;
}

inline pipeline::PipelineParams shippedParams()
{
  pipeline::PipelineParams p;
  p.robot = config::loadRobotConfig(loadYaml(ROOT + "/config/robot.yaml"), "robot.yaml");
  p.fusion = config::loadFusionParams(loadYaml(ROOT + "/config/fusion.yaml"), "fusion.yaml");
  p.vpf = config::loadVpfParams(loadYaml(ROOT + "/config/vpf.yaml"), "vpf.yaml", p.robot);
  return p;
}

}  // namespace hfr::test
