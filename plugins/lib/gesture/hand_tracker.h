// The depth hand tracker: from a depth recording, the 3D trajectory of the gesturing
// hand relative to the body, which is what the gesture recogniser's motion features
// need (after Parisi et al., HandSOM 2014, who tracked the hand in depth video the same
// way: segment the person, find the torso, take the hand as the body's extremity).
//
// Per frame: the person is the largest edge-free region of human size (so a wall
// behind is left out), grown to every pixel in a depth band around it; the torso centre
// is the centroid of the silhouette's thickest part (distance transform) moved half a
// trunk depth behind its surface, and, where the head's top is seen, under the head's
// crown (an arm held against the trunk shifts the trunk's silhouette, not the head). The
// hand is the gesturing arm's free end among the body points out of the trunk (an
// elliptic cylinder as wide as the trunk; head and legs left out): the point that is
// farthest out of the trunk, from the shoulder and from the torso centre over the body's
// surface together. That covers a hand out to the side or raised, a hand reaching
// towards the sensor in front of the torso (the nearest point, far out of the trunk's
// depth), an arm raised beside the head and a hand folded back in front of the chest;
// the hand may cross the body's midline in front of it. Over the whole recording, the
// side whose arm end moves more is the gesturing hand's.
//
// Limits: a hand held against the body (not 20 cm in front of it) is not told from the
// body, and the elbow is taken for it; a person turned more than about 20 degrees away
// from the sensor has an outstretched arm behind the depth band; parts outside the image
// are not seen (at 320x240 and fx = 285, the view is +-22.8 degrees vertically: a hand
// raised over the head leaves it nearer than about 2.3 m).
#pragma once

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "depth.h"

namespace irl::gesture {

/// The tracker's parameters; the defaults suit a person 2 to 3.6 m from the sensor (tested).
struct HandTrackerOptions {
  double band_front_m = 1.2;        ///< the person: pixels up to this far in front of the trunk ...
  double band_back_m = 0.35;        ///< ... and this far behind it
  int min_person_pixels = 300;      ///< smaller regions are not a person
  double trunk_half_depth_m = 0.1;  ///< the torso centre lies this far behind the trunk's surface
  double hand_radius_m = 0.08;      ///< body points this near the hand's tip make the hand
  double hand_depth_m = 0.03;       ///< the palm centre lies this far behind the hand's surface
  double min_extension = 1.0;       ///< out of the trunk: this many trunk radii from its axis
  double smoothing = 0;             ///< weight of the previous hand position (exponential), [0, 1)
};

/// The tracker's answer for one frame.
struct HandFrame {
  bool person = false;  ///< a person was found
  bool found = false;   ///< ... and the gesturing hand (otherwise hold the last value)
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();         ///< palm centre, sensor coordinates, m
  Eigen::Vector3d relative = Eigen::Vector3d::Zero();     ///< hand - body_centre, metres
  Eigen::Vector3d body_centre = Eigen::Vector3d::Zero();  ///< the torso centre, sensor coordinates
  /// The silhouette's trunk width, metres: about the shoulder width, more with arms held
  /// at the trunk's sides.
  double body_scale = 0;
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
