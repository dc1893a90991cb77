// The seven advice gestures, one per action of the cleaning-table environment, as
// paths of the gesturing hand in the body frame (subject.h), from rest back to rest.
// Directions are the sensor's (x to the right as seen from the sensor, y up, z away
// from it; a trainer facing the sensor has their front at -z):
//   go_left   the hand points or sweeps towards -x (either hand; across the body if it
//             is the hand on the +x side);
//   go_right  the same towards +x;
//   go_home   beckoning at chest height: two or three small strokes towards the body (+z);
//   grasp     a reach forward (-z) at table height, below the shoulder, a pause, a pull back;
//   place     a downward push (-y) in front of the body;
//   wipe      two to four horizontal back-and-forth strokes along x at table height;
//   abort     the hand raised above the head, waving (two to four waves along x).
// And motion that is no command (the manifest's class `none`), what a person in front
// of the camera does without advising:
//   idle      the hand drifting a few centimetres about its rest position;
//   talk      the hand in front of the belly or chest, small strokes in any direction;
//   scratch   the hand to the side of the head, a few small rubs;
//   cross     the hand to the other shoulder (arms folded), held;
//   reach     a slow reach out and up to the side for something on a shelf, held;
//   wander    the hand through two to four random points within reach.
// The bank tool's default motions of none are the first four; reach and wander are
// kept for measuring rejection of motion the recogniser was not trained to refuse.
#pragma once

#include <array>
#include <string_view>

#include "hand_path.h"
#include "irl/rng.h"
#include "subject.h"

namespace irl::gesture::synth {

enum class Gesture {
  go_left, go_right, go_home, grasp, place, wipe, abort,  // the advice classes
  idle, talk, scratch, cross, reach, wander               // motion of none
};
/// The advice classes: the first kGestures.
inline constexpr int kGestures = 7;
inline constexpr int kMotions = 13;

/// Every motion's name; the first kGestures are the advice classes, in the
/// environment's action order.
inline constexpr std::array<std::string_view, kMotions> kMotionNames = {
    "go_left", "go_right", "go_home", "grasp", "place", "wipe", "abort",
    "idle",    "talk",     "scratch", "cross", "reach", "wander"};
inline constexpr std::array<std::string_view, kGestures> kGestureNames = {
    "go_left", "go_right", "go_home", "grasp", "place", "wipe", "abort"};

/// True for the advice classes, false for motion of none.
constexpr bool is_command(Gesture g) { return static_cast<int>(g) < kGestures; }
/// The motion's name ("go_left", "idle").
constexpr std::string_view motion_name(Gesture g) {
  return kMotionNames[static_cast<std::size_t>(g)];
}
/// Its class in a manifest: the advice class, or none.
constexpr std::string_view class_name(Gesture g) { return is_command(g) ? motion_name(g) : "none"; }

/// The gesturing hand's path for one take: it starts and ends at the rest position;
/// its strokes last their nominal durations divided by `tempo`, each jittered by up to
/// 15%; the via points vary with the subject's size and amplitude and from take to take.
HandPath plan_gesture(Gesture gesture, const Subject& subject, double tempo, Rng& rng);

}  // namespace irl::gesture::synth
