// The depth hand tracker: from a depth recording, the 3D trajectory of the gesturing
// hand relative to the body, which is what the gesture recogniser's motion features
// need (after Parisi et al., HandSOM 2014, who tracked the hand in depth video the same
// way: segment the person, find the torso, take the hand as the body's extremity).
//
// Per frame: the person is the largest edge-free region of human size (so a wall or a
// floor behind is left out), grown to every pixel in a depth band around it; the torso
// centre is the centroid of the silhouette's thickest part (distance transform), moved
// half a trunk depth behind the trunk's surface; every body point gets its distance
// from the trunk (an elliptic cylinder, as wide as the silhouette's trunk, head and
// legs left out), and the farthest point on each side of the body is that side's hand
// candidate. That point may be the extremity in the image (a hand out to the side or
// raised) or the point nearest the sensor (a hand reaching forwards in front of the
// torso): the same distance covers both. Over the whole recording the side whose
// candidate moves more is the gesturing hand.
#pragma once

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "depth.h"

namespace irl::gesture {

/// The tracker's parameters; the defaults suit a person 1 to 4 m from the sensor.
struct HandTrackerOptions {
  double band_front_m = 1.2;        ///< the person: pixels up to this far in front of the trunk ...
  double band_back_m = 0.35;        ///< ... and this far behind it
  int min_person_pixels = 300;      ///< smaller regions are not a person
  double trunk_half_depth_m = 0.1;  ///< the torso centre lies this far behind the trunk's surface
  double hand_radius_m = 0.08;      ///< body points this near the hand's tip make the hand
  double hand_depth_m = 0.03;       ///< the palm centre lies this far behind the hand's surface
  double min_extension = 1.0;       ///< a hand is found this many trunk radii from the trunk axis
  double smoothing = 0;             ///< weight of the previous hand position (exponential), [0, 1)
};

/// The tracker's answer for one frame.
struct HandFrame {
  bool person = false;  ///< a person was found
  bool found = false;   ///< ... and the gesturing hand (otherwise hold the last value)
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();         ///< palm centre, sensor coordinates, m
  Eigen::Vector3d relative = Eigen::Vector3d::Zero();     ///< hand - body_centre, metres
  Eigen::Vector3d body_centre = Eigen::Vector3d::Zero();  ///< the torso centre, sensor coordinates
  double body_scale = 0;  ///< width of the silhouette's trunk (about the shoulder width), m
};

struct HandTrack {
  std::vector<HandFrame> frames;  ///< one per frame of the recording
  double body_scale = 0;          ///< median of the frames' body_scale, metres
  /// Which side of the image the gesturing hand is on: -1 the left (a person facing the
  /// sensor: their right hand), +1 the right.
  int image_side = 0;
};

/// Tracks the gesturing hand through `recording`. A recording without frames, or in which
/// no hand is found in any frame, is std::invalid_argument naming `folder` (where the
/// recording was read from; used in messages only).
HandTrack track_hand(const DepthRecording& recording, const std::filesystem::path& folder = {},
                     const HandTrackerOptions& options = {});

}  // namespace irl::gesture
