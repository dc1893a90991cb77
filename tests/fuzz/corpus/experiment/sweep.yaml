environment: {plugin: cleaning_table, initial_goblet: left}
learner: {plugin: sarsa, alpha: 0.3}
affordance: {plugin: affordance_mlp, eta: 0.8, hidden: 30}
sweep:
  feedback.theta_min: [0, 0.25, 0.5]
  affordance.eta: [0.3, 1.0]
