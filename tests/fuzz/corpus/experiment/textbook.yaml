name: textbook
run: {agents: 10, episodes: 50, max_steps: 100000, threads: 0}
environment: {plugin: cliff_walking}
learner: {plugin: q_learning, alpha: 0.5, gamma: 1.0, epsilon: 0.1}
affordance: {plugin: none}
conditions:
  windy: {environment: {plugin: windy_gridworld}, run.episodes: 170}
  fails: {environment.cliff_fails: true, affordance: {plugin: affordance_mlp, eta: 0.3}}
