/// @file markers.h
/// RViz markers of the cores' results (all in the header's frame).
#pragma once

#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/control/vpf_controller.h"

#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

namespace hfr {

/// One filled annular sector per zone (namespace "zones", id = zone index),
/// coloured by decision: HUMAN red, OBJECT grey, FREE green, UNKNOWN yellow,
/// with alpha growing with p_human; plus a sphere at each nearest echo
/// (namespace "echoes"). Untrusted perception draws every zone UNKNOWN.
void zoneMarkers(const Perception& perception, const std_msgs::Header& header,
                 visualization_msgs::MarkerArray& markers);

/// One arrow per VPF term from the base_link origin (namespace "vpf", 1 m per
/// m/s): V_a blue, V_rep grey, V_rephuman red, V_rot/V_roth orange, escape
/// purple, V_sum black. Zero terms are deleted.
void vpfMarkers(const control::VpfTerms& terms, const std_msgs::Header& header,
                visualization_msgs::MarkerArray& markers);

/// Marker slots of walkerMarkers(): tracks beyond these are not drawn.
constexpr int MAX_WALKER_MARKERS = 8;

/// The walker tracker's people (namespace "walkers", in the header's frame,
/// the tracker's odom, where its last update put them: the frame before the
/// command's), appended to @p markers: per track a disc of
/// @p body_radius_m, magenta when the dodge believes it
/// (WalkerTracker::confident), grey otherwise, and for a believed one an
/// arrow of its velocity (1 m per m/s); ids 2k and 2k + 1 for slot k. Unused
/// slots are deleted: a DELETEALL would also clear the fusion's and the VPF
/// terms' markers on the same topic.
void walkerMarkers(const control::WalkerTracker& tracker, double body_radius_m, const std_msgs::Header& header,
                   visualization_msgs::MarkerArray& markers);

}  // namespace hfr
