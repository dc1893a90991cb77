name: bad/name
environment: {plugin: cleaning_tabel}
learner: {plugin: sarsa, alpha: 1.5, gama: 0.9}
run: {agents: 0, episodes: x}
feedback: {delivery: shouted, probability: [1]}
