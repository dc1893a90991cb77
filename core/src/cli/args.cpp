#include "cli/args.h"

#include <charconv>

#include "util/errors.h"

namespace irl::cli {

std::optional<std::string> Args::flag(const std::string& name) const {
  auto it = flags.find(name);
  if (it == flags.end()) return std::nullopt;
  return it->second;
}

std::optional<long> Args::positive(const std::string& name, long max) const {
  const auto v = flag(name);
  if (!v) return std::nullopt;
  long n = 0;
  auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), n);
  if (ec != std::errc() || ptr != v->data() + v->size() || n < 1 || n > max)
    throw InputError("--" + name + ": expected an integer in [1, " + std::to_string(max) +
                     "], got '" + *v + "'");

  return n;
}

Args parse_args(int argc, char** argv, int first, const std::set<std::string>& valued,
                const std::set<std::string>& switches) {
  Args args;
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), value;
      const auto eq = name.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (valued.count(name) != 0) {
        if (!inline_value) {
          if (i + 1 >= argc) throw InputError("--" + name + " needs a value");
          value = argv[++i];
        }
        args.flags[name] = value;
      } else if (switches.count(name) != 0 && !inline_value) {
        args.flags[name] = "";
      } else {
        std::string known;
        for (const auto& s : valued) known += " --" + s;
        for (const auto& s : switches) known += " --" + s;
        throw InputError("unknown option --" + name + (known.empty() ? "" : "; known:" + known));
      }
    } else if (a.find('=') != std::string::npos && a[0] != '=') {
      args.overrides.push_back(a);
    } else {
      args.positional.push_back(a);
    }
  }
  return args;
}

}  // namespace irl::cli
