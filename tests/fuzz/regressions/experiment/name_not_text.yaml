name:  {plugin: none}
conditions:
  windy: {environment: {plugin: windy_gridworld}, run.episodes: 170}
  fails: {environment.cliff_fails: true, affordacne: {plugin: affoòdance_mlp, eta: 0.3}}
