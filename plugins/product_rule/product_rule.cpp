// A product rule, beyond the paper, for comparison with cruz2018: each modality's
// prediction read as a distribution over the K advice classes (its confidence on its
// label, the rest spread evenly over the other K - 1 classes), the distributions
// multiplied class by class as independent evidence (naive Bayes with a uniform
// prior), and normalised; the label is the most probable class, the confidence its
// probability. A modality with no label contributes a uniform distribution. The label
// is one that a modality gave: a modality's confidence below 1/K makes every other class
// more probable than its own, but a class that no modality named is not advice.
// No parameters; K is the environment's number of actions.
#include <algorithm>
#include <stdexcept>

#include "irl/action_set.h"
#include "irl/environment.h"
#include "irl/integration.h"

namespace irl::product_rule {

class ProductRule final : public Integration {
 public:
  explicit ProductRule(int classes) : classes_(classes) {}

  Prediction integrate(std::span<const Prediction> modalities) const override {
    double score[kMaxActions];
    for (int c = 0; c < classes_; ++c) score[c] = 1;
    bool any = false;
    for (const Prediction& p : modalities) {
      if (p.label == kNoLabel) continue;
      any = true;
      // A floor keeps a confidence of exactly 1 or 0 from vetoing every other class.
      const double on = std::clamp(p.confidence, 1e-6, 1 - 1e-6);
      const double off = (1 - on) / (classes_ - 1);
      for (int c = 0; c < classes_; ++c) score[c] *= c == p.label ? on : off;
    }
    if (!any) return {};
    int best = kNoLabel;
    for (const Prediction& p : modalities)
      if (p.label != kNoLabel && (best == kNoLabel || score[p.label] > score[best] ||
                                  (score[p.label] == score[best] && p.label < best)))
        best = p.label;
    double total = 0;
    for (int c = 0; c < classes_; ++c) total += score[c];
    return {best, score[best] / total};
  }

 private:
  int classes_;
};

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::integration,
      .name = "product_rule",
      .version = "1.1.0",
      .doc = "per-class product of the modalities' confidences (naive Bayes), normalised",
      .params = {},
      .create = [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        const int k = args.environment->num_actions();
        if (k < 2) throw std::invalid_argument("product_rule needs at least two advice classes");
        return std::make_unique<ProductRule>(k);
      }};
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::product_rule
