#include "human_friendly_robot/evidence/fusion_cycle.h"

#include "human_friendly_robot/evidence/combination.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hfr::evidence {

namespace {

// The free-space grid behind still-person tracking: cells of a body's size
// at most, over a 30 m square (a robot that leaves it starts a new one).
constexpr double FREE_SPACE_CELL_M = 0.2;
constexpr double FREE_SPACE_HALF_SIZE_M = 15.0;
// "Arrived" is asked this far behind an echo: inside a body (0.5 m deep), but
// beyond the free-space cells that straddle a wall's surface.
constexpr double STILL_PERSON_DEPTH_M = 0.3;
// More than this between two sensor frames is a jump of the odometry, not
// motion (the robot covers 0.03 m and 0.1 rad in a 0.05 s frame).
constexpr double MAX_ODOM_STEP_M = 0.5;
constexpr double MAX_ODOM_TURN_RAD = 1.0;
// Wall normals tried by the planar test (PirModelParams::planar_tolerance_m): 5 deg apart.
constexpr int PLANAR_NORMALS = 72;
static_assert(PLANAR_NORMALS <= 256, "markPlanar keeps normal indices in uint8_t");
// The new-echo rule (PirModelParams::new_echo_margin_s): a PIR silent this
// long starts a new firing; a zone echo that moves more than this between
// frames is another thing.
constexpr double NEW_ECHO_PIR_GAP_S = 0.5;
constexpr double NEW_ECHO_MAX_STEP_M = 0.2;

std::vector<ZoneSensors> buildSensors(const FusionParams& params, const RobotConfig& robot)
{
  std::vector<ZoneSensors> out(params.zones.size());
  std::vector<std::vector<SonarFootprint>> sonar_zone(robot.sonars.size());  // [sonar][zone]
  for (std::size_t i = 0; i < robot.sonars.size(); ++i)
    sonar_zone[i] = sonarFootprints(robot.sonars[i], static_cast<int>(i), params.zones);
  for (std::size_t z = 0; z < params.zones.size(); ++z)
  {
    for (std::size_t i = 0; i < robot.sonars.size(); ++i)
    {
      const SonarFootprint& f = sonar_zone[i][z];
      if (f.coverage > 0.0) out[z].sonars.push_back(f);
    }
    for (std::size_t j = 0; j < robot.pirs.size(); ++j)
    {
      const PirFootprint f = pirFootprint(robot.pirs[j], static_cast<int>(j), params.zones[z]);
      if (f.coverage > 0.0) out[z].pirs.push_back(f);
    }
  }
  return out;
}

void fillBelief(const MassFunction& m, double conflict, ZoneReport& r)
{
  r.p_human = m.pignistic(HUMAN);  // paper step 4: probability of a human in the zone
  r.belief_human = m.belief(HUMAN);
  r.plausibility_human = m.plausibility(HUMAN);
  r.conflict = conflict;
}

void copyGeometry(const ZoneGeometry& g, ZoneReport& r)
{
  r.bearing_min_rad = g.bearing_min_rad;
  r.bearing_max_rad = g.bearing_max_rad;
  r.range_min_m = g.range_min_m;
  r.range_max_m = g.range_max_m;
}

/// Keeps the nearer of @p n and the zone's reported thing. A zone without an
/// echo (the decision came from PIR or memory) is placed at its inner edge
/// and centre bearing: the nearest the thing could be.
void keepNearest(const ZoneReport& r, const ZoneGeometry& g, Nearest& n)
{
  const bool echo = std::isfinite(r.range_m);
  const double range = echo ? r.range_m : g.range_min_m;
  if (n.valid && n.range_m <= range) return;
  n.valid = true;
  n.range_m = range;
  n.bearing_rad = echo ? r.bearing_rad : g.centerRad();
}

/// Reliability of a frame's evidence for the memory, from its conflict K:
/// 1 without conflict, falling linearly to 0 at the decision's conflict
/// threshold. Repeated Dempster combination amplifies whichever side of a
/// persistent contradiction is stronger (a heat source would pile up into a
/// confident human); a frame contradictory enough to be undecidable on its
/// own is therefore no evidence at all, and the memory decays to ignorance.
double conflictReliability(double conflict, double threshold)
{
  if (threshold <= 0.0) return conflict > 0.0 ? 0.0 : 1.0;
  const double r = 1.0 - conflict / threshold;
  return r > 0.0 ? r : 0.0;
}

}  // namespace

double FusionCycle::arcDistance(const EchoArc& a, const EchoArc& b)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& p : a)
    for (const Vec2& q : b) best = std::min(best, (p - q).squaredNorm());
  return std::sqrt(best);
}

std::vector<std::string> FrameDiagnostics::describe() const
{
  std::vector<std::string> s;
  if (bad_stamp) s.push_back("sensor frame stamp is not finite; frame rejected");
  if (wrong_sonar_count) s.push_back("sensor frame has the wrong number of sonar readings or flags; frame rejected");
  if (wrong_pir_count) s.push_back("sensor frame has the wrong number of PIR flags; frame rejected");
  if (memory_reset) s.push_back("sensor frame stamp went backwards; temporal memory cleared");
  if (odom_jump) s.push_back("odometry jumped between frames; the still-person memory was cleared");
  for (int i = 0; i < 32; ++i)
    if (sonar_fault_mask & (1u << i))
      s.push_back("sonar " + std::to_string(i) + " reading is invalid (fault, NaN or negative)");
  for (int j = 0; j < 32; ++j)
    if (pir_fault_mask & (1u << j)) s.push_back("PIR " + std::to_string(j) + " is flagged invalid");
  if (total_conflict_zones > 0)
    s.push_back(std::to_string(total_conflict_zones) + " zone(s) with totally conflicting sensors (K = 1)");
  if (untrusted_zones > 0) s.push_back(std::to_string(untrusted_zones) + " zone(s) untrusted and marked unknown");
  return s;
}

FusionCycle::FusionCycle(FusionParams params, RobotConfig robot)
  : params_(std::move(params)), robot_(std::move(robot)), motion_(params_.motion, robot_.sonars)
{
  // The footprints are most of the construction's cost: built once, for the check and for use.
  const std::vector<std::string> p = problems(params_, robot_, zone_sensors_);
  if (!p.empty())
  {
    std::string what = "invalid fusion configuration:";
    for (const std::string& s : p) what += "\n  " + s;
    throw std::invalid_argument(what);
  }
  memory_.resize(params_.zones.size());
  readings_.resize(robot_.sonars.size());
  pir_ok_.resize(robot_.pirs.size());
  zone_has_echo_.resize(params_.zones.size());
  zone_echo_sonar_.resize(params_.zones.size());
  zone_echo_range_m_.resize(params_.zones.size());
  zone_arc_.resize(params_.zones.size());
  pir_explained_.resize(robot_.pirs.size());
  zone_moving_.resize(params_.zones.size());
  pir_new_echoes_.resize(robot_.pirs.size());
  pir_known_humans_.resize(robot_.pirs.size());
  pir_since_s_.assign(robot_.pirs.size(), -std::numeric_limits<double>::infinity());
  pir_last_fired_s_.assign(robot_.pirs.size(), -std::numeric_limits<double>::infinity());
  zone_planar_.resize(params_.zones.size());
  pir_unplanar_.resize(robot_.pirs.size());
  // Per sonar and wall normal: cos of the angle from the normal to the
  // cone's ray nearest to it (<= 0: the cone cannot see that wall) and the
  // sonar's offset along the normal.
  for (const SonarConfig& so : robot_.sonars)
    for (int k = 0; k < PLANAR_NORMALS; ++k)
    {
      const double phi = 2.0 * PI * k / PLANAR_NORMALS;
      const double off = std::max(0.0, std::fabs(angleDiff(phi, so.yaw_rad)) - 0.5 * so.fov_rad);
      planar_cos_.push_back(off < 0.5 * PI - 0.2 ? std::cos(off) : 0.0);
      planar_ns_.push_back(std::cos(phi) * so.x_m + std::sin(phi) * so.y_m);
    }
  // Per triple of sonars, the normals all three can see (a fifth or so of them).
  const std::size_t n_sonars = robot_.sonars.size();
  planar_normals_.resize(n_sonars * n_sonars * n_sonars);
  for (std::size_t sa = 0; sa < n_sonars; ++sa)
    for (std::size_t sb = 0; sb < n_sonars; ++sb)
      for (std::size_t sc = 0; sc < n_sonars; ++sc)
        for (int k = 0; k < PLANAR_NORMALS; ++k)
          if (planar_cos_[sa * PLANAR_NORMALS + k] > 0.0 && planar_cos_[sb * PLANAR_NORMALS + k] > 0.0 &&
              planar_cos_[sc * PLANAR_NORMALS + k] > 0.0)
            planar_normals_[(sa * n_sonars + sb) * n_sonars + sc].push_back(static_cast<uint8_t>(k));
  pir_sees_moving_.resize(robot_.pirs.size());
  sources_.reserve(robot_.sonars.size() + robot_.pirs.size());
  anchors_.reserve(params_.zones.size());
  arc_dirs_.resize(robot_.sonars.size());
  sonar_axes_.resize(robot_.sonars.size());
  for (std::size_t i = 0; i < robot_.sonars.size(); ++i)
  {
    const SonarConfig& c = robot_.sonars[i];
    for (int k = 0; k < ARC_POINTS; ++k)
    {
      const double a = c.yaw_rad + 0.5 * c.fov_rad * (2.0 * k / (ARC_POINTS - 1) - 1.0);
      arc_dirs_[i][static_cast<std::size_t>(k)] = Vec2(std::cos(a), std::sin(a));
    }
    sonar_axes_[i] = Vec2(std::cos(c.yaw_rad), std::sin(c.yaw_rad));
  }
  if (params_.temporal.track_still_people)
    free_space_.emplace(FREE_SPACE_CELL_M, FREE_SPACE_HALF_SIZE_M, STILL_PERSON_DEPTH_M,
                        params_.temporal.still_person_seen_free_s, robot_.sonars);
}

std::vector<std::string> FusionCycle::problems(const FusionParams& params, const RobotConfig& robot)
{
  std::vector<ZoneSensors> sensors;
  return problems(params, robot, sensors);
}

std::vector<std::string> FusionCycle::problems(const FusionParams& params, const RobotConfig& robot,
                                               std::vector<ZoneSensors>& sensors)
{
  std::vector<std::string> e = params.validate();
  for (const std::string& s : robot.validate()) e.push_back("robot: " + s);
  if (!e.empty()) return e;  // footprints of invalid geometry would be meaningless
  sensors = buildSensors(params, robot);
  for (std::size_t z = 0; z < sensors.size(); ++z)
  {
    // A zone without a sonar could never be free or occupied, one without a
    // PIR never human: both are configuration mistakes, not run-time states.
    if (sensors[z].sonars.empty()) e.push_back("zones[" + std::to_string(z) + "] is not seen by any sonar");
    if (sensors[z].pirs.empty()) e.push_back("zones[" + std::to_string(z) + "] is not seen by any PIR");
  }
  return e;
}

void FusionCycle::reset()
{
  for (ZoneMemory& m : memory_) m = ZoneMemory{};
  std::fill(pir_since_s_.begin(), pir_since_s_.end(), -std::numeric_limits<double>::infinity());
  std::fill(pir_last_fired_s_.begin(), pir_last_fired_s_.end(), -std::numeric_limits<double>::infinity());
  motion_.clear();
  anchors_.clear();
  if (free_space_) free_space_->clear();
  has_odom_ = false;
  has_last_stamp_ = false;
  last_stamp_s_ = 0.0;
}

FusionOutput FusionCycle::fuse(const SensorFrame& frame)
{
  FusionOutput out;
  fuse(frame, out);
  return out;
}

void FusionCycle::markBlind(double stamp_s, uint32_t seq, FusionOutput& out) const
{
  out.perception.stamp_s = stamp_s;
  out.perception.sensor_seq = seq;
  out.perception.zones.resize(params_.zones.size());
  out.perception.nearest_human = Nearest{};
  out.perception.nearest_obstacle = Nearest{};
  out.zones.resize(params_.zones.size());
  out.diagnostics = FrameDiagnostics{};
  rejectFrame(out);
}

void FusionCycle::rejectFrame(FusionOutput& out) const
{
  const MassFunction vacuous;
  for (std::size_t z = 0; z < params_.zones.size(); ++z)
  {
    ZoneReport& r = out.perception.zones[z];
    r = ZoneReport{};
    copyGeometry(params_.zones[z], r);
    fillBelief(vacuous, 0.0, r);
    r.decision = ZoneClass::UNKNOWN;
    out.zones[z] = ZoneEvidence{};
  }
  out.diagnostics.untrusted_zones = static_cast<int>(params_.zones.size());
  out.perception.trusted = false;
}

void FusionCycle::holdEcho(const SensorFrame& frame, ZoneReport& report, ZoneMemory& mem) const
{
  if (std::isfinite(report.range_m))
  {
    const Vec2 p = report.range_m * Vec2(std::cos(report.bearing_rad), std::sin(report.bearing_rad));
    mem.has_echo = true;
    mem.echo_in_odom = frame.odom_valid;
    // Pose2::toParent with this frame's cos and sin of the yaw.
    const Pose2& o = frame.odom_pose;
    mem.echo_point_m = frame.odom_valid ? Vec2(o.x_m + odom_cos_ * p.x() - odom_sin_ * p.y(),
                                               o.y_m + odom_sin_ * p.x() + odom_cos_ * p.y())
                                        : p;
    mem.echo_s = frame.stamp_s;
    return;
  }
  if (report.decision != ZoneClass::HUMAN || !mem.has_echo || mem.echo_in_odom != frame.odom_valid ||
      !(frame.stamp_s - mem.echo_s <= params_.temporal.echo_hold_s))
    return;
  const Vec2 p = mem.echo_in_odom ? frame.odom_pose.toLocal(mem.echo_point_m) : mem.echo_point_m;
  report.range_m = p.norm();
  report.bearing_rad = std::atan2(p.y(), p.x());
}

void FusionCycle::updateEchoAge(ZoneMemory& mem, double stamp_s, double range_m)
{
  // The zone's echo is one thing since echo_since_s while it stays and does not jump.
  const bool same = std::isfinite(range_m) && std::isfinite(mem.last_range_m) &&
                    std::fabs(range_m - mem.last_range_m) <= NEW_ECHO_MAX_STEP_M;
  if (std::isfinite(range_m) && !same) mem.echo_since_s = stamp_s;
  mem.last_range_m = range_m;
}

bool FusionCycle::newEcho(std::size_t zone, int pir) const
{
  const double margin = params_.pir.new_echo_margin_s;
  return margin > 0.0 && memory_[zone].echo_since_s >= pir_since_s_[static_cast<std::size_t>(pir)] - margin;
}

void FusionCycle::markPlanar()
{
  const std::size_t n = zone_has_echo_.size();
  std::fill(zone_planar_.begin(), zone_planar_.end(), 0);
  std::fill(pir_unplanar_.begin(), pir_unplanar_.end(), 0);
  const double tol = params_.pir.planar_tolerance_m;
  if (!(tol > 0.0) || n < 3) return;  // no zone is planar: pir_unplanar_ is never asked
  // This sonar's row of a per-sonar, per-normal table.
  auto row = [](const std::vector<double>& table, int sonar) {
    return &table[static_cast<std::size_t>(sonar) * PLANAR_NORMALS];
  };
  const std::size_t n_sonars = robot_.sonars.size();
  // Three neighbouring echoes that one straight wall explains (each the
  // nearest hit of that wall within its cone) are that wall.
  for (std::size_t b = 0; b < n; ++b)
  {
    const std::size_t a = (b + n - 1) % n, c = (b + 1) % n;
    const int sa = zone_echo_sonar_[a], sb = zone_echo_sonar_[b], sc = zone_echo_sonar_[c];
    if (sa < 0 || sb < 0 || sc < 0) continue;
    const double ra = zone_echo_range_m_[a], rb = zone_echo_range_m_[b], rc = zone_echo_range_m_[c];
    const double *ca = row(planar_cos_, sa), *cb = row(planar_cos_, sb), *cc = row(planar_cos_, sc);
    const double *na = row(planar_ns_, sa), *nb = row(planar_ns_, sb), *nc = row(planar_ns_, sc);
    const std::size_t triple = (static_cast<std::size_t>(sa) * n_sonars + static_cast<std::size_t>(sb)) * n_sonars +
                               static_cast<std::size_t>(sc);
    for (const uint8_t k : planar_normals_[triple])
    {
      const double d = rb * cb[k] + nb[k];  // the wall n.x = d that sonar b's echo puts there
      if (std::fabs((d - na[k]) / ca[k] - ra) <= tol && std::fabs((d - nc[k]) / cc[k] - rc) <= tol)
      {
        zone_planar_[a] = zone_planar_[b] = zone_planar_[c] = 1;
        break;
      }
    }
  }
  for (std::size_t z = 0; z < n; ++z)
    if (zone_has_echo_[z] && !zone_planar_[z])
      for (const PirFootprint& f : zone_sensors_[z].pirs) ++pir_unplanar_[f.pir];
}

void FusionCycle::updateMoved(std::size_t zone, double stamp_s, double range_m)
{
  ZoneMemory& mem = memory_[zone];
  const MotionCueParams& m = params_.motion;
  if (zone_moving_[zone])
  {
    mem.moved = true;
    mem.moved_range_m = range_m;
    mem.moved_s = stamp_s;
    return;
  }
  if (!mem.moved) return;
  if (std::isfinite(range_m) && std::fabs(range_m - mem.moved_range_m) <= m.hold_range_tolerance_m &&
      stamp_s - mem.moved_s <= m.hold_s && stamp_s >= mem.moved_s)
  {
    zone_moving_[zone] = 1;
    mem.moved_range_m = range_m;  // follow the person
  }
  else
  {
    mem.moved = false;
  }
}

void FusionCycle::updateAnchors(const SensorFrame& frame)
{
  const TemporalParams& t = params_.temporal;
  const Vec2 robot_m = frame.odom_pose.position();
  std::size_t kept = 0;
  for (const StillAnchor& old : anchors_)
  {
    if (frame.stamp_s - old.last_human_s > t.stationary_hold_s) continue;
    StillAnchor a = old;
    // Near the robot a body always meets some sonar's cone: no echo at the
    // anchor there means the person left.
    double range_m = HUGE_VAL;
    for (const Vec2& p : a.arc) range_m = std::min(range_m, (p - robot_m).norm());
    if (a.matched) a.unmatched_frames = 0;
    else if (range_m <= t.still_person_release_range_m) ++a.unmatched_frames;
    a.matched = false;
    if (a.unmatched_frames < t.still_person_release_frames) anchors_[kept++] = a;
  }
  anchors_.resize(kept);
}

FusionCycle::EchoArc FusionCycle::echoArc(int sonar, double range_m, const Pose2& odom_pose) const
{
  const SonarConfig& c = robot_.sonars[static_cast<std::size_t>(sonar)];
  const EchoArc& dirs = arc_dirs_[static_cast<std::size_t>(sonar)];
  const Vec2 t(odom_pose.x_m, odom_pose.y_m);
  EchoArc arc;
  for (std::size_t k = 0; k < dirs.size(); ++k)
  {
    const Vec2 p(c.x_m + range_m * dirs[k].x(), c.y_m + range_m * dirs[k].y());
    arc[k] = t + Vec2(odom_cos_ * p.x() - odom_sin_ * p.y(), odom_sin_ * p.x() + odom_cos_ * p.y());
  }
  return arc;
}

FusionCycle::StillAnchor* FusionCycle::anchorNear(const EchoArc& arc)
{
  StillAnchor* best = nullptr;
  double best_m = params_.temporal.still_person_radius_m;
  for (StillAnchor& a : anchors_)
  {
    const double d = arcDistance(a.arc, arc);
    if (d <= best_m)
    {
      best = &a;
      best_m = d;
    }
  }
  return best;
}

void FusionCycle::recordAnchor(const EchoArc& arc, double stamp_s)
{
  StillAnchor* a = anchorNear(arc);
  if (!a)
  {
    if (anchors_.size() < params_.zones.size())
    {
      anchors_.push_back(StillAnchor{});
      a = &anchors_.back();
    }
    else
    {
      a = &anchors_.front();
      for (StillAnchor& b : anchors_)
        if (b.last_human_s < a->last_human_s) a = &b;
    }
  }
  a->arc = arc;
  a->last_human_s = stamp_s;
  a->unmatched_frames = 0;
  a->matched = true;
}

bool FusionCycle::arrived(const EchoArc& arc, double stamp_s) const
{
  for (const Vec2& p : arc)
    if (!(free_space_->lastFree(p) >= stamp_s - params_.temporal.still_person_seen_free_s)) return false;
  return true;
}

bool FusionCycle::triggeredPirSees(std::size_t zone, const SensorFrame& frame) const
{
  for (const PirFootprint& f : zone_sensors_[zone].pirs)
    if (pir_ok_[f.pir] && frame.pir_triggered[f.pir]) return true;
  return false;
}

ZoneClass FusionCycle::decide(const ZoneEvidence& z, double p_human) const
{
  const DecisionParams& d = params_.decision;
  if (!z.trusted) return ZoneClass::UNKNOWN;
  // Contradicting sensors (typically a triggered PIR against a sonar that sees
  // the zone free: a heat source) are never a confident answer.
  if (z.frame_conflict >= d.conflict_threshold) return ZoneClass::UNKNOWN;
  const MassFunction& m = z.mass;
  if (p_human >= d.human_threshold) return ZoneClass::HUMAN;  // paper step 5
  if (m.belief(OCCUPIED) >= d.occupied_threshold)
  {
    // Occupied but not human enough: "object" needs positive evidence against
    // a human, otherwise (e.g. a person standing still) stay cautious.
    return m.belief(NOT_HUMAN) >= d.not_human_threshold ? ZoneClass::OBJECT : ZoneClass::UNKNOWN;
  }
  if (m.belief(FREE) >= d.free_threshold) return ZoneClass::FREE;
  return ZoneClass::UNKNOWN;
}

void FusionCycle::fuse(const SensorFrame& frame, FusionOutput& out)
{
  const std::size_t n_zones = params_.zones.size();
  const std::size_t n_sonars = robot_.sonars.size();
  const std::size_t n_pirs = robot_.pirs.size();

  out.perception.stamp_s = frame.stamp_s;
  out.perception.sensor_seq = frame.seq;
  out.perception.zones.resize(n_zones);
  out.perception.nearest_human = Nearest{};
  out.perception.nearest_obstacle = Nearest{};
  out.zones.resize(n_zones);
  FrameDiagnostics& diag = out.diagnostics;
  diag = FrameDiagnostics{};

  diag.bad_stamp = !std::isfinite(frame.stamp_s);
  diag.wrong_sonar_count = frame.sonar_range_m.size() != n_sonars ||
                           (!frame.sonar_valid.empty() && frame.sonar_valid.size() != n_sonars);
  diag.wrong_pir_count = frame.pir_triggered.size() != n_pirs ||
                         (!frame.pir_valid.empty() && frame.pir_valid.size() != n_pirs);
  if (diag.bad_stamp || diag.wrong_sonar_count || diag.wrong_pir_count)
  {
    rejectFrame(out);  // memory and last stamp untouched: the next good frame discounts over the gap
    return;
  }
  diag.valid = true;

  // Elapsed time since the last usable frame; a step back means a replayed or
  // restarted source, whose old evidence must not be mixed with the new.
  double dt_s = 0.0;
  if (has_last_stamp_)
  {
    if (frame.stamp_s < last_stamp_s_)
    {
      reset();
      diag.memory_reset = true;
    }
    else
    {
      dt_s = frame.stamp_s - last_stamp_s_;
    }
  }
  has_last_stamp_ = true;
  last_stamp_s_ = frame.stamp_s;

  const bool temporal = params_.temporal.mode == TemporalMode::DISCOUNTED_MEMORY;
  const double memory_alpha = std::exp(-dt_s / params_.temporal.memory_time_constant_s);  // exp(-dt / tau)

  // Step 1: read the sonars.
  for (std::size_t i = 0; i < n_sonars; ++i)
  {
    const bool flag_ok = frame.sonar_valid.empty() || frame.sonar_valid[i] != 0;
    readings_[i] = classifySonar(frame.sonar_range_m[i], flag_ok, robot_.sonars[i]);
    if (readings_[i].kind == SonarReadingKind::FAULT) diag.sonar_fault_mask |= 1u << i;
  }
  motion_.update(frame.stamp_s, frame.odom_valid, frame.odom_pose, readings_);
  const bool track_still = temporal && params_.temporal.track_still_people && frame.odom_valid;
  if (track_still)
  {
    // Anchors and free space are odom positions: after a jump (a reset
    // odometry, a restarted driver) they would mark the wrong places.
    if (has_odom_ && ((frame.odom_pose.position() - last_odom_.position()).norm() > MAX_ODOM_STEP_M ||
                      std::fabs(angleDiff(frame.odom_pose.yaw_rad, last_odom_.yaw_rad)) > MAX_ODOM_TURN_RAD))
    {
      anchors_.clear();
      free_space_->clear();
      diag.odom_jump = true;
    }
    has_odom_ = true;
    last_odom_ = frame.odom_pose;
  }
  if (frame.odom_valid)
  {
    odom_cos_ = std::cos(frame.odom_pose.yaw_rad);
    odom_sin_ = std::sin(frame.odom_pose.yaw_rad);
  }
  // Step 2: read the PIRs.
  for (std::size_t j = 0; j < n_pirs; ++j)
  {
    pir_ok_[j] = frame.pir_valid.empty() || frame.pir_valid[j] != 0;
    if (pir_ok_[j] && frame.pir_triggered[j])
    {
      // A firing that follows a silence (misses of a PIR that keeps seeing someone do not count).
      if (!(frame.stamp_s - pir_last_fired_s_[j] <= NEW_ECHO_PIR_GAP_S)) pir_since_s_[j] = frame.stamp_s;
      pir_last_fired_s_[j] = frame.stamp_s;
    }
    if (!pir_ok_[j]) diag.pir_fault_mask |= 1u << j;
    pir_explained_[j] = 0;
    pir_sees_moving_[j] = 0;
    pir_new_echoes_[j] = 0;
    pir_known_humans_[j] = 0;
  }

  // Nearest echo per zone, and which triggered PIRs an echo can explain.
  for (std::size_t z = 0; z < n_zones; ++z)
  {
    ZoneReport& r = out.perception.zones[z];
    r = ZoneReport{};
    copyGeometry(params_.zones[z], r);
    zone_has_echo_[z] = 0;
    zone_echo_sonar_[z] = -1;
    zone_moving_[z] = 0;
    const bool ask_motion = params_.motion.enabled && triggeredPirSees(z, frame);
    for (const SonarFootprint& f : zone_sensors_[z].sonars)
    {
      const SonarReading& s = readings_[f.sonar];
      if (!echoInFootprint(s, f, params_.sonar)) continue;
      // echoPoint() with the sonar's axis computed once.
      const SonarConfig& so = robot_.sonars[f.sonar];
      const Vec2& axis = sonar_axes_[f.sonar];
      const Vec2 p(so.x_m + s.range_m * axis.x(), so.y_m + s.range_m * axis.y());
      const double range = p.norm();
      zone_has_echo_[z] = 1;
      if (ask_motion && !zone_moving_[z] && motion_.moving(static_cast<std::size_t>(f.sonar)))
        zone_moving_[z] = 1;
      if (range < r.range_m)
      {
        zone_echo_sonar_[z] = f.sonar;
        zone_echo_range_m_[z] = s.range_m;
        r.range_m = range;
        r.bearing_rad = std::atan2(p.y(), p.x());
      }
    }
    updateMoved(z, frame.stamp_s, r.range_m);
    updateEchoAge(memory_[z], frame.stamp_s, r.range_m);
    if (track_still && zone_echo_sonar_[z] >= 0)
      zone_arc_[z] = echoArc(zone_echo_sonar_[z], zone_echo_range_m_[z], frame.odom_pose);
    if (zone_has_echo_[z])
      for (const PirFootprint& f : zone_sensors_[z].pirs)
      {
        ++pir_explained_[f.pir];
        if (zone_moving_[z]) pir_sees_moving_[f.pir] = 1;
        if (newEcho(z, f.pir)) ++pir_new_echoes_[f.pir];
        if (params_.pir.explain_by_known_human && memory_[z].was_human) ++pir_known_humans_[f.pir];
      }
  }
  markPlanar();

  for (std::size_t z = 0; z < n_zones; ++z)
  {
    ZoneReport& report = out.perception.zones[z];
    ZoneEvidence& ze = out.zones[z];
    ze = ZoneEvidence{};
    ZoneMemory& mem = memory_[z];
    sources_.clear();

    for (const SonarFootprint& f : zone_sensors_[z].sonars)
    {
      const SonarReading& s = readings_[f.sonar];
      if (s.kind == SonarReadingKind::FAULT) continue;
      ++ze.sonar_sources;
      sources_.push_back(sonarMass(s, f, params_.sonar));
    }

    // Stationary hold: a person who stopped is invisible to the PIRs, so their
    // silence says nothing here while the echo stays where the person was.
    bool hold = false;
    if (temporal && mem.hold)
    {
      hold = std::isfinite(report.range_m) &&
             std::fabs(report.range_m - mem.hold_range_m) <= params_.temporal.hold_range_tolerance_m &&
             frame.stamp_s - mem.last_human_s <= params_.temporal.stationary_hold_s;
      if (hold) mem.hold_range_m = report.range_m;  // follow a person who shifts slowly
      else mem.hold = false;
    }
    // The same for a person who stopped and whom the robot's motion carried
    // into another zone or range: the echo is still at their anchor. Only
    // something that arrived (its place was seen free) can be such a person;
    // a wall near an anchor cannot.
    const bool echo = zone_echo_sonar_[z] >= 0;
    const bool arrived_here =
        track_still && echo &&
        arrived(echoArc(zone_echo_sonar_[z], zone_echo_range_m_[z] + STILL_PERSON_DEPTH_M, frame.odom_pose),
                frame.stamp_s);
    StillAnchor* const anchor = arrived_here ? anchorNear(zone_arc_[z]) : nullptr;
    const bool still = anchor != nullptr;
    if (anchor) anchor->matched = true;
    hold = hold || still;
    ze.stationary_hold = hold;
    ze.moving_echo = zone_moving_[z] != 0;

    for (const PirFootprint& f : zone_sensors_[z].pirs)
    {
      if (!pir_ok_[f.pir]) continue;
      ++ze.pir_sources;
      if (frame.pir_triggered[f.pir])
      {
        // The warm body is in a zone of this PIR's view that reflects sound;
        // if one of those echoes moved, in a zone whose echo moved; not in a
        // wall (planar); in an echo that came with the firing, if any; else
        // in a person already known in the view (explain_by_known_human).
        if (params_.pir.attribute_to_echo_zones && pir_explained_[f.pir] &&
            (!zone_has_echo_[z] || (pir_sees_moving_[f.pir] && !zone_moving_[z]) ||
             (zone_planar_[z] && pir_unplanar_[f.pir] > 0) ||
             (pir_new_echoes_[f.pir] > 0 && !newEcho(z, f.pir)) ||
             (pir_known_humans_[f.pir] > 0 && !mem.was_human && !newEcho(z, f.pir))))
          continue;
        // Without a moving echo the warm body is in one of the PIR's echo zones,
        // not in each: the evidence is shared among them.
        const bool shared = params_.pir.attribute_to_echo_zones && params_.pir.share_among_echo_zones &&
                            pir_explained_[f.pir] > 1 && !pir_sees_moving_[f.pir];
        const double share = shared ? 1.0 / pir_explained_[f.pir] : 1.0;
        sources_.push_back(pirMass(true, f.coverage * share, params_.pir));
      }
      else if (!hold)
      {
        sources_.push_back(pirMass(false, f.coverage, params_.pir));
      }
    }

    // Step 3: combine this frame's sensors (eq. 1, or Yager).
    const Combination c = combine(sources_.data(), sources_.size(), params_.rule);
    ze.frame_mass = c.mass;
    ze.frame_conflict = c.conflict;  // K
    ze.total_conflict = c.status == CombinationStatus::TOTAL_CONFLICT;
    if (ze.total_conflict) ++diag.total_conflict_zones;
    ze.trusted = !ze.total_conflict && ze.sonar_sources > 0 && ze.pir_sources > 0;

    if (temporal)
    {
      const MassFunction evidence =
          discount(c.mass, conflictReliability(c.conflict, params_.decision.conflict_threshold));
      const Combination t = combine(discount(mem.mass, memory_alpha), evidence, params_.rule);
      ze.memory_conflict = t.conflict;
      // Total conflict with the memory can only follow dt = 0: the newer evidence wins.
      mem.mass = t.ok() ? t.mass : evidence;
      ze.mass = mem.mass;
    }
    else
    {
      ze.mass = c.mass;  // step 6: the next frame starts from ignorance
    }

    // Steps 4 and 5: probability of a human and the decision.
    fillBelief(ze.mass, ze.frame_conflict, report);
    const ZoneClass evidence_decision = decide(ze, report.p_human);
    report.decision = evidence_decision;
    if (still && evidence_decision != ZoneClass::HUMAN && evidence_decision != ZoneClass::FREE && ze.trusted &&
        ze.frame_conflict < params_.decision.conflict_threshold)
    {
      report.decision = ZoneClass::HUMAN;
      report.still_person = true;
    }
    if (arrived_here && evidence_decision == ZoneClass::HUMAN)
      recordAnchor(zone_arc_[z], frame.stamp_s);
    if (!ze.trusted) ++diag.untrusted_zones;

    // The holds run from evidence, not from their own decisions.
    if (temporal && evidence_decision == ZoneClass::HUMAN && std::isfinite(report.range_m) &&
        params_.temporal.stationary_hold_s > 0.0)
    {
      mem.hold = true;
      mem.hold_range_m = report.range_m;
      mem.last_human_s = frame.stamp_s;
    }

    report.planar = zone_planar_[z] != 0;
    report.arrived = arrived_here;
    if (params_.temporal.echo_hold_s > 0.0) holdEcho(frame, report, mem);
    mem.was_human = report.decision == ZoneClass::HUMAN && zone_has_echo_[z];
    if (report.decision == ZoneClass::HUMAN)
      keepNearest(report, params_.zones[z], out.perception.nearest_human);
    else if (report.decision == ZoneClass::OBJECT ||
             (report.decision == ZoneClass::UNKNOWN && std::isfinite(report.range_m)))
      keepNearest(report, params_.zones[z], out.perception.nearest_obstacle);
  }

  if (track_still)
  {
    updateAnchors(frame);
    free_space_->mark(frame.odom_pose, readings_, frame.stamp_s);
  }
  out.perception.trusted = diag.untrusted_zones <= params_.max_untrusted_zones;
}

}  // namespace hfr::evidence
