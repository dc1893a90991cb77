# experiments/thresholds.yaml under the paper's protocol (experiments/paper_protocol.yaml):
# its points and comparisons, one teacher per replicate (configs/feedback/teacher.yaml),
# 10 replicates, so that each speaker and subject of the banks teaches once.
name: thresholds_teacher
description: SARSA on the cleaning table; one teacher's multi-modal advice accepted above theta_min
include:
  - experiments/thresholds.yaml
  - configs/feedback/teacher.yaml
run:
  replicates: 10  # each its own teacher (docs/feedback.md, "The teacher split")
