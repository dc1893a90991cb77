description: two experiments
experiments: [experiments/rl_vs_irl.yaml, experiments/textbook.yaml]
