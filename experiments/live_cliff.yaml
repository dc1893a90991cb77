# Teach it yourself on another environment (irl live, docs/live.md): one SARSA agent
# walks along the cliff of Sutton and Barto's example 6.6 (the cliff a failed state,
# so that contextual affordances, eta 1, learn to keep the agent out of it), advised
# by a person through the page's keys: 1 up, 2 down, 3 left, 4 right. The page draws
# the grid through the environment's view. The agent asks on 30% of its decisions and
# waits up to 3 s for an answer; advice may also be given unprompted.
name: live_cliff
description: a person advises a SARSA agent on cliff walking by keys
seed: 2018
include:
  - configs/affordance_mlp.yaml
run:
  agents: 1
  episodes: 30
  max_steps: 200
environment:
  plugin: cliff_walking
  cliff_fails: true
learner:
  plugin: sarsa
  alpha: 0.5
  gamma: 1.0
  epsilon: 0.1
trainer:
  plugin: oracle
affordance:
  eta: 1.0
feedback:
  delivery: live
  probability: 0.3
  theta_min: 0.25
  integration: {plugin: unimodal}
  modalities:
    keyboard: {source: keys}
live:
  ask: probability
  advice_window: 3
  fusion_window: 1.0
  pace: 4
