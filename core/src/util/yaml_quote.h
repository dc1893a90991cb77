// Writing YAML by hand (metadata.yaml, a session's log): a string as a scalar.
#pragma once

#include <string>

namespace irl {

/// `s` as a double-quoted YAML scalar.
std::string yaml_quote(const std::string& s);

}  // namespace irl
