// MediaPipe Pose's 33 world landmarks -> the 15 joints of the skeleton CSV format
// (plugins/lib/gesture/skeleton.h; conventions in docs/gestures.md). Plain script for the
// page (window.irlPoseSkeleton) and a CommonJS module for the node tests.
//
// Axes. MediaPipe's world landmarks are metres, origin between the hips, x towards the
// image's right, y down, z away from the camera (smaller: closer), for an unmirrored
// image (selfieMode false). The skeleton format is metres in sensor coordinates: x to
// the right as seen from the sensor, y up, z away from the sensor. So x and z keep
// their sign and y flips. A person facing the camera has their own right hand on the
// image's left: at -x, as in the gesture banks, where go_left points towards -x.
// MediaPipe's LEFT_* landmarks are the person's own left, as are the format's left_*.
//
// World landmarks carry no distance from the camera: the hips' centre is placed at a
// nominal (0, -0.3, 2.5) m (a person 2.5 m in front of a sensor 1.2 m above the floor).
// The recogniser's features are relative to the torso, so this placement is cosmetic.
"use strict";

(function (root) {
  const JOINTS = ["head", "neck", "torso", "left_shoulder", "left_elbow", "left_hand",
    "right_shoulder", "right_elbow", "right_hand", "left_hip", "left_knee", "left_foot",
    "right_hip", "right_knee", "right_foot"];

  // Landmark indices (MediaPipe's POSE_LANDMARKS, pose.js of @mediapipe/pose).
  const L = {
    LEFT_EAR: 7, RIGHT_EAR: 8, LEFT_SHOULDER: 11, RIGHT_SHOULDER: 12, LEFT_ELBOW: 13,
    RIGHT_ELBOW: 14, LEFT_WRIST: 15, RIGHT_WRIST: 16, LEFT_PINKY: 17, RIGHT_PINKY: 18,
    LEFT_INDEX: 19, RIGHT_INDEX: 20, LEFT_HIP: 23, RIGHT_HIP: 24, LEFT_KNEE: 25,
    RIGHT_KNEE: 26, LEFT_HEEL: 29, RIGHT_HEEL: 30, LEFT_FOOT_INDEX: 31, RIGHT_FOOT_INDEX: 32,
  };

  // Each joint is the mean of these landmarks: the head's centre between the ears, the
  // neck between the shoulders, the torso between shoulders and hips, a hand at the palm
  // (wrist, index and pinky knuckles) where a skeleton tracker puts it, a foot between
  // heel and toes.
  const SOURCES = [
    [L.LEFT_EAR, L.RIGHT_EAR],
    [L.LEFT_SHOULDER, L.RIGHT_SHOULDER],
    [L.LEFT_SHOULDER, L.RIGHT_SHOULDER, L.LEFT_HIP, L.RIGHT_HIP],
    [L.LEFT_SHOULDER], [L.LEFT_ELBOW], [L.LEFT_WRIST, L.LEFT_INDEX, L.LEFT_PINKY],
    [L.RIGHT_SHOULDER], [L.RIGHT_ELBOW], [L.RIGHT_WRIST, L.RIGHT_INDEX, L.RIGHT_PINKY],
    [L.LEFT_HIP], [L.LEFT_KNEE], [L.LEFT_HEEL, L.LEFT_FOOT_INDEX],
    [L.RIGHT_HIP], [L.RIGHT_KNEE], [L.RIGHT_HEEL, L.RIGHT_FOOT_INDEX],
  ];

  const PLACEMENT = [0, -0.3, 2.5];
  // Below this visibility a landmark counts as not tracked (its position is a guess).
  const MIN_VISIBILITY = 0.3;

  function finite(x) { return typeof x === "number" && Number.isFinite(x); }

  // The 15 joints as a flat array of 60 numbers (x, y, z, confidence per joint, in the
  // format's joint order), from one frame's world landmarks (33 of {x, y, z, visibility}).
  // A joint's confidence is the smallest visibility of its landmarks, 0 (and the
  // position 0, 0, 0) when one is missing, not finite or less visible than 0.3; no
  // landmarks at all (no person) gives every joint confidence 0.
  function skeletonFromWorldLandmarks(landmarks) {
    const out = new Array(JOINTS.length * 4).fill(0);
    if (!Array.isArray(landmarks) || landmarks.length < 33) return out;
    for (let j = 0; j < SOURCES.length; ++j) {
      let x = 0, y = 0, z = 0, c = 1;
      for (const i of SOURCES[j]) {
        const p = landmarks[i];
        const v = p && p.visibility === undefined ? 1 : p && p.visibility;
        if (!p || !finite(p.x) || !finite(p.y) || !finite(p.z) || !finite(v) || v < MIN_VISIBILITY) {
          c = 0;
          break;
        }
        x += p.x; y += p.y; z += p.z;
        c = Math.min(c, v);
      }
      if (c <= 0) continue;
      const n = SOURCES[j].length;
      out[4 * j] = round(PLACEMENT[0] + x / n);
      out[4 * j + 1] = round(PLACEMENT[1] - y / n);
      out[4 * j + 2] = round(PLACEMENT[2] + z / n);
      out[4 * j + 3] = Math.round(Math.min(1, c) * 1000) / 1000;
    }
    return out;
  }

  // Millimetres, as the CSV format keeps them: a frame message stays under 1 kB.
  function round(v) { return Math.round(v * 1000) / 1000; }

  // The inverse, for the tests and the injected streams: world landmarks (33) that map to
  // the given joints (a flat array of 60 as above). Every landmark of a joint gets the
  // joint's position, which keeps the means exact except for head, neck and torso,
  // which come out as what their landmarks give.
  function worldLandmarksFromSkeleton(joints) {
    const lm = Array.from({ length: 33 }, () => ({ x: 0, y: 0, z: 0, visibility: 0 }));
    const set = (i, j) => {
      lm[i] = {
        x: joints[4 * j] - PLACEMENT[0], y: -(joints[4 * j + 1] - PLACEMENT[1]),
        z: joints[4 * j + 2] - PLACEMENT[2], visibility: joints[4 * j + 3] > 0 ? 1 : 0,
      };
    };
    for (let j = 3; j < SOURCES.length; ++j) for (const i of SOURCES[j]) set(i, j);
    set(L.LEFT_EAR, 0);
    set(L.RIGHT_EAR, 0);
    return lm;
  }

  const api = { JOINTS, LANDMARKS: L, PLACEMENT, MIN_VISIBILITY, skeletonFromWorldLandmarks,
    worldLandmarksFromSkeleton };
  if (typeof module !== "undefined" && module.exports) module.exports = api;
  else root.irlPoseSkeleton = api;
})(typeof window !== "undefined" ? window : globalThis);
