#pragma once
#include <cstdint>
#include <string>

namespace quicksand {

/// The checkpoint file format: "QSCHKPT" then this version. A reader refuses any other version.
inline constexpr std::uint32_t checkpoint_format_version = 4;
/// The oldest format a stage may start from (3 added the probes' state and 4 the particle stop
/// events' state at the end, which stages do not read).
inline constexpr std::uint32_t oldest_stage_format_version = 2;

/// A 64-bit FNV-1a hash of `text`: stable across builds, for the case fingerprint of a checkpoint.
std::uint64_t fingerprint(const std::string& text);

}  // namespace quicksand
