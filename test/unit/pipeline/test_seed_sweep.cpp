// Every scenario in scenarios/ over several seeds in process, against the
// pass-count floors of test/scenario/seed_sweep.yaml: a change that makes
// the robot fail seeds it passed before fails here, not only when it breaks
// the one seed a rostest scenario check runs.
#include "human_friendly_robot/pipeline/inprocess.h"

#include "shipped_config.h"

#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace {

using hfr::test::ROOT;

std::vector<std::string> scenarioNames()
{
  std::vector<std::string> names;
  if (DIR* d = opendir((ROOT + "/scenarios").c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0) names.push_back(n.substr(0, n.size() - 5));
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(SeedSweep, EveryScenarioPassesAtLeastItsFloorOfSeeds)
{
  const hfr::pipeline::PipelineParams p = hfr::test::shippedParams();
  const YAML::Node sweep = hfr::test::loadYaml(ROOT + "/test/scenario/seed_sweep.yaml");
  const int seeds = sweep["seeds"].as<int>();
  ASSERT_GE(seeds, 1);
  std::map<std::string, int> floors;
  for (const auto& kv : sweep["min_passed"]) floors[kv.first.as<std::string>()] = kv.second.as<int>();

  const std::vector<std::string> names = scenarioNames();
  ASSERT_FALSE(names.empty());
  for (const std::string& name : names)
  {
    const auto floor = floors.find(name);
    if (floor == floors.end())
    {
      ADD_FAILURE() << name << ": no floor in test/scenario/seed_sweep.yaml";
      continue;
    }
    const int min_passed = floor->second;
    floors.erase(floor);
    const hfr::sim::Scenario base = hfr::sim::loadScenario(ROOT + "/scenarios/" + name + ".yaml");
    int passed = 0;
    for (int k = 0; k < seeds; ++k)
    {
      hfr::sim::Scenario s = base;
      s.seed += k;
      passed += hfr::pipeline::runInProcess(s, p).passed ? 1 : 0;
    }
    std::printf("%-24s %2d of %d seeds passed (floor %d)\n", name.c_str(), passed, seeds, min_passed);
    EXPECT_GE(passed, min_passed) << name << " passed " << passed << " of " << seeds << " seeds";
  }
  for (const auto& stale : floors) ADD_FAILURE() << stale.first << ": floor for a scenario that does not exist";
}

}  // namespace
