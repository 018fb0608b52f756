// A bed given as a packing file (bed.file, bed.format) rather than deposited: read, checked
// against the box and for overlaps deeper than a settled packing's, optionally relaxed under
// gravity for bed.relax seconds, and measured like a prepared bed. It enters the world by
// the same path as a deposited bed (a PreparedBed). It is never cached: reading it costs
// less than hashing it, and the relaxation is short.
#pragma once

#include "bed/bed_preparation.hpp"

namespace crater {

/// The bed of `bed.file` in the box [0, width] x [0, height] [m] under `config`. Rows of
/// kind projectile or body (a CSV kind column) are left out and counted. Throws InputError
/// "FILE:LINE: ..." for a bad row (packing_file.hpp), a disk reaching out of the box or
/// overlapping another by more than bed.overlap_tolerance times the smallest radius, and
/// NumericalFailure if the relaxation blows up.
PreparedBed loadGivenBed(const BedDef& bed, const WorldConfig& config, double width,
                         double height, const SettleProgress& progress = {});

}  // namespace crater
