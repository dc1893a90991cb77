environment: {plugin: cleaning_table
learner: [sarsa
