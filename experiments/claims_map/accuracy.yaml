# The accuracy map (docs/claims_map.md): speech accuracy x gesture accuracy, 0.5 to 1.0,
# mistakes uniform over the other classes, no unanswered recordings, and each
# modality's confidence of right and of wrong answers as measured for its real
# recogniser on the default bank (`irl recognizer eval configs/speech/eval_docks.yaml`
# and `configs/gestures/eval_skeleton.yaml`, simulated.yaml, 2026-12-22: speech_docks
# right 0.577 +- 0.266, wrong 0.313 +- 0.219; gesture_gwr right 0.960 +- 0.115, wrong
# 0.667 +- 0.163).
name: claims_accuracy
description: the paper's findings over speech and gesture accuracy, confidences as measured
include:
  - conditions.yaml
feedback:
  modalities:
    speech:
      recognizer:
        confidence_right_mean: 0.577
        confidence_right_sd: 0.266
        confidence_wrong_mean: 0.313
        confidence_wrong_sd: 0.219
    gestures:
      recognizer:
        confidence_right_mean: 0.960
        confidence_right_sd: 0.115
        confidence_wrong_mean: 0.667
        confidence_wrong_sd: 0.163
sweep:  # an axis of one key each, for short point names: speech=0.7+gestures=0.9
  speech: {feedback.modalities.speech.recognizer.accuracy: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]}
  gestures: {feedback.modalities.gestures.recognizer.accuracy: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]}
