#include "human_friendly_robot/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace hfr::sim {

namespace {

// One independent stream per component, all from the scenario seed, so that
// adding draws to one model never changes another's numbers.
enum Component : uint32_t
{
  ROBOT = 1,
  SONAR = 2,
  PIR = 3,
};

uint32_t componentSeed(int seed, Component c)
{
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(c), 0x48465253u};
  uint32_t out = 0;
  seq.generate(&out, &out + 1);
  return out;
}

const Scenario& checked(const Scenario& s, const RobotConfig& robot, const SimParams& p, const HumanModelParams& h)
{
  std::string problems;
  for (const auto& e : robot.validate()) problems += "\n  robot: " + e;
  for (const auto& e : s.validate(robot.radius_m)) problems += "\n  scenario: " + e;
  for (const auto& e : p.validate()) problems += "\n  sim params: " + e;
  for (const auto& e : h.validate()) problems += "\n  human model: " + e;
  if (!problems.empty()) throw std::invalid_argument("Simulator: invalid configuration:" + problems);
  return s;
}

}  // namespace

Simulator::Simulator(const Scenario& scenario, const RobotConfig& robot, const SimParams& params,
                     const HumanModelParams& human_model)
  : scenario_(checked(scenario, robot, params, human_model)),
    robot_config_(robot),
    params_(params),
    world_(scenario_, human_model),
    robot_(robot, scenario_.driver, scenario_.encoders, scenario_.robot_start, componentSeed(scenario_.seed, ROBOT)),
    sonar_(robot.sonars, scenario_.sonar, componentSeed(scenario_.seed, SONAR)),
    pir_(robot.pirs, scenario_.pir, componentSeed(scenario_.seed, PIR)),
    human_contact_(world_.humans().size(), 0),
    static_contact_(static_cast<size_t>(world_.staticCount()), 0)
{
  const double frames = scenario_.sonar.period_s * 1e6 / static_cast<double>(params_.sensor_period_us);
  sonar_every_ = static_cast<int>(std::llround(frames));
  if (sonar_every_ < 1 || std::abs(frames - sonar_every_) > 1e-6)
    throw std::invalid_argument("Simulator: sensors.sonar.period_s must be a multiple of the sensor period");
  updateMetrics(0.0, robot_.pose().position());
  recordTrajectory();
}

int64_t Simulator::nextSensorFrameUs() const
{
  return (time_us_ / params_.sensor_period_us + 1) * params_.sensor_period_us;
}

void Simulator::applyCommand(const MotorCommand& command)
{
  for (const FaultSpec& f : scenario_.faults)
  {
    if (f.kind == FaultSpec::Kind::COMMAND_LOSS && f.active(timeS()))
    {
      ++metrics_.commands_lost;
      return;
    }
  }
  robot_.applyCommand(command, time_us_);
}

void Simulator::beginOutput()
{
  out_.sensor_frames.clear();
  out_.motor_states.clear();
  // The driver reports once at power-up (t = 0), before any motion.
  if (!initial_state_sent_)
  {
    out_.motor_states.push_back(robot_.motorState(time_us_));
    initial_state_sent_ = true;
  }
}

const StepOutput& Simulator::step(double dt_s)
{
  beginOutput();
  if (!(dt_s > 0.0)) return out_;
  target_us_ = std::max(target_us_, time_us_) + std::llround(dt_s * 1e6);
  while (time_us_ + params_.tick_us <= target_us_) tick();
  return out_;
}

const StepOutput& Simulator::runToNextSensorFrame()
{
  beginOutput();
  // Until the next frame time, even when a sensor dropout sends no frame.
  frame_tick_ = false;
  while (!frame_tick_) tick();
  target_us_ = time_us_;
  return out_;
}

void Simulator::tick()
{
  const double dt = static_cast<double>(params_.tick_us) * 1e-6;
  const Pose2 before = robot_.pose();
  robot_.step(dt, time_us_);
  Pose2 pose = robot_.pose();
  world_.stepHumans(dt, pose.position(), robot_config_.radius_m);

  // The robot cannot enter a human or a static obstacle: humans push it (they
  // do not yield to a bump), walls and obstacles last so it never ends inside one.
  Vec2 c = pose.position();
  const double rr = robot_config_.radius_m;
  for (const HumanState& h : world_.humans())
  {
    const Vec2 d = c - h.position_m;
    const double n = d.norm();
    const double overlap = rr + h.radius_m - n;
    if (overlap > 0.0)
      c += overlap * (n > 0.0 ? Vec2(d / n) : Vec2(std::cos(pose.yaw_rad + PI), std::sin(pose.yaw_rad + PI)));
  }
  world_.resolveStatic(c, rr);
  pose.x_m = c.x();
  pose.y_m = c.y();
  robot_.setPose(pose);

  time_us_ += params_.tick_us;
  motion_.velocity_m_s = (c - before.position()) / dt;
  motion_.yaw_rate_rad_s = angleDiff(pose.yaw_rad, before.yaw_rad) / dt;
  updateMetrics(dt, before.position());

  if (time_us_ % params_.motor_state_period_us == 0) out_.motor_states.push_back(robot_.motorState(time_us_));
  if (time_us_ % params_.sensor_period_us == 0)
  {
    frame_tick_ = true;
    bool dropped = false;
    for (const FaultSpec& f : scenario_.faults)
      dropped = dropped || (f.kind == FaultSpec::Kind::SENSOR_DROPOUT && f.active(timeS()));
    if (dropped)
      ++frame_count_;  // the MCU keeps counting; the host sees a seq gap afterwards
    else
      makeSensorFrame();
  }
  if (time_us_ % params_.trajectory_period_us == 0) recordTrajectory();
}

void Simulator::updateMetrics(double dt_s, const Vec2& before_m)
{
  RunMetrics& m = metrics_;
  const Vec2 c = robot_.pose().position();
  const double rr = robot_config_.radius_m;
  const double moved = (c - before_m).norm();
  m.path_length_m += moved;
  m.sim_time_s = timeS();

  // Contact events with hysteresis: touch (gap <= margin) starts one, a gap
  // beyond contact_release_m ends it; a long push is one event, not many.
  // Returns whether an event began.
  auto contact = [this](char& state, double gap, int& counter) {
    if (!state && gap <= params_.contact_margin_m)
    {
      state = 1;
      ++counter;
      return true;
    }
    if (state && gap > params_.contact_release_m) state = 0;
    return false;
  };
  // The wheels' velocity, not the motion: a robot pushed by one person into
  // another did not drive into them.
  const double yaw = robot_.pose().yaw_rad;
  const Vec2 robot_velocity = robot_.linearSpeed() * Vec2(std::cos(yaw), std::sin(yaw));
  double nearest_human = NO_HIT;
  for (size_t i = 0; i < world_.humans().size(); ++i)
  {
    const HumanState& h = world_.humans()[i];
    const Vec2 to_human = h.position_m - c;
    const double gap = to_human.norm() - rr - h.radius_m;
    nearest_human = std::min(nearest_human, gap);
    if (contact(human_contact_[i], gap, m.human_contacts) &&
        robot_velocity.dot(to_human.normalized()) > params_.approach_speed_m_s)
      ++m.human_contacts_by_robot;
  }
  m.min_human_clearance_m = std::min(m.min_human_clearance_m, std::max(0.0, nearest_human));
  if (nearest_human < params_.near_human_m) m.time_within_0_45m_of_human_s += dt_s;
  for (int i = 0; i < world_.staticCount(); ++i)
  {
    const double gap = world_.staticDistance(i, c) - rr;
    m.min_obstacle_clearance_m = std::min(m.min_obstacle_clearance_m, std::max(0.0, gap));
    contact(static_contact_[static_cast<size_t>(i)], gap, m.obstacle_contacts);
  }

  const double goal_distance = (c - scenario_.goal_m).norm();
  m.min_goal_distance_m = std::min(m.min_goal_distance_m, goal_distance);
  if (!m.reached_goal && goal_distance <= scenario_.goal_tolerance_m)
  {
    m.reached_goal = true;
    m.time_to_goal_s = timeS();
  }
  if (dt_s > 0.0)
  {
    if (!m.reached_goal && moved / dt_s < params_.stall_speed_m_s)
    {
      stall_run_s_ += dt_s;
      m.max_stall_s = std::max(m.max_stall_s, stall_run_s_);
    }
    else
      stall_run_s_ = 0.0;
    if (moved / dt_s >= params_.stall_speed_m_s)
      for (const FaultSpec& f : scenario_.faults)
        if (f.active(timeS())) m.max_fault_stop_s = std::max(m.max_fault_stop_s, timeS() - f.from_s);
  }
}

void Simulator::makeSensorFrame()
{
  McuFrame& f = last_frame_;
  f.utime = time_us_;
  f.seq = static_cast<int32_t>(frame_count_);
  if (frame_count_ % sonar_every_ == 0) sonar_.measure(world_, robot_.pose(), f.sonar_range_m, f.sonar_status);
  pir_.measure(world_, robot_.pose(), motion_, timeS(), f.pir_triggered);
  f.mcu_status = pir_.warmingUp(timeS()) ? mcu::PIR_WARMUP : 0;
  ++frame_count_;
  out_.sensor_frames.push_back(f);
}

void Simulator::recordTrajectory()
{
  TrajectorySample s;
  s.t_s = timeS();
  s.robot = robot_.pose();
  for (const HumanState& h : world_.humans()) s.humans_m.push_back(h.position_m);
  trajectory_.push_back(std::move(s));
}

}  // namespace hfr::sim
