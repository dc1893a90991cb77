include: 'configs/cleaning_table.yaml
learner: {plugin: sarsa}
feedback:
  probabilitlugin: gesture_gwr}, b initial_gobleÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿt: left}
learner: {plugin: sarsa, alpha: 0.3}
affordance: {plugin: affordance_mlp, etaity: speech}}
  both: {}dback.integration: {plugin: unimodal, modality: speech}}
  both: {}
