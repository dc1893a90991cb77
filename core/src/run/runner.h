// Runs the agents of a point in parallel. Each agent's seed derives from
// (experiment seed, point, agent) and each agent writes only its own slot, so the
// results do not depend on the number of threads.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "config/experiment.h"
#include "run/interactive_loop.h"
#include "feedback/recorded_feedback.h"

namespace irl {

/// Per episode, what a point's agents recorded besides their returns, summed over the
/// agents. Counts: their sums do not depend on the order the agents finish in.
struct EpisodeTotals {
  std::int64_t success = 0, failure = 0, steps = 0, advice_offered = 0, advice_accepted = 0,
               advice_correct = 0, bypasses = 0;
  /// Adds an episode's record or other totals (both name their counts alike).
  template <class Counts>
  void add(const Counts& c) {
    success += c.success;
    failure += c.failure;
    steps += c.steps;
    advice_offered += c.advice_offered;
    advice_accepted += c.advice_accepted;
    advice_correct += c.advice_correct;
    bypasses += c.bypasses;
  }
};

/// What one point's run keeps in memory: the returns themselves (agents x episodes
/// doubles) and per-episode totals, not every episode's record.
struct PointResult {
  int agents = 0, episodes = 0;
  std::vector<double> returns;        ///< agent-major: agent a's episode e at a * episodes + e
  std::vector<EpisodeTotals> totals;  ///< per episode
  double seconds = 0;
  std::int64_t steps = 0;
  int threads = 1;
  std::string feedback_metadata;  ///< the feedback channel's block of metadata.yaml
  /// run.save_q: each agent's Q table after its last episode (irl/q_table_file.h).
  std::vector<std::string> q_tables;
};

/// The instances a point shares between its agents.
struct PointSetup {
  std::unique_ptr<Environment> environment;
  std::unique_ptr<FeedbackChannel> channel;
  std::unique_ptr<Affordance> affordance;  ///< null without contextual affordances
};

/// The seeds of one agent's parts, derived from (experiment seed, point, agent).
struct AgentSeeds {
  std::uint64_t learner, trainer, loop, availability;
};
AgentSeeds agent_seeds(const Point& point, int agent);

/// The loop's feedback type for feedback.type's text.
FeedbackType feedback_type(const std::string& type);

/// One agent of a point as the runner makes it: its learner, its trainer and its loop,
/// seeded from (experiment seed, point, agent), so that `irl replay` replays the very
/// agent of the results. Refers to `setup`, which must outlive it.
class Agent final {
 public:
  Agent(const Point& point, const PointSetup& setup, int agent);
  InteractiveLoop& loop() { return *loop_; }
  const Learner& learner() const { return *learner_; }

 private:
  std::unique_ptr<Learner> learner_;
  std::unique_ptr<Trainer> trainer_;
  std::unique_ptr<InteractiveLoop> loop_;
};

/// Creates the environment and channel and checks that the per-agent plugins can
/// be created; plugin complaints about their parameters are InputErrors. With
/// `models`, also creates the models a point trains or loads (the affordance model);
/// validation leaves them out, as they may take time and write caches. The banks of
/// recorded feedback are checked either way; their predictions are computed (or read
/// from the cache) with `models`.
PointSetup prepare_point(const Point& point, bool models = true,
                         const PredictionOptions& options = {});

/// Runs every agent of `point`; `episodes_done` is advanced as episodes finish. With
/// `returns`, each agent's returns are handed to it as the agent finishes.
/// A callback handed each agent's returns as the agent finishes (from the thread that ran
/// it; calls may overlap), e.g. ReturnsWriter::add.
using AgentReturns = std::function<void(int agent, std::span<const double> returns)>;

PointResult run_point(const Point& point, const PointSetup& setup, int threads,
                      std::atomic<std::int64_t>& episodes_done,
                      const AgentReturns& returns = nullptr);


}  // namespace irl
