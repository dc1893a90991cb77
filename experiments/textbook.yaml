# Sutton and Barto (2018): cliff walking (example 6.6, figure 6.4) with SARSA and
# Q-learning, the windy gridworld (example 6.5, figure 6.3) with SARSA, and beyond
# the book, cliff walking with the cliff as a failed state, without and with
# contextual affordances. alpha 0.5, epsilon 0.1, undiscounted, 100 agents.
name: textbook
seed: 1998
run:
  agents: 100
  episodes: 500
  max_steps: 100000
environment:
  plugin: cliff_walking
learner:
  plugin: sarsa
  alpha: 0.5
  gamma: 1.0
  epsilon: 0.1
feedback:
  probability: 0.0
affordance:
  plugin: none
conditions:
  cliff_sarsa: {}
  cliff_q_learning:
    learner.plugin: q_learning
  windy_sarsa:
    environment: {plugin: windy_gridworld}
    run.episodes: 170
  cliff_fails_rl:
    environment.cliff_fails: true
  cliff_fails_affordances_eta_0_3:
    environment.cliff_fails: true
    affordance: {plugin: affordance_mlp, eta: 0.3}
  cliff_fails_affordances_eta_1:
    environment.cliff_fails: true
    affordance: {plugin: affordance_mlp, eta: 1.0}
