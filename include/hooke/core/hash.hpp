#pragma once
// FNV-1a, 64 bits: the checksum of a checkpoint file and the fingerprint of the network it
// belongs to.

#include <cstddef>
#include <cstdint>

namespace hooke {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;

inline std::uint64_t fnv1a(const char* data, std::size_t size, std::uint64_t hash = kFnvOffset) {
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace hooke
