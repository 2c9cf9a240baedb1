#pragma once
// Combining hashes of values into one key (cache keys: shadow maps, materials).
#include <cstddef>
#include <functional>

namespace tessera {

inline void hashCombine(std::size_t& seed, std::size_t value) { seed ^= value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2); }

inline void hashFloats(std::size_t& seed, const float* data, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) hashCombine(seed, std::hash<float>{}(data[i]));
}

}  // namespace tessera
