#include "teacher_templates.h"

#include <algorithm>
#include <map>
#include <string>

namespace irl::speech {

std::vector<Template> make_templates(const std::vector<HeardTake>& takes, int per_take) {
  std::vector<Template> out;
  // Keyed by the phonemes' bytes (std::map of vectors draws a false -Wstringop-overread
  // from GCC 12): (phonemes, class) -> index into out; phonemes -> takes that gave them.
  auto key = [](const PhonemeSequence& p) { return std::string(p.begin(), p.end()); };
  std::map<std::pair<std::string, int>, std::size_t> index;
  std::map<std::string, int> heard;
  for (const auto& take : takes) {
    std::vector<PhonemeSequence> seen;  // a take counts once per string
    const std::size_t n =
        std::min<std::size_t>(take.phonemes.size(), static_cast<std::size_t>(per_take));
    for (std::size_t h = 0; h < n; ++h) {
      const PhonemeSequence& p = take.phonemes[h];
      if (p.empty() || std::find(seen.begin(), seen.end(), p) != seen.end()) continue;
      seen.push_back(p);
      ++heard[key(p)];
      auto [it, added] = index.try_emplace({key(p), take.label}, out.size());
      if (added) out.push_back({p, take.label, take.texts[h], 0, 0});
      ++out[it->second].takes;
    }
  }
  for (auto& t : out) t.others = heard[key(t.phonemes)] - t.takes;
  return out;
}

TemplateMatch exact_template(const std::vector<PhonemeSequence>& hypotheses,
                             const std::vector<Template>& templates) {
  TemplateMatch best;
  for (std::size_t h = 0; h < hypotheses.size(); ++h)
    for (std::size_t t = 0; t < templates.size(); ++t)
      if (templates[t].phonemes == hypotheses[h] &&
          (best.template_index < 0 || templates[t].weight() > best.confidence)) {
        best.hypothesis = static_cast<int>(h);
        best.template_index = static_cast<int>(t);
        best.confidence = templates[t].weight();
      }
  return best;
}

}  // namespace irl::speech
