#pragma once
// The render world's draw-order keys (bgfx's habit: named fields at named shifts, one 64-bit integer an item) and
// the stable LSD radix sort that orders items by them. Pure CPU; tests/unit/render/sort_key_test.cpp checks both
// against std::stable_sort.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace tessera::render::sort_key {

// A field of the key: `bits` wide, its lowest bit at `shift`.
struct Field {
    int shift;
    int bits;
    [[nodiscard]] constexpr std::uint64_t mask() const { return (std::uint64_t{1} << bits) - 1; }
    [[nodiscard]] constexpr std::uint64_t put(std::uint64_t value) const { return (value & mask()) << shift; }
    [[nodiscard]] constexpr std::uint64_t get(std::uint64_t key) const { return (key >> shift) & mask(); }
    [[nodiscard]] constexpr std::uint64_t capacity() const { return std::uint64_t{1} << bits; }
};

// Opaque and other state-sorted queues: program rank, material rank, mesh rank, then the distance front to back in
// 28 bits (its float bits less the sign, always 0, and the lowest 3: a relative step of 1e-6). Used when every
// rank fits its field.
inline constexpr Field kProgram{56, 8};
inline constexpr Field kMaterial{42, 14};
inline constexpr Field kMesh{28, 14};
inline constexpr Field kDepth{0, 28};
// When a rank does not fit: the state alone in wider fields, the distance compared as a float after it.
inline constexpr Field kWideProgram{44, 20};
inline constexpr Field kWideMaterial{22, 22};
inline constexpr Field kWideMesh{0, 22};
// Back to front (blended queues): the distance's 32 bits, inverted so the farthest sorts first.
inline constexpr Field kFarFirst{0, 32};

// A distance (>= 0; negatives count as 0) as bits that order as the distances do (a positive IEEE 754 float's
// bits are monotonic in its value).
[[nodiscard]] inline std::uint32_t distanceBits(float d) {
    std::uint32_t bits = 0;
    const float positive = std::max(d, 0.0f);
    std::memcpy(&bits, &positive, sizeof bits);
    return bits;
}

[[nodiscard]] constexpr bool fitsNarrow(int programs, int materials, int meshes) {
    return static_cast<std::uint64_t>(programs) <= kProgram.capacity() && static_cast<std::uint64_t>(materials) <= kMaterial.capacity() &&
           static_cast<std::uint64_t>(meshes) <= kMesh.capacity();
}
[[nodiscard]] inline std::uint64_t stateKey(int program, int material, int mesh, float distance) {
    return kProgram.put(static_cast<std::uint64_t>(program)) | kMaterial.put(static_cast<std::uint64_t>(material)) |
           kMesh.put(static_cast<std::uint64_t>(mesh)) | kDepth.put(distanceBits(distance) >> 3);
}
[[nodiscard]] inline std::uint64_t wideStateKey(int program, int material, int mesh) {
    return kWideProgram.put(static_cast<std::uint64_t>(program)) | kWideMaterial.put(static_cast<std::uint64_t>(material)) |
           kWideMesh.put(static_cast<std::uint64_t>(mesh));
}
[[nodiscard]] inline std::uint64_t farFirstKey(float distance) { return kFarFirst.put(~distanceBits(distance)); }

// Sorts `items` by their `key` member, least significant 11-bit digit first, each pass stable: items equal in
// key keep their order. A digit every item shares costs only its count. `spare` is the second buffer (kept by
// the caller, so a frame allocates nothing once it has grown).
template <typename Item>
void radixSort(std::vector<Item>& items, std::vector<Item>& spare) {
    constexpr int kBits = 11, kBuckets = 1 << kBits;
    spare.resize(items.size());
    std::array<std::uint32_t, kBuckets> count{};
    for (int shift = 0; shift < 64; shift += kBits) {
        count.fill(0);
        for (const Item& i : items) ++count[(i.key >> shift) & (kBuckets - 1)];
        if (std::find(count.begin(), count.end(), static_cast<std::uint32_t>(items.size())) != count.end()) continue;  // one digit for all
        std::uint32_t sum = 0;
        for (std::uint32_t& c : count) {
            const std::uint32_t n = c;
            c = sum;
            sum += n;
        }
        for (const Item& i : items) spare[count[(i.key >> shift) & (kBuckets - 1)]++] = i;
        items.swap(spare);
    }
}

}  // namespace tessera::render::sort_key
