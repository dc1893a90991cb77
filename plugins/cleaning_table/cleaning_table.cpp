#include "cleaning_table.h"
#include "table_view.h"

#include <deque>
#include <stdexcept>

#include <fmt/format.h>

namespace irl::cleaning_table {

namespace {

const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::environment,
      .name = "cleaning_table",
      .version = "1.0.0",
      .doc =
          "table-cleaning task of Cruz, Parisi and Wermter (IJCNN 2018), docs/method.md section 1",
      .params =
          {
              choice("initial_goblet", {"left", "right", "random"}, "left",
                     "where the goblet stands at the start of an episode"),
              real("reward_final", 1.0, "reward on entering the final state"),
              real("reward_failed", -1.0, "reward on entering a failed state"),
              real("reward_step", -0.01, "reward of every other transition"),
          },
      .create = [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        const Params& p = args.params;
        return std::make_unique<CleaningTable>(
            p.get_text("initial_goblet"), p.get_real("reward_final"), p.get_real("reward_failed"),
            p.get_real("reward_step"));
      },
      .task =
          "The robot's hand cleans both sides of a table; a goblet stands on one of them. "
          "The sponge is taken (grasp) and put back (place) at home, and wipes only a side "
          "where the goblet does not stand, so the goblet is carried to a clean side (grasp, "
          "go, place) with a free hand. The task is done when both sides are clean and the "
          "hand is free at home. Wiping under the goblet or at home, grasping with a full "
          "hand, placing the goblet at home or the sponge away from home, and abort fail and "
          "end the episode. The clean table earns reward_final, a failure reward_failed, "
          "every other step reward_step.",
      .view = [](const Environment& env) -> std::unique_ptr<View> {
        return std::make_unique<TableView>(static_cast<const CleaningTable&>(env));
      }};
  return d;
}

constexpr const char* kObjectNames[] = {"free", "sponge", "goblet"};
constexpr const char* kPlaceNames[] = {"left", "right", "home"};
constexpr const char* kActionNames[] = {"go_left", "go_right", "go_home", "grasp",
                                        "place",   "wipe",     "abort"};

}  // namespace

IRL_PLUGIN(describe_plugin)

int TableState::code() const {
  return (((hand_object * 3 + hand_position) * 3 + goblet_position) * 2 + left_clean) * 2 +
         right_clean;
}

bool is_final_state(const TableState& s) {
  return s.hand_object == kFree && s.hand_position == kHome && s.left_clean && s.right_clean;
}

bool apply(const TableState& s, int action, TableState& next) {
  next = s;
  switch (action) {
    case kGoLeft:
    case kGoRight:
    case kGoHome:
      next.hand_position = action;  // the actions are numbered like the places
      if (s.hand_object == kGoblet) next.goblet_position = action;
      return true;
    case kGrasp:
      if (s.hand_object != kFree) return false;
      if (s.hand_position == s.goblet_position) return next.hand_object = kGoblet, true;
      if (s.hand_position == kHome) return next.hand_object = kSponge, true;
      return false;
    case kPlace:
      if (s.hand_object == kGoblet && s.hand_position != kHome) {
        next.goblet_position = s.hand_position;
        return next.hand_object = kFree, true;
      }
      if (s.hand_object == kSponge && s.hand_position == kHome)
        return next.hand_object = kFree, true;
      return false;
    case kWipe:
      if (s.hand_object != kSponge || s.hand_position == kHome ||
          s.goblet_position == s.hand_position)
        return false;
      (s.hand_position == kLeft ? next.left_clean : next.right_clean) = true;
      return true;
    default:  // abort
      return false;
  }
}

CleaningTable::CleaningTable(const std::string& initial_goblet, double reward_final,
                             double reward_failed, double reward_step) {
  ids_.fill(kFailedState);
  std::vector<TableState> starts;
  for (int place : {kLeft, kRight}) {
    TableState s;
    s.goblet_position = place;
    if (initial_goblet == kPlaceNames[place] || initial_goblet == "random") starts.push_back(s);
  }
  if (starts.empty()) throw std::invalid_argument("initial_goblet must be left, right or random");
  // Breadth-first from the goblet-left state, first without going past final states
  // (ids 0..52 are the states episodes visit), then through them, so that ids do not
  // depend on the option and every next state of the model has an id.
  std::deque<TableState> queue;
  std::vector<TableState> finals;
  bool past_finals = false;
  auto visit = [&](const TableState& s) {
    if (ids_[s.code()] != kFailedState) return;
    ids_[s.code()] = static_cast<int>(states_.size());
    states_.push_back(s);
    if (is_final_state(s) && !past_finals)
      finals.push_back(s);
    else
      queue.push_back(s);
  };
  auto expand = [&] {
    while (!queue.empty()) {
      const TableState s = queue.front();
      queue.pop_front();
      for (int a = 0; a < kNumActions; ++a) {
        TableState next;
        if (apply(s, a, next)) visit(next);
      }
    }
  };
  visit(TableState{});
  for (const auto& s : starts) visit(s);
  expand();
  past_finals = true;
  queue.assign(finals.begin(), finals.end());
  expand();
  for (const auto& s : starts) initial_ids_.push_back(ids_[s.code()]);

  outcomes_.resize(states_.size() * kNumActions);
  for (std::size_t i = 0; i < states_.size(); ++i) {
    for (int a = 0; a < kNumActions; ++a) {
      TableState next;
      Outcome& o = outcomes_[i * kNumActions + a];
      if (!apply(states_[i], a, next)) {
        o = Outcome{kFailedState, reward_failed, true};
      } else if (is_final_state(next)) {
        o = Outcome{ids_[next.code()], reward_final, true};
      } else {
        o = Outcome{ids_[next.code()], reward_step, false};
      }
    }
  }
}

std::vector<int> CleaningTable::initial_states() const { return initial_ids_; }

int CleaningTable::initial_state(Rng& rng) const {
  if (initial_ids_.size() == 1) return initial_ids_[0];
  return initial_ids_[rng.below(static_cast<std::uint32_t>(initial_ids_.size()))];
}

void CleaningTable::encode(int s, std::span<float> out) const {
  const TableState& t = states_[s];
  std::fill(out.begin(), out.begin() + 13, 0.0f);
  out[t.hand_object] = 1;
  out[3 + t.hand_position] = 1;
  out[6 + t.goblet_position] = 1;
  out[9 + (t.left_clean ? 1 : 0)] = 1;
  out[11 + (t.right_clean ? 1 : 0)] = 1;
}

std::string CleaningTable::describe(int s) const {
  const TableState& t = states_[s];
  return fmt::format("hand={}@{} goblet={} left={} right={}", kObjectNames[t.hand_object],
                     kPlaceNames[t.hand_position], kPlaceNames[t.goblet_position],
                     t.left_clean ? "clean" : "dirty", t.right_clean ? "clean" : "dirty");
}

std::string_view CleaningTable::action_name(int a) const { return kActionNames[a]; }

}  // namespace irl::cleaning_table
