// The gesture recogniser's two hierarchically arranged Growing When Required networks
// (after Parisi et al., HandSOM 2014, and docs/method.md section 3): the first learns per-frame
// motion features; the second learns the concatenation of the first layer's
// best-matching-unit weights at `window` frames `stride` apart, and carries a label
// histogram per node. A label is predicted every `stride` frames; the recording's label
// is the mode of the last `vote` predictions of the gesture (its active segment, see
// motion_features.h) and the confidence N / vote, N the mode's count.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "gwr.h"
#include "irl/prediction.h"
#include "irl/rng.h"
#include "motion_features.h"

namespace irl::gesture {

struct ClassifierOptions {
  GwrParams layer1, layer2;
  int epochs = 20;  ///< passes over the training samples, per layer
  int window = 4;   ///< first-layer BMUs per second-layer input
  int stride = 3;   ///< frames between them, and between predictions
  int vote = 5;     ///< predictions whose mode is the label
  /// A window whose second-layer best match has an activity exp(-distance) below this
  /// predicts no label: motion unlike anything learned (0: never).
  double novelty_activity = 0;
};

/// The mode of `predictions` (kNoLabel entries do not vote) and N / vote; among tied
/// labels the one predicted last wins. Only the last `vote` entries count.
Prediction vote_on(std::span<const int> predictions, int vote);

class GestureClassifier final {
 public:
  GestureClassifier(int classes, const ClassifierOptions& options);

  /// Trains both layers on the recordings' features (labels: their classes).
  void train(const std::vector<MotionFeatures>& recordings, const std::vector<int>& labels,
             Rng& rng);

  /// The label predicted every `stride` frames over the active segment, ending at its
  /// last frame, in time order (kNoLabel where the second layer has no labelled node).
  std::vector<int> predictions(const MotionFeatures& features) const;

  /// The recording's (label, confidence).
  Prediction recognize(const MotionFeatures& features) const;

  /// Both layers as one text (gwr_file.h's format for each); from_text throws
  /// std::invalid_argument naming `source` when the text is not such a pair.
  std::string to_text() const;
  static GestureClassifier from_text(std::string_view text, const std::string& source, int classes,
                                     const ClassifierOptions& options);

  const Gwr& layer1() const { return layer1_; }
  const Gwr& layer2() const { return layer2_; }

 private:
  /// The second layer's input at frame t from the first layer's BMUs per frame.
  Eigen::VectorXd window_input(const std::vector<int>& bmus, int t) const;
  std::vector<int> bmus(const MotionFeatures& features) const;

  ClassifierOptions options_;
  Gwr layer1_, layer2_;
};

}  // namespace irl::gesture
