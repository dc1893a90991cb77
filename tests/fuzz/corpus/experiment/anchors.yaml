base: &b {plugin: sarsa, alpha: 0.3}
learner: *b
environment: {plugin: cleaning_table}
include: experiment.yaml
sweep: {learner.alpha: [0.1, 0.2], run.agents: []}
