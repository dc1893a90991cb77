// irl plugins: what the search path holds, with every parameter's specification.
#include <fmt/format.h>

#include "config/experiment.h"
#include "cli/commands.h"

namespace irl::cli {

static void print_params(const std::vector<ParamSpec>& params) {
  for (const auto& p : params)
    fmt::print("      {:<16} {:<28} default {:<8} {}\n", p.name, p.expected(), p.default_text(),
               p.doc);
}

int plugins_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {"plugin-path"}, {});
  const Registry registry = load_registry(args);
  fmt::print("search path:\n");
  for (const auto& d : registry.searched()) fmt::print("  {}\n", d.string());
  for (Kind kind : {Kind::environment, Kind::learner, Kind::trainer, Kind::recognizer,
                    Kind::integration, Kind::affordance}) {
    for (const auto& name : registry.names(kind)) {
      const PluginEntry* e = registry.find(kind, name);
      const Descriptor& d = *e->descriptor;
      fmt::print("\n{:<12} {} {}  ({})\n  {}\n", kind_name(kind), d.name, d.version,
                 e->file.string(), d.doc);
      if (kind == Kind::environment)
        fmt::print("    view: {}\n", d.view != nullptr ? "yes (irl replay and irl live draw it)"
                                                       : "none (irl replay and irl live refuse it)");
      if (!d.params.empty()) {
        fmt::print("    parameters:\n");
        print_params(d.params);
      }
    }
  }
  fmt::print("\nhost sections of an experiment file:\n");
  for (const auto& [section, specs] : host_sections()) {
    fmt::print("  {}\n", section);
    print_params(*specs);
  }
  return kExitOk;
}

}  // namespace irl::cli
