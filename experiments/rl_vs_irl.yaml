# Autonomous RL against interactive RL with a perfect trainer: the oracle advises
# the optimal action with probability 0.3 per decision and the advice always
# arrives (delivery: perfect). 100 agents x 500 episodes per condition.
name: rl_vs_irl
description: SARSA on the cleaning table, without and with oracle advice
seed: 2018
include:
  - configs/cleaning_table.yaml
  - configs/learners/sarsa.yaml
run:
  agents: 100
  episodes: 500
  max_steps: 100
trainer:
  plugin: oracle
  consistency: 1.0
feedback:
  probability: 0.3
  theta_min: 0.0
  delivery: perfect
conditions:
  rl:
    feedback.probability: 0.0
  irl:
    feedback.probability: 0.3
