#pragma once
#include <array>
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace quicksand::io {

/// A checkpoint that cannot be read: truncated, not a checkpoint, another format version.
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

/// Reads what BinaryWriter wrote; throws CheckpointError when the stream ends early.
class BinaryReader {
 public:
  explicit BinaryReader(std::istream& in) : in_(in) {}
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
  template <class T>
  void vector(std::vector<T>& v) {
    const auto n = value<std::uint64_t>();
    if (n > (std::uint64_t{1} << 40)) throw CheckpointError("corrupt checkpoint: an array claims " + std::to_string(n) + " entries");
    v.resize(n);
    read(v.data(), n * sizeof(T));
  }
  void string(std::string& s) {
    const auto n = value<std::uint64_t>();
    if (n > (std::uint64_t{1} << 20)) throw CheckpointError("corrupt checkpoint: a name claims " + std::to_string(n) + " bytes");
    s.resize(n);
    read(s.data(), n);
  }

 private:
  void read(void* to, std::size_t bytes) {
    in_.read(static_cast<char*>(to), static_cast<std::streamsize>(bytes));
    if (static_cast<std::size_t>(in_.gcount()) != bytes) throw CheckpointError("the checkpoint ends early (truncated file?)");
  }
  std::istream& in_;
};

}  // namespace quicksand::io
