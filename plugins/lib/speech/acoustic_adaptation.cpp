// MAP and MLLR with sphinxtrain; what it does is in acoustic_adaptation.h.
#include "acoustic_adaptation.h"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "irl/file_io.h"
#include "mixture_weights.h"
#include "program.h"

namespace irl::speech {

namespace fs = std::filesystem;

namespace {

/// feat.params' "-key value" lines.
std::map<std::string, std::string> feature_params(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open the model's feat.params");
  std::map<std::string, std::string> out;
  std::string key, value;
  while (in >> key >> value)
    if (key.size() > 1 && key[0] == '-') out[key] = value;
  return out;
}

/// A program's options and their values, in order.
using Options = std::vector<std::pair<std::string, std::string>>;

/// The command line of an adaptation program (program.h) with its options.
std::vector<std::string> command(const std::string& program, const Options& options) {
  std::vector<std::string> out{adaptation_program(program).string()};
  for (const auto& [key, value] : options) {
    out.push_back(key);
    out.push_back(value);
  }
  return out;
}

/// bw's and map_adapt's name of the model's tying: ".ptm." (Debian's en-us), ".semi.",
/// ".cont.".
std::string tying(const std::map<std::string, std::string>& params) {
  const auto it = params.find("-model");
  const std::string model = it == params.end() ? "ptm" : it->second;
  if (model == "ptm" || model == "semi" || model == "cont") return "." + model + ".";
  throw std::invalid_argument("feat.params: -model '" + model + "' is none of ptm, semi, cont");
}

}  // namespace

std::vector<std::string> adapted_files(AcousticMethod method) {
  if (method == AcousticMethod::mllr) return {"means", "mllr_matrix"};
  return {"means", "variances", "mixture_weights", "transition_matrices"};
}

void adapt_acoustic_model(const AcousticAdaptation& how, const std::vector<AdaptationTake>& takes,
                          const fs::path& work, const fs::path& out) {
  if (takes.empty())
    throw std::invalid_argument("acoustic adaptation: no training take with a transcript");
  const fs::path& model = how.model;
  for (const char* f :
       {"mdef", "means", "variances", "transition_matrices", "feat.params", "noisedict"})
    if (!fs::exists(model / f))
      throw std::invalid_argument(fmt::format(
          "{}: missing; acoustic adaptation needs the model's {}", (model / f).string(), f));
  const auto params = feature_params(model / "feat.params");
  const std::string ts2cb = tying(params);
  const fs::path feat = work / "feat", acc = work / "acc", log = work / "adapt.log";
  fs::create_directories(feat);
  fs::create_directories(acc);

  // The takes as raw 16 kHz samples and sphinxtrain's control and transcript files.
  std::string fileids, transcription;
  for (std::size_t i = 0; i < takes.size(); ++i) {
    const std::string id = fmt::format("take{:05}", i);
    const auto& s = takes[i].samples;
    write_file_atomically(
        feat / (id + ".raw"),
        std::string_view(reinterpret_cast<const char*>(s.data()), s.size() * sizeof(std::int16_t)));
    fileids += id + "\n";
    transcription += fmt::format("<s> {} </s> ({})\n", takes[i].transcript, id);
  }
  write_file_atomically(work / "fileids", fileids);
  write_file_atomically(work / "transcription", transcription);

  run_program(command("sphinx_fe", {{"-argfile", (model / "feat.params").string()},
                                    {"-samprate", "16000"},
                                    {"-c", (work / "fileids").string()},
                                    {"-di", feat.string()},
                                    {"-do", feat.string()},
                                    {"-ei", "raw"},
                                    {"-eo", "mfc"},
                                    {"-raw", "yes"},
                                    {"-input_endian", "little"},
                                    {"-dither", how.dither ? "yes" : "no"},
                                    {"-remove_noise", how.remove_noise ? "yes" : "no"}}),
              log);
  // bw reads the model definition as text only, and mixture weights as a Sphinx-III file.
  const fs::path mdef = work / "mdef.txt";
  run_program({adaptation_program("pocketsphinx_mdef_convert").string(), "-text",
               (model / "mdef").string(), mdef.string()},
              log);
  fs::path mixw = model / "mixture_weights";
  if (!fs::exists(mixw)) {
    mixw = work / "mixture_weights";
    sendump_to_mixture_weights(model / "sendump", mixw);
  }
  // The model as bw and map_adapt read it.
  const Options model_options{{"-moddeffn", mdef.string()},
                              {"-ts2cbfn", ts2cb},
                              {"-meanfn", (model / "means").string()},
                              {"-varfn", (model / "variances").string()},
                              {"-mixwfn", mixw.string()},
                              {"-tmatfn", (model / "transition_matrices").string()}};
  Options bw = model_options;
  bw.insert(bw.end(), {{"-dictfn", how.dictionary.string()},
                       {"-fdictfn", (model / "noisedict").string()},
                       {"-ctlfn", (work / "fileids").string()},
                       {"-lsnfn", (work / "transcription").string()},
                       {"-cepdir", feat.string()},
                       {"-cepext", "mfc"},
                       {"-accumdir", acc.string()},
                       {"-timing", "no"}});
  for (const char* key : {"-feat", "-svspec", "-agc", "-cmn", "-varnorm", "-lda", "-ldadim"})
    if (const auto it = params.find(key); it != params.end()) bw.emplace_back(key, it->second);
  run_program(command("bw", bw), log);

  fs::create_directories(out);
  std::vector<std::string> linked;
  if (how.method == AcousticMethod::mllr) {
    run_program(command("mllr_solve", {{"-meanfn", (model / "means").string()},
                                       {"-varfn", (model / "variances").string()},
                                       {"-outmllrfn", (out / "mllr_matrix").string()},
                                       {"-accumdir", acc.string()}}),
                log);
    run_program(command("mllr_transform", {{"-inmeanfn", (model / "means").string()},
                                           {"-outmeanfn", (out / "means").string()},
                                           {"-mllrmat", (out / "mllr_matrix").string()}}),
                log);
    linked = {"variances", "transition_matrices",
              fs::exists(model / "sendump") ? "sendump" : "mixture_weights"};
  } else {
    Options map = model_options;
    map.insert(map.end(), {{"-accumdir", acc.string()},
                           {"-mapmeanfn", (out / "means").string()},
                           {"-mapvarfn", (out / "variances").string()},
                           {"-mapmixwfn", (out / "mixture_weights").string()},
                           {"-maptmatfn", (out / "transition_matrices").string()}});
    run_program(command("map_adapt", map), log);
    // No sendump: pocketsphinx would read it in place of the adapted mixture_weights.
  }
  linked.insert(linked.end(), {"mdef", "feat.params", "noisedict"});
  for (const auto& f : linked) fs::create_symlink(fs::absolute(model / f), out / f);
}

}  // namespace irl::speech
