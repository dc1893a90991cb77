# The calibration map (docs/claims_map.md): how informative the confidence is. Both
# modalities alike: accuracy 0.5 to 1.0, mistakes uniform; the confidence of a right
# answer Beta with mean 0.7 and standard deviation 0.15, that of a wrong answer with the
# same deviation and a mean `wrong_mean` from 0.7 (the same: confidence says nothing
# about correctness) down to 0.2.
name: claims_calibration
description: the paper's findings over accuracy and the confidence gap of right and wrong answers
include:
  - conditions.yaml
feedback:
  modalities:
    speech:
      recognizer: {confidence_right_mean: 0.7, confidence_right_sd: 0.15, confidence_wrong_sd: 0.15}
    gestures:
      recognizer: {confidence_right_mean: 0.7, confidence_right_sd: 0.15, confidence_wrong_sd: 0.15}
sweep:
  accuracy:
    feedback.modalities.speech.recognizer.accuracy: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
    feedback.modalities.gestures.recognizer.accuracy: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  wrong_mean:
    feedback.modalities.speech.recognizer.confidence_wrong_mean: [0.7, 0.6, 0.5, 0.4, 0.3, 0.2]
    feedback.modalities.gestures.recognizer.confidence_wrong_mean: [0.7, 0.6, 0.5, 0.4, 0.3, 0.2]
