// A bank of labelled recordings (speech utterances, gesture sequences): a manifest
// CSV beside the files, header `path,class,speaker,take,split` (further columns, such
// as snr_db, are kept as annotations), paths relative to the manifest's folder. The
// class is an advice class or `none` (kNoneClass): a recording that is no advice,
// label kNoLabel, which recognisers may learn to refuse and the loop never draws.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "irl/recognizer.h"

namespace irl {

/// The class of recordings that are no advice (motion or speech that is no command).
inline constexpr std::string_view kNoneClass = "none";

struct Bank {
  std::filesystem::path manifest;
  std::vector<Recording> recordings;
  std::vector<std::string> annotation_names;          ///< extra columns
  std::vector<std::vector<std::string>> annotations;  ///< per recording
  std::vector<std::string> classes;                   ///< class names by label
};

/// Reads and checks a manifest: every row's file exists, its class is one of
/// `classes` or `none`, its take an integer and its split train or test. Problems are an
/// InputError naming the manifest, the line and the column.
Bank read_bank(const std::filesystem::path& manifest, const std::vector<std::string>& classes);

/// A new draw of the bank's split, for one replicate: its speakers (in the order they
/// first appear) shuffled with `seed`, the first as many as were train speakers
/// become the train speakers, the others test speakers; a speaker's recordings stay
/// together, so test speakers stay unseen. A bank with no train speaker or no test
/// speaker is left as it is.
void redraw_split(Bank& bank, std::uint64_t seed);

/// The seed of a replicate's draw of `bank`: from the experiment's seed, the replicate
/// and the manifest's content, never from where the bank lies, so that the same bank
/// in another folder or on another machine draws the same split.
std::uint64_t split_seed(std::uint64_t experiment_seed, const Bank& bank, int replicate);

}  // namespace irl
