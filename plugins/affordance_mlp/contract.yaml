# What the plugin contract tests create affordance_mlp with (tests/plugins/contract.h):
# its trained networks cached in a temporary folder, not in the build folder.
params: {cache_dir: "{temp}"}
