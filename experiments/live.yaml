# Teach it yourself (irl live, docs/live.md): one SARSA agent on the cleaning table,
# with contextual affordances (eta 1), advised by a person through the page, by
# voice (speech_docks) and keys, fused by the paper's rule and accepted above
# theta_min 0.25. The agent asks on 30% of its decisions, as the paper's trainer
# advised, and waits up to 3 s for an answer; advice may also be given unprompted.
name: live
description: a person advises a SARSA agent on the cleaning table by voice and keys
seed: 2018
include:
  - configs/cleaning_table.yaml
  - configs/learners/sarsa.yaml
  - configs/affordance_mlp.yaml
  - configs/feedback/live.yaml
run:
  agents: 1
  episodes: 50
  max_steps: 100
trainer:
  plugin: oracle
affordance:
  eta: 1.0
feedback:
  probability: 0.3
  theta_min: 0.25
live:
  ask: probability
  advice_window: 3
  fusion_window: 1.0
  pace: 2
