name: rl_vs_irl
seed: 2018
include:
  - configs/cleaning_table.yaml
  - configs/learners/sarsa.yaml
run: {agents: 100, episodes: 500, max_steps: 100}
trainer: {plugin: oracle, consistency: 1.0}
feedback: {probability: 0.3, theta_min: 0.0, delivery: perfect}
conditions:
  rl: {feedback.probability: 0.0}
  irl: {feedback.probability: 0.3}
