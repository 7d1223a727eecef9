#pragma once
// FNV-1a, 64 bits, of a byte string: a cheap fingerprint for comparing states across ranks
// (restart files) and for naming cached runs, not a cryptographic hash.

#include <cstdint>
#include <string_view>

namespace beltsim::dem {

inline std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 14695981039346656037ull)
{
  for (const char c : bytes)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

} // namespace beltsim::dem
