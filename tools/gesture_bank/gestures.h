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
#pragma once

#include <array>
#include <string_view>

#include "hand_path.h"
#include "irl/rng.h"
#include "subject.h"

namespace irl::gesture::synth {

enum class Gesture { go_left, go_right, go_home, grasp, place, wipe, abort };
inline constexpr int kGestures = 7;

/// The advice classes, in the environment's action order.
inline constexpr std::array<std::string_view, kGestures> kGestureNames = {
    "go_left", "go_right", "go_home", "grasp", "place", "wipe", "abort"};

/// The gesturing hand's path for one take: it starts and ends at the rest position;
/// its strokes last their nominal durations divided by `tempo`, each jittered by up to
/// 15%; the via points vary with the subject's size and amplitude and from take to take.
HandPath plan_gesture(Gesture gesture, const Subject& subject, double tempo, Rng& rng);

}  // namespace irl::gesture::synth
