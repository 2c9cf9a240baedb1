#pragma once
#include <functional>
// Compiling a pass variant into a linked program, and what the program exposes (reflection through
// glGetProgramResource*), checked against the descriptor's parameter list.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/core/result.hpp"
#include "tessera/describe/effect_desc.hpp"
#include "tessera/gl/objects.hpp"
#include "tessera/gl/program_interface.hpp"
#include "tessera/gl/render_state.hpp"

namespace tessera::effect {

// Uniform block bindings the engine owns. Blocks are found by name after linking and bound here.
namespace block {
inline constexpr int kFrame = 0;
inline constexpr int kLights = 1;
inline constexpr int kObject = 2;
inline constexpr int kMaterial = 3;
inline constexpr int kShadow = 4;
}  // namespace block

using gl::BlockInfo;
using gl::ProgramInterface;
using gl::UniformInfo;
[[nodiscard]] const char* glslTypeName(GLenum type);
// The GL state a declared render state means (blend modes as blend functions, and so on).
[[nodiscard]] gl::RasterState rasterState(const describe::RenderState& state);
// `over` written over `base` (a material's state over its program's); `depthOnly` passes take only the cull mode.
[[nodiscard]] gl::RasterState rasterOver(gl::RasterState base, const describe::RenderStateOverride& over, bool depthOnly);

struct CompiledProgram {
    gl::Program program;
    ProgramInterface interface;
    describe::VariantDesc variant;
    gl::RasterState raster;  // variant.state in GL terms
    std::set<std::string> dependencies;  // every shader file and include read
    std::vector<std::pair<std::string, SourcePos>> uniformDeclarations;  // for contract diagnostics
    // Engine samplers (`tessera_*`, e.g. shadow maps, post inputs): first texture unit of each, assigned
    // after the material's own units in reflection order. Arrays take consecutive units.
    std::vector<std::pair<std::string, int>> engineUnits;
    bool fromCache = false;  // linked from a cached binary instead of compiled
    std::string cacheKey;    // empty without a cache
    std::size_t sourceHash = 0;  // of every preprocessed stage: equal sources, equal hash (shadow cache keys)
    bool reused = false;         // BuildOptions::reusable said so: nothing was compiled, `program` is empty
    [[nodiscard]] int engineUnit(const std::string& name) const {
        for (const auto& [n, unit] : engineUnits)
            if (n == name) return unit;
        return -1;
    }
    // Points the image uniform `name` (an engine image: `tessera_output`, ...) at image unit `unit`, when the
    // program has it. The program must be in use.
    void setImageUnit(const std::string& name, int unit) const {
        if (const UniformInfo* u = interface.uniform(name); u && u->location >= 0) program.setUniform(u->location, unit);
    }
};

class ProgramCache;

struct BuildOptions {
    std::vector<describe::Define> extraDefines;  // material define switches
    bool viewportLayerSupported = false;
    std::string label;
    ProgramCache* cache = nullptr;  // null (the default): always compile from source
    std::string prelude;            // emitted before every stage's code: the generated Material block
    // Asked with the preprocessed sources' hash before compiling: true when a linked program of exactly these
    // sources can be used instead (a reload of an effect whose other variants changed). buildProgram then
    // returns without compiling, `reused` set.
    std::function<bool(std::size_t sourceHash, const gl::RasterState& raster)> reusable;
};

// Preprocess, compile and link every stage of the variant. Errors point at the original files and lines.
[[nodiscard]] Result<CompiledProgram> buildProgram(const describe::VariantDesc& variant, const asset::AssetRoots& roots,
                                                   const BuildOptions& options, const SourcePos& effectPos);

// Contract between a descriptor and a program: a declared parameter the program does not use (warning), a
// uniform or sampler the program uses that is not declared (error), or a type mismatch (error).
// Engine uniforms (`tessera_*`) and the engine blocks are exempt.
void checkContract(const describe::EffectDesc& effect, const CompiledProgram& program, Diagnostics& d, bool reportUnused);

}  // namespace tessera::effect
