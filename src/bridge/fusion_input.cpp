#include "human_friendly_robot/bridge/fusion_input.h"

#include <limits>

namespace hfr::bridge {

void toFusionInput(const McuFrame& frame, const FrameCheck& check, double stamp_s, evidence::SensorFrame& out)
{
  out.stamp_s = stamp_s;
  out.seq = static_cast<uint32_t>(frame.seq);
  const size_t n = frame.sonar_range_m.size();
  out.sonar_range_m.resize(n);
  out.sonar_valid.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    const bool ok = check.usable && i < check.sonar_ok.size() && check.sonar_ok[i];
    const SonarStatus s = i < frame.sonar_status.size() ? frame.sonar_status[i] : SonarStatus::FAULT;
    out.sonar_valid[i] = ok && (s == SonarStatus::OK || s == SonarStatus::NO_ECHO);
    out.sonar_range_m[i] = !out.sonar_valid[i]   ? std::numeric_limits<double>::quiet_NaN()
                           : s == SonarStatus::OK ? static_cast<double>(frame.sonar_range_m[i])
                                                  : std::numeric_limits<double>::infinity();
  }
  const size_t m = frame.pir_triggered.size();
  out.pir_triggered.assign(frame.pir_triggered.begin(), frame.pir_triggered.end());
  out.pir_valid.resize(m);
  for (size_t j = 0; j < m; ++j) out.pir_valid[j] = check.usable && j < check.pir_ok.size() && check.pir_ok[j];
}

}  // namespace hfr::bridge
