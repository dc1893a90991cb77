// irl env table NAME: an environment's whole model as CSV, one row per
// (state, action) pair, so the rules can be read and checked by eye or by script.
#include <fmt/format.h>

#include "config/experiment.h"
#include "config/instantiate.h"
#include "config/params_check.h"
#include "cli/commands.h"
#include "irl/environment.h"

namespace irl::cli {

static std::string encoding_text(const Environment& env, int s) {
  std::vector<float> code(static_cast<std::size_t>(env.encoding_size()));
  env.encode(s, code);
  return fmt::format("{}", fmt::join(code, " "));
}

int env_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {"plugin-path"}, {});
  if (args.positional.size() != 2 || args.positional[0] != "table")
    throw InputError("usage: irl env table NAME [key=value ...]");
  const Registry registry = load_registry(args);
  const std::string& name = args.positional[1];
  PluginChoice choice;
  choice.entry = registry.find(Kind::environment, name);
  if (choice.entry == nullptr) throw PluginError(registry.unknown_message(Kind::environment, name));

  ConfigNode section = ConfigNode::mapping({});
  apply_overrides(section, args.overrides);
  std::vector<Diagnostic> problems;
  ConfigNode resolved = ConfigNode::mapping({});
  choice.params =
      check_params(section, "environment", choice.descriptor().params, {}, problems, resolved);
  if (!problems.empty()) throw ConfigError(problems);
  const auto env = instantiate<Environment>(choice, nullptr, 0);

  std::string csv = "state,encoding,description,action,outcome,next_state,reward\n";
  // The states episodes visit: the cleaning table's 53 x 7 pairs.
  for (int s : episode_states(*env)) {
    const std::string head = fmt::format("{},{},{}", s, encoding_text(*env, s), env->describe(s));
    for (int a = 0; a < env->num_actions(); ++a) {
      const Outcome o = env->step(s, a);
      const char* outcome = o.failed()              ? "failed"
                            : o.next == s           ? "unchanged"
                            : env->is_final(o.next) ? "final"
                                                    : "moved";
      fmt::format_to(std::back_inserter(csv), "{},{},{},{},{}\n", head, env->action_name(a),
                     outcome, o.failed() ? "" : std::to_string(o.next), o.reward);
    }
  }
  fmt::print("{}", csv);
  return kExitOk;
}

}  // namespace irl::cli
