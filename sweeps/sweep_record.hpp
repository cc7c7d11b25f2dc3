#pragma once
// What a sweep's rows were computed from, so that `--resume` never mixes rows of another sweep.
//
// The record is a canonical serialisation of the *parsed* SweepSpec, as (key, value) lines in a
// fixed order: vmc's version, the job and its base problem (EvaluationJob::record), the
// parameters in order with their grids (kind, range, count, list values, every number %.17g),
// Latin-hypercube samples and seed, the outputs in order, and the number of points. Two specs
// that differ in comments, key order or number spelling (5 vs 5.0) give the same record; any
// change to what is computed gives another. A journal's first line carries the record's hash;
// the record itself is kept beside the journals, so a refused resume can say what changed.

#include <string>
#include <utility>
#include <vector>

#include "sweeps/sweep_spec.hpp"

namespace vmc {

using SweepRecord = std::vector<std::pair<std::string, std::string>>;

SweepRecord sweepRecord(const SweepSpec& spec);

/// "key = value" lines, and back (an unreadable line is kept whole as a key with no value).
std::string recordText(const SweepRecord& record);
SweepRecord parseRecord(const std::string& text);

/// 64-bit FNV-1a of recordText, as 16 hex digits.
std::string recordHash(const SweepRecord& record);

/// "" when equal; else what changed, for a message: `parameter wv range (was 1 .. 60, now 1 ..
/// 50), outputs (was ..., now ...)`, at most three keys and a count of the rest.
std::string recordChanges(const SweepRecord& was, const SweepRecord& now);

/// %.17g, "" for NaN, "inf"/"-inf": how sweep CSVs and records write numbers (exact round trip).
std::string exactNumber(double x);

}  // namespace vmc
