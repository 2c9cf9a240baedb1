// The program-binary cache without GL: keys, the file format, and how bad files and drivers without binary
// formats are handled. Loading binaries into GL is tested in tests/gl/descriptor_tests_test.cpp.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/core/text.hpp"
#include "tessera/effect/program_cache.hpp"

namespace tessera::effect {

using namespace describe;
namespace {

namespace fs = std::filesystem;

const std::vector<std::pair<int, std::string>> kStages = {{0, "#version 450\nvoid main() {}\n"}, {4, "#version 450\nout vec4 c;\nvoid main() { c = vec4(1); }\n"}};

ProgramBinary binaryOf(std::initializer_list<std::uint8_t> bytes) { return {0x8b41u, std::vector<std::uint8_t>(bytes)}; }

TEST(ProgramCache, KeyDependsOnEveryInput) {
    const ProgramCache cache(test::freshTempFolder("program_cache").string(), "Mesa|llvmpipe|4.5", 1);
    const std::string key = cache.key(kStages);
    EXPECT_EQ(key.size(), 32u);
    EXPECT_EQ(key, cache.key(kStages));  // stable
    auto edited = kStages;
    edited[1].second += " ";  // one more character in a fragment stage (an edited include, a changed define)
    EXPECT_NE(cache.key(edited), key);
    auto restaged = kStages;
    restaged[1].first = 3;  // the same text as another stage
    EXPECT_NE(cache.key(restaged), key);
    const ProgramCache otherDriver(cache.directory(), "Mesa|llvmpipe|4.6", 1);
    EXPECT_NE(otherDriver.key(kStages), key);
    // Concatenation must not collide: "ab"+"c" differs from "a"+"bc".
    EXPECT_NE(cache.key({{0, "ab"}, {4, "c"}}), cache.key({{0, "a"}, {4, "bc"}}));
}

TEST(ProgramCache, StoresAndLoadsBinaries) {
    ProgramCache cache((test::freshTempFolder("program_cache") / "nested" / "dir").string(), "driver", 1);
    ASSERT_TRUE(cache.enabled()) << cache.status();
    const std::string key = cache.key(kStages);
    EXPECT_FALSE(cache.load(key).has_value());
    EXPECT_EQ(cache.stats().misses, 1);
    ASSERT_TRUE(cache.store(key, binaryOf({1, 2, 3, 250})));
    EXPECT_TRUE(fs::exists(cache.pathFor(key)));
    const auto loaded = cache.load(key);
    ASSERT_TRUE(loaded.has_value());
    EXPECT_EQ(loaded->format, 0x8b41u);
    EXPECT_EQ(loaded->data, (std::vector<std::uint8_t>{1, 2, 3, 250}));
    EXPECT_EQ(cache.stats().hits, 1);
    EXPECT_EQ(cache.stats().stores, 1);
}

TEST(ProgramCache, CorruptTruncatedAndMisplacedFilesAreRejectedAndRemoved) {
    ProgramCache cache(test::freshTempFolder("program_cache").string(), "driver", 1);
    const std::string key = cache.key(kStages);
    ASSERT_TRUE(cache.store(key, binaryOf({9, 8, 7, 6, 5})));
    const std::string good = *readTextFile(cache.pathFor(key));

    std::string flipped = good;
    flipped[flipped.size() - 10] ^= 0x40;  // one bit of the binary itself: the checksum catches it
    ASSERT_TRUE(writeFileAtomically(cache.pathFor(key), flipped));
    EXPECT_FALSE(cache.load(key).has_value());
    EXPECT_FALSE(fs::exists(cache.pathFor(key)));

    ASSERT_TRUE(writeFileAtomically(cache.pathFor(key), good.substr(0, good.size() - 3)));
    EXPECT_FALSE(cache.load(key).has_value());

    const std::string otherKey = cache.key({{0, "other"}});
    ASSERT_TRUE(writeFileAtomically(cache.pathFor(otherKey), good));  // a file under the wrong name
    EXPECT_FALSE(cache.load(otherKey).has_value());

    ASSERT_TRUE(writeFileAtomically(cache.pathFor(key), "not a program binary"));
    EXPECT_FALSE(cache.load(key).has_value());
    EXPECT_EQ(cache.stats().rejected, 4);
    EXPECT_EQ(cache.stats().hits, 0);

    ASSERT_TRUE(cache.store(key, binaryOf({1})));  // and the next build writes a good one again
    EXPECT_TRUE(cache.load(key).has_value());
}

TEST(ProgramCache, DriverWithoutBinaryFormatsDisablesTheCacheAndSaysSo) {
    const fs::path folder = test::freshTempFolder("program_cache") / "never";
    ProgramCache cache(folder.string(), "llvmpipe", 0);
    EXPECT_FALSE(cache.enabled());
    EXPECT_NE(cache.status().find("GL_NUM_PROGRAM_BINARY_FORMATS = 0"), std::string::npos) << cache.status();
    EXPECT_FALSE(cache.store(cache.key(kStages), binaryOf({1, 2})));
    EXPECT_FALSE(cache.load(cache.key(kStages)).has_value());
    EXPECT_FALSE(fs::exists(folder));  // a disabled cache touches nothing
}

TEST(ProgramCache, DefaultDirectoryFollowsTheEnvironment) {
    const char* saved = std::getenv("TESSERA_PROGRAM_CACHE");
    const std::string savedValue = saved ? saved : "";
    const char* savedXdg = std::getenv("XDG_CACHE_HOME");
    const std::string savedXdgValue = savedXdg ? savedXdg : "";
    setenv("TESSERA_PROGRAM_CACHE", "/tmp/own-cache", 1);
    EXPECT_EQ(ProgramCache::defaultDirectory(), "/tmp/own-cache");
    unsetenv("TESSERA_PROGRAM_CACHE");
    setenv("XDG_CACHE_HOME", "/tmp/xdg", 1);
    EXPECT_EQ(ProgramCache::defaultDirectory(), "/tmp/xdg/tessera/programs");
    if (saved) setenv("TESSERA_PROGRAM_CACHE", savedValue.c_str(), 1);
    if (savedXdg) setenv("XDG_CACHE_HOME", savedXdgValue.c_str(), 1);
    else unsetenv("XDG_CACHE_HOME");
}

}  // namespace
}  // namespace tessera::effect
