// Contextual affordances learned by a multi-layer perceptron, as in Cruz, Parisi and
// Wermter (IJCNN 2018), docs/method.md section 4: effect = f(state, action), 20 inputs (the
// 13 state components and the 7 actions, sizes taken from the environment), 30
// sigmoid hidden units, 13 outputs (the next state's encoding, zeros for a failed
// state), trained with Levenberg-Marquardt (Hagan and Menhaj 1994) for 100 epochs on
// every (state, action) pair episodes can meet. A prediction means "fails" when no
// output exceeds 0.5.
//
// The trained network is saved under cache_dir, named by the hash of its training
// set and settings, and reused while the hash matches; a damaged cache file is
// reported and retrained. `load` names a saved network to use instead of training.
//
// Parameters: hidden (30), epochs (100), mu (0.001), mu_factor (10), mu_max (1e10),
// output (linear | sigmoid), holdout (0: the share of pairs kept out of training),
// cache_dir ("cache/affordance_mlp", "" for no cache), load ("").
#include <chrono>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "irl/affordance.h"
#include "irl/hash.h"
#include "levenberg_marquardt.h"
#include "network_file.h"

namespace irl::affordance_mlp {

namespace fs = std::filesystem;

struct Settings {
  int hidden = 30;
  bool sigmoid_output = false;
  double holdout = 0;
  mlp::LmSettings lm;
  std::string cache_dir, load;
  bool retrain = false;
  std::uint64_t seed = 0;
};

class AffordanceMlp final : public Affordance {
 public:
  AffordanceMlp(const Environment& env, const Settings& settings) : env_(env) {
    inputs_ = env.encoding_size() + env.num_actions();
    outputs_ = env.encoding_size();
    if (!settings.load.empty()) {
      load_given(settings.load);
    } else {
      train_or_reuse(settings);
    }
    const int n = env.num_states(), m = env.num_actions();
    fails_.resize(static_cast<std::size_t>(n) * m);
    std::vector<float> effect(static_cast<std::size_t>(outputs_));
    for (int s = 0; s < n; ++s)
      for (int a = 0; a < m; ++a) {
        predict(s, a, effect);
        fails_[static_cast<std::size_t>(s) * m + a] = effect_is_failure(effect);
      }
  }

  void predict(int state, int action, std::span<float> effect) const override {
    float input[1024];
    const std::span<float> x(input, static_cast<std::size_t>(inputs_));
    affordance_input(env_, state, action, x);
    net_.forward(x, effect);
  }

  // The network's verdict for every pair, computed once at creation from predict():
  // the loop then pays a table lookup per decision.
  bool predicts_failure(int state, int action) const override {
    return fails_[static_cast<std::size_t>(state) * env_.num_actions() + action] != 0;
  }

  std::vector<double> training_errors() const override { return errors_; }

 private:
  void load_given(const std::string& path) {
    mlp::NetworkFile file;
    try {
      file = mlp::load_network(path);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());
    }
    if (file.net.inputs != inputs_ || file.net.outputs != outputs_)
      throw std::invalid_argument(fmt::format(
          "{}: the network has {} inputs and {} outputs; this environment needs {} inputs "
          "({} state components + {} actions) and {} outputs",
          path, file.net.inputs, file.net.outputs, inputs_, env_.encoding_size(),
          env_.num_actions(), outputs_));
    net_ = std::move(file.net);
  }

  void train_or_reuse(const Settings& settings) {
    const auto pairs = affordance_pairs(env_, settings.holdout, settings.seed);
    Eigen::MatrixXd x, t;
    std::vector<float> in(static_cast<std::size_t>(inputs_)),
        out(static_cast<std::size_t>(outputs_));
    std::vector<const AffordancePair*> train;
    for (const auto& p : pairs)
      if (!p.held_out) train.push_back(&p);
    if (train.empty()) throw std::invalid_argument("holdout leaves no pair to train on");
    x.resize(static_cast<Eigen::Index>(train.size()), inputs_);
    t.resize(static_cast<Eigen::Index>(train.size()), outputs_);
    Fnv1a hash;
    for (std::size_t n = 0; n < train.size(); ++n) {
      affordance_input(env_, train[n]->state, train[n]->action, in);
      affordance_target(env_, train[n]->state, train[n]->action, out);
      hash.update_values(std::span<const float>(in));
      hash.update_values(std::span<const float>(out));
      for (int i = 0; i < inputs_; ++i)
        x(static_cast<Eigen::Index>(n), i) = in[static_cast<std::size_t>(i)];
      for (int k = 0; k < outputs_; ++k)
        t(static_cast<Eigen::Index>(n), k) = out[static_cast<std::size_t>(k)];
    }
    hash.update(fmt::format("|{} {} {} {} {} {} {}", settings.hidden, settings.sigmoid_output,
                            settings.lm.epochs, settings.lm.mu, settings.lm.mu_factor,
                            settings.lm.mu_max, settings.seed));
    hash.update(fmt::format("|lm {}", mlp::kTrainerRevision));
    const std::string key = fmt::format("{:016x}", hash.value());
    const fs::path cache = settings.cache_dir.empty()
                               ? fs::path()
                               : fs::path(settings.cache_dir) / ("affordance_mlp-" + key + ".net");
    if (!cache.empty() && fs::exists(cache) && !settings.retrain) {
      try {
        mlp::NetworkFile file = mlp::load_network(cache);
        if (file.training_hash == key && file.net.inputs == inputs_ &&
            file.net.outputs == outputs_ && file.net.hidden == settings.hidden) {
          net_ = std::move(file.net);
          return;
        }
        fmt::print(stderr, "affordance_mlp: {} does not match this training set; retraining\n",
                   cache.string());
      } catch (const std::runtime_error& e) {
        fmt::print(stderr, "affordance_mlp: unusable cache ({}); retraining\n", e.what());
      }
    }
    const auto start = std::chrono::steady_clock::now();
    net_ = mlp::Mlp::random(inputs_, settings.hidden, outputs_, settings.sigmoid_output,
                            derive_seed(settings.seed, 0x6166666f7264ULL));  // "afford"
    errors_ = mlp::train_levenberg_marquardt(net_, x, t, settings.lm).mse;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print(stderr, "affordance_mlp: trained {} epochs on {} pairs in {:.2f} s, MSE {:.3g}{}\n",
               errors_.size() - 1, train.size(), seconds, errors_.back(),
               cache.empty() ? "" : "; saved " + cache.string());
    if (!cache.empty()) mlp::save_network(cache, {net_, key, errors_.back()});
  }

  const Environment& env_;
  int inputs_ = 0, outputs_ = 0;
  mlp::Mlp net_;
  std::vector<char> fails_;
  std::vector<double> errors_;
};

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::affordance,
      .name = "affordance_mlp",
      .version = "1.0.0",
      .doc =
          "contextual affordances by a Levenberg-Marquardt-trained perceptron (Cruz et al. 2018)",
      .params =
          {
              integer("hidden", 30, "sigmoid hidden units").at_least(1).at_most(mlp::kMaxHidden),
              integer("epochs", 100, "Levenberg-Marquardt epochs").at_least(0).at_most(100000),
              real("mu", 1e-3, "initial damping of the Levenberg-Marquardt step").above(0),
              real("mu_factor", 10,
                   "mu is divided by it after a good step, multiplied after a bad one")
                  .above(1),
              real("mu_max", 1e10, "training stops when mu exceeds this").above(0),
              choice("output", {"linear", "sigmoid"}, "linear", "activation of the output layer"),
              real("holdout", 0.0, "share of the pairs kept out of training").at_least(0).below(1),
              text("cache_dir", "cache/affordance_mlp",
                   "where trained networks are kept; '' for none")
                  .names_output(),
              text("load", "", "a saved network to use instead of training"),
              boolean("retrain", false, "train even when the cache holds this network"),
          },
      .create = [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        const Params& p = args.params;
        Settings s;
        s.hidden = static_cast<int>(p.get_int("hidden"));
        s.sigmoid_output = p.get_text("output") == "sigmoid";
        s.holdout = p.get_real("holdout");
        s.lm = {static_cast<int>(p.get_int("epochs")), p.get_real("mu"), p.get_real("mu_factor"),
                p.get_real("mu_max")};
        s.cache_dir = p.get_text("cache_dir");
        s.load = p.get_text("load");
        s.retrain = p.get_bool("retrain");

        s.seed = args.seed;
        const Environment& env = *args.environment;
        if (env.encoding_size() + env.num_actions() > 1024)
          throw std::invalid_argument("the environment's encoding is too large for affordance_mlp");
        // Levenberg-Marquardt holds J^T J (weights squared) twice: keep it to ~1.6 GB.
        const long weights = (env.encoding_size() + env.num_actions() + 1L) * s.hidden +
                             (s.hidden + 1L) * env.encoding_size();
        if (weights > 10000)
          throw std::invalid_argument(fmt::format(
              "{} hidden units make {} weights; Levenberg-Marquardt's J^T J would need {:.1f} GB "
              "(at most 10,000 weights)",
              s.hidden, weights, 2.0 * 8 * weights * weights / 1e9));
        return std::make_unique<AffordanceMlp>(env, s);
      }};
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::affordance_mlp
