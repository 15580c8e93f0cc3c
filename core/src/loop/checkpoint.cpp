#include "quicksand/loop/checkpoint.hpp"

#include <fmt/format.h>

#include <cstring>
#include <optional>

#include "quicksand/io/binary_stream.hpp"

namespace quicksand {

namespace {
constexpr std::uint64_t fnv_offset = 14695981039346656037ull;
constexpr std::uint64_t fnv_prime = 1099511628211ull;
constexpr std::size_t header_bytes = sizeof checkpoint_magic + sizeof(std::uint32_t);

std::uint64_t word_at(std::string_view file, std::size_t at) {
  std::uint64_t v;
  std::memcpy(&v, file.data() + at, sizeof v);
  return v;
}

bool sealed(std::string_view file) {
  if (file.size() < header_bytes + checkpoint_trailer_bytes) return false;
  const std::size_t end = file.size() - checkpoint_trailer_bytes;
  return word_at(file, end) == end && word_at(file, end + 8) == fingerprint(file.substr(0, end));
}

// The first place where a valid trailer of the bytes before it starts (one pass of the hash),
// for telling appended bytes from damage.
std::optional<std::size_t> first_trailer(std::string_view file) {
  std::uint64_t h = fnv_offset;
  for (std::size_t at = 0; at + checkpoint_trailer_bytes <= file.size(); ++at) {
    if (at >= header_bytes && word_at(file, at) == at && word_at(file, at + 8) == h) return at;
    h = (h ^ static_cast<unsigned char>(file[at])) * fnv_prime;
  }
  return std::nullopt;
}

// Why a format-5 file's trailer does not check out.
std::string trailer_problem(std::string_view file) {
  if (file.size() < header_bytes + checkpoint_trailer_bytes)
    return fmt::format("the file is {} bytes, too short for a format-5 checkpoint with its trailer (truncated?)", file.size());
  const std::size_t end = file.size() - checkpoint_trailer_bytes;
  if (word_at(file, end) == end)
    return fmt::format("its checksum does not match: the bytes were changed after it was written\n"
                       "  stored {:016x}, computed {:016x} over its {} bytes",
                       word_at(file, end + 8), fingerprint(file.substr(0, end)), end);
  if (const auto at = first_trailer(file))
    return fmt::format("{} bytes follow its end at byte {} (bytes appended to the file)",
                       file.size() - *at - checkpoint_trailer_bytes, *at + checkpoint_trailer_bytes);
  return fmt::format("it does not end in a valid trailer: truncated or damaged\n"
                     "  the file is {} bytes; its last 16 give a length of {} and no valid trailer is found before",
                     file.size(), word_at(file, end));
}

std::string version_problem(std::uint32_t version, std::uint32_t oldest) {
  if (oldest == checkpoint_format_version)
    return fmt::format("the checkpoint has format version {}; this quicksand reads version {} only\n"
                       "  rerun the case from its start with this quicksand, or resume it with the quicksand that wrote it",
                       version, checkpoint_format_version);
  return fmt::format("the checkpoint has format version {}; a stage starts from versions {} to {}", version, oldest,
                     checkpoint_format_version);
}
}  // namespace

std::uint64_t fingerprint(std::string_view text) {
  std::uint64_t h = fnv_offset;
  for (unsigned char c : text) h = (h ^ c) * fnv_prime;
  return h;
}

void seal_checkpoint(std::string& bytes) {
  const std::uint64_t trailer[2] = {bytes.size(), fingerprint(bytes)};
  bytes.append(reinterpret_cast<const char*>(trailer), sizeof trailer);
}

CheckedCheckpoint check_checkpoint(std::string_view file, std::uint32_t oldest) {
  if (file.size() < header_bytes)
    throw io::CheckpointError(fmt::format("the file is {} bytes, too short for a checkpoint (truncated?)", file.size()));
  if (file.substr(0, sizeof checkpoint_magic) != std::string_view(checkpoint_magic, sizeof checkpoint_magic))
    throw io::CheckpointError("not a quicksand checkpoint (it does not start with QSCHKPT)");
  std::uint32_t version;
  std::memcpy(&version, file.data() + sizeof checkpoint_magic, sizeof version);
  if (version < oldest || version > checkpoint_format_version) throw io::CheckpointError(version_problem(version, oldest));
  if (version == checkpoint_format_version) {
    if (!sealed(file)) throw io::CheckpointError(trailer_problem(file));
    return {version, file.substr(header_bytes, file.size() - checkpoint_trailer_bytes - header_bytes)};
  }
  // An older format has no trailer; one that ends like a format-5 file is a damaged one.
  if (file.size() >= header_bytes + checkpoint_trailer_bytes &&
      word_at(file, file.size() - checkpoint_trailer_bytes) == file.size() - checkpoint_trailer_bytes)
    throw io::CheckpointError(fmt::format(
        "it says format version {} but ends in a format-{} trailer: its version field is damaged", version,
        checkpoint_format_version));
  return {version, file.substr(header_bytes)};
}

}  // namespace quicksand
