# Affordance availability (docs/method.md section 5): for eta in {0.3, 0.5, 0.8, 1.0}, RL and
# IRL without and with contextual affordances (the network of configs/
# affordance_mlp.yaml). IRL advice is multi-modal (recorded speech and gestures,
# integrated), accepted above theta_min 0.25 as in the paper. 100 agents x 500
# episodes per point.
name: affordances
description: SARSA on the cleaning table; RL and IRL, with and without contextual affordances
seed: 2018
include:
  - configs/cleaning_table.yaml
  - configs/learners/sarsa.yaml
  - configs/affordance_mlp.yaml
  - configs/feedback/recorded.yaml
run:
  agents: 100
  episodes: 500
  replicates: 20  # each its own draw of the banks' speakers and subjects (docs/statistics.md, Replicates)
trainer:
  plugin: oracle
feedback:
  probability: 0.3
  theta_min: 0.25
conditions:
  rl:
    feedback.probability: 0.0
    affordance: {plugin: none}
  irl:
    affordance: {plugin: none}
  rl_affordances:
    feedback.probability: 0.0
  irl_affordances: {}
sweep:
  affordance.eta: [0.3, 0.5, 0.8, 1.0]
# The paper's claims as comparisons, at every eta (comparisons.csv; docs/statistics.md):
# the return of the first condition minus the second's, paired within a replicate.
compare:
  affordances_help_irl: [irl_affordances, irl]
  affordances_help_rl: [rl_affordances, rl]
  advice_with_affordances: [irl_affordances, rl_affordances]
