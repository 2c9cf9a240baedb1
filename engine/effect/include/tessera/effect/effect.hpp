#pragma once
// A loaded effect: its descriptor and its compiled pass variants, one per (pass, material switch values).
#include <map>
#include <set>
#include <memory>
#include <string>
#include <vector>

#include "tessera/describe/effect_parser.hpp"
#include "tessera/effect/material_layout.hpp"
#include "tessera/effect/program.hpp"

namespace tessera::effect {

class ProgramCache;

class Effect;

struct EffectBuildContext {
    const asset::AssetRoots& roots;
    describe::Capabilities capabilities;
    ProgramCache* programCache = nullptr;  // null: every program compiles from source
    // The effect this one replaces (a hot reload): its linked programs whose preprocessed sources and state
    // did not change are shared instead of compiled again (no compile, no link, no first-draw JIT).
    const Effect* previous = nullptr;
};

// One program an effect compiled (the variant log: which permutations a run really used, and their cost).
struct VariantRecord {
    describe::PassKind pass = describe::PassKind::Forward;
    std::vector<describe::Define> switches;  // the permutation: every axis, then other define switches
    double milliseconds = 0.0;     // preprocess + compile + link (or load from the cache)
    bool fromCache = false;
};

// Where one parameter lives in the std140 'Material' block (or which texture unit it is bound to).
struct ParameterSlot {
    std::string name;
    describe::ParamType type = describe::ParamType::Float;
    GLint offset = -1;         // -1: not in the block (define switch, texture, or unused)
    GLint matrixStride = 0;
    GLint arrayStride = 0;
    int arraySize = 0;
    int textureUnit = -1;      // textures: engine-assigned unit, in declaration order
};

class Effect {
public:
    // Parse, validate and compile every variant with default switches. Warnings travel with the value.
    static Result<std::unique_ptr<Effect>> load(const std::string& path, const EffectBuildContext& context);

    [[nodiscard]] const describe::EffectDesc& desc() const { return mDesc; }
    [[nodiscard]] const std::string& path() const { return mPath; }
    // The program for a pass and a set of material switches, compiled on first use. nullptr when the effect
    // has no such variant or it failed (the failure is added to `d`).
    // `outputImageFormat` is the GLSL image format of the target a compute form writes ("rgba16f"); the engine
    // declares `tessera_output` with it before the stage's code. Empty: rgba16f.
    const CompiledProgram* program(describe::PassKind pass, const std::vector<describe::Define>& switches, Diagnostics& d,
                                   const std::string& outputImageFormat = {});
    [[nodiscard]] bool hasVariant(describe::PassKind pass) const;
    // The program program() would return if it is compiled already; never compiles (nullptr otherwise).
    [[nodiscard]] const CompiledProgram* compiled(describe::PassKind pass, const std::vector<describe::Define>& switches,
                                                  const std::string& outputImageFormat = {}) const;

    [[nodiscard]] const std::vector<ParameterSlot>& slots() const { return mSlots; }
    [[nodiscard]] int materialBlockSize() const { return mMaterialBlockSize; }
    // First texture unit free for engine textures (shadow maps, post inputs) after the material's own.
    [[nodiscard]] int engineTextureUnitBase() const { return mTextureCount; }
    // Every file this effect was built from: descriptor, stages, includes (hot reload edges).
    [[nodiscard]] const std::set<std::string>& dependencies() const { return mDependencies; }
    [[nodiscard]] std::size_t compiledVariantCount() const { return mPrograms.size(); }
    // Programs taken over from the effect this one replaced, unchanged (hot reload).
    [[nodiscard]] std::size_t reusedProgramCount() const { return mReusedPrograms; }
    // The effect this one replaces is about to go: later programs compile from source.
    void forgetPrevious() { mPrevious = nullptr; }
    // Programs compiled so far, in order; distinct switch permutations among them (what variant_budget limits).
    [[nodiscard]] const std::vector<VariantRecord>& variantLog() const { return mVariantLog; }
    [[nodiscard]] std::size_t permutationCount() const { return mPermutations.size(); }
    // Every axis at its value in `switches` (else its default) in declaration order, then the other switches
    // (the last of each name wins): the same permutation always has the same key.
    [[nodiscard]] std::vector<describe::Define> permutation(const std::vector<describe::Define>& switches) const;

private:
    Effect(std::string path, describe::EffectDesc desc, const EffectBuildContext& context);
    Diagnostics buildLayout(const CompiledProgram& forward);
    [[nodiscard]] std::string key(describe::PassKind pass, const std::vector<describe::Define>& switches, const std::string& outputImageFormat) const;
    [[nodiscard]] bool withinBudget(const std::string& permutationKey, const std::vector<describe::Define>& switches, Diagnostics& d) const;
    void assignUnits(CompiledProgram& program) const;

    std::string mPath;
    describe::EffectDesc mDesc;
    asset::AssetRoots mRoots;
    bool mViewportLayer = false;
    std::map<std::string, std::shared_ptr<CompiledProgram>> mPrograms;  // shared with the effect a reload replaced
    const Effect* mPrevious = nullptr;  // only while loading (EffectBuildContext::previous)
    std::size_t mReusedPrograms = 0;
    std::map<std::string, Diagnostics> mFailures;
    std::vector<ParameterSlot> mSlots;
    int mMaterialBlockSize = 0;
    int mTextureCount = 0;
    std::set<std::string> mDependencies;
    ProgramCache* mProgramCache = nullptr;
    std::set<std::string> mPermutations;
    std::vector<VariantRecord> mVariantLog;
    MaterialLayout mLayout;    // generated from the parameters (material_layout.hpp)
    std::string mBlockSource;  // its GLSL declaration, emitted into every stage
};

}  // namespace tessera::effect
