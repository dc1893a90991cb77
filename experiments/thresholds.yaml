# The threshold experiment (docs/method.md section 5): autonomous RL, and IRL with multi-modal
# feedback (recorded speech and gestures, integrated) accepted when its confidence
# exceeds theta_min, for theta_min in {0, 0.25, 0.5, 0.75}. 100 agents x 500 episodes.
name: thresholds
description: SARSA on the cleaning table; multi-modal advice accepted above theta_min
seed: 2018
include:
  - configs/cleaning_table.yaml
  - configs/learners/sarsa.yaml
  - configs/feedback/recorded.yaml
run:
  agents: 100
  episodes: 500
  replicates: 20  # each its own draw of the banks' speakers and subjects (docs/statistics.md, Replicates)
trainer:
  plugin: oracle
feedback:
  probability: 0.3
conditions:
  rl: {feedback.probability: 0.0}
  irl_theta_0: {feedback.theta_min: 0.0}
  irl_theta_0_25: {feedback.theta_min: 0.25}
  irl_theta_0_5: {feedback.theta_min: 0.5}
  irl_theta_0_75: {feedback.theta_min: 0.75}
# The paper's claims as comparisons (comparisons.csv; docs/statistics.md): the return of
# the first condition minus the second's, paired within a replicate.
compare:
  advice_helps: [irl_theta_0_25, rl]
  theta_0_25_vs_0: [irl_theta_0_25, irl_theta_0]
  theta_0_5_vs_0: [irl_theta_0_5, irl_theta_0]
  theta_0_75_vs_0: [irl_theta_0_75, irl_theta_0]
  theta_0_25_vs_0_75: [irl_theta_0_25, irl_theta_0_75]
