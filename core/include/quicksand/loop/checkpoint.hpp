#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace quicksand {

/// The first 8 bytes of every checkpoint file.
inline constexpr char checkpoint_magic[8] = {'Q', 'S', 'C', 'H', 'K', 'P', 'T', '\0'};
/// The checkpoint file format: "QSCHKPT\0", this version (uint32), the state, then a trailer
/// (checkpoint_trailer_bytes): the byte length of everything before the trailer and the FNV-1a
/// 64 checksum of those bytes (uint64 each). A restart reads this version only.
inline constexpr std::uint32_t checkpoint_format_version = 5;
/// The oldest format a stage may start from (3 added the probes' state and 4 the particle stop
/// events' state at the end, which stages do not read; 2 to 4 have no trailer).
inline constexpr std::uint32_t oldest_stage_format_version = 2;
/// Bytes of the trailer of a format-5 checkpoint.
inline constexpr std::size_t checkpoint_trailer_bytes = 16;

/// A 64-bit FNV-1a hash of `text`: stable across builds, for the case fingerprint of a checkpoint
/// and the checksum of its bytes (a single changed byte always changes it).
std::uint64_t fingerprint(std::string_view text);

/// Appends the trailer to `bytes` (a whole checkpoint from its magic to its last part).
void seal_checkpoint(std::string& bytes);

/// A checkpoint file whose length, magic, version and (format 5) checksum were checked.
struct CheckedCheckpoint {
  std::uint32_t version = 0;
  std::string_view state;  ///< the bytes after the version and before the trailer (a view of the file)
};

/// Checks a whole checkpoint file before anything of it is parsed: its magic, its format version
/// (from `oldest` to checkpoint_format_version) and, for format 5, its trailer (length and
/// checksum). Throws io::CheckpointError saying what is wrong: too short, not a checkpoint,
/// another version, truncated, bytes appended, bytes changed.
CheckedCheckpoint check_checkpoint(std::string_view file, std::uint32_t oldest);

}  // namespace quicksand
