// The speech recognisers end to end on a small bank synthesised in the test: most
// utterances are labelled right, predictions are cached, and bad banks, recordings
// and sentence lists are refused with status 2 (silence gets confidence 0); the bank tool
// is deterministic per seed, draws another bank for another seed, and writes the voice
// families, noise kinds and SNRs asked for; the denoise front end is refused out of range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

/// A bank of 3 classes x 5 phrasings, one train and one test speaker, clean audio.
const fs::path& small_bank() {
  static const fs::path dir = [] {
    const fs::path d = test::shared_temp_dir("speech-bank");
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
  // Measured 9 of 15 (60%) on this bank as Debian 12's espeak-ng 1.51 makes it, and 7 of
  // 15 as Debian 13's 1.52 does (its test voice, en-us+f2, is one whose breath noise
  // 1.52 makes otherwise: docs/statistics.md, "Where the tables hold"); the floor allows
  // one more error than the lower. All labelled go_left (a phonemiser or distance that
  // tells nothing apart) would be 5 of 15.
  EXPECT_GE(accuracy, 100.0 * 6 / 15 - 1e-6) << first.out;
  for (const char* f : {"predictions.csv", "reliability.csv", "reliability.png"})
    EXPECT_TRUE(fs::is_regular_file(cwd / "out" / f)) << f;
  const auto again = eval(cwd, "speech_docks", small_bank() / "manifest.csv");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("0 recognised now, 15 from the cache"), std::string::npos) << again.out;
  EXPECT_EQ(test::read_file(cwd / "out" / "predictions.csv").empty(), false);
  // Another sentence list is another recogniser: not answered from the cache.
  test::write_file(cwd / "fewer.yaml",
                   "go_left: [go left]\ngo_right: [go right]\ngrasp: [grasp]\n");
  const auto cache_files = [&] {
    std::set<fs::path> files;
    for (const auto& f : fs::directory_iterator(cwd / "cache" / "predictions"))
      files.insert(f.path());
    return files;
  };
  const std::set<fs::path> before = cache_files();
  const auto other = eval(cwd, "speech_docks", small_bank() / "manifest.csv",
                          {"recognizer.sentences=" + (cwd / "fewer.yaml").string()});
  ASSERT_EQ(other.status, 0) << other.err;
  EXPECT_NE(other.out.find("15 recognised now"), std::string::npos) << other.out;
  // A damaged cache line (a confidence that is no number in [0, 1]) makes the whole file
  // damaged: none of it is used, everything is recomputed. The file is the one the
  // other sentence list's run added (by name, not by time: clocks are coarse).
  std::vector<fs::path> added;
  for (const auto& f : cache_files())
    if (!before.count(f)) added.push_back(f);
  ASSERT_EQ(added.size(), 1u) << "the other recogniser's run added no cache file of its own";
  const fs::path cache_file = added.front();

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

/// A small bank "closer to people": two voice families, babble and white noise, a room.
fs::path people_bank(const fs::path& dir, int seed) {
  const std::string command =
      test::source_path("tools/make_speech_bank").string() + " --out " + dir.string() + " --seed " +
      std::to_string(seed) +
      " --speakers 4 --train-speakers 2 --families espeak-ng,festival-hts --noise white,babble "
      "--snr inf,10,0:20 --reverb 0.5 --classes go_left,grasp --jobs 2 > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("make_speech_bank failed");
  return dir / "manifest.csv";
}

/// Every file of a bank by its path in the bank, with its content.
std::map<std::string, std::string> bank_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& f : fs::recursive_directory_iterator(dir))
    if (f.is_regular_file())
      files[fs::relative(f.path(), dir).string()] = test::read_file(f.path());
  return files;
}

TEST(SpeechBank, DeterministicPerSeedAndAnotherBankForAnotherSeed) {
  const fs::path d = test::temp_dir("people-bank");
  people_bank(d / "a", 3);
  people_bank(d / "b", 3);
  people_bank(d / "c", 4);
  const auto a = bank_files(d / "a"), b = bank_files(d / "b"), c = bank_files(d / "c");
  ASSERT_GT(a.size(), 30u);
  EXPECT_TRUE(a == b) << "the same seed gave another bank";
  // provenance.yaml names the system and tool versions that made the bank, the same for
  // every seed (docs/statistics.md, "Where the tables hold").
  ASSERT_TRUE(a.count("provenance.yaml"));
  const std::string& provenance = a.at("provenance.yaml");
  for (const char* key : {"\nsystem: \"", "\nespeak-ng: \"", "\nsox: \""})
    EXPECT_NE(provenance.find(key), std::string::npos) << key << " not in:\n" << provenance;
  int same = 0;
  for (const auto& [path, bytes] : a)
    if (auto it = c.find(path);
        path != "provenance.yaml" && it != c.end() && it->second == bytes)
      ++same;
  EXPECT_EQ(same, 0) << same << " files equal across seeds";
  EXPECT_NE(a.at("manifest.csv"), c.at("manifest.csv"));
}

TEST(SpeechBank, ManifestNamesVoiceFamilyNoiseAndSnr) {
  const fs::path d = test::temp_dir("people-manifest");
  const auto rows = test::read_csv(people_bank(d / "bank", 5));
  ASSERT_GT(rows.size(), 1u);
  const std::vector<std::string> head(rows[0].begin(), rows[0].begin() + 5);
  EXPECT_EQ(head, (std::vector<std::string>{"path", "class", "speaker", "take", "split"}));
  auto column = [&](const std::string& name) {
    const auto at = std::find(rows[0].begin(), rows[0].end(), name);
    EXPECT_NE(at, rows[0].end()) << name;
    return static_cast<std::size_t>(at - rows[0].begin());
  };
  const std::size_t family = column("voice_family"), noise = column("noise"),
                    snr = column("snr_db"), speaker = column("speaker"), split = column("split");
  std::set<std::string> families, noises, snrs;
  std::map<std::string, std::set<std::string>> splits_of;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    families.insert(rows[i][family]);
    noises.insert(rows[i][noise]);
    snrs.insert(rows[i][snr]);
    splits_of[rows[i][speaker]].insert(rows[i][split]);
    EXPECT_TRUE(fs::is_regular_file(d / "bank" / rows[i][0])) << rows[i][0];
    if (rows[i][noise] == "none") {
      EXPECT_EQ(rows[i][snr], "inf");
    }
  }
  EXPECT_EQ(families, (std::set<std::string>{"espeak-ng", "festival-hts"}));
  EXPECT_EQ(noises, (std::set<std::string>{"none", "white", "babble"}));
  EXPECT_TRUE(snrs.count("inf") && snrs.count("10")) << snrs.size();
  EXPECT_GE(snrs.size(), 4u);  // inf, 10 and values drawn from 0:20
  for (const auto& [who, splits] : splits_of) EXPECT_EQ(splits.size(), 1u) << who;  // apart
}

TEST(SpeechBank, RefusesUnknownFamiliesAndNoises) {
  const fs::path d = test::temp_dir("people-bad");
  const std::string tool = test::source_path("tools/make_speech_bank").string() + " --out " +
                           (d / "x").string() + " --classes go_left ";
  EXPECT_NE(std::system((tool + "--families flite 2>/dev/null").c_str()), 0);
  EXPECT_NE(std::system((tool + "--noise pink 2>/dev/null").c_str()), 0);
  EXPECT_NE(std::system((tool + "--snr 10:0 2>/dev/null").c_str()), 0);
}

TEST(SpeechRun, DenoiseIsAParameterAndRefusedOutOfRange) {
  const fs::path cwd = test::temp_dir("denoise");
  const auto on = eval(cwd, "speech_grammar", small_bank() / "manifest.csv",
                       {"recognizer.denoise=true", "--cache", ""});
  ASSERT_EQ(on.status, 0) << on.err;
  EXPECT_GE(accuracy_of(on.out.substr(on.out.find("all: "))), 50.0) << on.out;
  for (const std::string bad :
       {"recognizer.denoise_attenuation_db=0", "recognizer.denoise_attenuation_db=90",
        "recognizer.denoise_warmup=9"}) {
    const auto r = eval(cwd, "speech_docks", small_bank() / "manifest.csv", {bad});
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.err;
    EXPECT_NE(r.err.find(bad.substr(11, bad.find('=') - 11)), std::string::npos) << bad << "\n"
                                                                                 << r.err;
  }
}

TEST(SpeechRun, SearchCapsAreParametersWithZeroForNoCap) {
  const fs::path cwd = test::temp_dir("caps");
  const auto result = [&](std::vector<std::string> params) {
    params.insert(params.end(), {"--cache", ""});
    const auto r = eval(cwd, "speech_docks", small_bank() / "manifest.csv", params);
    EXPECT_EQ(r.status, 0) << r.err;
    const auto all = r.out.find("all: ");
    return all == std::string::npos ? std::string()
                                    : r.out.substr(all, r.out.find('\n', all) - all);
  };
  // 0 means no cap: the same labels as a cap no utterance reaches (pocketsphinx's own 0
  // would keep no HMM at all).
  const auto none = result({"recognizer.maxhmmpf=0", "recognizer.maxwpf=0"});
  EXPECT_EQ(none, result({"recognizer.maxhmmpf=1000000", "recognizer.maxwpf=100000"}));
  EXPECT_GE(accuracy_of(none), 50.0) << none;
  for (const std::string bad : {"recognizer.maxhmmpf=-1", "recognizer.maxwpf=-5"}) {
    const auto r = eval(cwd, "speech_docks", small_bank() / "manifest.csv", {bad});
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.err;
    EXPECT_NE(r.err.find(bad.substr(11, bad.find('=') - 11)), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace irl
