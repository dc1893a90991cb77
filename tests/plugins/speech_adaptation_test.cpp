// The speech recognisers' `adapt` (docs/speech.md, "Adaptation") on a small bank made by
// tools/make_speech_bank (2 espeak-ng speakers, one of them the train speaker; go_left,
// go_right, grasp; clean): `adapt: none` learns nothing and keeps the host's cache of
// predictions independent of the training set; speech_docks' templates are saved under
// adapt_dir, read by a second recogniser trained on the same takes, made again when the
// saved ones are damaged or the training takes change, and turn a misheard train take
// into its class when it is heard again; MAP adaptation writes an adapted acoustic model,
// made from transcripts that are the sentences the takes said, that hears the teacher's
// takes better.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "adaptation.h"
#include "contract.h"
#include "feedback/recording_bank.h"
#include "heard_takes.h"
#include "irl/file_io.h"
#include "irl/recognizer.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kClasses{"go_left", "go_right", "grasp"};

/// The bank, made once per test program.
const Bank& small_bank() {
  static const Bank bank = [] {
    const fs::path out = test::shared_temp_dir("adapt-bank") / "bank";
    const std::string command =
        test::source_path("tools/make_speech_bank").string() +
        " --speakers 2 --train-speakers 1 --snr inf --classes go_left,go_right,grasp --out " +
        out.string() + " > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
    const auto env = test::contract_environment("cleaning_table");
    std::vector<std::string> actions;
    for (int a = 0; a < env->num_actions(); ++a) actions.emplace_back(env->action_name(a));
    return read_bank(out / "manifest.csv", actions);
  }();
  return bank;
}

std::vector<Recording> split(bool test) {
  std::vector<Recording> out;
  for (const auto& r : small_bank().recordings)
    if (r.test == test) out.push_back(r);
  return out;
}

class SpeechAdaptation : public ::testing::Test {
 protected:
  void SetUp() override {
    env_ = test::contract_environment("cleaning_table");
    train_ = split(false);
    test_ = split(true);
    ASSERT_EQ(train_.size(), 15u);  // 3 classes x 5 sentences
    dir_ = test::temp_dir("adapt");
  }
  std::unique_ptr<Recognizer> recognizer(const std::string& plugin, const std::string& adapt,
                                         const fs::path& dir) {
    return test::make_plugin<Recognizer>(
        Kind::recognizer, plugin, {"adapt=" + adapt, "adapt_dir=" + dir.string()}, env_.get());
  }
  std::unique_ptr<Recognizer> trained(const std::string& plugin, const std::string& adapt,
                                      const std::vector<Recording>& on) {
    auto r = recognizer(plugin, adapt, dir_);
    r->train(on);
    return r;
  }
  /// The folders of what was learned.
  std::vector<fs::path> saved() const {
    std::vector<fs::path> out;
    if (fs::exists(dir_))
      for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path());
    return out;
  }
  std::unique_ptr<Environment> env_;
  std::vector<Recording> train_, test_;
  fs::path dir_;
};

TEST_F(SpeechAdaptation, NoneLearnsNothingSoPredictionsAreCachedWhateverTheSplit) {
  for (const std::string plugin : {"speech_docks", "speech_grammar"}) {
    SCOPED_TRACE(plugin);
    const Descriptor& d = *test::built_plugins().find(Kind::recognizer, plugin)->descriptor;
    ASSERT_NE(d.trains_with, nullptr);
    auto params = [&](const std::string& adapt) {
      auto values = std::map<std::string, Value>{{"adapt", adapt}};
      return Params(values);
    };
    EXPECT_FALSE(d.trains_with(params("none")));
    EXPECT_TRUE(d.trains_with(params("map")));
    auto untrained = recognizer(plugin, "none", dir_);
    auto none = trained(plugin, "none", train_);
    for (const auto& r : test_) {
      const Recognition a = untrained->recognize_recording(r), b = none->recognize_recording(r);
      EXPECT_EQ(a.prediction.label, b.prediction.label) << r.file;
      EXPECT_EQ(a.prediction.confidence, b.prediction.confidence) << r.file;
      EXPECT_EQ(a.detail, b.detail);
    }
    EXPECT_TRUE(saved().empty()) << "adapt: none wrote into adapt_dir";
  }
  // speech_grammar has no templates (its hypotheses are the sentences themselves).
  EXPECT_THROW(recognizer("speech_grammar", "templates", dir_), ConfigError);
}

/// The seven classes of the cleaning table, as the saved heard takes name them.
const std::vector<std::string> kAllClasses{"go_left", "go_right", "go_home", "grasp",
                                           "place",   "wipe",     "abort"};

/// The train takes a recogniser answers by a template (no hypothesis of theirs is a
/// sentence, and their own hypotheses are templates).
std::vector<Recording> answered_by_templates(Recognizer& r, const std::vector<Recording>& takes) {
  std::vector<Recording> out;
  for (const auto& t : takes)
    if (r.recognize_recording(t).detail.find("= template") != std::string::npos) out.push_back(t);
  return out;
}

TEST_F(SpeechAdaptation, TemplatesAreSavedAndASecondRecogniserReadsThem) {
  auto first = trained("speech_docks", "templates", train_);
  const auto folders = saved();
  ASSERT_EQ(folders.size(), 1u);
  const fs::path folder = folders[0];
  EXPECT_EQ(folder.filename().string().rfind("speech_docks-templates-", 0), 0u) << folder;
  const fs::path heard = folder / "heard.txt";
  const auto takes = speech::heard_takes_from_text(read_file(heard), heard.string(), kAllClasses);
  ASSERT_EQ(takes.size(), train_.size());
  const auto by_template = answered_by_templates(*first, train_);
  ASSERT_FALSE(by_template.empty()) << "no train take answered by a template";

  // Planted templates (every take relabelled grasp, the folder sealed again) are what a
  // second recogniser trained on the same takes answers with: it read them.
  auto planted = takes;
  const int grasp = 3;
  for (auto& t : planted) t.label = grasp;
  write_file_atomically(heard, speech::heard_takes_to_text(planted, kAllClasses));
  speech::seal_adaptation(folder, {"heard.txt"});
  auto second = trained("speech_docks", "templates", train_);
  for (const auto& r : by_template)
    EXPECT_EQ(second->recognize_recording(r).prediction.label, grasp) << r.file;
  EXPECT_EQ(saved().size(), 1u);
}

TEST_F(SpeechAdaptation, TemplatesAreMadeAgainWhenDamagedOrForOtherTakes) {
  auto first = trained("speech_docks", "templates", train_);
  const auto folders = saved();
  ASSERT_EQ(folders.size(), 1u);
  const fs::path heard = folders[0] / "heard.txt";
  const std::string made = read_file(heard);
  // A damaged file is not used: the takes are heard again (the decoder hears them alike)
  // and the folder is whole again.
  std::ofstream(heard, std::ios::app) << "damage\n";
  std::string problem;
  ASSERT_FALSE(speech::adaptation_intact(folders[0], &problem));
  auto again = trained("speech_docks", "templates", train_);
  EXPECT_EQ(read_file(heard), made);
  EXPECT_TRUE(speech::adaptation_intact(folders[0], &problem)) << problem;
  // Other training takes: learned anew, into a folder of their own.
  auto fewer = trained("speech_docks", "templates", {train_.begin(), train_.begin() + 3});
  EXPECT_EQ(saved().size(), 2u);
}

TEST_F(SpeechAdaptation, AMisheardTrainTakeHeardAgainIsItsClass) {
  auto none = trained("speech_docks", "none", train_);
  auto adapted = trained("speech_docks", "templates", train_);
  int mended = 0, right_before = 0, right_after = 0;
  for (const auto& r : train_) {
    // The same take again (the teacher repeats it): the decoder hears what it heard in
    // training, which is now a template of the take's class.
    const Recognition before = none->recognize_recording(r),
                      after = adapted->recognize_recording(r);
    right_before += before.prediction.label == r.label;
    right_after += after.prediction.label == r.label;
    if (before.prediction.label != r.label && after.prediction.label == r.label) {
      ++mended;
      EXPECT_NE(after.detail.find("= template"), std::string::npos) << after.detail;
    }
  }
  EXPECT_GT(mended, 0) << "no misheard train take became right";
  EXPECT_GT(right_after, right_before);
}

TEST_F(SpeechAdaptation, MapAdaptsTheAcousticModelToTranscriptsOfTheTakesClasses) {
  if (!fs::exists("/usr/lib/sphinxtrain/bw") || !fs::exists("/usr/bin/sphinx_fe"))
    GTEST_SKIP() << "no sphinxtrain or sphinxbase-utils (tools/install-deps.sh --rest)";
  auto none = trained("speech_docks", "none", train_);
  auto map = trained("speech_docks", "map", train_);
  const auto folders = saved();
  ASSERT_EQ(folders.size(), 1u);
  const fs::path model = folders[0] / "en-us";
  for (const char* f : {"means", "variances", "mixture_weights", "transition_matrices"})
    EXPECT_TRUE(fs::is_regular_file(model / f)) << f;
  EXPECT_FALSE(fs::exists(model / "sendump"))
      << "pocketsphinx would read it, not the adapted weights";
  EXPECT_NE(file_hash(model / "means"),
            file_hash("/usr/share/pocketsphinx/model/en-us/en-us/means"));
  // Each take's transcript is the sentence it said (the manifest's `sentence`).
  const Bank& bank = small_bank();
  const auto column =
      std::find(bank.annotation_names.begin(), bank.annotation_names.end(), "sentence");
  ASSERT_NE(column, bank.annotation_names.end());
  std::map<std::string, std::string> said;
  for (std::size_t i = 0; i < bank.recordings.size(); ++i)
    said[file_hash(bank.recordings[i].file)] =
        bank.annotations[i][static_cast<std::size_t>(column - bank.annotation_names.begin())];
  const auto lines = irl::split(read_file(folders[0] / "transcripts.txt"), '\n');
  int right = 0, total = 0;
  for (const auto& line : lines) {
    if (line.empty()) continue;
    const auto first_space = line.find(' '), second = line.find(' ', first_space + 1);
    ++total;
    right +=
        said[line.substr(first_space + 1, second - first_space - 1)] == line.substr(second + 1);
  }
  EXPECT_EQ(total, 15);
  EXPECT_GE(right, 14) << read_file(folders[0] / "transcripts.txt");
  // The adapted model hears its teacher's takes better than the model it was made from.
  int before = 0, after = 0;
  for (const auto& r : train_) {
    before += none->recognize_recording(r).prediction.label == r.label;
    after += map->recognize_recording(r).prediction.label == r.label;
  }
  EXPECT_GT(after, before);
  // A second recogniser reads the saved model: nothing is written again.
  const auto written = fs::last_write_time(model / "means");
  auto again = trained("speech_docks", "map", train_);
  EXPECT_EQ(fs::last_write_time(model / "means"), written);
  EXPECT_EQ(saved().size(), 1u);
  for (std::size_t i = 0; i < train_.size(); i += 5)
    EXPECT_EQ(again->recognize_recording(train_[i]).detail,
              map->recognize_recording(train_[i]).detail);
}

}  // namespace
}  // namespace irl
