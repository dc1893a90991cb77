// Uni-modal feedback (SPEC section 3): one modality's recogniser alone, its label and
// confidence passed on unchanged, the others ignored.
//
// Parameters: modality (0: the first modality the experiment lists).
#include "irl/integration.h"

namespace irl::unimodal {

class Unimodal final : public Integration {
 public:
  explicit Unimodal(std::size_t modality) : modality_(modality) {}
  Prediction integrate(std::span<const Prediction> modalities) const override {
    return modality_ < modalities.size() ? modalities[modality_] : Prediction{};
  }

 private:
  std::size_t modality_;
};

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      kApiVersion,
      Kind::integration,
      "unimodal",
      "1.0.0",
      "one modality's prediction alone",
      {integer("modality", 0, "which modality, in the order the experiment lists them")
           .at_least(0)
           .at_most(15)},
      [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        return std::make_unique<Unimodal>(
            static_cast<std::size_t>(args.params.get_int("modality")));
      }};
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::unimodal
