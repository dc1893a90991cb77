include: configs/cleaning_table.yaml
learner: {plugin: sarsa}
feedback:
  probability: 0.3
  theta_min: 0.25
  delivery: recorded
  integration: {plugin: cruz2018}
  modalities:
    speech: {recognizer: {plugin: speech_docks}, bank: banks/speech/manifest.csv}
    gestures: {recognizer: {plugin: gesture_gwr}, bank: banks/gestures/manifest.csv}
conditions:
  speech: {feedback.integration: {plugin: unimodal, modality: speech}}
  both: {}
