#pragma once
#include <cstddef>
#include <string>

namespace quicksand::io {

/// Standard base64 (RFC 4648) of `size` bytes at `data`, with padding.
std::string base64(const void* data, std::size_t size);

}  // namespace quicksand::io
