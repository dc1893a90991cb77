# What the plugin contract tests create agent_trainer with (tests/plugins/contract.h):
# a Q table of the environment under test, as run.save_q writes one.
params: {q_table: "{q_table}"}
