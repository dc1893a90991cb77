#include "run/runner.h"

#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "config/instantiate.h"
#include "feedback/channel_factory.h"
#include "irl/q_table_file.h"
#include "util/threads.h"

namespace irl {

namespace {

constexpr std::uint64_t kLearnerStream = 1;
constexpr std::uint64_t kTrainerStream = 2;
constexpr std::uint64_t kLoopStream = 3;
constexpr std::uint64_t kAvailabilityStream = 4;

void run_agent(const Point& point, const PointSetup& setup, int agent,
               std::vector<EpisodeRecord>& out, std::string& q_table,
               std::atomic<std::int64_t>& episodes_done) {
  Agent a(point, setup, agent);
  out.resize(static_cast<std::size_t>(point.run.episodes));
  // The shared count is advanced every kEpisodesPerCount episodes, not every episode:
  // threads that add to one counter fight over its cache line (a locked add per
  // episode of about 1.3 us was 13% of a 2-thread run's samples). The progress line
  // reads it every few seconds.
  constexpr int kEpisodesPerCount = 64;
  int uncounted = 0;
  for (auto& record : out) {
    record = a.loop().run_episode();
    if (++uncounted == kEpisodesPerCount) {
      episodes_done.fetch_add(uncounted, std::memory_order_relaxed);
      uncounted = 0;
    }
  }
  if (uncounted > 0) episodes_done.fetch_add(uncounted, std::memory_order_relaxed);
  if (point.run.save_q)
    q_table = q_table_csv(a.learner(), *setup.environment, point.environment.descriptor().name);
}

}  // namespace

FeedbackType feedback_type(const std::string& type) {
  if (type == "evaluation") return FeedbackType::evaluation;
  if (type == "persistent") return FeedbackType::persistent;
  return FeedbackType::advice;
}

AgentSeeds agent_seeds(const Point& point, int agent) {
  const std::uint64_t key = point.seed_key();
  const auto a = static_cast<std::uint64_t>(agent);
  return {derive_seed(point.seed, key, a, kLearnerStream),
          derive_seed(point.seed, key, a, kTrainerStream),
          derive_seed(point.seed, key, a, kLoopStream),
          derive_seed(point.seed, key, a, kAvailabilityStream)};
}

Agent::Agent(const Point& point, const PointSetup& setup, int agent) {
  const AgentSeeds seeds = agent_seeds(point, agent);
  const Environment& env = *setup.environment;
  learner_ = instantiate<Learner>(point.learner, &env, seeds.learner);
  trainer_ =
      instantiate<Trainer>(point.trainer, &env, seeds.trainer, point.environment.descriptor().name);
  const LoopParts parts{.environment = env,
                        .learner = *learner_,
                        .trainer = *trainer_,
                        .channel = *setup.channel,
                        .feedback_probability = point.feedback.probability,
                        .theta_min = point.feedback.theta_min,
                        .max_steps = point.run.max_steps,
                        .affordance = setup.affordance.get(),
                        .eta = point.eta,
                        .type = feedback_type(point.feedback.type),
                        .evaluation_weight = point.feedback.evaluation_weight,
                        .retention = point.feedback.retention};
  loop_ = std::make_unique<InteractiveLoop>(parts, seeds.loop, seeds.availability);
}

PointSetup prepare_point(const Point& point, bool models, const PredictionOptions& options) {
  PointSetup setup;
  setup.environment = instantiate<Environment>(point.environment, nullptr, point.seed);
  const Environment& env = *setup.environment;
  if (env.num_actions() < 1 || env.num_actions() > kMaxActions || env.num_states() < 1) {
    throw PluginError(fmt::format(
        "environment '{}' reports {} states and {} actions (1 to {} "
        "actions are supported)",
        point.environment.descriptor().name, env.num_states(), env.num_actions(), kMaxActions));
  }
  setup.channel = make_feedback_channel(point, env, models, options);
  // Creating agent 0's parts once surfaces plugin complaints before anything runs.
  instantiate<Learner>(point.learner, &env, 0);
  instantiate<Trainer>(point.trainer, &env, 0, point.environment.descriptor().name);
  if (models && point.affordance.entry != nullptr)
    setup.affordance = instantiate<Affordance>(point.affordance, &env, point.seed);
  return setup;
}

PointResult run_point(const Point& point, const PointSetup& setup, int threads,
                      std::atomic<std::int64_t>& episodes_done, const AgentReturns& returns) {
  PointResult result;
  const int agents = point.run.agents;
  const auto episodes = static_cast<std::size_t>(point.run.episodes);
  result.agents = agents;
  result.episodes = point.run.episodes;
  result.returns.resize(static_cast<std::size_t>(agents) * episodes);
  result.totals.resize(episodes);
  if (point.run.save_q) result.q_tables.resize(static_cast<std::size_t>(agents));
  result.threads = std::min(resolve_threads(threads), agents);

  const auto start = std::chrono::steady_clock::now();
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex mutex;  // guards failure and result.totals
  auto work = [&] {
    // Each thread sums its agents' counts apart and adds them once at the end.
    std::vector<EpisodeTotals> totals(episodes);
    std::vector<EpisodeRecord> records;
    std::string unsaved;
    for (int a = next.fetch_add(1); a < agents; a = next.fetch_add(1)) {
      try {
        const auto i = static_cast<std::size_t>(a);
        run_agent(point, setup, a, records, point.run.save_q ? result.q_tables[i] : unsaved,
                  episodes_done);
        double* row = result.returns.data() + i * episodes;
        for (std::size_t e = 0; e < episodes; ++e) {
          row[e] = records[e].ret;
          totals[e].add(records[e]);
        }
        if (returns) returns(a, {row, episodes});
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next.store(agents);
      }
    }
    std::lock_guard lock(mutex);
    for (std::size_t e = 0; e < episodes; ++e) result.totals[e].add(totals[e]);
  };
  run_on_threads(result.threads, work);
  if (failure) std::rethrow_exception(failure);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& t : result.totals) result.steps += t.steps;
  result.feedback_metadata = setup.channel->metadata_yaml();
  return result;
}

}  // namespace irl
