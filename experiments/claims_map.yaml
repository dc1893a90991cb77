# Where the paper's findings hold (docs/claims_map.md): the paper's threshold, modality and
# affordance comparisons in every cell of two maps of simulated recognisers
# (simulated_recognizer, docs/recognizers.md) over the default banks' recordings:
#   claims_map/accuracy.yaml     speech accuracy x gesture accuracy, the confidences as
#                                measured for the real recognisers;
#   claims_map/calibration.yaml  accuracy (both modalities) x how far the confidence of
#                                a wrong answer lies below that of a right one.
# `irl run experiments/claims_map.yaml`, then `tools/report results`: a heatmap per
# finding and a table of the cells where it holds.
description: the paper's findings over recogniser accuracy and calibration
experiments:
  - claims_map/accuracy.yaml
  - claims_map/calibration.yaml
