#include "decoder.h"

#include <pocketsphinx.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace irl::speech {

std::string clean_hypothesis(const std::string& text) {
  std::istringstream words(text);
  std::string word, out;
  while (words >> word) {
    if (word.front() == '<' || word.front() == '[') continue;
    if (const auto paren = word.find('('); paren != std::string::npos) word.erase(paren);
    if (!out.empty()) out += ' ';
    out += word;
  }
  return out;
}

std::vector<std::string> merge_hypotheses(const std::string& best, int n,
                                          const std::function<std::optional<std::string>()>& next) {
  std::vector<std::string> texts;
  auto add = [&](const std::string& text) {
    const std::string clean = clean_hypothesis(text);
    if (!clean.empty() && std::find(texts.begin(), texts.end(), clean) == texts.end())
      texts.push_back(clean);
  };
  add(best);
  for (int read = 0; static_cast<int>(texts.size()) < n && read < 10 * n; ++read) {
    const auto text = next();
    if (!text) break;
    add(*text);
  }
  return texts;
}

Decoder::Decoder(const DecoderSettings& settings) : settings_(settings) {
  const auto& dir = settings.model_dir;
  const std::filesystem::path acoustic =
      settings.acoustic_model.empty() ? dir / "en-us" : settings.acoustic_model;
  const std::string hmm = acoustic.string(), dict = (dir / "cmudict-en-us.dict").string(),
                    lm = (dir / "en-us.lm.bin").string(), grammar = settings.grammar.string();
  for (const auto& p : {hmm, dict})
    if (!std::filesystem::exists(p))
      throw std::invalid_argument(p +
                                  ": missing; install pocketsphinx-en-us (tools/install-deps.sh)");
  // IRL_POCKETSPHINX_LOG names a file for the decoder's log (silenced otherwise).
  const char* log_env = std::getenv("IRL_POCKETSPHINX_LOG");
  const std::string log = log_env != nullptr ? log_env : "/dev/null";
  const char* dither = settings.dither ? "yes" : "no";
  const char* noise = settings.remove_noise ? "yes" : "no";
  const std::string beam = fmt::format("{}", settings.beam),
                    wbeam = fmt::format("{}", settings.wbeam),
                    pbeam = fmt::format("{}", settings.pbeam), ds = std::to_string(settings.ds),
                    topn = std::to_string(settings.topn),
                    pl_window = std::to_string(settings.pl_window),
                    maxhmmpf = std::to_string(settings.maxhmmpf),
                    maxwpf = std::to_string(settings.maxwpf),
                    lpbeam = fmt::format("{}", settings.lpbeam);
  const char* fwdflat = settings.fwdflat ? "yes" : "no";
  if (!settings.grammars.empty()) {
    config_ = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-dict", dict.c_str(),
                          "-bestpath", "yes", "-dither", dither, "-remove_noise", noise, "-beam",
                          beam.c_str(), "-wbeam", wbeam.c_str(), "-pbeam", pbeam.c_str(), "-ds",
                          ds.c_str(), "-topn", topn.c_str(), "-maxhmmpf", maxhmmpf.c_str(),
                          "-logfn", log.c_str(), nullptr);
  } else if (settings.grammar.empty()) {
    config_ = cmd_ln_init(
        nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-lm", lm.c_str(), "-dict", dict.c_str(),
        "-dither", dither, "-remove_noise", noise, "-beam", beam.c_str(), "-wbeam", wbeam.c_str(),
        "-pbeam", pbeam.c_str(), "-ds", ds.c_str(), "-topn", topn.c_str(), "-pl_window",
        pl_window.c_str(), "-fwdflat", fwdflat, "-maxhmmpf", maxhmmpf.c_str(), "-maxwpf",
        maxwpf.c_str(), "-lpbeam", lpbeam.c_str(), "-logfn", log.c_str(), nullptr);
  } else {
    config_ = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-jsgf", grammar.c_str(),
                          "-dict", dict.c_str(), "-bestpath", "yes", "-dither", dither,
                          "-remove_noise", noise, "-beam", beam.c_str(), "-wbeam", wbeam.c_str(),
                          "-pbeam", pbeam.c_str(), "-ds", ds.c_str(), "-topn", topn.c_str(),
                          "-maxhmmpf", maxhmmpf.c_str(), "-logfn", log.c_str(), nullptr);
  }

  if (config_ == nullptr) throw std::runtime_error("pocketsphinx rejected its configuration");
  decoder_ = ps_init(config_);
  if (decoder_ == nullptr) {
    cmd_ln_free_r(config_);
    throw std::invalid_argument("pocketsphinx cannot load the model in " +
                                (settings.acoustic_model.empty() ? dir.string() : hmm) +
                                (grammar.empty() ? "" : " with the grammar " + grammar));
  }
  // Each named grammar through a file: Debian's ps_set_jsgf_string keeps the parsed
  // grammar (LeakSanitizer: 7 KB for a grammar of two sentences), ps_set_jsgf_file frees it.
  static std::atomic<int> files{0};
  for (const auto& [name, jsgf] : settings.grammars) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       fmt::format("irl-search-{}-{}.jsgf", getpid(), files++);
    std::ofstream(file) << jsgf;
    const int set = ps_set_jsgf_file(decoder_, name.c_str(), file.c_str());
    std::error_code ignored;
    std::filesystem::remove(file, ignored);
    if (set < 0) {
      ps_free(decoder_);
      cmd_ln_free_r(config_);
      throw std::invalid_argument("pocketsphinx cannot use the grammar '" + name + "':\n" + jsgf);
    }
  }
}

Decoder::~Decoder() {
  if (decoder_ != nullptr) ps_free(decoder_);
  if (config_ != nullptr) cmd_ln_free_r(config_);
}

double Decoder::option(const char* name) const {
  const std::string n = name;
  if (n == "-beam" || n == "-wbeam" || n == "-pbeam" || n == "-lpbeam")
    return cmd_ln_float64_r(config_, name);
  if (n == "-fwdflat") return cmd_ln_boolean_r(config_, name) ? 1 : 0;
  return static_cast<double>(cmd_ln_int32_r(config_, name));
}

Hypotheses Decoder::decode(const std::vector<std::int16_t>& samples) {
  begin();
  // The whole utterance at once: its cepstral mean is its own (pocketsphinx's full_utt).
  ps_process_raw(decoder_, samples.data(), samples.size(), FALSE, TRUE);
  return end();
}

void Decoder::begin() {
  if (in_utterance_) end();
  // A new stream per recording: channel parameters such as the noise level are reset,
  // so that a recognition depends on the recording alone, not on the ones before it.
  if (ps_start_stream(decoder_) < 0 || ps_start_utt(decoder_) < 0)
    throw std::runtime_error("pocketsphinx: cannot start an utterance");
  in_utterance_ = true;
}

void Decoder::process(std::span<const std::int16_t> samples) {
  if (!in_utterance_) throw std::logic_error("Decoder::process outside an utterance");
  if (samples.empty()) return;
  // Searched as it comes (full_utt false): the cepstral mean is the running estimate.
  ps_process_raw(decoder_, samples.data(), samples.size(), FALSE, FALSE);
}

Hypotheses Decoder::end() {
  Hypotheses h;
  if (!in_utterance_) return h;
  in_utterance_ = false;
  ps_end_utt(decoder_);
  int32 score = 0;
  const char* hyp = ps_get_hyp(decoder_, &score);
  const std::string best = hyp != nullptr ? hyp : "";  // before the N-best search
  if (!settings_.grammar.empty() || !settings_.grammars.empty()) {
    h.texts = merge_hypotheses(best, 1, [] { return std::optional<std::string>(); });
    h.posterior = logmath_exp(ps_get_logmath(decoder_), ps_get_prob(decoder_));
    return h;
  }
  ps_nbest_t* nbest = ps_nbest(decoder_);
  h.texts = merge_hypotheses(best, settings_.nbest, [&]() -> std::optional<std::string> {
    if (nbest == nullptr) return std::nullopt;
    const char* text = ps_nbest_hyp(nbest, &score);
    std::string copy = text != nullptr ? text : "";  // before the list moves on
    nbest = ps_nbest_next(nbest);
    return copy;
  });
  if (nbest != nullptr) ps_nbest_free(nbest);
  return h;
}

Hypotheses Decoder::decode_with(const std::string& name, const std::vector<std::int16_t>& samples) {
  if (ps_set_search(decoder_, name.c_str()) < 0)
    throw std::logic_error("Decoder::decode_with: no grammar '" + name + "'");
  return decode(samples);
}

}  // namespace irl::speech
