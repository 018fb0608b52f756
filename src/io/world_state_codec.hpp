// A WorldState as bytes and back, for checkpoints: every array whole, in its stored order,
// so that decoding gives back the very bits the world held.
#pragma once

#include "core/world_state.hpp"
#include "io/binary_codec.hpp"

namespace crater {

void encodeWorldState(BinaryWriter& out, const WorldState& state);
/// Throws std::out_of_range when the bytes end early or an array length is impossible.
WorldState decodeWorldState(BinaryReader& in);

}  // namespace crater
