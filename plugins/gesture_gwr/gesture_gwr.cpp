// Gesture advice after Parisi et al. (HandSOM 2014), as in Cruz, Parisi and Wermter
// (IJCNN 2018), docs/method.md section 3: hand-independent motion features of the gesturing hand
// (motion_features.h) from a skeleton recording (a CSV file) or from a depth recording
// (a folder of frames, through the depth hand tracker), learned by two hierarchically
// arranged Growing When Required networks (gesture_classifier.h); a label every 3
// frames, the recording's label the mode of the last 5, the confidence N / 5.
//
// Trained on train_per_class recordings of each class (4, as in the paper; 0: all),
// picked round-robin over the training subjects. Training recordings of none (motion
// that is no command, the manifest's class `none`) are learned as one more class,
// train_none of them (0: all; the class of none holds several kinds of motion) picked
// the same way: its predictions vote for no advice class, so that a recording
// mostly like them gets no label or a confidence of a vote or two (1/5, 2/5). The trained networks are saved under
// model_dir, named by a hash of the training recordings and the parameters, and
// loaded from there the next time (a file that fails its checksum is retrained).
//
// Live (irl/stream.h): a stream that segments skeleton frames or depth images into
// gestures (gesture_stream.h), each then recognised as a recording.
//
// Parameters: train_per_class, train_none, model_dir, epochs, layer1_activity, layer2_activity
// (the insertion thresholds a_T), window, stride, vote, velocity_weight, smoothing.
#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "gesture_classifier.h"
#include "gesture_stream.h"
#include "gwr_file.h"
#include "hand_tracker.h"
#include "irl/environment.h"
#include "irl/file_io.h"
#include "irl/hash.h"
#include "irl/recognizer.h"
#include "motion_features.h"
#include "skeleton.h"

namespace irl::gesture_gwr {

namespace fs = std::filesystem;
using namespace irl::gesture;

namespace {

/// Folds a file's (or a folder's files') content hash into `h`.
void hash_file(Fnv1a& h, const fs::path& file) { h.update(file_hash(file) + "|"); }

/// This plugin's own file, so that saved networks are named by the code that made them
/// (the features and the tracker are linked into it): a rebuilt plugin retrains.
fs::path plugin_file() {
  Dl_info info{};
  static const int anchor = 0;
  if (dladdr(&anchor, &info) == 0 || info.dli_fname == nullptr) return {};
  return info.dli_fname;
}

class GestureGwr final : public Recognizer {
 public:
  GestureGwr(const CreateArgs& args)
      : classes_(args.environment != nullptr ? args.environment->num_actions() : 7),
        per_class_(static_cast<int>(args.params.get_int("train_per_class"))),
        none_(static_cast<int>(args.params.get_int("train_none"))),
        model_dir_(args.params.get_text("model_dir")),
        seed_(args.seed) {
    options_.epochs = static_cast<int>(args.params.get_int("epochs"));
    options_.window = static_cast<int>(args.params.get_int("window"));
    options_.stride = static_cast<int>(args.params.get_int("stride"));
    options_.vote = static_cast<int>(args.params.get_int("vote"));
    options_.novelty_activity = args.params.get_real("novelty_activity");
    options_.layer1.activity_threshold = args.params.get_real("layer1_activity");
    options_.layer2.activity_threshold = args.params.get_real("layer2_activity");
    options_.layer1.max_nodes = options_.layer2.max_nodes = 2000;
    features_.velocity_weight = args.params.get_real("velocity_weight");
    features_.smoothing_frames = static_cast<int>(args.params.get_int("smoothing"));
    // Everything that shapes the networks names their file.
    // (train_none is not in it: which recordings of none it picks are hashed with them.)
    key_ = fmt::format("{}|{}|{}|{}|{}|{}|{}|{}|{}|{}", per_class_, options_.epochs,
                       options_.window, options_.stride, options_.layer1.activity_threshold,
                       options_.layer2.activity_threshold, features_.velocity_weight,
                       features_.smoothing_frames, seed_, classes_);
  }

  void train(std::span<const Recording> recordings) override {
    const auto chosen = choose(recordings);
    labels_ = classes_ + (std::any_of(chosen.begin(), chosen.end(),
                                      [](const Recording* r) { return r->label == kNoLabel; })
                              ? 1
                              : 0);
    Fnv1a h;
    h.update(key_);
    for (const Recording* r : chosen) {
      h.update(fmt::format("|{}|", r->label));
      hash_file(h, r->file);
    }
    // The training draws depend on the data and parameters only; the file name also on
    // the code.
    const std::uint64_t data_hash = h.value();
    if (const fs::path self = plugin_file(); !self.empty()) hash_file(h, self);
    const fs::path file =
        model_dir_.empty()
            ? fs::path()
            : fs::path(model_dir_) / fmt::format("gesture_gwr-{:016x}.txt", h.value());
    if (!file.empty() && fs::exists(file)) {
      try {
        std::ifstream in(file, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        classifier_ = GestureClassifier::from_text(text.str(), file.string(), labels_, options_);
        return;
      } catch (const std::invalid_argument& e) {
        // A damaged file (bad checksum, truncated) is never used: retrain and replace it.
        fmt::print(stderr, "gesture_gwr: unusable saved networks ({}); retraining\n", e.what());
      }
    }
    std::vector<MotionFeatures> features;
    std::vector<int> labels;
    for (const Recording* r : chosen) {
      features.push_back(features_of(r->file));
      labels.push_back(r->label == kNoLabel ? classes_ : r->label);
    }
    GestureClassifier c(labels_, options_);
    Rng rng(derive_seed(seed_, data_hash));
    c.train(features, labels, rng);
    if (!file.empty()) write_file_atomically(file, c.to_text());
    classifier_ = std::move(c);
  }

  /// Live: the segmenter cuts gestures out of skeleton frames or depth images.
  std::unique_ptr<RecognizerStream> stream() override { return std::make_unique<GestureStream>(); }
  std::vector<Chunk> replay(const fs::path& file) override { return replay_recording(file); }

  Recognition recognize(const fs::path& file) override {
    if (!classifier_)
      throw std::logic_error("gesture_gwr: recognize before train (the host trains first)");
    const MotionFeatures f = features_of(file);
    auto predictions = classifier_->predictions(f);
    // The class of none votes for no advice class: it only lowers the mode's share.
    for (int& label : predictions)
      if (label >= classes_) label = kNoLabel;
    const Prediction p = vote_on(predictions, options_.vote);
    std::string detail = "predictions:";
    for (int label : predictions) detail += " " + std::to_string(label);
    return {p, detail};
  }

 private:
  MotionFeatures features_of(const fs::path& file) const {
    std::error_code ec;
    if (fs::is_directory(file, ec)) {
      const DepthRecording depth = read_depth_recording(file);
      return depth_features(track_hand(depth, file), file, features_);
    }
    return skeleton_features(read_skeleton_csv(file), file, features_);
  }

  /// per_class_ recordings of each class, round-robin over the subjects in name order
  /// (each subject's takes in order), so that a few recordings span several trainers.
  std::vector<const Recording*> choose(std::span<const Recording> recordings) const {
    std::vector<const Recording*> chosen;
    for (int c = 0; c <= classes_; ++c) {
      const int label = c < classes_ ? c : kNoLabel;  // the last: recordings of none
      std::map<std::string, std::vector<const Recording*>> by_subject;
      for (const auto& r : recordings)
        if (r.label == label && !r.test) by_subject[r.speaker].push_back(&r);
      for (auto& [s, list] : by_subject)
        std::sort(list.begin(), list.end(), [](const Recording* a, const Recording* b) {
          return a->take != b->take ? a->take < b->take : a->file < b->file;
        });
      const int limit = label == kNoLabel ? none_ : per_class_;
      int taken = 0;
      for (std::size_t round = 0;; ++round) {
        bool any = false;
        for (auto& [s, list] : by_subject)
          if (round < list.size() && (limit == 0 || taken < limit)) {
            chosen.push_back(list[round]);
            ++taken;
            any = true;
          }
        if (!any) break;
      }
      if (taken == 0 && label != kNoLabel)
        throw std::invalid_argument(fmt::format(
            "gesture_gwr: no training recordings of class {} (the bank's train split must hold "
            "every class)",
            c));
    }
    return chosen;
  }

  int classes_;
  int labels_ = 0;  ///< the networks' labels: the classes, and none if trained on it
  int per_class_;
  int none_;  ///< training recordings of none (0: all)
  std::string model_dir_;
  std::uint64_t seed_;
  ClassifierOptions options_;
  FeatureOptions features_;
  std::string key_;
  std::optional<GestureClassifier> classifier_;
};

}  // namespace

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::recognizer,
      .name = "gesture_gwr",
      .version = "1.0.0",
      .doc =
          "hand motion features learned by two hierarchical Growing When Required networks "
          "(Parisi et al. 2014); skeleton CSV or depth folder",
      .params = {integer("train_per_class", 4,
                         "training recordings per class (4 as in the paper; 0: all)")
                     .at_least(0)
                     .at_most(100000),
                 integer("train_none", 0,
                         "training recordings of none (motion that is no command) learned as "
                         "one more class, round-robin over the subjects (0: all)")
                     .at_least(0)
                     .at_most(100000),
                 text("model_dir", "cache/gestures",
                      "where the trained networks are saved and reused (\"\": never saved)")
                     .names_output(),
                 integer("epochs", 20, "passes over the training samples, per layer")
                     .at_least(1)
                     .at_most(10000),
                 real("layer1_activity", 0.82,
                      "first layer's insertion threshold a_T (activity exp(-distance))")
                     .above(0)
                     .at_most(1),
                 real("layer2_activity", 0.67, "second layer's insertion threshold a_T")
                     .above(0)
                     .at_most(1),
                 integer("window", 4, "first-layer BMUs concatenated per second-layer input")
                     .at_least(1)
                     .at_most(64),
                 integer("stride", 3, "frames between them, and between predictions")
                     .at_least(1)
                     .at_most(300),
                 integer("vote", 5, "predictions whose mode is the label; confidence N / vote")
                     .at_least(1)
                     .at_most(100),
                 real("novelty_activity", 0.0,
                      "a prediction window matched with an activity exp(-distance) below this "
                      "predicts no label: motion unlike anything learned (0: never)")
                     .at_least(0)
                     .at_most(1),
                 real("velocity_weight", 0.2,
                      "scale of the velocity features (body widths per second)")
                     .at_least(0),
                 integer("smoothing", 5,
                         "frames of the centred moving average of the hand position")
                     .at_least(1)
                     .at_most(61)},
      .create = [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        return std::make_unique<GestureGwr>(args);
      },
      .trains = true,
      .inputs = {".csv", "/"}};
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::gesture_gwr
