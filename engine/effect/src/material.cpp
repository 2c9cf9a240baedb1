#include "tessera/effect/material.hpp"

#include <atomic>
#include <cstring>

#include "tessera/core/hash.hpp"
#include "tessera/core/text.hpp"
#include "tessera/describe/schema_reader.hpp"

namespace tessera::effect {

using namespace describe;  // the descriptions this module builds from

Result<std::unique_ptr<Material>> Material::create(const MaterialDesc& desc, Effect& effect, TextureCache& textures) {
    Diagnostics d;
    std::unique_ptr<Material> m(new Material());
    static std::atomic<std::uint32_t> next{0};
    m->mSerial = next++;
    m->mPath = desc.path;
    m->mDesc = desc;
    m->mFiles = desc.files;
    m->mEffect = &effect;
    const auto& params = effect.desc().parameters;
    m->mValues.resize(params.size());
    m->mTexturePaths.resize(params.size());
    m->mTextures.resize(params.size(), nullptr);
    m->mSamplers.resize(params.size(), nullptr);
    m->mBoundSamplers.resize(params.size(), nullptr);
    const std::vector<MaterialValue> values = materialValues(desc, effect.desc());  // the material's, else the defaults
    for (std::size_t i = 0; i < params.size(); ++i) {
        const ParameterDesc& p = params[i];
        m->mValues[i] = values[i].values;
        m->mTexturePaths[i] = values[i].texture;
        if (isTexture(p.type)) {
            m->mSamplers[i] = &textures.sampler(values[i].sampler.value_or(p.sampler));
        } else if (!p.define.empty()) {
            m->mSwitches.push_back({p.define, std::to_string(static_cast<int>(m->mValues[i][0])), p.pos});
        }
    }
    m->mTextureCache = &textures;
    // Where each texture was named: the material's line for its own value, the effect's for a default.
    m->mTexturePos.resize(params.size());
    for (std::size_t i = 0; i < params.size(); ++i)
        m->mTexturePos[i] = values[i].valuePos.known() ? values[i].valuePos : values[i].pos.known() ? values[i].pos : params[i].pos;
    for (const Define& s : desc.switches) m->mSwitches.push_back(s);
    // The shader must know whether its alpha becomes coverage (masked glTF materials): as the effect's own state does.
    if (desc.state && desc.state->alphaToCoverage && *desc.state->alphaToCoverage && !effect.desc().state.alphaToCoverage)
        m->mSwitches.push_back({"TESSERA_ALPHA_TO_COVERAGE", "1", desc.pos});
    for (std::size_t i = 0; i < params.size(); ++i)
        if (isTexture(params[i].type)) m->refreshTexture(i, d);
    m->mBlockData.assign(static_cast<std::size_t>(effect.materialBlockSize()), 0);
    if (!m->mBlockData.empty()) m->mBlock = gl::Buffer("material " + desc.path, m->mBlockData.size());
    m->writeBlock();
    // Compile the variants this material's switches need now, so errors show at load time.
    for (PassKind pass : variantsOf(effect.desc()))
        if (!describe::isBuiltOnDemand(pass)) (void)m->program(pass, d);
    if (d.hasErrors()) return d;
    m->mDrawSwitches = m->mSwitches;
    return Result<std::unique_ptr<Material>>(std::move(m), std::move(d));
}

const std::vector<float>& Material::value(const std::string& name) const {
    static const std::vector<float> kNone;
    const auto& params = mEffect->desc().parameters;
    for (std::size_t i = 0; i < params.size(); ++i)
        if (params[i].name == name) return mValues[i];
    return kNone;
}

const std::string& Material::texturePath(const std::string& name) const {
    static const std::string kNone;
    const auto& params = mEffect->desc().parameters;
    for (std::size_t i = 0; i < params.size(); ++i)
        if (params[i].name == name) return mTexturePaths[i];
    return kNone;
}

bool Material::setTexture(const std::string& name, const std::string& path, Diagnostics& d) {
    const auto& params = mEffect->desc().parameters;
    for (std::size_t i = 0; i < params.size(); ++i) {
        if (params[i].name != name || !isTexture(params[i].type)) continue;
        if (params[i].type != describe::ParamType::Texture2D) {
            d.error({path}, "'" + name + "' is a cube map: only 2D textures can be set by file");
            return false;
        }
        const std::string before = mTexturePaths[i];
        const SourcePos beforePos = i < mTexturePos.size() ? mTexturePos[i] : SourcePos{};
        mTexturePaths[i] = path;
        if (i < mTexturePos.size()) mTexturePos[i] = SourcePos{path};
        Diagnostics loaded;
        refreshTexture(i, loaded);
        d.append(loaded);
        if (!loaded.hasErrors()) return true;
        mTexturePaths[i] = before;  // as it was: the old texture keeps drawing
        if (i < mTexturePos.size()) mTexturePos[i] = beforePos;
        Diagnostics ignored;
        refreshTexture(i, ignored);
        return false;
    }
    d.error({path}, "no texture parameter '" + name + "' in " + mEffect->path());
    return false;
}

void Material::refreshTexture(std::size_t index, Diagnostics& d) {
    const ParameterDesc& p = mEffect->desc().parameters[index];
    int radius = 0;
    if (!p.smoothEnabled.empty() && !value(p.smoothEnabled).empty() && value(p.smoothEnabled)[0] != 0.0f && !value(p.smoothRadius).empty())
        radius = static_cast<int>(value(p.smoothRadius)[0]);
    mTextures[index] = &mTextureCache->get(mTexturePaths[index], p.srgb, index < mTexturePos.size() ? mTexturePos[index] : p.pos, d, radius);
    mBoundSamplers[index] = TextureCache::isSolid(mTexturePaths[index]) ? &mTextureCache->solidSampler() : mSamplers[index];
}

bool Material::set(const std::string& name, const std::vector<float>& value) {
    const auto& params = mEffect->desc().parameters;
    for (std::size_t i = 0; i < params.size(); ++i) {
        if (params[i].name != name || isTexture(params[i].type)) continue;
        if (value.size() != mValues[i].size()) return false;
        mValues[i] = value;
        if (!params[i].define.empty()) {
            for (Define& d : mSwitches)
                if (d.name == params[i].define) d.value = std::to_string(static_cast<int>(value[0]));
            // A compile-time switch: build every variant of the new permutation now (edit time), never at draw
            // time. Until they build, the last good permutation keeps drawing.
            mSwitchDiagnostics = Diagnostics{};
            for (PassKind pass : variantsOf(mEffect->desc()))
                if (!describe::isBuiltOnDemand(pass)) (void)program(pass, mSwitchDiagnostics);
            if (!mSwitchDiagnostics.hasErrors()) mDrawSwitches = mSwitches;
        }
        writeBlock();
        // Parameters that control a texture's smoothing: fetch (or compute once) the matching texture.
        for (std::size_t t = 0; t < params.size(); ++t)
            if (isTexture(params[t].type) && (params[t].smoothEnabled == name || params[t].smoothRadius == name)) {
                Diagnostics ignored;  // the image loaded before; a failure would show the fallback
                refreshTexture(t, ignored);
            }
        return true;
    }
    return false;
}

const CompiledProgram* Material::drawProgram(PassKind pass) const { return mEffect->compiled(pass, mDrawSwitches, mDesc.outputImageFormat); }

std::size_t Material::drawHash(PassKind pass) const {
    std::size_t h = 0;  // mValues: every value the block is written from, and the switches' values
    for (const std::vector<float>& v : mValues) hashFloats(h, v.data(), v.size());
    for (const Define& d : mDrawSwitches) hashCombine(h, std::hash<std::string>{}(d.name + "=" + d.value));
    for (const gl::Texture* t : mTextures) hashCombine(h, t ? t->id() : 0u);
    hashCombine(h, mTextureCache ? mTextureCache->revision() : 0u);
    const CompiledProgram* program = mEffect->compiled(pass, mDrawSwitches, mDesc.outputImageFormat);
    hashCombine(h, program ? program->sourceHash : 0u);
    return h;
}

void Material::writeBlock() {
    if (mBlockData.empty()) return;
    const auto& slots = mEffect->slots();
    for (std::size_t i = 0; i < slots.size() && i < mValues.size(); ++i) {
        const ParameterSlot& slot = slots[i];
        if (slot.offset < 0) continue;
        const std::vector<float>& all = mValues[i];
        const std::size_t components = paramComponents(slot.type);
        for (int element = 0; element < std::max(1, slot.arraySize); ++element) {
        auto* at = mBlockData.data() + slot.offset + element * slot.arrayStride;
        const std::vector<float> v(all.begin() + static_cast<std::ptrdiff_t>(element * components),
                                   all.begin() + static_cast<std::ptrdiff_t>((element + 1) * components));
        switch (slot.type) {
            case ParamType::Int:
            case ParamType::Bool: {
                const std::int32_t n = static_cast<std::int32_t>(v[0]);
                std::memcpy(at, &n, sizeof n);
                break;
            }
            case ParamType::Mat4:
                for (int c = 0; c < 4; ++c) std::memcpy(at + c * slot.matrixStride, v.data() + c * 4, 4 * sizeof(float));
                break;
            default: std::memcpy(at, v.data(), v.size() * sizeof(float)); break;
        }
        }
    }
    mBlock.update(0, mBlockData.size(), mBlockData.data());
}

void Material::bind(gl::StateTracker& state) const {
    if (mBlock) state.bindUniformBuffer(block::kMaterial, mBlock.id(), 0, static_cast<GLsizeiptr>(mBlockData.size()));
    const auto& slots = mEffect->slots();
    for (std::size_t i = 0; i < slots.size(); ++i) {
        if (slots[i].textureUnit < 0 || !mTextures[i]) continue;
        state.bindTexture(slots[i].textureUnit, mTextures[i]->id());
        state.bindSampler(slots[i].textureUnit, mBoundSamplers[i]->id());
    }
}

}  // namespace tessera::effect
