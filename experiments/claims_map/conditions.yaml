# What every cell of the claims maps runs (docs/claims_map.md): the paper's setting
# (SARSA on the cleaning table, advice with probability 0.3 from the oracle trainer,
# recorded speech and gestures fused by the paper's rule) with both recognisers
# simulated, and the paper's comparisons. The banks are virtual recordings shaped like
# the default banks (10 speakers or subjects, 4 of them train; 15 takes per class of a
# speaker, as the speech bank's 5 sentences x 3 noise levels, and 4 of a subject), so
# that a replicate's test split holds as many recordings per class as in the paper's
# experiments, and the map is the same on every release (no speech synthesis in it):
#   tools/make_virtual_bank --out banks/virtual_speech --takes 15
#   tools/make_virtual_bank --out banks/virtual_gestures --takes 4
seed: 2018
include:
  - ../../configs/cleaning_table.yaml
  - ../../configs/learners/sarsa.yaml
  - ../../configs/affordance_mlp.yaml
  - ../../configs/feedback/recorded.yaml
run:
  agents: 100
  episodes: 500
  replicates: 10  # each its own draw of the banks' speakers and subjects
trainer:
  plugin: oracle
feedback:
  probability: 0.3
  theta_min: 0.25
  modalities:
    speech:
      recognizer: {plugin: simulated_recognizer, mistakes: uniform, seed: 1}
      bank: banks/virtual_speech/manifest.csv
    gestures:
      recognizer: {plugin: simulated_recognizer, mistakes: uniform, seed: 2}
      bank: banks/virtual_gestures/manifest.csv
affordance:
  plugin: none
conditions:
  rl: {feedback.probability: 0.0}
  irl_theta_0: {feedback.theta_min: 0.0}
  multimodal: {}
  irl_theta_0_75: {feedback.theta_min: 0.75}
  speech: {feedback.integration: {plugin: unimodal, modality: speech}}
  gestures: {feedback.integration: {plugin: unimodal, modality: gestures}}
  rl_affordances_0_3: {feedback.probability: 0.0, affordance: {plugin: affordance_mlp, eta: 0.3}}
  rl_affordances_0_5: {feedback.probability: 0.0, affordance: {plugin: affordance_mlp, eta: 0.5}}
  irl_affordances_0_3: {affordance: {plugin: affordance_mlp, eta: 0.3}}
  irl_affordances_0_5: {affordance: {plugin: affordance_mlp, eta: 0.5}}
# The paper's findings, each a paired difference within a replicate, in every cell.
compare:
  theta_0_25_vs_0: [multimodal, irl_theta_0]
  theta_0_25_vs_0_75: [multimodal, irl_theta_0_75]
  multimodal_vs_speech: [multimodal, speech]
  multimodal_vs_gestures: [multimodal, gestures]
  affordances_help_rl_0_3: [rl_affordances_0_3, rl]
  affordances_help_irl_0_3: [irl_affordances_0_3, multimodal]
  affordances_help_irl_0_5: [irl_affordances_0_5, multimodal]
