// Recorded feedback (docs/method.md section 3): when the trainer advises class c, one test
// recording of class c is drawn from each modality's bank, its recogniser's
// prediction (computed once, before the agents start, or read from the cache) is
// looked up, and the integration rule fuses the modalities' predictions. The per-step
// path draws one index per modality and calls the rule: no allocation, no I/O.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "config/experiment.h"
#include "feedback/feedback_channel.h"
#include "irl/environment.h"
#include "irl/integration.h"

namespace irl {

/// Where and how the banks' predictions are computed.
struct PredictionOptions {
  std::filesystem::path cache_dir = "cache/predictions";
  int threads = 0;  ///< 0: every core
  bool progress = true;
};

/// The predictions of one modality's test recordings, by advice class.
struct ModalityPredictions {
  std::vector<std::vector<Prediction>> by_class;  ///< [class]: non-empty
  std::size_t recordings = 0;
  double accuracy = 0;  ///< share of the recordings whose label is their class
};

class RecordedDelivery final : public FeedbackChannel {
 public:
  static constexpr std::size_t kMaxModalities = 16;
  /// `modalities` in the experiment's order; the integration already bound to their names.
  RecordedDelivery(const std::vector<const ModalityPredictions*>& modalities,
                   std::unique_ptr<Integration> integration, std::string metadata);
  Prediction deliver(int advised, Rng& rng) const override;
  std::string metadata_yaml() const override { return metadata_; }

 private:
  std::size_t modalities_ = 0, classes_ = 0;
  std::vector<Prediction> predictions_;       // all, modality-major then class
  std::vector<std::uint32_t> begin_, count_;  // [modality * classes + class]
  std::unique_ptr<Integration> integration_;
  std::string metadata_;
};

/// The experiment's integration rule, created and bound to its modalities' names (an
/// InputError naming the rule's configuration if it refuses them).
std::unique_ptr<Integration> make_bound_integration(const Point& point, const Environment& env);

/// The recorded channel of `point`: reads every modality's bank and checks that it
/// holds test recordings of every advice class (InputError naming the manifest
/// otherwise), then, with `predict`, gets the predictions (memoised for the process,
/// so a sweep computes them once) and creates and binds the integration rule.
/// Without `predict` (validation) only the checks run and the result is null.
std::unique_ptr<FeedbackChannel> make_recorded_delivery(const Point& point, const Environment& env,
                                                        bool predict,
                                                        const PredictionOptions& options);

}  // namespace irl
