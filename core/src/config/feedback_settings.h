// The experiment's feedback section: the host's keys (probability, theta_min,
// delivery) and, for recorded delivery, the modalities (each a recogniser and a bank)
// and the integration rule.
//
//   feedback:
//     probability: 0.3
//     theta_min: 0.25
//     delivery: recorded
//     integration: {plugin: cruz2018}
//     modalities:
//       speech:   {recognizer: {plugin: speech_docks}, bank: banks/speech/manifest.csv}
//       gestures: {recognizer: {plugin: gesture_gwr}, bank: banks/gestures/manifest.csv}
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "config/experiment.h"

namespace irl {

/// The host's own keys of the feedback section.
const std::vector<ParamSpec>& feedback_specs();

/// Validates the feedback section of `tree`; problems are appended, the resolved
/// section is set in `resolved`. A relative bank path is looked for from the current
/// folder, then beside the file that names it, then in the source tree; a bank found
/// nowhere keeps its path and is reported when the point is prepared.
FeedbackSettings resolve_feedback(const ConfigNode& tree, const Registry& registry,
                                  std::vector<Diagnostic>& problems, ConfigNode& resolved);

/// Where a bank path named at `origin` is looked for: as given (from the current
/// folder), beside the file that names it, then in the source tree; the first that
/// exists, or the path as given when none does. `tried` receives every place looked.
std::filesystem::path find_bank(const std::string& text, const Origin& origin,
                                std::vector<std::filesystem::path>* tried = nullptr);

/// How to make the bank at `manifest` (a hint for an error: the tool and its flag).
std::string bank_hint(const std::filesystem::path& manifest);

}  // namespace irl
