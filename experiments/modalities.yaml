# The modality experiment (docs/method.md section 5): autonomous RL, and IRL with speech only,
# gestures only and multi-modal feedback, theta_min 0.25. Uni-modal conditions pass one
# recogniser's (label, confidence) on unchanged. 100 agents x 500 episodes.
name: modalities
description: SARSA on the cleaning table; advice by speech, by gestures, or both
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
  theta_min: 0.25
conditions:
  rl: {feedback.probability: 0.0}
  speech: {feedback.integration: {plugin: unimodal, modality: speech}}
  gestures: {feedback.integration: {plugin: unimodal, modality: gestures}}
  multimodal: {}
# The paper's claims as comparisons (comparisons.csv; docs/statistics.md): the return of
# the first condition minus the second's, paired within a replicate.
compare:
  multimodal_vs_speech: [multimodal, speech]
  multimodal_vs_gestures: [multimodal, gestures]
  gestures_vs_speech: [gestures, speech]
  speech_vs_rl: [speech, rl]
