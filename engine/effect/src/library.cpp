#include "tessera/effect/library.hpp"

#include <algorithm>
#include <tuple>

#include "tessera/describe/document_resolve.hpp"
#include "tessera/gl/render_state.hpp"

namespace tessera::effect {

using namespace describe;  // the descriptions this module builds from

namespace {
// deformedMaterial's key suffixes, longest first (so "#skinned+morphed" is not read as "#morphed").
constexpr std::tuple<const char*, bool, bool> kDeformedKeys[] = {{"#skinned+morphed", true, true}, {"#skinned", true, false}, {"#morphed", false, true}};
}  // namespace

Library::Library(asset::AssetRoots roots, const describe::Capabilities& capabilities)
    : mRoots(std::move(roots)), mCapabilities(capabilities), mTextures(mRoots, capabilities.maxTextureSize) {}

describe::Capabilities capabilitiesOf(const gl::DeviceInfo& device) {
    describe::Capabilities c;
    c.viewportLayerArray = device.viewportLayerArray;
    c.maxPatchVertices = device.maxPatchVertices;
    c.maxTextureUnits = device.maxTextureUnits;
    c.maxCombinedTextureUnits = std::min(device.maxCombinedTextureUnits, gl::StateTracker::kMaxTextureUnits);
    c.maxTextureSize = device.maxTextureSize;
    c.maxSamples = device.maxSamples;
    return c;
}

Result<Effect*> Library::effect(const std::string& path) {
    if (auto it = mEffects.find(path); it != mEffects.end()) return it->second.get();
    auto loaded = Effect::load(path, {mRoots, mCapabilities, mProgramCache});
    if (!loaded) return std::move(loaded.diagnostics());
    Diagnostics warnings = loaded.diagnostics();
    Effect* raw = mEffects.emplace(path, loaded.take()).first->second.get();
    return Result<Effect*>(raw, std::move(warnings));
}

// The description chain (describe::loadMaterial: parse, defaults, validate, nothing compiled) with the effect's
// description taken from the effect itself, compiled here (or found in the library): the effect file is parsed
// once, not once for the material's description and again for its build. Then the material made on it.
Result<std::unique_ptr<Material>> Library::buildMaterial(const std::string& path, const asset::ModelMaterialTextures* modelTextures) {
    Effect* fx = nullptr;
    auto loaded = describe::loadMaterial(path, mRoots, mCapabilities, [&](const std::string& effectPath) -> Result<const describe::EffectDesc*> {
        auto found = effect(effectPath);
        if (!found) return std::move(found.diagnostics());
        fx = *found;
        return Result<const describe::EffectDesc*>(&fx->desc(), found.diagnostics());
    });
    if (!loaded) return std::move(loaded.diagnostics());
    Diagnostics d = loaded.diagnostics();
    describe::MaterialDesc& desc = *loaded;
    if (desc.abstract || !fx) {
        d.error(desc.pos, "'" + path + "' is abstract (a base for 'extends:'): it cannot be used directly");
        return d;
    }
    if (modelTextures) addModelTextures(desc, fx->desc(), *modelTextures);
    auto built = Material::create(desc, *fx, mTextures);
    d.append(built.diagnostics());
    if (!built) return d;
    return Result<std::unique_ptr<Material>>(built.take(), std::move(d));
}

Result<Material*> Library::material(const std::string& path) {
    if (auto it = mMaterials.find(path); it != mMaterials.end()) return it->second.get();
    auto built = buildMaterial(path);
    if (!built) return std::move(built.diagnostics());
    Diagnostics warnings = built.diagnostics();
    Material* raw = mMaterials.emplace(path, built.take()).first->second.get();
    return Result<Material*>(raw, std::move(warnings));
}

void Library::addModelTextures(describe::MaterialDesc& desc, const describe::EffectDesc& effect, const asset::ModelMaterialTextures& t) {
    // The effect says which parameters take a model's maps (`bind: model.*`); a map the model has also sets
    // the parameter bound to its `model.has_*`.
    auto file = [&](describe::EngineBinding b) -> const std::string& {
        static const std::string kNone;
        switch (b) {
            case describe::EngineBinding::ModelBaseColorMap:
            case describe::EngineBinding::ModelHasBaseColorMap: return t.color;
            case describe::EngineBinding::ModelNormalMap:
            case describe::EngineBinding::ModelHasNormalMap: return t.normal;
            case describe::EngineBinding::ModelOcclusionMap:
            case describe::EngineBinding::ModelHasOcclusionMap: return t.ambientOcclusion;
            case describe::EngineBinding::ModelRoughnessMap:
            case describe::EngineBinding::ModelHasRoughnessMap: return t.roughness;
            case describe::EngineBinding::None:
            case describe::EngineBinding::CameraFocusDistance:
            case describe::EngineBinding::CameraFocusRange:
            case describe::EngineBinding::CameraCocScale: return kNone;
        }
        return kNone;
    };
    for (const describe::ParameterDesc& p : effect.parameters) {
        const std::string& path = file(p.bind);
        if (path.empty()) continue;
        if (isTexture(p.type)) desc.values.push_back({p.name, desc.pos, {}, path, {}});
        else desc.values.push_back({p.name, desc.pos, {1.0f}, {}, {}});
    }
}

Result<Material*> Library::modelMaterial(const std::string& basePath, const asset::ModelMaterialTextures& t) {
    const std::string key = basePath + "#model:" + t.color + "|" + t.normal + "|" + t.ambientOcclusion + "|" + t.roughness;
    if (auto it = mMaterials.find(key); it != mMaterials.end()) return it->second.get();
    auto built = buildMaterial(basePath, &t);
    if (!built) return std::move(built.diagnostics());
    Diagnostics warnings = built.diagnostics();
    Material* raw = mMaterials.emplace(key, built.take()).first->second.get();
    return Result<Material*>(raw, std::move(warnings));
}

Result<Material*> Library::passMaterial(const std::string& key, const std::string& effectPath, const std::vector<MaterialValue>& values,
                                        const std::string& outputImageFormat, const std::vector<describe::AxisChoice>& axes) {
    auto fx = effect(effectPath);
    if (!fx) return std::move(fx.diagnostics());
    MaterialDesc desc;
    desc.path = key;
    desc.effect = effectPath;
    desc.outputImageFormat = outputImageFormat;
    Diagnostics d = fx.diagnostics();
    describe::validateMaterialValues(values, (*fx)->desc(), effectPath, d);
    describe::resolveAxisChoices(axes, (*fx)->desc(), effectPath, desc.switches, d);
    desc.values = values;
    if (d.hasErrors()) return d;
    return replaceMaterial(desc, **fx, std::move(d));
}

Result<Material*> Library::replaceMaterial(const describe::MaterialDesc& desc, Effect& fx, Diagnostics d) {
    auto built = Material::create(desc, fx, mTextures);
    if (!built) return std::move(built.diagnostics());
    d.append(built.diagnostics());
    // An existing entry is replaced in place: a renderer still drawing with it keeps a valid pointer.
    auto& slot = mMaterials[desc.path];
    if (slot) *slot = std::move(*built.take());
    else slot = built.take();
    return Result<Material*>(slot.get(), std::move(d));
}

Diagnostics Library::reloadEffect(const std::string& path) {
    auto it = mEffects.find(path);
    auto loaded = Effect::load(path, {mRoots, mCapabilities, mProgramCache});
    if (!loaded) return loaded.diagnostics();
    Diagnostics d = loaded.diagnostics();
    if (it == mEffects.end()) {
        mEffects.emplace(path, loaded.take());
        return d;
    }
    // Swap contents so materials keep their Effect pointer.
    *it->second = std::move(*loaded.take());
    // Every material of this effect - files, model-derived and pipeline-pass ones alike - is rebuilt from the
    // description it was made from, in place (same address), so renderers keep their pointers.
    for (auto& [key, material] : mMaterials) {
        if (&material->effect() != it->second.get()) continue;
        auto rebuilt = Material::create(material->desc(), *it->second, mTextures);
        d.append(rebuilt.diagnostics());
        if (rebuilt) *material = std::move(*rebuilt.take());
    }
    return d;
}

Diagnostics Library::reloadMaterial(const std::string& path) {
    auto built = buildMaterial(path);
    if (!built) return built.diagnostics();
    Diagnostics d = built.diagnostics();
    if (auto it = mMaterials.find(path); it != mMaterials.end()) *it->second = std::move(*built.take());
    else mMaterials.emplace(path, built.take());
    // Its skinned and morphed copies (deformedMaterial) are made from it again, in place.
    const Material& base = *mMaterials.at(path);
    for (const auto& [suffix, skinned, morphed] : kDeformedKeys)
        if (mMaterials.count(path + suffix)) {
            auto copy = deformedMaterial(base, skinned, morphed);
            d.append(copy.diagnostics());
        }
    return d;
}

std::vector<Material*> Library::deformedCopies(const std::string& key) const {
    std::vector<Material*> out;
    for (const auto& [suffix, skinned, morphed] : kDeformedKeys)
        if (const auto it = mMaterials.find(key + suffix); it != mMaterials.end()) out.push_back(it->second.get());
    return out;
}

std::string Library::baseKey(const std::string& key) {
    for (const auto& [suffix, skinned, morphed] : kDeformedKeys) {
        const std::string s = suffix;
        if (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0) return key.substr(0, key.size() - s.size());
    }
    return key;
}

}  // namespace tessera::effect
