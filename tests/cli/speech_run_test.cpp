// The speech recognisers end to end on a small bank synthesised in the test: most
// utterances are labelled right, predictions are cached, and bad banks, recordings
// and sentence lists are refused with status 2 (silence gets confidence 0).
#include <gtest/gtest.h>

#include <cstdlib>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

/// A bank of 3 classes x 5 phrasings, one train and one test speaker, clean audio.
const fs::path& small_bank() {
  static const fs::path dir = [] {
    const fs::path d = test::temp_dir("speech-bank");
    const std::string command = test::source_path("tools/make_speech_bank").string() + " --out " +
                                (d / "bank").string() +
                                " --speakers 2 --train-speakers 1 --snr inf "
                                "--classes go_left,go_right,grasp > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("make_speech_bank failed");
    return d / "bank";
  }();
  return dir;
}

test::Run eval(const fs::path& cwd, const std::string& plugin, const fs::path& manifest,
               std::vector<std::string> extra = {}) {
  test::write_file(cwd / "eval.yaml",
                   "recognizer: {plugin: " + plugin + "}\nbank: " + manifest.string() + "\n");
  std::vector<std::string> args{"recognizer", "eval", "eval.yaml", "--quiet", "--out", "out"};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::run_irl(args, cwd);
}

double accuracy_of(const std::string& out) {
  const auto at = out.find("accuracy ");
  return at == std::string::npos ? -1 : std::stod(out.substr(at + 9));
}

TEST(SpeechRun, DocksLabelsMostUtterancesAndCachesItsPredictions) {
  const fs::path cwd = test::temp_dir("docks");
  const auto first = eval(cwd, "speech_docks", small_bank() / "manifest.csv");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.out.find("15 recognised now, 0 from the cache"), std::string::npos) << first.out;
  const double accuracy = accuracy_of(first.out.substr(first.out.find("all: ")));
  RecordProperty("accuracy_percent", std::to_string(accuracy));
  EXPECT_GE(accuracy, 35.0) << first.out;  // measured: 60 to 70% on such banks
  for (const char* f : {"predictions.csv", "reliability.csv", "reliability.png"})
    EXPECT_TRUE(fs::is_regular_file(cwd / "out" / f)) << f;
  const auto again = eval(cwd, "speech_docks", small_bank() / "manifest.csv");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("0 recognised now, 15 from the cache"), std::string::npos) << again.out;
  EXPECT_EQ(test::read_file(cwd / "out" / "predictions.csv").empty(), false);
  // Another sentence list is another recogniser: not answered from the cache.
  test::write_file(cwd / "fewer.yaml",
                   "go_left: [go left]\ngo_right: [go right]\ngrasp: [grasp]\n");
  const auto other = eval(cwd, "speech_docks", small_bank() / "manifest.csv",
                          {"recognizer.sentences=" + (cwd / "fewer.yaml").string()});
  ASSERT_EQ(other.status, 0) << other.err;
  EXPECT_NE(other.out.find("15 recognised now"), std::string::npos) << other.out;
  // A damaged cache line (a confidence that is no number in [0, 1]) makes the whole file
  // damaged: none of it is used, everything is recomputed.
  fs::path cache_file;
  for (const auto& f : fs::directory_iterator(cwd / "cache" / "predictions"))  // the newest
    if (cache_file.empty() || f.last_write_time() > fs::last_write_time(cache_file))
      cache_file = f.path();

  std::string text = test::read_file(cache_file);
  const auto tab = text.find('\t', text.find('\t') + 1);
  text.replace(tab + 1, text.find('\t', tab + 1) - tab - 1, "nan");
  test::write_file(cache_file, text);
  const auto damaged = eval(cwd, "speech_docks", small_bank() / "manifest.csv",
                            {"recognizer.sentences=" + (cwd / "fewer.yaml").string()});
  ASSERT_EQ(damaged.status, 0) << damaged.err;
  EXPECT_NE(damaged.out.find("15 recognised now, 0 from the cache"), std::string::npos)
      << damaged.out;
  EXPECT_NE(damaged.err.find("damaged prediction cache"), std::string::npos) << damaged.err;
}

TEST(SpeechRun, GrammarDecodingLabelsCleanUtterances) {
  const fs::path cwd = test::temp_dir("grammar");
  const auto r = eval(cwd, "speech_grammar", small_bank() / "manifest.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GE(accuracy_of(r.out.substr(r.out.find("all: "))), 70.0) << r.out;
}

TEST(SpeechRun, SilenceGetsConfidenceZeroWithAReason) {
  const fs::path cwd = test::temp_dir("silence");
  // 1 s of digital silence, as a valid 16 kHz mono WAV.
  std::string wav = "RIFF";
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) wav += static_cast<char>((v >> (8 * i)) & 0xff);
  };
  u32(36 + 32000);
  wav += "WAVEfmt ";
  u32(16);
  wav += std::string("\x01\x00\x01\x00", 4);
  u32(16000);
  u32(32000);
  wav += std::string("\x02\x00\x10\x00", 4);
  wav += "data";
  u32(32000);
  wav += std::string(32000, '\0');
  test::write_file(cwd / "bank" / "quiet.wav", wav);
  test::write_file(cwd / "bank" / "manifest.csv",
                   "path,class,speaker,take,split\nquiet.wav,go_left,s,0,test\n");
  const auto r = eval(cwd, "speech_docks", cwd / "bank" / "manifest.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(test::read_file(cwd / "out" / "predictions.csv").find(",0,\"silent (RMS 0.0)\""),
            std::string::npos)
      << test::read_file(cwd / "out" / "predictions.csv");
}

struct BadBank {
  const char* name;
  std::string manifest;
  std::string expected;
};

TEST(SpeechRun, BadBanksAndRecordingsAreRefused) {
  const fs::path cwd = test::temp_dir("bad-banks");
  test::write_file(cwd / "bank" / "text.wav", "this is not audio\n");
  fs::copy(small_bank() / "test", cwd / "bank" / "test", fs::copy_options::recursive);
  const std::string one_good = "test/s01/go_left_0_clean.wav";
  const std::vector<BadBank> cases{
      {"nowhere", "path,class,speaker,take,split\nmissing.wav,go_left,s,0,test\n",
       "manifest.csv:2: path: '"},
      {"unknown_class", "path,class,speaker,take,split\n" + one_good + ",go_up,s,0,test\n",
       "manifest.csv:2: class: 'go_up' is no advice class; the classes are: go_left"},
      {"bad_split", "path,class,speaker,take,split\n" + one_good + ",go_left,s,0,validation\n",
       "manifest.csv:2: split: 'validation', expected train or test"},
      {"bad_take", "path,class,speaker,take,split\n" + one_good + ",go_left,s,first,test\n",
       "manifest.csv:2: take: 'first' is not a non-negative integer"},
      {"bad_header", "file,label\n" + one_good + ",go_left\n",
       "manifest.csv:1: the header must begin with path,class,speaker,take,split"},
      {"no_rows", "path,class,speaker,take,split\n", "the manifest lists no recordings"},
      {"not_a_wav", "path,class,speaker,take,split\ntext.wav,go_left,s,0,test\n",
       "text.wav: not a WAV file (no RIFF/WAVE header)"},
  };
  for (const auto& c : cases) {
    test::write_file(cwd / "bank" / "manifest.csv", c.manifest);
    const auto r = eval(cwd, "speech_docks", cwd / "bank" / "manifest.csv", {"--cache", ""});
    EXPECT_EQ(r.status, 2) << c.name << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << "\n" << r.err;
  }
  test::write_file(cwd / "empty.yaml", "{}\n");
  test::write_file(cwd / "bank" / "manifest.csv",
                   "path,class,speaker,take,split\n" + one_good + ",go_left,s,0,test\n");
  const auto r = eval(cwd, "speech_docks", cwd / "bank" / "manifest.csv",
                      {"recognizer.sentences=" + (cwd / "empty.yaml").string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("empty.yaml: the sentence list is empty"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace irl
