// Inputs fuzz_descriptors crashed on (tests/data/fuzz/descriptors), replayed through the fuzz target's code.
#include "../fuzz_replay.hpp"

TEST(FuzzRegressions, Descriptors) {
    // abstract_material_without_effect: `abstract: true` and no `effect:` dereferenced a null node.
    EXPECT_GE(tessera::test::replayFuzzInputs("tests/data/fuzz/descriptors"), 1);
}
