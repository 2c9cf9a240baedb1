// Inputs fuzz_glsl crashed on (tests/data/fuzz/glsl), replayed through the fuzz target's code.
#include "../fuzz_replay.hpp"

TEST(FuzzRegressions, GlslPreprocessor) {
    // include_name_too_long: an #include of a name longer than NAME_MAX; std::filesystem::exists threw
    // "File name too long" out of the preprocessor (found by scripts/fuzz.sh in CI, session 14).
    EXPECT_GE(tessera::test::replayFuzzInputs("tests/data/fuzz/glsl"), 1);
}
