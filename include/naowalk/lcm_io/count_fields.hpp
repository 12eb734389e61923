#pragma once
// Where naowalk's LCM types keep the counts of their variable-length arrays, so that a decoder can
// refuse a corrupt count before the generated code allocates that many elements (a log's bytes
// could otherwise ask for gigabytes). Each count is an int32 at a fixed byte offset of the encoded
// message (fingerprint included), because only fixed-size fields come before it; lcm_io's tests
// check every offset against an encoded message.

#include <array>
#include <cstddef>

#include "naowalk/stability_t.hpp"
#include "naowalk/walk_state_t.hpp"

namespace naowalk::lcm_io {

struct CountField {
  std::size_t offset;         // bytes from the start of the encoded message
  std::size_t element_bytes;  // the fewest bytes one element of its arrays takes encoded
};

// The count fields of Msg: none unless specialised.
template <class Msg>
struct CountFields {
  static constexpr std::array<CountField, 0> kFields{};
};

// num_joints: fingerprint 8, utime 8, step 4, step_kind 1, phase 1, t_step 8, support_foot 1.
// Each joint has a name (4-byte length, at least a NUL) and three doubles.
template <>
struct CountFields<naowalk::walk_state_t> {
  static constexpr std::array<CountField, 1> kFields{{{31, 5 + 3 * 8}}};
};

// num_aos_points: fingerprint 8, utime 8, status 1, support_foot 1, fsr 8 x 8, fsr_on_ground 8,
// fsr_S 8 x 3 x 8, cop_S, cop_gt_S and zmp_S 3 x 2 x 8. Each point is two doubles.
template <>
struct CountFields<naowalk::stability_t> {
  static constexpr std::array<CountField, 1> kFields{{{330, 2 * 8}}};
};

}  // namespace naowalk::lcm_io
