#include "gesture_classifier.h"

#include <cmath>

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "gwr_file.h"

namespace irl::gesture {

namespace {
constexpr std::string_view kSeparator = "\n--- layer 2 ---\n";
}

Prediction vote_on(std::span<const int> predictions, int vote) {
  const std::size_t n = std::min(predictions.size(), static_cast<std::size_t>(std::max(vote, 1)));
  const auto last = predictions.subspan(predictions.size() - n);
  int best = kNoLabel, best_count = 0;
  // Walking from the most recent backwards, a label only replaces the best with a
  // strictly higher count, so among tied labels the most recent one stays.
  for (std::size_t i = last.size(); i-- > 0;) {
    const int label = last[i];
    if (label == kNoLabel) continue;
    const int count = static_cast<int>(std::count(last.begin(), last.end(), label));
    if (count > best_count) {
      best = label;
      best_count = count;
    }
  }
  if (best == kNoLabel) return {};
  return {best, static_cast<double>(best_count) / std::max(vote, 1)};
}

GestureClassifier::GestureClassifier(int classes, const ClassifierOptions& options)
    : options_(options),
      layer1_(kFeatureSize, 0, options.layer1),
      layer2_(kFeatureSize * options.window, classes, options.layer2) {
  if (options.window < 1 || options.stride < 1 || options.vote < 1 || options.epochs < 1)
    throw std::invalid_argument("gesture classifier: window, stride, vote and epochs must be >= 1");
}

std::vector<int> GestureClassifier::bmus(const MotionFeatures& f) const {
  std::vector<int> out(static_cast<std::size_t>(f.frames.cols()));
  for (Eigen::Index t = 0; t < f.frames.cols(); ++t)
    out[static_cast<std::size_t>(t)] = layer1_.best_matching(f.frames.col(t)).node;
  return out;
}

Eigen::VectorXd GestureClassifier::window_input(const std::vector<int>& bmus, int t) const {
  Eigen::VectorXd x(kFeatureSize * options_.window);
  for (int k = 0; k < options_.window; ++k) {
    // The oldest first; frames before the recording's start repeat its first frame.
    const int frame = std::max(0, t - (options_.window - 1 - k) * options_.stride);
    x.segment(k * kFeatureSize, kFeatureSize) =
        layer1_.weight(bmus[static_cast<std::size_t>(frame)]);
  }
  return x;
}

void GestureClassifier::train(const std::vector<MotionFeatures>& recordings,
                              const std::vector<int>& labels, Rng& rng) {
  if (recordings.empty() || recordings.size() != labels.size())
    throw std::invalid_argument("gesture classifier: no training recordings");
  Eigen::Index frames = 0;
  for (const auto& r : recordings) frames += r.frames.cols();
  Eigen::MatrixXd first(kFeatureSize, frames);
  Eigen::Index at = 0;
  for (const auto& r : recordings) {
    first.middleCols(at, r.frames.cols()) = r.frames;
    at += r.frames.cols();
  }
  layer1_.train(first, options_.epochs, rng);

  // The second layer learns the gesture proper: windows ending in the active segment.
  std::vector<Eigen::VectorXd> inputs;
  std::vector<int> input_labels;
  for (std::size_t r = 0; r < recordings.size(); ++r) {
    const auto b = bmus(recordings[r]);
    for (int t = recordings[r].first_active; t <= recordings[r].last_active; ++t) {
      inputs.push_back(window_input(b, t));
      input_labels.push_back(labels[r]);
    }
  }
  Eigen::MatrixXd second(kFeatureSize * options_.window, static_cast<Eigen::Index>(inputs.size()));
  for (std::size_t i = 0; i < inputs.size(); ++i)
    second.col(static_cast<Eigen::Index>(i)) = inputs[i];
  layer2_.train(second, input_labels, options_.epochs, rng);
  // Histograms from a final pass without weight changes, so that every node's counts
  // describe the network as it ends up.
  layer2_.clear_labels();
  layer2_.label(second, input_labels);
}

std::vector<int> GestureClassifier::predictions(const MotionFeatures& f) const {
  const auto b = bmus(f);
  std::vector<int> out;
  for (int t = f.last_active; t >= f.first_active; t -= options_.stride) {
    const Eigen::VectorXd x = window_input(b, t);
    if (options_.novelty_activity > 0 &&
        std::exp(-layer2_.best_matching(x).distance) < options_.novelty_activity) {
      out.push_back(kNoLabel);
      continue;
    }
    const auto label = layer2_.predict(x);
    out.push_back(label ? *label : kNoLabel);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

Prediction GestureClassifier::recognize(const MotionFeatures& f) const {
  const auto p = predictions(f);
  return vote_on(p, options_.vote);
}

std::string GestureClassifier::to_text() const {
  return gwr_to_text(layer1_) + std::string(kSeparator) + gwr_to_text(layer2_);
}

GestureClassifier GestureClassifier::from_text(std::string_view text, const std::string& source,
                                               int classes, const ClassifierOptions& options) {
  const std::size_t split = text.find(kSeparator);
  if (split == std::string_view::npos)
    throw std::invalid_argument(source + ": not a gesture network file (no second layer)");
  GestureClassifier c(classes, options);
  c.layer1_ = gwr_from_text(text.substr(0, split), source + " (layer 1)");
  c.layer2_ = gwr_from_text(text.substr(split + kSeparator.size()), source + " (layer 2)");
  if (c.layer1_.dimension() != kFeatureSize ||
      c.layer2_.dimension() != kFeatureSize * options.window || c.layer2_.labels() != classes)
    throw std::invalid_argument(
        fmt::format("{}: networks of dimensions {} and {} with {} labels, expected {}, {} and {}",
                    source, c.layer1_.dimension(), c.layer2_.dimension(), c.layer2_.labels(),
                    kFeatureSize, kFeatureSize * options.window, classes));
  return c;
}

}  // namespace irl::gesture
