name: {a: 1}
environment: {plugin: cleaning_table}
learner: {plugin: sarsa}
