// The speech recognisers' stream (plugins/lib/speech/speech_stream.h) against their
// whole-recording decoding, on a bank made by tools/make_speech_bank (2 espeak-ng
// speakers, the default noise; go_left, go_right, grasp): every test utterance fed in 20 ms blocks between
// hold(true) and hold(false), as the live page streams it, gets mostly the label the
// whole file gets (the decoder's cepstral mean is a running estimate while streaming,
// the utterance's own when whole), and the end of an utterance (what is left after the
// person stops) costs a fraction of decoding it whole. IRL_SPEECH_STREAM_BANK=MANIFEST
// measures on another bank (docs/speech.md, "Decoding while the person speaks").
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>

#include <fmt/format.h>

#include "contract.h"
#include "feedback/recording_bank.h"
#include "irl/recognizer.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path bank_manifest() {
  if (const char* other = std::getenv("IRL_SPEECH_STREAM_BANK"); other && *other) return other;
  const fs::path out = test::shared_temp_dir("stream-bank") / "bank";
  if (!fs::exists(out / "manifest.csv")) {
    const std::string command = test::source_path("tools/make_speech_bank").string() +
                                " --speakers 2 --train-speakers 1 --classes go_left,go_right,grasp --out " +
                                out.string() +
                                " > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
  }
  return out / "manifest.csv";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

class SpeechStreaming : public ::testing::TestWithParam<std::string> {};

TEST_P(SpeechStreaming, StreamedUtterancesMostlyGetTheLabelOfTheWholeFileAndEndSooner) {
  const auto env = test::contract_environment("cleaning_table");
  std::vector<std::string> actions;
  for (int a = 0; a < env->num_actions(); ++a) actions.emplace_back(env->action_name(a));
  const Bank bank = read_bank(bank_manifest(), actions);
  auto r = test::make_plugin<Recognizer>(Kind::recognizer, GetParam(), {}, env.get());
  auto stream = r->stream();
  ASSERT_TRUE(stream);
  int n = 0, same = 0, right_whole = 0, right_stream = 0;
  std::vector<double> tail, whole, seconds;
  for (const auto& rec : bank.recordings) {
    if (!rec.test) continue;
    SCOPED_TRACE(rec.file.string());
    auto t0 = Clock::now();
    const Recognition w = r->recognize(rec.file);
    whole.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    const std::vector<Chunk> chunks = r->replay(rec.file);
    ASSERT_FALSE(chunks.empty());
    seconds.push_back(chunks.back().t + static_cast<double>(chunks.back().values.size()) / 16000);
    ASSERT_EQ(stream->hold(true).kind, StreamEvent::Kind::began);
    for (const Chunk& c : chunks) ASSERT_EQ(stream->feed(c).why, "");
    t0 = Clock::now();
    const StreamEvent e = stream->hold(false);
    tail.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    ASSERT_EQ(e.kind, StreamEvent::Kind::ended);
    ASSERT_TRUE(e.recognition);
    ++n;
    same += e.recognition->prediction.label == w.prediction.label;
    right_whole += w.prediction.label == rec.label;
    right_stream += e.recognition->prediction.label == rec.label;
  }
  ASSERT_GT(n, 0);
  std::cout << fmt::format(
      "[ speech stream ] {}: {} test utterances (median {:.2f} s): {} streamed with the whole "
      "file's label; right {} streamed, {} whole; end of utterance to answer median {:.0f} ms, "
      "max {:.0f} ms; whole decoding median {:.0f} ms, max {:.0f} ms\n",
      GetParam(), n, median(seconds), same, right_stream, right_whole, 1000 * median(tail),
      1000 * *std::max_element(tail.begin(), tail.end()), 1000 * median(whole),
      1000 * *std::max_element(whole.begin(), whole.end()));
  // Figures in docs/speech.md; the floors say only that streaming is the same
  // recogniser and that it leaves less for the end.
  EXPECT_GE(same, n * 3 / 4);
  EXPECT_LT(median(tail), median(whole));
}

INSTANTIATE_TEST_SUITE_P(BothSpeechRecognizers, SpeechStreaming,
                         ::testing::Values("speech_docks", "speech_grammar"));

}  // namespace
}  // namespace irl
