#pragma once
// Materials: an effect plus parameter values and textures. The std140 'Material' block is filled from
// the offsets the effect's program reports, so C++ never mirrors a GLSL struct by hand.
#include <memory>
#include <string>
#include <vector>

#include "tessera/effect/effect.hpp"
#include "tessera/effect/texture_cache.hpp"
#include "tessera/gl/render_state.hpp"

namespace tessera::effect {

inline constexpr int kMaterialSchemaVersion = 1;

struct MaterialValue {
    std::string name;
    SourcePos pos;
    std::vector<float> values;  // numbers
    std::string texture;        // textures
};

struct MaterialDesc {
    std::string path;
    SourcePos pos;
    std::string effect;
    SourcePos effectPos;
    std::vector<MaterialValue> values;
};

[[nodiscard]] Result<MaterialDesc> parseMaterialHeader(const Node& root);
// Values are typed by the effect's declarations; unknown names get the nearest declared one.
[[nodiscard]] Result<MaterialDesc> parseMaterial(const Node& root, const EffectDesc& effect);

class Material {
public:
    static Result<std::unique_ptr<Material>> create(const MaterialDesc& desc, Effect& effect, TextureCache& textures);

    [[nodiscard]] Effect& effect() const { return *mEffect; }
    [[nodiscard]] const std::string& path() const { return mPath; }
    [[nodiscard]] const std::vector<Define>& switches() const { return mSwitches; }
    // Current value of a numeric parameter (for inspectors); empty for textures and unknown names.
    [[nodiscard]] const std::vector<float>& value(const std::string& name) const;
    [[nodiscard]] const std::string& texturePath(const std::string& name) const;
    // Sets a numeric parameter; define switches recompile lazily on next use. Returns false for unknown names.
    bool set(const std::string& name, const std::vector<float>& value);

    // Binds the material block and textures for drawing with `program` (a program of this material's effect).
    void bind(gl::StateTracker& state) const;
    [[nodiscard]] const CompiledProgram* program(PassKind pass, Diagnostics& d) const { return mEffect->program(pass, mSwitches, d); }

private:
    void writeBlock();
    void refreshTexture(std::size_t index, Diagnostics& d);
    TextureCache* mTextureCache = nullptr;
    std::string mPath;
    Effect* mEffect = nullptr;
    std::vector<std::vector<float>> mValues;   // per effect parameter
    std::vector<std::string> mTexturePaths;    // per effect parameter
    std::vector<const gl::Texture*> mTextures; // per effect parameter (nullptr for numbers)
    std::vector<const gl::Sampler*> mSamplers;
    std::vector<Define> mSwitches;
    std::vector<std::uint8_t> mBlockData;
    gl::Buffer mBlock;
};

}  // namespace tessera::effect
