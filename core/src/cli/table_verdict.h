// How a picture of the table is marked (cli/table_renderer.h draws it, and
// cli/table_drawing.h colours it).
#pragma once

namespace irl::cli {

/// How a picture is marked: the failed state in red, the final state in green, an
/// episode cut off at max_steps in amber.
enum class Verdict { none, failed, final, truncated };

}  // namespace irl::cli
