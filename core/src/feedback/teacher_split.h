// The paper's protocol as a split of a bank (`feedback.split: teacher`, docs/feedback.md,
// "The teacher split"): one teacher per replicate, a speaker of the speech bank or a
// subject of the gesture bank; the recognisers train on the teacher's first takes of
// every class and the advice is drawn from the teacher's other takes. Nobody else's
// recordings are used.
#pragma once

#include <cstdint>
#include <string>

#include "feedback/recording_bank.h"

namespace irl {

/// The teacher of `replicate` (0 for a run of one replicate, else 1..R): the bank's
/// speakers in an order shuffled with `experiment_seed` and the bank's content (never
/// its path), replicate r taking the r-th, so that up to as many replicates as the bank
/// has speakers each have a teacher of their own; replicate 0 has replicate 1's. Past
/// the last speaker a new order begins (a new shuffle every that many replicates).
std::string teacher_of(const Bank& bank, std::uint64_t experiment_seed, int replicate);

/// Keeps only `teacher`'s recordings in `bank` (and their annotations): of each class,
/// the recordings of the teacher's `train_per_class` lowest take numbers become train
/// recordings, those of its other takes test recordings. A take's recordings (the
/// speech bank's noise variants of one utterance) stay together. A class of which the
/// teacher has fewer than train_per_class + 1 takes is an InputError naming the
/// manifest, the teacher and the class, ended by `remedy` (how to make a bank with
/// more takes); so is a teacher the bank does not hold.
void split_by_teacher(Bank& bank, const std::string& teacher, int train_per_class,
                      const std::string& remedy);

}  // namespace irl
