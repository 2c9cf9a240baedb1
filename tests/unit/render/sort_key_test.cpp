// The render world's draw order and culling without a GL context: the sort keys' fields (render/sort_key.hpp)
// against the order they promise, the radix sort against std::stable_sort, and the view frustum's plane test
// against points sampled inside each box (render/render_world.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/render/render_world.hpp"
#include "tessera/render/sort_key.hpp"

namespace tessera::render {
namespace {

struct Item {
    std::uint64_t key;
    int index;
};

TEST(SortKey, FieldsDoNotOverlapAndHoldWhatTheyAreGiven) {
    using namespace sort_key;
    for (const auto& fields : {std::vector<Field>{kProgram, kMaterial, kMesh, kDepth}, std::vector<Field>{kWideProgram, kWideMaterial, kWideMesh},
                               std::vector<Field>{kFarFirst}}) {
        std::uint64_t used = 0;
        for (const Field& f : fields) {
            ASSERT_LE(f.shift + f.bits, 64);
            const std::uint64_t bits = f.mask() << f.shift;
            EXPECT_EQ(used & bits, 0u) << "field at " << f.shift << " overlaps another";
            used |= bits;
            EXPECT_EQ(f.get(f.put(f.mask())), f.mask());
            EXPECT_EQ(f.get(f.put(5)), 5u);
        }
    }
    // The depth field keeps every bit of a positive float's distance but the sign and the lowest three.
    EXPECT_LT(distanceBits(3.4e38f) >> 3, kDepth.capacity());
}

TEST(SortKey, StateKeysOrderByProgramThenMaterialThenMeshThenNearFirst) {
    using namespace sort_key;
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> program(0, 255), material(0, (1 << 14) - 1), mesh(0, (1 << 14) - 1);
    std::uniform_real_distribution<float> distance(0.0f, 5000.0f);
    for (int n = 0; n < 20000; ++n) {
        const int pa = program(rng), pb = n % 3 ? pa : program(rng), ma = material(rng), mb = n % 5 ? ma : material(rng);
        const int ea = mesh(rng), eb = n % 2 ? ea : mesh(rng);
        const float da = distance(rng), db = distance(rng);
        const auto expected = std::tie(pa, ma, ea) < std::tie(pb, mb, eb) || (std::tie(pa, ma, ea) == std::tie(pb, mb, eb) && da < db * (1.0f - 1e-5f));
        if (std::tie(pa, ma, ea) == std::tie(pb, mb, eb) && std::abs(da - db) <= db * 1e-5f) continue;  // within the depth field's step
        EXPECT_EQ(stateKey(pa, ma, ea, da) < stateKey(pb, mb, eb, db), expected) << pa << " " << ma << " " << ea << " " << da << " | " << pb << " " << mb
                                                                                 << " " << eb << " " << db;
    }
    EXPECT_TRUE(fitsNarrow(256, 1 << 14, 1 << 14));
    EXPECT_FALSE(fitsNarrow(257, 1, 1));
    EXPECT_FALSE(fitsNarrow(1, (1 << 14) + 1, 1));
}

TEST(SortKey, DistanceBitsOrderAsDistancesAndFarFirstKeysReverseThem) {
    using namespace sort_key;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> d(0.0f, 1e6f);
    for (int n = 0; n < 10000; ++n) {
        const float a = d(rng) * (n % 7 ? 1.0f : 1e-30f), b = d(rng);
        EXPECT_EQ(distanceBits(a) < distanceBits(b), a < b);
        EXPECT_EQ(farFirstKey(a) < farFirstKey(b), a > b);
    }
    EXPECT_EQ(distanceBits(-3.0f), distanceBits(0.0f)) << "negative distances count as 0";
}

TEST(SortKey, RadixSortIsTheStableSortOfTheKeys) {
    std::mt19937_64 rng(7);
    std::vector<Item> spare;
    for (const std::size_t count : {0u, 1u, 2u, 17u, 1000u, 50000u}) {
        for (const int distinct : {1, 3, 1000, 0}) {  // 0: any 64-bit key
            std::vector<Item> items(count);
            for (std::size_t i = 0; i < count; ++i) {
                const std::uint64_t r = rng();
                items[i] = {distinct == 0 ? r : (r % static_cast<std::uint64_t>(distinct)) << 40, static_cast<int>(i)};
            }
            std::vector<Item> expected = items;
            std::stable_sort(expected.begin(), expected.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
            sort_key::radixSort(items, spare);
            ASSERT_EQ(items.size(), expected.size());
            for (std::size_t i = 0; i < count; ++i) {
                ASSERT_EQ(items[i].key, expected[i].key) << count << " items, " << distinct << " keys, at " << i;
                ASSERT_EQ(items[i].index, expected[i].index) << "equal keys must keep the scene's order";
            }
        }
    }
}

TEST(ViewFrustum, NoBoxWithAPointInsideTheViewIsCulledAndBoxesBeyondAPlaneAre) {
    const glm::mat4 viewProjection = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.5f, 80.0f) *
                                     glm::lookAt(glm::vec3(3, 2, 5), glm::vec3(0, 0, -10), glm::vec3(0, 1, 0));
    const ViewFrustum frustum(viewProjection);
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> centre(-60.0f, 60.0f), size(0.01f, 8.0f), t(0.0f, 1.0f);
    int inside = 0, culled = 0;
    for (int n = 0; n < 20000; ++n) {
        const glm::vec3 c(centre(rng), centre(rng) * 0.5f, centre(rng) - 20.0f), h(size(rng), size(rng), size(rng));
        const asset::Bounds box{c - h, c + h};
        // Any of 64 points of the box in the clip volume: the box must be kept (the test is conservative).
        bool seen = false;
        for (int k = 0; k < 64 && !seen; ++k) {
            const glm::vec4 clip = viewProjection * glm::vec4(box.min + (box.max - box.min) * glm::vec3(t(rng), t(rng), t(rng)), 1.0f);
            seen = std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w && std::abs(clip.z) <= clip.w;
        }
        const bool touches = frustum.touches(box);
        EXPECT_EQ(touches, boundsTouch(viewProjection, box)) << "the plane test and the corner test disagree";
        if (seen) {
            EXPECT_TRUE(touches) << "a box with a point in view was culled";
            ++inside;
        }
        // All eight corners beyond one clip plane: the box must be culled.
        bool beyond = false;
        for (int axis = 0; axis < 3 && !beyond; ++axis)
            for (const float side : {-1.0f, 1.0f}) {
                bool all = true;
                for (int corner = 0; corner < 8 && all; ++corner) {
                    const glm::vec3 p(corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y, corner & 4 ? box.max.z : box.min.z);
                    const glm::vec4 clip = viewProjection * glm::vec4(p, 1.0f);
                    all = side * clip[axis] > clip.w;
                }
                beyond = beyond || all;
            }
        if (beyond) {
            EXPECT_FALSE(touches) << "a box beyond a clip plane was kept";
            ++culled;
        }
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(culled, 1000);
}

}  // namespace
}  // namespace tessera::render
