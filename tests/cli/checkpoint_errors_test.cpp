// Damaged checkpoints are refused, never trusted: every single-bit flip (format 5's trailer
// holds the length and an FNV-1a 64 checksum), truncation, appended bytes, crafted counts and
// indices with a recomputed checksum, and paths that are not regular files. A refusal is a config
// error (exit 2) naming the file and what is wrong, with nothing written. Older stage files
// (format 4) still start a stage.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <limits>
#include <fstream>
#include <random>

#include "cli_support.hpp"
#include "quicksand/io/binary_stream.hpp"
#include "quicksand/loop/checkpoint.hpp"
#include "quicksand/state/domain.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The 8 lattice spheres on a floor, settling for 100 steps: pairs and wall pairs with forces, so
// both files hold neighbour lists. Writes checkpoints/step_*.qsc and stage.qsc.
json settling_case() {
  json c = small_case();
  c["run"]["duration"] = 2e-4;
  c["run"]["dem"] = {{"time_step", 2e-6}};
  c["run"]["checkpoint"] = {{"at_end", true}, {"stage_at_end", true}};
  c["walls"] = {{{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "glass"}}};
  c["contact"] = {{"type", "hertz_mindlin"}};
  return c;
}

// One run's two checkpoints, made once for all tests here.
struct Files {
  TempDir dir{"checkpoint_errors"};
  fs::path restart, stage;
  std::string restart_bytes, stage_bytes;
  Files() {
    const auto out = run_case(dir, "settle", settling_case());
    for (const auto& e : fs::directory_iterator(out / "checkpoints"))
      (e.path().filename() == "stage.qsc" ? stage : restart) = e.path();
    restart_bytes = read_bytes(restart), stage_bytes = read_bytes(stage);
    dir.write("resume.json", settling_case());
    json next = settling_case();
    next.erase("sources");
    dir.write("next.json", next);
  }
  static std::string read_bytes(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  fs::path write(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir.path() / name, std::ios::binary) << bytes;
    return dir.path() / name;
  }
};

const Files& files() {
  static const Files f;
  return f;
}

// Runs the resume (restart) or the next stage (--from) from `bytes`; expects a refusal that
// writes nothing, and returns its message.
std::string refusal(const std::string& bytes, bool stage) {
  const auto& f = files();
  f.write("bad.qsc", bytes);
  fs::remove_all(f.dir.path() / "again");
  const auto o = run_shell(cli() + (stage ? " run next.json --from bad.qsc" : " run resume.json --restart bad.qsc") +
                               " --output again",
                           f.dir.path());
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_FALSE(fs::exists(f.dir.path() / "again")) << "a refused checkpoint must write nothing";
  return o.err;
}

std::string header(bool stage) {
  return stage ? "config error: --from bad.qsc at /\n  cannot start a stage from this checkpoint\n"
               : "config error: --restart bad.qsc at /\n  cannot resume from this checkpoint\n";
}

// A checkpoint's bytes with a new trailer, as a crafted file would have.
std::string resealed(std::string bytes) {
  bytes.resize(bytes.size() - checkpoint_trailer_bytes);
  seal_checkpoint(bytes);
  return bytes;
}

template <class T>
void put(std::string& bytes, std::size_t at, T v) {
  std::memcpy(bytes.data() + at, &v, sizeof v);
}
template <class T>
T get(const std::string& bytes, std::size_t at) {
  T v;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return v;
}

// Offsets in a format-5 checkpoint: magic and version (12), fingerprint (8), StepInfo (40) and
// TimeSteps (40), then the particles: local count, next tag, then their arrays.
constexpr std::size_t local_count_at = 100;
constexpr std::size_t first_array_at = 116;

// The offset of the count of particle array k (0-25 the doubles, then tag, material, motion, body).
std::size_t array_at(const std::string& bytes, int k) {
  static const std::size_t element[] = {8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 4, 1, 4};
  std::size_t at = first_array_at;
  for (int j = 0; j < k; ++j) at += 8 + get<std::uint64_t>(bytes, at) * element[j];
  return at;
}
constexpr int material_array = 27, body_array = 29;

// The offset of the first pair index (pairs_.i's first entry) of a checkpoint without plates:
// past the 30 particle arrays, owner and ghost_shift, the plates, walls, schedules and the flag.
std::size_t first_pair_at(const std::string& bytes) {
  std::size_t at = array_at(bytes, body_array);
  auto skip_vector = [&](std::size_t element) { at += 8 + get<std::uint64_t>(bytes, at) * element; };
  skip_vector(4);                   // body
  skip_vector(4), skip_vector(24);  // owner, ghost_shift
  EXPECT_EQ(get<std::uint64_t>(bytes, at), 0u) << "no plates";
  at += 8;
  skip_vector(sizeof(Wall));
  skip_vector(8), skip_vector(8);  // next probe and writer times
  at += 8 + 1;                     // next checkpoint time, neighbour flag
  EXPECT_GT(get<std::uint64_t>(bytes, at), 0u) << "the settled spheres have pairs";
  return at + 8;
}

TEST(CheckpointErrors, EverySingleBitFlipIsRefused) {
  const auto& f = files();
  // 60 seeded random bits of each file, and every bit of its trailer.
  std::mt19937_64 random(16);
  for (const std::string* file : {&f.restart_bytes, &f.stage_bytes}) {
    std::vector<std::size_t> bits;
    std::uniform_int_distribution<std::size_t> pick(0, 8 * file->size() - 1);
    for (int k = 0; k < 60; ++k) bits.push_back(pick(random));
    for (std::size_t b = 8 * (file->size() - checkpoint_trailer_bytes); b < 8 * file->size(); ++b) bits.push_back(b);
    ASSERT_EQ(bits.size(), 60u + 128u);
    for (const std::size_t bit : bits) {
      std::string damaged = *file;
      damaged[bit / 8] = static_cast<char>(damaged[bit / 8] ^ (1 << (bit % 8)));
      // Both readers check the whole file before parsing anything: magic, version, trailer.
      for (const std::uint32_t oldest : {checkpoint_format_version, oldest_stage_format_version})
        EXPECT_THROW(check_checkpoint(damaged, oldest), io::CheckpointError) << "bit " << bit << " of " << file->size() << " bytes";
    }
    EXPECT_NO_THROW(check_checkpoint(*file, checkpoint_format_version));
  }
}

// What the refusal of a file whose bytes changed says: both checksums and the length.
std::string checksum_message(const std::string& bytes) {
  const std::size_t end = bytes.size() - checkpoint_trailer_bytes;
  char line[160];
  std::snprintf(line, sizeof line, "  stored %016llx, computed %016llx over its %zu bytes\n",
                static_cast<unsigned long long>(get<std::uint64_t>(bytes, end + 8)),
                static_cast<unsigned long long>(fingerprint(std::string_view(bytes).substr(0, end))), end);
  return "  its checksum does not match: the bytes were changed after it was written\n" + std::string(line);
}

TEST(CheckpointErrors, AFlippedBitIsRefusedByRestartAndStage) {
  const auto& f = files();
  std::string damaged = f.restart_bytes;
  damaged[500] = static_cast<char>(damaged[500] ^ 4);  // inside the particle arrays
  EXPECT_EQ(refusal(damaged, false), header(false) + checksum_message(damaged));
  std::string stage = f.stage_bytes;
  stage[200] = static_cast<char>(stage[200] ^ 1);
  EXPECT_EQ(refusal(stage, true), header(true) + checksum_message(stage));
}

TEST(CheckpointErrors, TruncatedFilesAreRefused) {
  const auto& f = files();
  const std::string& whole = f.restart_bytes;
  EXPECT_EQ(refusal("", false), header(false) + "  the file is 0 bytes, too short for a checkpoint (truncated?)\n");
  EXPECT_EQ(refusal(whole.substr(0, 5), true), header(true) + "  the file is 5 bytes, too short for a checkpoint (truncated?)\n");
  EXPECT_EQ(refusal(whole.substr(0, 20), false),
            header(false) + "  the file is 20 bytes, too short for a format-5 checkpoint with its trailer (truncated?)\n");
  // Cut anywhere else, no valid trailer is left: its last 16 bytes are ordinary data.
  for (const std::size_t size : {std::size_t{100}, whole.size() / 2, whole.size() - 16, whole.size() - 1}) {
    const std::string cut = whole.substr(0, size);
    const auto err = refusal(cut, size % 2 == 0);
    EXPECT_NE(err.find("  it does not end in a valid trailer: truncated or damaged\n  the file is " + std::to_string(size) +
                       " bytes; its last 16 give a length of "),
              std::string::npos)
        << err;
  }
}

TEST(CheckpointErrors, BytesAppendedAreRefused) {
  const auto& f = files();
  const std::size_t size = f.restart_bytes.size();
  EXPECT_EQ(refusal(f.restart_bytes + "garbage", false),
            header(false) + "  7 bytes follow its end at byte " + std::to_string(size) + " (bytes appended to the file)\n");
  EXPECT_EQ(refusal(f.stage_bytes + f.stage_bytes, true),
            header(true) + "  " + std::to_string(f.stage_bytes.size()) + " bytes follow its end at byte " +
                std::to_string(f.stage_bytes.size()) + " (bytes appended to the file)\n");
}

// Files crafted with a consistent trailer: the structure itself is checked, before any
// allocation, indexing or run (before, these crashed or allocated without bound).
TEST(CheckpointErrors, CraftedCountsAndIndicesAreRefused) {
  const auto& f = files();
  ASSERT_EQ(get<std::uint64_t>(f.restart_bytes, local_count_at), 8u);
  std::string bytes = f.restart_bytes;
  put<std::uint64_t>(bytes, local_count_at, std::uint64_t{1} << 32);  // 2^32 particles
  EXPECT_EQ(refusal(resealed(bytes), false),
            header(false) + "  damaged checkpoint: 4294967296 local particles, but the arrays have 8 entries\n");

  bytes = f.restart_bytes;
  put<std::uint64_t>(bytes, first_array_at, std::uint64_t{1} << 32);  // an array of 2^32 positions
  const std::size_t left = f.restart_bytes.size() - checkpoint_trailer_bytes - (first_array_at + 8);
  EXPECT_EQ(refusal(resealed(bytes), false),
            header(false) + "  damaged checkpoint: an array claims 4294967296 entries of 8 bytes, but " + std::to_string(left) +
                " bytes are left in the file\n");

  bytes = f.stage_bytes;
  put<std::uint64_t>(bytes, local_count_at, 1);  // a stage with 1 local particle and 8 in its arrays
  EXPECT_EQ(refusal(resealed(bytes), true), header(true) + "  damaged checkpoint: 7 ghosts, but 0 owners and 0 shifts\n");

  bytes = f.restart_bytes;
  const std::size_t pair = first_pair_at(bytes);
  put<std::uint32_t>(bytes, pair, 1000);  // the first pair's first particle
  const auto err = refusal(resealed(bytes), false);
  EXPECT_EQ(err.rfind(header(false) + "  damaged checkpoint: pair 0 joins particles 1000 and ", 0), 0u) << err;
  EXPECT_NE(err.find("; there are 8\n"), std::string::npos) << err;

  bytes = f.restart_bytes;
  put<std::int32_t>(bytes, array_at(bytes, material_array) + 8 + 2 * 4, 5);  // particle 2's material
  EXPECT_EQ(refusal(resealed(bytes), false),
            header(false) + "  damaged checkpoint: particle 2 has material 5; the case has 1 materials\n");

  bytes = f.stage_bytes;
  put<std::int32_t>(bytes, array_at(bytes, body_array) + 8 + 4 * 4, 0);  // particle 4 in plate 0, of none
  EXPECT_EQ(refusal(resealed(bytes), true),
            header(true) + "  damaged checkpoint: particle 4 belongs to plate 0; the checkpoint has 0 plates\n");

  bytes = f.restart_bytes;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  put<double>(bytes, first_array_at + 8 + 3 * 8, nan);  // particle 3's x
  EXPECT_EQ(refusal(resealed(bytes), false), header(false) + "  damaged checkpoint: particle 3 has x = nan\n");
}

// A format-4 stage file (no trailer) still starts a stage; one that ends like a format-5 file
// is one whose version field was damaged.
TEST(CheckpointErrors, AFormat4StageStillStartsAStage) {
  const auto& f = files();
  std::string old = f.stage_bytes.substr(0, f.stage_bytes.size() - checkpoint_trailer_bytes);
  put<std::uint32_t>(old, 8, 4);
  f.write("old.qsc", old);
  const auto o = run_shell(cli() + " run next.json --from old.qsc --output old_stage", f.dir.path());
  EXPECT_EQ(o.exit_code, 0) << o.err;
  std::string flipped = f.stage_bytes;
  put<std::uint32_t>(flipped, 8, 4);  // 5 -> 4, one bit
  EXPECT_EQ(refusal(flipped, true),
            header(true) + "  it says format version 4 but ends in a format-5 trailer: its version field is damaged\n");
  // Its counts are checked all the same.
  put<std::uint64_t>(old, local_count_at, 1);
  EXPECT_EQ(refusal(old, true), header(true) + "  damaged checkpoint: 7 ghosts, but 0 owners and 0 shifts\n");
  put<std::uint64_t>(old, local_count_at, 8);
  // A restart reads format 5 only.
  EXPECT_EQ(refusal(old, false), header(false) +
                                     "  the checkpoint has format version 4; this quicksand reads version 5 only\n"
                                     "  rerun the case from its start with this quicksand, or resume it with the quicksand that wrote it\n");
}

TEST(CheckpointErrors, APathThatIsNotARegularFileIsRefusedAtOnce) {
  const auto& f = files();
  fs::create_directories(f.dir.path() / "folder.qsc");
  for (const std::string& path : {std::string("/dev/zero"), std::string("folder.qsc")})
    for (const bool stage : {false, true}) {
      const auto o = run_shell(cli() + (stage ? " run next.json --from " : " run resume.json --restart ") + path +
                                   " --output again",
                               f.dir.path());
      EXPECT_EQ(o.exit_code, 2);
      EXPECT_EQ(o.err, "config error: " + std::string(stage ? "--from " : "--restart ") + path +
                           " at /\n  the checkpoint is not a regular file\n  give a checkpoints/*.qsc file of a run\n");
    }
}

}  // namespace
}  // namespace quicksand::test
