#pragma once
// Materials: an effect plus parameter values and textures. The std140 'Material' block is filled from
// the offsets the effect's program reports, so C++ never mirrors a GLSL struct by hand.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tessera/effect/effect.hpp"
#include "tessera/describe/material_desc.hpp"
#include "tessera/effect/texture_cache.hpp"
#include "tessera/gl/render_state.hpp"

namespace tessera::effect {

class Material {
public:
    static Result<std::unique_ptr<Material>> create(const describe::MaterialDesc& desc, Effect& effect, TextureCache& textures);

    [[nodiscard]] Effect& effect() const { return *mEffect; }
    [[nodiscard]] const std::string& path() const { return mPath; }
    // Unique in the process, in order of creation (the render world indexes its per-frame tables by it).
    [[nodiscard]] std::uint32_t serial() const { return mSerial; }
    [[nodiscard]] const describe::MaterialDesc& desc() const { return mDesc; }
    // The material file and its `extends` bases, resolved (hot reload edges); empty for built materials.
    [[nodiscard]] const std::vector<std::string>& files() const { return mFiles; }
    [[nodiscard]] const std::vector<describe::Define>& switches() const { return mSwitches; }
    // Current value of a numeric parameter (for inspectors); empty for textures and unknown names.
    [[nodiscard]] const std::vector<float>& value(const std::string& name) const;
    [[nodiscard]] const std::string& texturePath(const std::string& name) const;
    // Sets a numeric parameter. Returns false for unknown names. A compile-time switch (a parameter with
    // `define:`) builds every pass variant of the new value here; switchDiagnostics() holds their problems, and
    // until they build, drawProgram() keeps the last permutation that did.
    bool set(const std::string& name, const std::vector<float>& value);
    [[nodiscard]] const Diagnostics& switchDiagnostics() const { return mSwitchDiagnostics; }
    // Another image file (a path the asset roots resolve) for 2D texture parameter `name`. A file that does not
    // load leaves the old texture drawing and returns false, with the reason in `d`.
    bool setTexture(const std::string& name, const std::string& path, Diagnostics& d);
    // The compiled program to draw `pass` with; never compiles (nullptr when the effect has no such pass).
    [[nodiscard]] const CompiledProgram* drawProgram(describe::PassKind pass) const;

    // The state to draw `program` (one of this material's) with: the program's, with the material's `state:`
    // written over it.
    [[nodiscard]] gl::RasterState raster(const CompiledProgram& program, describe::PassKind pass) const {
        if (!mDesc.state) return program.raster;
        return rasterOver(program.raster, *mDesc.state, describe::isDepthPass(pass));
    }
    // Binds the material block and textures for drawing with `program` (a program of this material's effect).
    void bind(gl::StateTracker& state) const;
    [[nodiscard]] const CompiledProgram* program(describe::PassKind pass, Diagnostics& d) const {
        return mEffect->program(pass, mSwitches, d, mDesc.outputImageFormat);
    }
    // Changes whenever what this material draws in `pass` may change: parameter values, switches, textures
    // (also reloaded in place), or the program's preprocessed source (an effect, shader or include reload).
    [[nodiscard]] std::size_t drawHash(describe::PassKind pass) const;

private:
    void writeBlock();
    void refreshTexture(std::size_t index, Diagnostics& d);
    TextureCache* mTextureCache = nullptr;
    std::uint32_t mSerial = 0;
    std::string mPath;
    describe::MaterialDesc mDesc;  // what it was built from: an effect reload rebuilds it from this
    std::vector<std::string> mFiles;
    Effect* mEffect = nullptr;
    std::vector<std::vector<float>> mValues;   // per effect parameter
    std::vector<std::string> mTexturePaths;    // per effect parameter
    std::vector<SourcePos> mTexturePos;        // per effect parameter: where its texture was named
    std::vector<const gl::Texture*> mTextures; // per effect parameter (nullptr for numbers)
    std::vector<const gl::Sampler*> mSamplers;       // as declared (the parameter's, or the material's override)
    std::vector<const gl::Sampler*> mBoundSamplers;  // what is bound: solid builtins get the cache's solid sampler
    std::vector<describe::Define> mSwitches;      // the values the material has
    std::vector<describe::Define> mDrawSwitches;  // the last of them whose every variant built
    Diagnostics mSwitchDiagnostics;     // of the last switch edit
    std::vector<std::uint8_t> mBlockData;
    gl::Buffer mBlock;
};

}  // namespace tessera::effect
