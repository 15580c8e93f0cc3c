#pragma once
#include <array>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace quicksand::io {

/// A checkpoint that cannot be read: truncated, damaged, not a checkpoint, another format version.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes trivially copyable values and vectors of them as raw bytes (native byte order: a
/// checkpoint is for the same build on the same kind of machine).
class BinaryWriter {
 public:
  explicit BinaryWriter(std::ostream& out) : out_(out) {}
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  void string(const std::string& s) {
    value<std::uint64_t>(s.size());
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }

 private:
  std::ostream& out_;
};

/// Reads what BinaryWriter wrote from bytes held in memory (a whole checkpoint, already read),
/// knowing how many are left: every count is checked against the remaining bytes before anything
/// is allocated, so a damaged count is refused instead of allocating or reading past the end.
/// Throws CheckpointError. The bytes must outlive the reader.
class BinaryReader {
 public:
  explicit BinaryReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  void value(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    read(&v, sizeof v);
  }
  template <class T>
  T value() {
    T v{};
    value(v);
    return v;
  }
  /// A bool written as one byte (BinaryWriter's value(bool)): refused unless 0 or 1.
  bool flag(const char* what) {
    const auto b = value<std::uint8_t>();
    if (b > 1) throw CheckpointError(std::string("damaged checkpoint: ") + what + " is " + std::to_string(b) + ", not 0 or 1");
    return b == 1;
  }
  /// A count of items that take at least `bytes_each` bytes each in what follows; refused when
  /// the bytes left could not hold them.
  std::size_t count(std::size_t bytes_each, const char* what) {
    const auto n = value<std::uint64_t>();
    if (bytes_each > 0 && n > remaining() / bytes_each)
      throw CheckpointError("damaged checkpoint: " + std::string(what) + " claims " + std::to_string(n) + " entries of " +
                            std::to_string(bytes_each) + " bytes, but " + std::to_string(remaining()) +
                            " bytes are left in the file");
    return static_cast<std::size_t>(n);
  }
  template <class T>
  void vector(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t n = count(sizeof(T), "an array");
    v.resize(n);
    read(v.data(), n * sizeof(T));
  }
  void string(std::string& s) {
    const std::size_t n = count(1, "a name");
    s.assign(bytes_.substr(at_, n));
    at_ += n;
  }
  /// Bytes not read yet.
  std::size_t remaining() const { return bytes_.size() - at_; }
  /// Bytes read so far.
  std::size_t offset() const { return at_; }

 private:
  void read(void* to, std::size_t bytes) {
    if (bytes > remaining())
      throw CheckpointError("damaged checkpoint: it ends " + std::to_string(bytes - remaining()) +
                            " bytes before its last part (truncated file?)");
    if (bytes > 0) std::memcpy(to, bytes_.data() + at_, bytes);
    at_ += bytes;
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace quicksand::io
