#pragma once
// Hashes of bytes: 64-bit FNV-1a (equal hashes mean equal bytes, in practice: the state
// hash, the identity of a checkpoint's config, sample and build, the calibration's cache
// keys) and CRC-32 (IEEE 802.3, reflected; the checksum of each section of a checkpoint).
#include <array>
#include <cstdint>
#include <string_view>

namespace demcrete {

inline constexpr std::uint64_t fnvOffset = 1469598103934665603ull;

// a 64-bit FNV-1a hash of the bytes, continued from h
inline std::uint64_t fnv1a(std::string_view text, std::uint64_t h = fnvOffset) {
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

namespace detail {
constexpr std::array<std::uint32_t, 256> crcTable() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[n] = c;
  }
  return t;
}
inline constexpr std::array<std::uint32_t, 256> crc32Table = crcTable();
}  // namespace detail

// CRC-32 of the bytes, continued from an earlier crc32 result (0 to start)
inline std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0) {
  crc = ~crc;
  for (unsigned char c : bytes) crc = detail::crc32Table[(crc ^ c) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

}  // namespace demcrete
