# The paper's comparison (RL, IRL, and both with contextual affordances) repeated with
# three learners: SARSA (the paper's), Expected SARSA and SARSA(lambda) (lambda 0.9,
# replacing traces: the plugin's defaults), each with alpha 0.3, gamma 0.9, epsilon 0.1
# (docs/learners.md). Advice as in rl_vs_irl.yaml: the oracle on 30% of the decisions,
# perfect delivery, theta_min 0. 100 agents x 500 episodes per point, 12 points.
#
# Affordances: affordance_oracle (the environment's own model) at eta 0.5, not the
# paper's trained network (affordances.yaml). The network predicts all 371 outcomes of
# the cleaning table exactly (docs/affordance.md), so its verdicts are the
# oracle's; the oracle needs no training or cache, which keeps this file at about a
# second. eta 0.5 is the middle of the paper's sweep, where affordances neither do
# nothing nor decide everything (at eta 1 every learner reaches about 0.85).
name: learners
description: SARSA, Expected SARSA and SARSA(lambda) on the cleaning table; RL and IRL, with and without contextual affordances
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
affordance:
  plugin: affordance_oracle
  eta: 0.5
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
  learner.plugin: [sarsa, expected_sarsa, sarsa_lambda]
# At every learner: what advice buys, and what affordances add with and without it
# (comparisons.csv; one replicate, so the interval is over agents).
compare:
  advice: [irl, rl]
  affordances_help_rl: [rl_affordances, rl]
  affordances_help_irl: [irl_affordances, irl]
