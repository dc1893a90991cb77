#include "config/comparison.h"

#include <algorithm>

#include <fmt/format.h>

namespace irl {

static std::string hint(const std::string& name, const std::vector<std::string>& known) {
  const std::string h = did_you_mean(name, known);
  return h.empty() ? "" : " (" + h + ")";
}

std::vector<Comparison> parse_comparisons(const ConfigNode& tree,
                                          const std::vector<std::string>& conditions,
                                          std::vector<Diagnostic>& problems) {
  std::vector<Comparison> out;
  const ConfigNode* section = tree.find("compare");
  if (section == nullptr || section->is_null()) return out;
  if (!section->is_mapping()) {
    problems.push_back({section->origin(), "compare",
                        "expected a mapping of comparison names to [condition, condition]"});
    return out;
  }
  for (const auto& e : section->entries()) {
    const std::string key = "compare." + e.key;
    const auto& v = e.value;
    if (!v.is_sequence() || v.items().size() != 2 || !v.items()[0].is_scalar() ||
        !v.items()[1].is_scalar()) {
      problems.push_back({v.origin(), key, "expected two condition names: [a, b]"});
      continue;
    }
    Comparison c{e.key, v.items()[0].text(), v.items()[1].text()};
    bool known = true;
    for (const auto* name : {&c.a, &c.b}) {
      if (std::find(conditions.begin(), conditions.end(), *name) != conditions.end()) continue;
      known = false;
      const ConfigNode& item = v.items()[name == &c.a ? 0 : 1];
      problems.push_back(
          {item.origin(), key,
           conditions.empty()
               ? "the experiment has no conditions to compare"
               : fmt::format("no condition named '{}'; known: {}{}", *name,
                             fmt::join(conditions, ", "), hint(*name, conditions))});
    }
    if (known && c.a == c.b) {
      problems.push_back({v.origin(), key, "compares condition '" + c.a + "' with itself"});
      continue;
    }
    if (known) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace irl
