// A saved Growing When Required network (gwr.h): a small text file, so that the
// gesture recogniser's trained networks can be read, diffed and reused.
//
//   irl-gwr 1
//   dimension 6
//   labels 7                          (0: no histograms)
//   activity_threshold 0.9            (then every other GwrParams field, one a line,
//   ...                                in the order of gwr_file.cpp's table)
//   nodes 57
//   node <habituation> <dimension weights>          (one line per node, in order)
//   edges 80
//   edge <i> <j> <age>                              (i < j, one line per edge)
//   histogram <labels counts>                       (one line per node, if labels > 0)
//   checksum <FNV-1a 64 of every byte before this line, 16 hex digits>
//
// Numbers are written in their shortest round-trip form, so a loaded network finds
// the same best-matching units and labels as the saved one.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "gwr.h"

namespace irl::gesture {

/// The file's text, checksum line included.
std::string gwr_to_text(const Gwr& net);

/// Parses and checks a text made by gwr_to_text(); any problem (truncated, altered,
/// malformed, out of range) throws std::invalid_argument "<source>:<line>: what".
Gwr gwr_from_text(std::string_view text, const std::string& source);

/// Writes the file atomically (a temporary file beside it, renamed into place).
void save_gwr(const std::filesystem::path& path, const Gwr& net);

/// Reads a file written by save_gwr(); a missing, truncated, altered or malformed file
/// throws std::invalid_argument naming the file and the line.
Gwr load_gwr(const std::filesystem::path& path);

}  // namespace irl::gesture
