// FrameValidator: every FrameProblem bit from a hand-made frame, usable/drop
// semantics, counters, seq gaps, resets and per-sensor refusal.
#include "human_friendly_robot/bridge/frame_validator.h"
#include "human_friendly_robot/common/robot_config.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

using hfr::McuFrame;
using hfr::SonarStatus;
namespace bridge = hfr::bridge;

constexpr int32_t FIRST_SEQ = 10;
constexpr int64_t FIRST_UTIME_US = 1'000'000;
constexpr int64_t PERIOD_US = 50'000;  // the MCU's 0.05 s frame period
constexpr size_t NUM_SONARS = 8;       // RobotConfig::reference()
constexpr size_t NUM_PIRS = 4;

const hfr::RobotConfig& robot()
{
  static const hfr::RobotConfig r = hfr::RobotConfig::reference();
  return r;
}

McuFrame cleanFrame(int32_t seq, int64_t utime)
{
  McuFrame f;
  f.utime = utime;
  f.seq = seq;
  f.sonar_range_m.assign(NUM_SONARS, 1.0f);
  f.sonar_status.assign(NUM_SONARS, SonarStatus::OK);
  f.pir_triggered.assign(NUM_PIRS, false);
  return f;
}

/// The frame that follows the first one in a healthy stream.
McuFrame nextFrame() { return cleanFrame(FIRST_SEQ + 1, FIRST_UTIME_US + PERIOD_US); }

/// A validator that has seen one clean frame.
bridge::FrameValidator primed(bridge::ValidatorParams params = {})
{
  bridge::FrameValidator v(robot(), params);
  const bridge::FrameCheck c = v.check(cleanFrame(FIRST_SEQ, FIRST_UTIME_US));
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(c.problems, 0u);
  return v;
}

/// Checks @p bad after a clean frame, then confirms that a clean frame in its
/// place has no problem at all.
bridge::FrameCheck checkAfterClean(const McuFrame& bad)
{
  {
    bridge::FrameValidator clean = primed();
    const bridge::FrameCheck c = clean.check(nextFrame());
    EXPECT_TRUE(c.usable);
    EXPECT_EQ(c.problems, 0u) << bridge::describeProblems(c.problems);
  }
  bridge::FrameValidator v = primed();
  return v.check(bad);
}

int countOk(const std::vector<uint8_t>& v)
{
  int n = 0;
  for (uint8_t x : v) n += x ? 1 : 0;
  return n;
}

}  // namespace

TEST(FrameValidator, CleanFramesAreUsableWithoutProblems)
{
  bridge::FrameValidator v(robot());
  for (int i = 0; i < 5; ++i)
  {
    const bridge::FrameCheck c = v.check(cleanFrame(FIRST_SEQ + i, FIRST_UTIME_US + i * PERIOD_US));
    EXPECT_TRUE(c.usable);
    EXPECT_FALSE(c.drop);
    EXPECT_EQ(c.problems, 0u) << bridge::describeProblems(c.problems);
    EXPECT_EQ(c.lost_frames, 0);
    EXPECT_EQ(c.reason, "");
    EXPECT_EQ(c.sonar_ok, std::vector<uint8_t>(NUM_SONARS, 1));
    EXPECT_EQ(c.pir_ok, std::vector<uint8_t>(NUM_PIRS, 1));
  }
  const bridge::ValidatorCounters& n = v.counters();
  EXPECT_EQ(n.frames, 5u);
  EXPECT_EQ(n.rejected + n.duplicates + n.lost_frames + n.resets + n.bad_ranges + n.sonar_faults + n.clock_problems,
            0u);
}

TEST(FrameValidator, NoEchoIsUsableWhateverItsRange)
{
  McuFrame f = nextFrame();
  f.sonar_status[2] = SonarStatus::NO_ECHO;
  f.sonar_range_m[2] = std::numeric_limits<float>::quiet_NaN();
  f.sonar_status[3] = SonarStatus::NO_ECHO;
  f.sonar_range_m[3] = -4.0f;
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(c.problems, 0u) << bridge::describeProblems(c.problems);
  EXPECT_EQ(countOk(c.sonar_ok), int(NUM_SONARS));
}

TEST(FrameValidator, WrongSonarCountRejectsTheFrame)
{
  McuFrame f = nextFrame();
  f.sonar_range_m.resize(7);
  f.sonar_status.resize(7);
  bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::WRONG_SONAR_COUNT));
  EXPECT_FALSE(c.usable);
  EXPECT_FALSE(c.drop);
  EXPECT_NE(c.reason.find("7 sonar readings"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("has 8"), std::string::npos) << c.reason;

  // Ranges and statuses of different lengths are a wrong count too.
  f = nextFrame();
  f.sonar_status.pop_back();
  c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::WRONG_SONAR_COUNT));
  EXPECT_FALSE(c.usable);
}

TEST(FrameValidator, WrongPirCountRejectsTheFrame)
{
  McuFrame f = nextFrame();
  f.pir_triggered.push_back(true);
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::WRONG_PIR_COUNT));
  EXPECT_FALSE(c.usable);
  EXPECT_FALSE(c.drop);
  EXPECT_NE(c.reason.find("5 PIR readings"), std::string::npos) << c.reason;
}

TEST(FrameValidator, NonFiniteRangeDisablesThatSonarOnly)
{
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()})
  {
    McuFrame f = nextFrame();
    f.sonar_range_m[4] = bad;
    const bridge::FrameCheck c = checkAfterClean(f);
    EXPECT_EQ(c.problems, uint32_t(bridge::RANGE_NOT_FINITE)) << bridge::describeProblems(c.problems);
    EXPECT_TRUE(c.usable);
    EXPECT_EQ(c.sonar_ok[4], 0);
    EXPECT_EQ(countOk(c.sonar_ok), int(NUM_SONARS) - 1);
    EXPECT_EQ(countOk(c.pir_ok), int(NUM_PIRS));
  }
}

TEST(FrameValidator, NegativeRangeDisablesThatSonarOnly)
{
  McuFrame f = nextFrame();
  f.sonar_range_m[0] = -0.01f;
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::RANGE_NEGATIVE));
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(c.sonar_ok[0], 0);
  EXPECT_EQ(countOk(c.sonar_ok), int(NUM_SONARS) - 1);
}

TEST(FrameValidator, RangeBeyondMaxPlusToleranceDisablesThatSonarOnly)
{
  const double max_m = robot().sonars[6].max_range_m;
  const double tolerance_m = bridge::ValidatorParams{}.range_tolerance_m;
  McuFrame f = nextFrame();
  f.sonar_range_m[6] = static_cast<float>(max_m + tolerance_m + 0.01);
  bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::RANGE_OUT_OF_BOUNDS));
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(c.sonar_ok[6], 0);
  EXPECT_EQ(countOk(c.sonar_ok), int(NUM_SONARS) - 1);

  // Within the tolerance, and exactly zero, are readings.
  f = nextFrame();
  f.sonar_range_m[6] = static_cast<float>(max_m + tolerance_m - 0.01);
  f.sonar_range_m[7] = 0.0f;
  c = checkAfterClean(f);
  EXPECT_EQ(c.problems, 0u) << bridge::describeProblems(c.problems);
  EXPECT_EQ(countOk(c.sonar_ok), int(NUM_SONARS));
}

TEST(FrameValidator, McuFlaggedSonarFaultDisablesThatSonarOnly)
{
  McuFrame f = nextFrame();
  f.sonar_status[5] = SonarStatus::FAULT;
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::SONAR_FAULT));
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(c.sonar_ok[5], 0);
  EXPECT_EQ(countOk(c.sonar_ok), int(NUM_SONARS) - 1);
}

TEST(FrameValidator, SeveralBadSonarsLeaveTheOthersUsable)
{
  McuFrame f = nextFrame();
  f.sonar_range_m[1] = std::numeric_limits<float>::quiet_NaN();
  f.sonar_range_m[3] = -1.0f;
  f.sonar_range_m[5] = 50.0f;
  f.sonar_status[7] = SonarStatus::FAULT;
  bridge::FrameValidator v = primed();
  const bridge::FrameCheck c = v.check(f);
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(c.problems, uint32_t(bridge::RANGE_NOT_FINITE | bridge::RANGE_NEGATIVE | bridge::RANGE_OUT_OF_BOUNDS |
                                 bridge::SONAR_FAULT));
  EXPECT_EQ(c.sonar_ok, (std::vector<uint8_t>{1, 0, 1, 0, 1, 0, 1, 0}));
  EXPECT_EQ(c.pir_ok, std::vector<uint8_t>(NUM_PIRS, 1));
  EXPECT_EQ(v.counters().bad_ranges, 3u);
  EXPECT_EQ(v.counters().sonar_faults, 1u);
  EXPECT_EQ(v.counters().rejected, 0u);
}

TEST(FrameValidator, DuplicateSeqIsDropped)
{
  McuFrame f = cleanFrame(FIRST_SEQ, FIRST_UTIME_US + PERIOD_US);
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::SEQ_DUPLICATE));
  EXPECT_TRUE(c.drop);
  EXPECT_FALSE(c.usable);
  EXPECT_TRUE(c.sonar_ok.empty());
}

TEST(FrameValidator, LateReorderedFrameIsDroppedAsDuplicate)
{
  bridge::FrameValidator v = primed();
  const bridge::FrameCheck c = v.check(cleanFrame(FIRST_SEQ - 3, FIRST_UTIME_US - 3 * PERIOD_US));
  EXPECT_EQ(c.problems, uint32_t(bridge::SEQ_DUPLICATE));
  EXPECT_TRUE(c.drop);
  EXPECT_FALSE(c.usable);
  EXPECT_EQ(v.counters().duplicates, 1u);
  EXPECT_EQ(v.counters().resets, 0u);
  // The history still holds the newest frame.
  EXPECT_EQ(v.check(nextFrame()).problems, 0u);
}

TEST(FrameValidator, SeqGapReportsTheNumberOfLostFrames)
{
  const McuFrame f = cleanFrame(FIRST_SEQ + 5, FIRST_UTIME_US + 5 * PERIOD_US);
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::SEQ_GAP));
  EXPECT_EQ(c.lost_frames, 4);
  EXPECT_TRUE(c.usable);
  EXPECT_FALSE(c.drop);
}

TEST(FrameValidator, LostFramesAccumulateInTheCounters)
{
  bridge::FrameValidator v = primed();
  EXPECT_EQ(v.check(cleanFrame(FIRST_SEQ + 3, FIRST_UTIME_US + 3 * PERIOD_US)).lost_frames, 2);
  EXPECT_EQ(v.check(cleanFrame(FIRST_SEQ + 4, FIRST_UTIME_US + 4 * PERIOD_US)).lost_frames, 0);
  EXPECT_EQ(v.check(cleanFrame(FIRST_SEQ + 14, FIRST_UTIME_US + 14 * PERIOD_US)).lost_frames, 9);
  EXPECT_EQ(v.counters().lost_frames, 11u);
  EXPECT_EQ(v.counters().frames, 4u);
}

// Regression (fixed; found by the fuzz targets and review)
// (frame_validator.cpp, the SEQ_GAP branch): the gap is computed in int64 but
// stored with static_cast<int32_t>, so a gap above INT32_MAX comes out negative
// (here -2) while counters().lost_frames adds the true value.
TEST(FrameValidator, HugeSeqGapNeverReportsNegativeLostFrames)
{
  bridge::FrameValidator v(robot());
  v.check(cleanFrame(std::numeric_limits<int32_t>::min(), FIRST_UTIME_US));
  const bridge::FrameCheck c = v.check(cleanFrame(std::numeric_limits<int32_t>::max(), FIRST_UTIME_US + PERIOD_US));
  EXPECT_TRUE(c.problems & bridge::SEQ_GAP);
  EXPECT_GT(c.lost_frames, 0);
}

TEST(FrameValidator, SeqBackToZeroIsAReset)
{
  bridge::FrameValidator v(robot());
  v.check(cleanFrame(500, FIRST_UTIME_US));
  // The rebooted MCU's clock restarts too: no clock problem on a reset.
  const bridge::FrameCheck c = v.check(cleanFrame(0, 0));
  EXPECT_EQ(c.problems, uint32_t(bridge::SEQ_RESET)) << bridge::describeProblems(c.problems);
  EXPECT_TRUE(c.usable);
  EXPECT_FALSE(c.drop);
  EXPECT_EQ(v.counters().resets, 1u);
  EXPECT_EQ(v.counters().clock_problems, 0u);
  // The stream goes on from the new seq.
  EXPECT_EQ(v.check(cleanFrame(1, PERIOD_US)).problems, 0u);
}

TEST(FrameValidator, FarBackwardSeqIsAResetNearBackwardIsReordering)
{
  const int32_t threshold = bridge::ValidatorParams{}.reset_threshold;
  bridge::FrameValidator v(robot());
  v.check(cleanFrame(1000, FIRST_UTIME_US));
  bridge::FrameCheck c = v.check(cleanFrame(1000 - threshold + 1, FIRST_UTIME_US + PERIOD_US));
  EXPECT_EQ(c.problems, uint32_t(bridge::SEQ_DUPLICATE));
  EXPECT_TRUE(c.drop);
  c = v.check(cleanFrame(1000 - threshold, FIRST_UTIME_US + PERIOD_US));
  EXPECT_EQ(c.problems, uint32_t(bridge::SEQ_RESET));
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(v.counters().resets, 1u);
  EXPECT_EQ(v.counters().duplicates, 1u);
}

TEST(FrameValidator, AnEarlyRebootWithItsFirstFramesLostIsAReset)
{
  // 50 frames, then the MCU reboots and its frames 0 and 1 are lost: seq 2
  // is only 48 behind (under reset_threshold), but its clock is 2.4 s behind.
  bridge::FrameValidator v(robot());
  for (int32_t k = 0; k < 50; ++k) v.check(cleanFrame(k, FIRST_UTIME_US + k * PERIOD_US));
  bridge::FrameCheck c = v.check(cleanFrame(2, 2 * PERIOD_US));
  EXPECT_EQ(c.problems, uint32_t(bridge::SEQ_RESET)) << bridge::describeProblems(c.problems);
  EXPECT_FALSE(c.drop);
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(v.check(cleanFrame(3, 3 * PERIOD_US)).problems, 0u);
  // A late frame of the stream, its clock only a little behind, is still reordering.
  v.check(cleanFrame(10, 10 * PERIOD_US));
  c = v.check(cleanFrame(8, 8 * PERIOD_US));
  EXPECT_TRUE(c.drop);
  EXPECT_EQ(v.counters().resets, 1u);
}

TEST(FrameValidator, ClockSteppingBackIsReported)
{
  const McuFrame f = cleanFrame(FIRST_SEQ + 1, FIRST_UTIME_US - 1);
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::UTIME_BACKWARDS));
  EXPECT_TRUE(c.usable);
}

TEST(FrameValidator, ClockJumpingForwardIsReported)
{
  const double jump_s = bridge::ValidatorParams{}.max_utime_jump_s;
  McuFrame f = cleanFrame(FIRST_SEQ + 1, FIRST_UTIME_US + static_cast<int64_t>(jump_s * 1e6) + 1000);
  bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::UTIME_JUMP));
  EXPECT_TRUE(c.usable);
  // A step just under the limit is no jump.
  f.utime = FIRST_UTIME_US + static_cast<int64_t>(jump_s * 1e6) - 1000;
  c = checkAfterClean(f);
  EXPECT_EQ(c.problems, 0u);
}

TEST(FrameValidator, ClockProblemsAreCounted)
{
  bridge::FrameValidator v = primed();
  v.check(cleanFrame(FIRST_SEQ + 1, FIRST_UTIME_US - PERIOD_US));  // back
  v.check(cleanFrame(FIRST_SEQ + 2, FIRST_UTIME_US + 10'000'000));  // jump
  v.check(cleanFrame(FIRST_SEQ + 3, FIRST_UTIME_US + 10'050'000));  // fine
  EXPECT_EQ(v.counters().clock_problems, 2u);
}

// Regression (fixed; found by the fuzz targets and review)
// (frame_validator.cpp:106, and odometry.cpp:41 likewise): `f.utime -
// last_utime_` is int64 subtraction on wire values and overflows (UB, found by
// fuzz_sensor_frame); in practice it wraps, so a clock that steps back to
// INT64_MIN reads as a forward jump.
TEST(FrameValidator, ClockSteppingBackToTheMostNegativeUtimeIsBackwards)
{
  bridge::FrameValidator v = primed();
  const bridge::FrameCheck c = v.check(cleanFrame(FIRST_SEQ + 1, std::numeric_limits<int64_t>::min()));
  EXPECT_EQ(c.problems, uint32_t(bridge::UTIME_BACKWARDS)) << bridge::describeProblems(c.problems);
}

TEST(FrameValidator, McuBrownoutOrBusFaultRejectsTheFrame)
{
  for (int32_t status : {hfr::mcu::BROWNOUT, hfr::mcu::SONAR_BUS_FAULT})
  {
    McuFrame f = nextFrame();
    f.mcu_status = status;
    const bridge::FrameCheck c = checkAfterClean(f);
    EXPECT_EQ(c.problems, uint32_t(bridge::MCU_FAULT));
    EXPECT_FALSE(c.usable);
    EXPECT_FALSE(c.drop);
    EXPECT_NE(c.reason.find(status == hfr::mcu::BROWNOUT ? "brownout" : "sonar bus fault"), std::string::npos)
        << c.reason;
  }
}

TEST(FrameValidator, OverrunAloneIsNoProblem)
{
  McuFrame f = nextFrame();
  f.mcu_status = hfr::mcu::OVERRUN;
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, 0u);
  EXPECT_TRUE(c.usable);
}

TEST(FrameValidator, PirWarmupInvalidatesEveryPirButNoSonar)
{
  McuFrame f = nextFrame();
  f.mcu_status = hfr::mcu::PIR_WARMUP;
  f.pir_triggered = {true, true, false, true};
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::PIR_WARMUP));
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(c.pir_ok, std::vector<uint8_t>(NUM_PIRS, 0));
  EXPECT_EQ(c.sonar_ok, std::vector<uint8_t>(NUM_SONARS, 1));
}

TEST(FrameValidator, RejectedFramesDoNotBecomeTheHistory)
{
  bridge::FrameValidator v = primed();
  McuFrame bad = nextFrame();
  bad.mcu_status = hfr::mcu::BROWNOUT;
  EXPECT_FALSE(v.check(bad).usable);
  bad = nextFrame();
  bad.pir_triggered.clear();
  EXPECT_FALSE(v.check(bad).usable);
  // The same seq, now well formed, is neither a duplicate nor a gap.
  const bridge::FrameCheck c = v.check(nextFrame());
  EXPECT_EQ(c.problems, 0u) << bridge::describeProblems(c.problems);
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(v.counters().rejected, 2u);
  EXPECT_EQ(v.counters().frames, 4u);
}

TEST(FrameValidator, StructuralProblemsAreAllReportedFirstReasonWins)
{
  McuFrame f = nextFrame();
  f.sonar_range_m.clear();
  f.sonar_status.clear();
  f.pir_triggered.clear();
  f.mcu_status = hfr::mcu::BROWNOUT;
  const bridge::FrameCheck c = checkAfterClean(f);
  EXPECT_EQ(c.problems, uint32_t(bridge::WRONG_SONAR_COUNT | bridge::WRONG_PIR_COUNT | bridge::MCU_FAULT));
  EXPECT_FALSE(c.usable);
  EXPECT_NE(c.reason.find("sonar"), std::string::npos) << c.reason;
}

TEST(FrameValidator, CountersAddUpOverAMixedStream)
{
  bridge::FrameValidator v(robot());
  int64_t t = FIRST_UTIME_US;
  v.check(cleanFrame(1, t));                    // first
  v.check(cleanFrame(1, t += PERIOD_US));       // duplicate
  McuFrame f = cleanFrame(2, t += PERIOD_US);
  f.sonar_range_m[0] = -1.0f;                   // bad range
  f.sonar_status[1] = SonarStatus::FAULT;       // sonar fault
  v.check(f);
  v.check(cleanFrame(6, t += PERIOD_US));       // 3 lost
  f = cleanFrame(7, t += PERIOD_US);
  f.mcu_status = hfr::mcu::SONAR_BUS_FAULT;     // rejected
  v.check(f);
  v.check(cleanFrame(7, t - 5'000'000));        // clock back
  v.check(cleanFrame(0, 0));                    // reset
  const bridge::ValidatorCounters& n = v.counters();
  EXPECT_EQ(n.frames, 7u);
  EXPECT_EQ(n.duplicates, 1u);
  EXPECT_EQ(n.bad_ranges, 1u);
  EXPECT_EQ(n.sonar_faults, 1u);
  EXPECT_EQ(n.lost_frames, 3u);
  EXPECT_EQ(n.rejected, 1u);
  EXPECT_EQ(n.clock_problems, 1u);
  EXPECT_EQ(n.resets, 1u);
}

TEST(FrameValidator, ResetForgetsTheHistoryButNotTheCounters)
{
  bridge::FrameValidator v = primed();
  v.reset();
  // Same seq and an older clock: a first frame again, so neither is a problem.
  const bridge::FrameCheck c = v.check(cleanFrame(FIRST_SEQ, 0));
  EXPECT_EQ(c.problems, 0u) << bridge::describeProblems(c.problems);
  EXPECT_TRUE(c.usable);
  EXPECT_EQ(v.counters().frames, 2u);
}

TEST(FrameValidator, DescribesEveryProblemBit)
{
  EXPECT_EQ(bridge::describeProblems(0), "");
  EXPECT_EQ(bridge::describeProblems(bridge::SEQ_GAP), "seq gap");
  EXPECT_EQ(bridge::describeProblems(bridge::WRONG_SONAR_COUNT | bridge::PIR_WARMUP),
            "wrong sonar count, PIR warm-up");
  for (uint32_t bit = 0; bit <= 12; ++bit)
    EXPECT_FALSE(bridge::describeProblems(1u << bit).empty()) << "bit " << bit;
}

TEST(FrameValidator, InvalidParamsOrRobotAreRefused)
{
  bridge::ValidatorParams p;
  p.range_tolerance_m = -0.1;
  EXPECT_THROW(bridge::FrameValidator(robot(), p).reset(), std::invalid_argument);
  p = {};
  p.max_utime_jump_s = 0.0;
  EXPECT_THROW(bridge::FrameValidator(robot(), p).reset(), std::invalid_argument);
  p = {};
  p.reset_threshold = 0;
  EXPECT_THROW(bridge::FrameValidator(robot(), p).reset(), std::invalid_argument);
  hfr::RobotConfig no_sonars = robot();
  no_sonars.sonars.clear();
  EXPECT_THROW(bridge::FrameValidator(no_sonars, {}).reset(), std::invalid_argument);
}

TEST(FrameValidator, ParamsValidateNamesEveryField)
{
  EXPECT_TRUE(bridge::ValidatorParams{}.validate().empty());
  bridge::ValidatorParams p;
  p.range_tolerance_m = std::numeric_limits<double>::quiet_NaN();
  p.max_utime_jump_s = -1.0;
  p.reset_threshold = 0;
  const std::vector<std::string> e = p.validate();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NE(e[0].find("range_tolerance_m"), std::string::npos);
  EXPECT_NE(e[1].find("max_utime_jump_s"), std::string::npos);
  EXPECT_NE(e[2].find("reset_threshold"), std::string::npos);
}
