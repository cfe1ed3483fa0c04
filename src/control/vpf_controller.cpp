#include "human_friendly_robot/control/vpf_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hfr::control {

namespace {

constexpr double INF = std::numeric_limits<double>::infinity();
// Two goals closer than this are the same goal [m].
constexpr double SAME_GOAL_M = 1e-9;
// |V_sum| below this has no direction: do not turn [m/s].
constexpr double MIN_DIRECTION_M_S = 1e-9;
// Room reserved for distinct human detections (one per zone is the most a
// perception frame gives; more zones than this only cost an allocation).
constexpr size_t MAX_DETECTIONS = 16;
// V_sum more than 120 deg off the heading: back up (LimitParams::max_reverse_speed_m_s).
constexpr double REVERSE_COS = -0.5;
// A committed turn (LimitParams::turn_away_from_human) longer than this is
// dropped for the shorter one [rad].
constexpr double MAX_COMMITTED_TURN_RAD = 1.5 * PI;
// Lateral crowd preference below this [-] leaves the V_roth side to the goal.
constexpr double MIN_CROWD_PREFERENCE = 1e-6;

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// One acceleration-limited step from prev toward target: speeding up (growing
// magnitude, same sign) is limited by up * dt, everything else by down * dt.
double ramp(double target, double prev, double up, double down, double dt)
{
  const bool speeding_up = std::fabs(target) > std::fabs(prev) && target * prev >= 0.0;
  const double max_change = (speeding_up ? up : down) * dt;
  return prev + clamp(target - prev, -max_change, max_change);
}

bool zoneValuesValid(const ZoneReport& z) { return !std::isnan(z.range_m) && std::isfinite(z.bearing_rad); }

bool nearestValid(const Nearest& n) { return !n.valid || (!std::isnan(n.range_m) && std::isfinite(n.bearing_rad)); }

}  // namespace

const char* toString(NavStatus status)
{
  switch (status)
  {
    case NavStatus::IDLE: return "IDLE";
    case NavStatus::MOVING: return "MOVING";
    case NavStatus::GOAL_REACHED: return "GOAL_REACHED";
    case NavStatus::STOPPED: return "STOPPED";
  }
  return "UNKNOWN";
}

const char* toString(StopReason reason)
{
  switch (reason)
  {
    case StopReason::NONE: return "NONE";
    case StopReason::STALE_INPUT: return "STALE_INPUT";
    case StopReason::UNTRUSTED_PERCEPTION: return "UNTRUSTED_PERCEPTION";
    case StopReason::INVALID_GOAL: return "INVALID_GOAL";
    case StopReason::INVALID_STATE: return "INVALID_STATE";
    case StopReason::STUCK: return "STUCK";
  }
  return "UNKNOWN";
}

const char* toString(VpfCase vpf_case)
{
  switch (vpf_case)
  {
    case VpfCase::ATTRACTION_ONLY: return "ATTRACTION_ONLY";
    case VpfCase::HUMAN: return "HUMAN";
    case VpfCase::OBSTACLE: return "OBSTACLE";
  }
  return "UNKNOWN";
}

VpfController::VpfController(const VpfParams& params, const RobotConfig& robot)
  : params_(params),
    robot_(robot),
    stuck_detector_(params.stuck),
    follower_(params.stuck, robot.radius_m),
    walkers_(params.prediction, robot.sonars),
    echoes_(robot.sonars)
{
  const std::vector<std::string> problems = params_.validate(robot_);
  if (!problems.empty())
  {
    std::string what = "invalid VpfParams:";
    for (const std::string& p : problems) what += "\n  " + p;
    throw std::invalid_argument(what);
  }
  human_zone_model_ = params_.humanZoneModel(robot_);
  governor_near_human_ = params_.governor;
  if (!governor_near_human_.slow_in_unknown_near_human) governor_near_human_.slow_in_unknown = false;
  humans_.reserve(MAX_DETECTIONS);
}


void VpfController::reset()
{
  has_prev_ = false;
  prev_time_s_ = 0.0;
  prev_v_m_s_ = 0.0;
  prev_omega_rad_s_ = 0.0;
  has_goal_ = false;
  goal_reached_ = false;
  stuck_stopped_ = false;
  was_moving_ = false;
  obstacle_side_.reset();
  human_side_.reset();
  echoes_.reset();
  escapes_used_ = 0;
  escape_side_ = 0;
  turn_side_ = 0;
  escape_until_s_ = -INF;
  walkers_.reset();
  tracking_pending_ = false;
}

bool VpfController::track()
{
  if (!tracking_pending_) return false;
  tracking_pending_ = false;
  walkers_.update(tracking_pose_, tracking_perception_, tracking_s_);
  return true;
}

VpfOutput VpfController::stop(VpfOutput out, NavStatus status, StopReason reason, double now_s)
{
  out.v_m_s = 0.0;
  out.omega_rad_s = 0.0;
  out.status = status;
  out.reason = reason;
  // A stop restarts the ramp from zero and pauses stuck detection (standing
  // still while stopped is not a local minimum), any escape and the turn's
  // committed direction.
  was_moving_ = false;
  escape_until_s_ = -INF;
  turn_side_ = 0;
  prev_v_m_s_ = 0.0;
  prev_omega_rad_s_ = 0.0;
  has_prev_ = std::isfinite(now_s);
  if (has_prev_) prev_time_s_ = now_s;
  return out;
}

void VpfController::findDetections(const Perception& perception, Detection& human, Detection& obstacle,
                                   Detection& off_wall_human, Detection& opposite)
{
  humans_.clear();
  obstacles_.clear();
  const FieldParams& f = params_.field;
  // Neighbouring echoes at about the same range are one person, kept at the nearer echo.
  auto addHuman = [&](const Detection& d) {
    for (Detection& h : humans_)
    {
      if (std::fabs(angleDiff(h.bearing_rad, d.bearing_rad)) <= f.human_merge_angle_rad &&
          std::fabs(h.clearance_m - d.clearance_m) <= f.human_merge_range_m)
      {
        if (d.clearance_m < h.clearance_m) h = d;
        return;
      }
    }
    humans_.push_back(d);
  };
  const ZoneShape& a0 = params_.human_zone.zone;      // A0
  const ZoneShape& a1 = params_.field.obstacle_zone;  // A1
  const double r = robot_.radius_m;

  auto consider = [&](ZoneClass decision, double range_m, double bearing_rad, bool planar, int zone) {
    if (!(range_m < INF)) return;  // no echo
    const double clearance = range_m - r;  // d_obs of eq. 8-10: from the robot's rim
    const Detection d{true, clearance, bearing_rad, zone};
    if (decision == ZoneClass::HUMAN && a0.contains(clearance, bearing_rad))
    {
      if (clearance < human.clearance_m) human = d;
      if (!planar && clearance < off_wall_human.clearance_m) off_wall_human = d;
      if (params_.field.sum_human_terms) addHuman(d);
      return;
    }
    if (decision == ZoneClass::FREE) return;
    // OBJECT, UNKNOWN with an echo, and a human outside A0 are obstacles for eq. 11.
    if (!a1.contains(clearance, bearing_rad)) return;
    if (clearance < obstacle.clearance_m) obstacle = d;
    if (f.opposite_obstacle_min_rad > 0.0) obstacles_.push_back(d);
  };

  if (perception.zones.empty())
  {
    if (perception.nearest_human.valid)
      consider(ZoneClass::HUMAN, perception.nearest_human.range_m, perception.nearest_human.bearing_rad, true, -1);
    if (perception.nearest_obstacle.valid)
      consider(ZoneClass::OBJECT, perception.nearest_obstacle.range_m, perception.nearest_obstacle.bearing_rad, true,
               -1);
    return;
  }
  for (std::size_t i = 0; i < perception.zones.size(); ++i)
  {
    const ZoneReport& z = perception.zones[i];
    consider(z.decision, z.range_m, z.bearing_rad, z.planar, static_cast<int>(i));
  }
  std::sort(humans_.begin(), humans_.end(),
            [](const Detection& a, const Detection& b) { return a.clearance_m < b.clearance_m; });
  for (const Detection& d : obstacles_)
    if (std::fabs(angleDiff(d.bearing_rad, obstacle.bearing_rad)) >= f.opposite_obstacle_min_rad &&
        d.clearance_m < opposite.clearance_m)
      opposite = d;
}

template <class F>
void VpfController::forEachWalker(const RobotState& state, double now_s, F&& f) const
{
  // The tracker's tracks are of the frames before this one (track()); an
  // override is given for this one (hfr_run --walker-truth moves the
  // tracker's tracks it corrects on itself).
  const double since_s = has_walker_override_ ? 0.0 : std::max(0.0, now_s - walkers_.stampS());
  for (const WalkerTrack& t : has_walker_override_ ? walker_override_ : walkers_.tracks())
  {
    // A track unseen beyond coast_s is one the tracker drops on this frame.
    if (!has_walker_override_ && (!walkers_.confident(t) || now_s - t.last_s > params_.prediction.coast_s))
      continue;
    f(t, state.pose.toLocal(t.position_m + since_s * t.velocity_m_s), state.pose.rotateToLocal(t.velocity_m_s));
  }
}

void VpfController::humanTerms(const RobotState& state, const Detection& nearest, const Vec2& goal_local,
                               const Perception& perception, double now_s, VpfTerms& t)
{
  const FieldParams& f = params_.field;
  if (!f.sum_human_terms || humans_.size() <= 1)
  {
    const double preference = humanSidePreference(state, perception, nearest, goal_local, now_s);
    const int side = humanSide(preference, perception, now_s);
    t.v_rep_human = repulsiveVelocity(f.human_gain, nearest.clearance_m, nearest.bearing_rad, f.human_decay_m,
                                      f.min_distance_m);  // V_rephuman, eq. 9
    t.v_rot_human = rotationAheadWeight(nearest.bearing_rad) *
                    rotationalVelocity(f.human_rotation_gain, nearest.clearance_m, nearest.bearing_rad,
                                       f.human_decay_m, f.min_distance_m, side);  // V_roth, eq. 10
    return;
  }
  // Several people: pass the nearest one on the side away from the others
  // (weighted by their eq. 9 magnitude); with no clear crowd side, the goal's.
  const Detection& h0 = humans_.front();
  double lateral = 0.0, total = 0.0;
  for (size_t i = 1; i < humans_.size(); ++i)
  {
    const double w = repulsiveSpeed(f.human_gain, humans_[i].clearance_m, f.human_decay_m, f.min_distance_m);
    lateral += w * std::sin(angleDiff(humans_[i].bearing_rad, h0.bearing_rad));
    total += w;
  }
  const double preference = (std::fabs(lateral) > MIN_CROWD_PREFERENCE && total > 0.0)
                                ? -lateral / total
                                : humanSidePreference(state, perception, h0, goal_local, now_s);
  const int side = humanSide(preference, perception, now_s);
  for (const Detection& h : humans_)
    t.v_rep_human += repulsiveVelocity(f.human_gain, h.clearance_m, h.bearing_rad, f.human_decay_m,
                                       f.min_distance_m);  // V_rephuman, eq. 9, per person
  // V_roth, eq. 10, around the nearest person only: tangents of people on
  // different sides would point in opposite directions and cancel.
  t.v_rot_human = rotationAheadWeight(h0.bearing_rad) *
                  rotationalVelocity(f.human_rotation_gain, h0.clearance_m, h0.bearing_rad, f.human_decay_m,
                                     f.min_distance_m, side);
}

bool VpfController::obstacleTermsNearHuman(const Perception& perception, const Detection& human,
                                           const Detection& obstacle) const
{
  const double half_rad = params_.field.obstacle_ahead_near_human_rad;
  if (!(half_rad > 0.0) || obstacle.zone < 0 || std::fabs(wrapAngle(obstacle.bearing_rad)) > half_rad) return false;
  // Everyone in A0 behind (the side sonars' axes, at +-1.570796 rad, are
  // not): the human terms push the robot ahead.
  if (std::cos(human.bearing_rad) > 0.0) return false;
  for (const Detection& h : humans_)
    if (std::cos(h.bearing_rad) > 0.0) return false;
  // Not a person beyond A0: something fusion did not take for one.
  const std::size_t i = static_cast<std::size_t>(obstacle.zone);
  return perception.zones[i].decision != ZoneClass::HUMAN &&
         clusterSize(perception, i) <= params_.compact_object.max_zones;
}

void VpfController::passTerm(const RobotState& state, const Perception& perception, const Vec2& goal_local,
                             double now_s, VpfTerms& t)
{
  const FieldParams& f = params_.field;
  if (!(f.human_pass_range_m > 0.0)) return;
  Detection ahead;
  const double cos_max = std::cos(f.human_pass_half_angle_rad);
  for (const ZoneReport& z : perception.zones)
  {
    if (z.decision != ZoneClass::HUMAN || !(z.range_m < INF) || std::cos(z.bearing_rad) < cos_max) continue;
    const double clearance = z.range_m - robot_.radius_m;
    if (clearance <= f.human_pass_range_m && clearance < ahead.clearance_m)
      ahead = Detection{true, clearance, z.bearing_rad};
  }
  if (!ahead.valid) return;
  const double preference = humanSidePreference(state, perception, ahead, goal_local, now_s);
  const int side = humanSide(preference, perception, now_s);
  t.v_rot_human = rotationAheadWeight(ahead.bearing_rad) *
                  rotationalVelocity(f.human_pass_gain, ahead.clearance_m, ahead.bearing_rad, f.human_decay_m,
                                     f.min_distance_m, side);
}

int VpfController::humanSide(double preference, const Perception& perception, double now_s)
{
  const FieldParams& f = params_.field;
  return human_side_.selectPreferred(now_s, preference, f.human_rotation_hysteresis, f.rotation_side_memory_s,
                                     f.rotation_hysteresis, freerSide(perception));
}

double VpfController::humanSidePreference(const RobotState& state, const Perception& perception,
                                          const Detection& person, const Vec2& goal_local, double now_s) const
{
  const double goal_side = goalSide(person.bearing_rad, goal_local);
  const double min_m_s = params_.field.human_side_behind_min_m_s;
  if (!(min_m_s > 0.0) || !predicting() || perception.zones.empty()) return goal_side;
  // The walker whose body lies a body radius beyond the echo, in its zone.
  const PredictionParams& p = params_.prediction;
  const double centre_m = person.clearance_m + robot_.radius_m + p.body_radius_m;
  const double half_zone_rad = PI / static_cast<double>(perception.zones.size());
  double best_m = INF, across_m_s = 0.0, along_m_s = 0.0;
  forEachWalker(state, now_s, [&](const WalkerTrack&, const Vec2& local, const Vec2& velocity) {
    const double r = local.norm();
    if (!(r > 0.0) || std::fabs(r - centre_m) > p.gate_m ||
        std::fabs(angleDiff(std::atan2(local.y(), local.x()), person.bearing_rad)) > half_zone_rad)
      return;
    const double d = (local - centre_m * bearingUnit(person.bearing_rad)).norm();
    if (d >= best_m) return;
    best_m = d;
    across_m_s = velocity.y();
    along_m_s = velocity.x();
  });
  // Across the heading (someone walking at the robot, or its way, is passed
  // on the goal's side); walking to the robot's left, they are passed to the
  // right of where they are (clockwise round them), behind them.
  if (std::fabs(across_m_s) < min_m_s || std::fabs(across_m_s) < std::fabs(along_m_s)) return goal_side;
  return across_m_s > 0.0 ? -1.0 : 1.0;
}

double VpfController::rotationAheadWeight(double bearing_rad) const
{
  // Ahead of the heading (weighting by the goal direction instead did worse
  // on the benchmark suites and on the paper's scenario).
  return params_.field.human_rotation_ahead_only ? std::max(0.0, std::cos(bearing_rad)) : 1.0;
}

void VpfController::shapeAttraction(const Perception& perception, Vec2& v_a) const
{
  const double r = robot_.radius_m;
  auto cut = [&](double range_m, double bearing_rad) {
    if (!(range_m < INF) || !std::isfinite(bearing_rad)) return;
    const Vec2 u = bearingUnit(bearing_rad);
    const double toward = v_a.dot(u);
    const double cap = maxApproachSpeed(params_.governor, range_m - r);
    if (toward > cap) v_a -= (toward - cap) * u;
  };
  if (perception.zones.empty())
  {
    if (perception.nearest_human.valid) cut(perception.nearest_human.range_m, perception.nearest_human.bearing_rad);
    return;
  }
  for (const ZoneReport& z : perception.zones)
    if (z.decision == ZoneClass::HUMAN) cut(z.range_m, z.bearing_rad);
}

void VpfController::slideAlongObstacles(const Perception& perception, Vec2& v_sum) const
{
  const GovernorParams& g = params_.governor;
  const double within_m = robot_.radius_m + g.obstacle_margin_m + g.slide_band_m;
  for (const ZoneReport& z : perception.zones)
  {
    if (!(z.range_m < within_m) || z.decision == ZoneClass::FREE || z.decision == ZoneClass::HUMAN) continue;
    const Vec2 u = bearingUnit(z.bearing_rad);
    const double toward = v_sum.dot(u);
    if (toward > 0.0) v_sum -= toward * u;
  }
}

int VpfController::freerSide(const Perception& perception) const
{
  double left = INF, right = INF;
  for (const ZoneReport& z : perception.zones)
  {
    if (!(z.range_m < INF) || z.decision == ZoneClass::FREE) continue;
    const double b = wrapAngle(z.bearing_rad);
    if (b > 0.0) left = std::min(left, z.range_m);
    if (b < 0.0) right = std::min(right, z.range_m);
  }
  return left >= right ? 1 : -1;
}

void VpfController::limitCommand(const RobotState& state, double now_s, double& v, double& omega)
{
  const LimitParams& l = params_.limits;
  double prev_v = prev_v_m_s_, prev_omega = prev_omega_rad_s_;
  double dt = now_s - prev_time_s_;
  if (!has_prev_ || dt < 0.0 || dt > l.max_step_gap_s)
  {
    // No usable previous command: ramp from what the wheels are doing now.
    prev_v = state.v_m_s;
    prev_omega = state.omega_rad_s;
    dt = l.nominal_period_s;
  }
  v = ramp(v, prev_v, l.max_accel_m_s2, l.max_decel_m_s2, dt);
  omega = ramp(omega, prev_omega, l.max_angular_accel_rad_s2, l.max_angular_accel_rad_s2, dt);
  // Only the dodge asks for more reverse than the VPF may (prediction.max_reverse_speed_m_s).
  const double reverse =
      std::max(l.max_reverse_speed_m_s, predicting() ? params_.prediction.max_reverse_speed_m_s : 0.0);
  v = clamp(v, -reverse, l.max_speed_m_s);
  omega = clamp(omega, -l.max_angular_speed_rad_s, l.max_angular_speed_rad_s);
}

VpfOutput VpfController::step(const RobotState& state, const std::optional<Vec2>& goal_odom,
                              const Perception& perception, double now_s)
{
  track();  // the last step's echoes, if the caller did not give them yet
  VpfOutput out;
  if (!std::isfinite(now_s)) return stop(out, NavStatus::STOPPED, StopReason::INVALID_STATE, now_s);
  if (has_prev_ && now_s < prev_time_s_)
  {
    // Time went backwards (replay, clock reset): no history is trustworthy.
    walkers_.reset();  // the dodge would take the old tracks before track() saw the clock
    obstacle_side_.reset();
    human_side_.reset();
    escape_until_s_ = -INF;
    was_moving_ = false;
  }

  if (!goal_odom)
  {
    has_goal_ = false;
    goal_reached_ = false;
    stuck_stopped_ = false;
    return stop(out, NavStatus::IDLE, StopReason::NONE, now_s);
  }
  const Vec2 goal = *goal_odom;
  if (!goal.allFinite())
  {
    has_goal_ = false;  // a refused goal also cancels the previous one
    return stop(out, NavStatus::STOPPED, StopReason::INVALID_GOAL, now_s);
  }
  if (!state.pose.isFinite() || !std::isfinite(state.v_m_s) || !std::isfinite(state.omega_rad_s) ||
      !std::isfinite(state.stamp_s))
    return stop(out, NavStatus::STOPPED, StopReason::INVALID_STATE, now_s);

  if (!has_goal_ || (goal - goal_).norm() > SAME_GOAL_M)
  {
    has_goal_ = true;
    goal_ = goal;
    goal_reached_ = false;
    stuck_stopped_ = false;
    escapes_used_ = 0;
    escape_until_s_ = -INF;
    was_moving_ = false;
  }

  const double age = params_.max_input_age_s;
  if (std::fabs(now_s - state.stamp_s) > age || !(std::fabs(now_s - perception.stamp_s) <= age))
    return stop(out, NavStatus::STOPPED, StopReason::STALE_INPUT, now_s);
  bool perception_ok = perception.trusted && nearestValid(perception.nearest_human) &&
                       nearestValid(perception.nearest_obstacle);
  for (const ZoneReport& z : perception.zones) perception_ok = perception_ok && zoneValuesValid(z);
  if (!perception_ok) return stop(out, NavStatus::STOPPED, StopReason::UNTRUSTED_PERCEPTION, now_s);
  // Also under an override: hfr_run's --walker-truth=matched* corrects the tracker's own tracks.
  if (predicting())
  {
    tracking_perception_ = perception;  // copied into the capacity it has
    tracking_pose_ = state.pose;
    tracking_s_ = now_s;
    tracking_pending_ = true;
  }
  if (params_.compact_object.side_from_echoes || params_.prediction.standing_range_m > 0.0)
  {
    echoes_.record(state.pose, perception, now_s);
    // Fusion's HUMAN zones (still people too) are none of EchoHistory's
    // standing bodies: a still person stopped where the robot saw them walk,
    // so their last seconds of echoes are of a moving body
    // (person_stops_in_path passed 53 of 60 seeds with them, 60 without).
    raw_range_m_.clear();
    for (const ZoneReport& z : perception.zones)
      raw_range_m_.push_back(z.decision == ZoneClass::HUMAN ? INF : z.range_m);
  }
  if (stuck_stopped_) return stop(out, NavStatus::STOPPED, StopReason::STUCK, now_s);
  if (!params_.human_priority) return move(out, state, goal, withoutHumans(perception), now_s);
  const Perception& p = params_.still_person_margin_m >= 0.0 ? stillPeopleAsObstacles(perception) : perception;
  return move(out, state, goal, compactObjectsNearer(p, now_s), now_s);
}

int VpfController::clusterSize(const Perception& perception, std::size_t i) const
{
  const std::vector<ZoneReport>& zones = perception.zones;
  const std::size_t n = zones.size();
  const CompactObjectParams& c = params_.compact_object;
  auto echo = [&](std::size_t k) { return zones[k].range_m < INF && zones[k].decision != ZoneClass::FREE; };
  int size = 1;
  for (const std::size_t step : {std::size_t{1}, n - 1})  // counter-clockwise, then clockwise
  {
    std::size_t prev = i;
    for (std::size_t k = (i + step) % n; k != i && size <= c.max_zones; prev = k, k = (k + step) % n)
    {
      if (!echo(k) || std::fabs(zones[k].range_m - zones[prev].range_m) > c.range_step_m) break;
      ++size;
    }
  }
  return size;
}

const Perception& VpfController::compactObjectsNearer(const Perception& perception, double now_s)
{
  const CompactObjectParams& c = params_.compact_object;
  if (!(c.margin_m > 0.0 || c.side_margin_m > 0.0) || now_s < escape_until_s_) return perception;
  for (const ZoneReport& z : perception.zones)
    if (z.decision == ZoneClass::HUMAN) return perception;  // the human terms take over
  bool copied = false;  // most frames have no small thing near: no copy then
  for (std::size_t i = 0; i < perception.zones.size(); ++i)
  {
    const ZoneReport& z = perception.zones[i];
    const double off_rad = std::fabs(wrapAngle(z.bearing_rad));
    const double margin =
        off_rad <= c.half_angle_rad ? c.margin_m : (off_rad <= c.side_half_angle_rad ? c.side_margin_m : 0.0);
    // A still person is an OBJECT here by now (stillPeopleAsObstacles) with a
    // margin of its own: both together left two still people, one each side,
    // at no clearance, and the fields' 1 / d between them threw the robot
    // from one to the other (the paper's scenario, docs/benchmark.md,
    // "Twenty-second round").
    if (!(margin > 0.0) || !(z.range_m < INF) || z.decision == ZoneClass::FREE || z.still_person ||
        clusterSize(perception, i) > c.max_zones)
      continue;
    if (!copied) compact_ = perception;  // reuses the capacity of the previous copy
    copied = true;
    ZoneReport& nearer = compact_.zones[i];
    nearer.range_m = std::max(z.range_m - margin, 0.0);
    Nearest& obstacle = compact_.nearest_obstacle;
    if (!obstacle.valid || nearer.range_m < obstacle.range_m) obstacle = Nearest{true, nearer.range_m, z.bearing_rad};
  }
  return copied ? compact_ : perception;
}

const Perception& VpfController::stillPeopleAsObstacles(const Perception& perception)
{
  bool any = false;
  for (const ZoneReport& z : perception.zones) any = any || (z.still_person && z.decision == ZoneClass::HUMAN);
  if (!any) return perception;
  still_people_ = perception;  // reuses the capacity of the previous copy
  Nearest& human = still_people_.nearest_human;
  Nearest& obstacle = still_people_.nearest_obstacle;
  human = Nearest{};
  for (ZoneReport& z : still_people_.zones)
  {
    if (z.decision != ZoneClass::HUMAN) continue;
    if (z.still_person && z.range_m < INF)  // fusion sets it only with an echo
    {
      z.decision = ZoneClass::OBJECT;
      z.range_m = std::max(z.range_m - params_.still_person_margin_m, 0.0);
      if (!obstacle.valid || z.range_m < obstacle.range_m) obstacle = Nearest{true, z.range_m, z.bearing_rad};
      continue;
    }
    // As fusion places a HUMAN zone without an echo: its inner edge, centre bearing.
    const bool echo = z.range_m < INF;
    const double range = echo ? z.range_m : z.range_min_m;
    if (!human.valid || range < human.range_m)
      human = Nearest{true, range, echo ? z.bearing_rad : sectorCenterRad(z.bearing_min_rad, z.bearing_max_rad)};
  }
  return still_people_;
}

const Perception& VpfController::withoutHumans(const Perception& perception)
{
  no_humans_ = perception;  // reuses the capacity of the previous copy
  for (ZoneReport& z : no_humans_.zones)
    if (z.decision == ZoneClass::HUMAN) z.decision = ZoneClass::OBJECT;
  if (no_humans_.nearest_human.valid &&
      (!no_humans_.nearest_obstacle.valid || no_humans_.nearest_human.range_m < no_humans_.nearest_obstacle.range_m))
    no_humans_.nearest_obstacle = no_humans_.nearest_human;
  no_humans_.nearest_human = Nearest{};
  return no_humans_;
}

const Perception& VpfController::mirrored(const Perception& perception)
{
  mirrored_ = perception;  // reuses the capacity of the previous copy
  for (ZoneReport& z : mirrored_.zones)
  {
    const double width_rad = z.bearing_max_rad - z.bearing_min_rad;
    z.bearing_rad = wrapAngle(z.bearing_rad + PI);
    z.bearing_min_rad = wrapAngle(z.bearing_min_rad + PI);
    z.bearing_max_rad = z.bearing_min_rad + width_rad;
  }
  mirrored_.nearest_human.bearing_rad = wrapAngle(mirrored_.nearest_human.bearing_rad + PI);
  mirrored_.nearest_obstacle.bearing_rad = wrapAngle(mirrored_.nearest_obstacle.bearing_rad + PI);
  return mirrored_;
}

bool VpfController::standingBody(const Pose2& pose, double now_s, const Perception& perception, std::size_t i,
                                 const Vec2& centre, const Vec2& goal_local) const
{
  const PredictionParams& p = params_.prediction;
  const ZoneReport& z = perception.zones[i];
  // A HUMAN zone's echo is a walker's; a person fusion holds for one who
  // stopped has the VPF's still_person_margin_m (with the berth too, the
  // robot waited between the two people who stopped in the paper's scenario).
  if (!(p.standing_range_m > 0.0) || z.range_m - robot_.radius_m > p.standing_range_m ||
      z.decision == ZoneClass::HUMAN || z.still_person || i >= raw_range_m_.size() || !(raw_range_m_[i] < INF) ||
      clusterSize(perception, i) > params_.compact_object.max_zones)
    return false;
  // A goal within its berth is the user's to ask for: the VPF goes there
  // (a person walked past the goal at the end of a corridor and stopped).
  if ((goal_local - centre).norm() < p.body_radius_m + robot_.radius_m + p.min_clearance_m) return false;
  // A wall beside the robot, seen in two cones, gives ranges no one standing
  // disc gives as the robot drives along it.
  return echoes_.fit(pose, raw_range_m_[i] * bearingUnit(z.bearing_rad), now_s - p.standing_fit_window_s)
             .cost_per_echo <= p.standing_max_fit_cost;
}

void VpfController::dodgeWalkers(const RobotState& state, const Perception& perception, const Vec2& goal_local,
                                 double now_s, VpfOutput& out, double& v, double& omega)
{
  const PredictionParams& p = params_.prediction;
  PredictionScene& scene = walker_scene_;
  scene.walker_positions.clear();
  scene.walker_velocities.clear();
  scene.walker_paths.clear();
  scene.standing.clear();
  scene.statics.clear();
  forEachWalker(state, now_s, [&](const WalkerTrack& t, const Vec2& local, const Vec2& velocity) {
    // Someone standing whose path goes on is a walker too.
    const bool moves = t.velocity_m_s.norm() >= p.min_walker_speed_m_s ||
                       (!t.path_m.empty() &&
                        (t.path_m.back() - t.position_m).norm() >= p.min_walker_speed_m_s * p.horizon_s);
    if (!moves || local.norm() - robot_.radius_m - p.body_radius_m > p.dodge_range_m) return;
    scene.walker_positions.push_back(local);
    scene.walker_velocities.push_back(velocity);
    scene.walker_paths.emplace_back();
    for (const Vec2& q : t.path_m) scene.walker_paths.back().push_back(state.pose.toLocal(q));
  });
  if (scene.walker_positions.empty() && !(p.standing_range_m > 0.0)) return;
  // Everything else the sonars see stands still; a walker's own echo is not
  // something to keep clear of twice (a standing body's is: the static
  // margin holds over the whole horizon).
  auto walkers_echo = [&](const Vec2& e) {
    for (const Vec2& w : scene.walker_positions)
      if ((e - w).norm() <= p.body_radius_m + p.merge_m) return true;
    return false;
  };
  for (std::size_t i = 0; i < perception.zones.size(); ++i)
  {
    const ZoneReport& z = perception.zones[i];
    if (!(z.range_m < INF) || z.decision == ZoneClass::FREE) continue;
    const Vec2 e = z.range_m * bearingUnit(z.bearing_rad);
    if (walkers_echo(e)) continue;
    scene.statics.push_back(e);
    const Vec2 centre = (z.range_m + p.body_radius_m) * bearingUnit(z.bearing_rad);
    if (standingBody(state.pose, now_s, perception, i, centre, goal_local)) scene.standing.push_back(centre);
  }
  out.standing_bodies = static_cast<int>(scene.standing.size());
  if (scene.walker_positions.empty() && scene.standing.empty()) return;
  const double v0 = has_prev_ ? prev_v_m_s_ : state.v_m_s;
  const double omega0 = has_prev_ ? prev_omega_rad_s_ : state.omega_rad_s;
  const DodgeChoice d =
      chooseCommand(p, params_.limits, robot_.radius_m, v0, omega0, v, omega, out.speed_cap.max_forward_m_s, scene);
  out.predicted_clearance_m = d.clearance_m;
  out.dodging = d.changed;
  v = d.v_m_s;
  omega = d.omega_rad_s;
}

double VpfController::followCap(const RobotState& state, const Perception& perception, const Vec2& goal_local,
                                double now_s) const
{
  const FollowParams& f = params_.follow;
  if (!f.enabled || !predicting()) return INF;
  // A corridor: the nearest echoes on either side, across the heading, of
  // things not taken for people (people beside are no corridor to follow in).
  double left_m = INF, right_m = INF;
  for (const ZoneReport& z : perception.zones)
  {
    if (!(z.range_m < INF) || z.decision == ZoneClass::HUMAN ||
        std::fabs(std::fabs(wrapAngle(z.bearing_rad)) - 0.5 * PI) > 0.25 * PI + 1e-6)
      continue;
    const double across = z.range_m * std::sin(z.bearing_rad);
    if (across > 0.0) left_m = std::min(left_m, across);
    else right_m = std::min(right_m, -across);
  }
  if (!(left_m + right_m <= f.max_width_m)) return INF;
  const PredictionParams& p = params_.prediction;
  // The nearest walker within max_range_m ahead, walking away, with the goal
  // beyond them; anyone else near who closes on the robot needs the human terms.
  double cap = INF, followed_m = INF;
  bool closing = false;
  forEachWalker(state, now_s, [&](const WalkerTrack&, const Vec2& local, const Vec2& velocity) {
    const double dist = local.norm();
    const double gap = dist - robot_.radius_m - p.body_radius_m;
    if (gap > f.max_range_m || !(dist > 0.0)) return;
    const Vec2 u = local / dist;
    const double away_m_s = velocity.dot(u);
    closing = closing || away_m_s < -f.min_speed_m_s;
    // Ahead, walking the robot's way (a track gone astray, its velocity
    // mirrored across the line of sight, walks elsewhere), the goal beyond them.
    if (away_m_s < f.min_speed_m_s || std::fabs(std::atan2(local.y(), local.x())) > f.half_angle_rad ||
        velocity.dot(goal_local) < std::cos(f.half_angle_rad) * velocity.norm() * goal_local.norm() ||
        goal_local.dot(u) <= dist || dist >= followed_m)
      return;
    followed_m = dist;
    cap = std::max(0.0, away_m_s + f.gain_1_s * (gap - f.gap_m));
  });
  return closing ? INF : cap;
}

double VpfController::sideBearing(const RobotState& state, const Perception& perception,
                                  const Detection& obstacle) const
{
  const std::size_t zone = static_cast<std::size_t>(obstacle.zone);
  if (!has_side_people_)
  {
    // A small thing only: a wall's echoes are no one body, and the side
    // along a wall is the goal's business.
    if (!params_.compact_object.side_from_echoes || obstacle.zone < 0 || zone >= raw_range_m_.size() ||
        !(raw_range_m_[zone] < INF) || clusterSize(perception, zone) > params_.compact_object.max_zones)
      return obstacle.bearing_rad;
    return echoes_.bearing(state.pose, raw_range_m_[zone] * bearingUnit(obstacle.bearing_rad));
  }
  // The echo is where the sonar saw it; a person's centre lies up to a body
  // radius behind it, and a small thing's margin (compact_object) put it nearer.
  const Vec2 echo = (obstacle.clearance_m + robot_.radius_m) * bearingUnit(obstacle.bearing_rad);
  double bearing = obstacle.bearing_rad, nearest_m = SIDE_TRUTH_MATCH_M;
  for (const Vec2& person : side_people_)
  {
    const Vec2 local = state.pose.toLocal(person);
    const double d = (local - echo).norm();
    if (d >= nearest_m) continue;
    nearest_m = d;
    bearing = std::atan2(local.y(), local.x());
  }
  return bearing;
}

double VpfController::turnBehind(double turn_rad, const Detection& person)
{
  if (turn_side_ == 0)
  {
    if (!person.valid) return turn_rad;
    // The short turn sweeps the front (bearing 0) through the person when
    // their bearing lies between 0 and the turn, on the same side.
    const double b = person.bearing_rad;
    const bool sweeps = turn_rad * b > 0.0 && std::fabs(b) < std::fabs(turn_rad);
    turn_side_ = (turn_rad > 0.0) != sweeps ? 1 : -1;
  }
  // Keep the chosen direction while V_sum stays behind: the nearest echo and
  // the wall-line test change from frame to frame.
  const double committed = (turn_side_ > 0) == (turn_rad > 0.0) ? turn_rad : turn_rad + turn_side_ * 2.0 * PI;
  if (std::fabs(committed) <= MAX_COMMITTED_TURN_RAD) return committed;
  turn_side_ = 0;
  return turn_rad;
}

VpfOutput VpfController::move(VpfOutput out, const RobotState& state, const Vec2& goal, const Perception& perception,
                              double now_s)
{

  const Vec2 goal_local = state.pose.toLocal(goal);
  const double d_goal = goalDistance(state.pose.position(), goal);  // d_goal, eq. 6
  out.d_goal_m = d_goal;
  if (d_goal <= params_.goal_tolerance_m ||
      (goal_reached_ && d_goal <= params_.goal_tolerance_m + params_.goal_reacquire_m))
  {
    goal_reached_ = true;
    return stop(out, NavStatus::GOAL_REACHED, StopReason::NONE, now_s);
  }
  goal_reached_ = false;

  // Eq. 11: which row applies.
  Detection human, obstacle, off_wall_human, opposite;
  findDetections(perception, human, obstacle, off_wall_human, opposite);
  out.human_clearance_m = human.clearance_m;
  out.obstacle_clearance_m = obstacle.clearance_m;
  const FieldParams& f = params_.field;
  const double v_mr = params_.limits.max_speed_m_s;  // V_mr, eq. 7

  VpfTerms& t = out.terms;
  t.v_a = attractiveVelocity(goal_local, v_mr, f.goal_radius_m);  // V_a, eq. 7
  if (params_.governor.enabled && params_.governor.shape_attraction) shapeAttraction(perception, t.v_a);
  if (human.valid)
  {
    // A human in A0: human terms only, obstacle terms suppressed, even at the
    // risk of touching the obstacle (the paper's extreme case; but see
    // obstacleTermsNearHuman()). Following someone along a corridor, the
    // obstacle terms instead, at the follower's speed.
    out.vpf_case = VpfCase::HUMAN;
    out.follow_cap_m_s = followCap(state, perception, goal_local, now_s);
    out.following = out.follow_cap_m_s < INF;
    if (!out.following) humanTerms(state, human, goal_local, perception, now_s, t);
  }
  else if (obstacle.valid)
    out.vpf_case = VpfCase::OBSTACLE;
  if (obstacle.valid && (!human.valid || out.following || obstacleTermsNearHuman(perception, human, obstacle)))
  {
    if (params_.gnron.enabled && d_goal < params_.gnron.influence_m)
      out.gnron_scale = std::pow(d_goal / params_.gnron.influence_m, params_.gnron.exponent);  // Ge & Cui 2000
    // While an escape follows the boundary, V_rot turns the escape's way.
    int side = escape_side_;
    if (now_s < escape_until_s_ && params_.stuck.escape_until_progress && escape_side_ != 0)
      obstacle_side_.force(now_s, escape_side_);
    else
      side = obstacle_side_.select(now_s, sideBearing(state, perception, obstacle), goal_local,
                                   f.rotation_hysteresis, f.rotation_side_memory_s);
    t.v_rep = out.gnron_scale * repulsiveVelocity(f.obstacle_gain, obstacle.clearance_m, obstacle.bearing_rad,
                                                  f.obstacle_decay_m, f.min_distance_m);  // V_rep, eq. 8
    if (opposite.valid)  // the other side of the gap (field.opposite_obstacle_min_rad)
      t.v_rep += out.gnron_scale * repulsiveVelocity(f.obstacle_gain, opposite.clearance_m, opposite.bearing_rad,
                                                     f.obstacle_decay_m, f.min_distance_m);
    t.v_rot = out.gnron_scale * rotationalVelocity(f.rotation_gain, obstacle.clearance_m, obstacle.bearing_rad,
                                                   f.obstacle_decay_m, f.min_distance_m, side);  // V_rot, eq. 10
  }
  // Beyond the paper: start going round a person ahead before they reach A0.
  if (!human.valid) passTerm(state, perception, goal_local, now_s, t);

  // Escape (beyond the paper): the attraction that led into the trap is
  // replaced by motion along one obstacle's boundary (BoundaryFollower; or,
  // without escape_until_progress, along the nearest obstacle or across the
  // goal line).
  const StuckParams& sp = params_.stuck;
  // Leave condition of the boundary-following escape: closer to the goal
  // than anywhere in the trap (Bug1/Bug2's leave rule).
  if (now_s < escape_until_s_ && sp.escape_until_progress && d_goal < escape_leave_d_goal_m_)
    escape_until_s_ = now_s;
  out.escaping = now_s < escape_until_s_;
  if (!out.escaping && escape_until_s_ > -INF)
  {
    escape_until_s_ = -INF;
    stuck_detector_.reset(now_s, d_goal);  // judge progress afresh after the manoeuvre
  }
  if (out.escaping)
  {
    if (sp.escape_until_progress)
    {
      t.v_escape = follower_.velocity(state.pose, perception, escape_side_, goal_local);
    }
    else
    {
      // A fixed-time turn along the nearest obstacle (or across the goal line).
      const Vec2 toward = obstacle.valid ? bearingUnit(obstacle.bearing_rad) : goal_local.normalized();
      t.v_escape = sp.escape_speed_m_s * perpendicular(toward, escape_side_);
    }
    t.v_a = Vec2::Zero();
  }
  t.v_sum = t.v_a + t.v_rep + t.v_rep_human + t.v_rot + t.v_rot_human + t.v_escape;  // V_sum, eq. 11
  if (params_.governor.enabled && params_.governor.slide_band_m >= 0.0) slideAlongObstacles(perception, t.v_sum);

  // V_sum -> differential drive: drive along it when it points ahead, turn
  // toward it; when it points well behind and reversing is allowed, back
  // along it and turn the rear toward it.
  const double speed = t.v_sum.norm();
  const double heading = std::atan2(t.v_sum.y(), t.v_sum.x());
  const double c = std::cos(heading);
  const double v_rev = params_.limits.max_reverse_speed_m_s;
  const bool reverse = v_rev > 0.0 && c < REVERSE_COS;
  double v = c > 0.0 ? std::min(speed * c, v_mr) : (reverse ? std::max(speed * c, -v_rev) : 0.0);
  double turn = reverse ? wrapAngle(heading - PI) : heading;
  if (params_.limits.turn_away_from_human && !reverse && human.valid && !out.following && c < 0.0)
    turn = turnBehind(turn, off_wall_human);
  else
    turn_side_ = 0;
  double omega = speed > MIN_DIRECTION_M_S ? params_.limits.heading_gain_1_s * turn : 0.0;
  // Near a person in A0 both caps use the same governor (slow_in_unknown_near_human).
  const GovernorParams& governor = human.valid ? governor_near_human_ : params_.governor;
  out.speed_cap = computeSpeedCap(governor, perception, robot_.radius_m);
  if (predicting()) dodgeWalkers(state, perception, goal_local, now_s, out, v, omega);
  limitCommand(state, now_s, v, omega);

  // The governor is applied after the ramp: safety caps override smoothness.
  v = std::min({v, out.speed_cap.max_forward_m_s, out.follow_cap_m_s});
  if (v < 0.0)
  {
    out.reverse_cap = computeSpeedCap(governor, mirrored(perception), robot_.radius_m);
    v = std::max(v, -out.reverse_cap.max_forward_m_s);
  }

  // Wheel-speed limit: scale v and omega together so the path's curvature is kept.
  const DriveConfig& d = robot_.drive;
  const double half_track = 0.5 * d.wheel_separation_m;
  const double wheel_rad_s = (std::fabs(v) + std::fabs(omega) * half_track) / d.wheel_radius_m;
  if (wheel_rad_s > d.max_wheel_speed_rad_s)
  {
    const double k = d.max_wheel_speed_rad_s / wheel_rad_s;
    v *= k;
    omega *= k;
  }

  // Stuck detection sees the final command; an escape starts on the next step.
  if (sp.enabled && !out.escaping)
  {
    const bool yielding = sp.pause_while_yielding && out.vpf_case == VpfCase::HUMAN;
    if (!was_moving_ || yielding) stuck_detector_.reset(now_s, d_goal);
    out.stuck = stuck_detector_.update(now_s, d_goal, omega);
    if (out.stuck != StuckKind::NONE)
    {
      if (!sp.escape_enabled || escapes_used_ >= sp.max_escapes)
      {
        stuck_stopped_ = true;
        return stop(out, NavStatus::STOPPED, StopReason::STUCK, now_s);
      }
      ++escapes_used_;
      // First escape toward the freer side, later ones alternate.
      escape_side_ = (escapes_used_ == 1) ? freerSide(perception) : -escape_side_;
      escape_until_s_ = now_s + sp.escape_time_s;
      escape_leave_d_goal_m_ = std::min(d_goal, stuck_detector_.bestGoalDistance()) - sp.min_progress_m;
      follower_.reset();
    }
  }

  out.v_m_s = v;
  out.omega_rad_s = omega;
  out.status = NavStatus::MOVING;
  was_moving_ = true;
  has_prev_ = true;
  prev_time_s_ = now_s;
  prev_v_m_s_ = v;
  prev_omega_rad_s_ = omega;
  return out;
}

}  // namespace hfr::control
