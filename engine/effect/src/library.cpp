#include "tessera/effect/library.hpp"

#include "tessera/describe/document_resolve.hpp"

namespace tessera::effect {

using namespace describe;  // the descriptions this module builds from

Library::Library(asset::AssetRoots roots, bool viewportLayerSupported)
    : mRoots(std::move(roots)), mViewportLayer(viewportLayerSupported), mTextures(mRoots) {}

Result<Effect*> Library::effect(const std::string& path) {
    if (auto it = mEffects.find(path); it != mEffects.end()) return it->second.get();
    auto loaded = Effect::load(path, {mRoots, mViewportLayer, mProgramCache});
    if (!loaded) return std::move(loaded.diagnostics());
    Diagnostics warnings = loaded.diagnostics();
    Effect* raw = mEffects.emplace(path, loaded.take()).first->second.get();
    return Result<Effect*>(raw, std::move(warnings));
}

Result<std::unique_ptr<Material>> Library::buildMaterial(const std::string& path) {
    auto document = loadResolvedDocument(mRoots.resolve(path), path, "material", mRoots);
    if (!document) return std::move(document.diagnostics());
    auto header = parseMaterialHeader(document->root);
    if (!header) return std::move(header.diagnostics());
    if (header->abstract) return Result<std::unique_ptr<Material>>::failure(header->pos, "'" + path + "' is abstract (a base for 'extends:'): it cannot be used directly");
    auto fx = effect(header->effect);
    if (!fx) {
        Diagnostics d = fx.diagnostics();
        d.add({Severity::Note, header->effectPos, "while loading the effect of material '" + path + "'", {}, {}});
        return d;
    }
    auto desc = parseMaterial(document->root, (*fx)->desc());
    if (!desc) return std::move(desc.diagnostics());
    desc->files = document->files;
    return Material::create(*desc, **fx, mTextures);
}

Result<Material*> Library::material(const std::string& path) {
    if (auto it = mMaterials.find(path); it != mMaterials.end()) return it->second.get();
    auto built = buildMaterial(path);
    if (!built) return std::move(built.diagnostics());
    Diagnostics warnings = built.diagnostics();
    Material* raw = mMaterials.emplace(path, built.take()).first->second.get();
    return Result<Material*>(raw, std::move(warnings));
}

Result<Material*> Library::modelMaterial(const std::string& basePath, const asset::ModelMaterialTextures& t) {
    const std::string key = basePath + "#model:" + t.color + "|" + t.normal + "|" + t.ambientOcclusion + "|" + t.roughness;
    if (auto it = mMaterials.find(key); it != mMaterials.end()) return it->second.get();
    auto document = loadResolvedDocument(mRoots.resolve(basePath), basePath, "material", mRoots);
    if (!document) return std::move(document.diagnostics());
    auto header = parseMaterialHeader(document->root);
    if (!header) return std::move(header.diagnostics());
    auto fx = effect(header->effect);
    if (!fx) return std::move(fx.diagnostics());
    auto desc = parseMaterial(document->root, (*fx)->desc());
    if (!desc) return std::move(desc.diagnostics());
    // The effect says which parameters take a model's maps (`bind: model.*`); a map the model has also sets
    // the parameter bound to its `model.has_*`.
    auto file = [&](EngineBinding b) -> const std::string& {
        static const std::string kNone;
        switch (b) {
            case EngineBinding::ModelBaseColorMap:
            case EngineBinding::ModelHasBaseColorMap: return t.color;
            case EngineBinding::ModelNormalMap:
            case EngineBinding::ModelHasNormalMap: return t.normal;
            case EngineBinding::ModelOcclusionMap:
            case EngineBinding::ModelHasOcclusionMap: return t.ambientOcclusion;
            case EngineBinding::ModelRoughnessMap:
            case EngineBinding::ModelHasRoughnessMap: return t.roughness;
            case EngineBinding::None:
            case EngineBinding::CameraFocusDistance:
            case EngineBinding::CameraFocusRange: return kNone;
        }
        return kNone;
    };
    for (const ParameterDesc& p : (*fx)->desc().parameters) {
        const std::string& path = file(p.bind);
        if (path.empty()) continue;
        if (isTexture(p.type)) desc->values.push_back({p.name, header->pos, {}, path});
        else desc->values.push_back({p.name, header->pos, {1.0f}, {}});
    }
    auto built = Material::create(*desc, **fx, mTextures);
    if (!built) return std::move(built.diagnostics());
    Diagnostics warnings = built.diagnostics();
    Material* raw = mMaterials.emplace(key, built.take()).first->second.get();
    return Result<Material*>(raw, std::move(warnings));
}

Result<Material*> Library::passMaterial(const std::string& key, const std::string& effectPath, const std::vector<MaterialValue>& values,
                                        const std::vector<Define>& switches) {
    auto fx = effect(effectPath);
    if (!fx) return std::move(fx.diagnostics());
    MaterialDesc desc;
    desc.path = key;
    desc.effect = effectPath;
    desc.switches = switches;
    Diagnostics d = fx.diagnostics();
    for (const MaterialValue& v : values) {
        const ParameterDesc* p = (*fx)->desc().parameter(v.name);
        if (!p) {
            d.error(v.pos, "effect '" + effectPath + "' has no parameter '" + v.name + "'");
            continue;
        }
        if (v.values.size() != paramComponents(p->type)) {
            d.error(v.pos, "parameter '" + v.name + "' takes " + std::to_string(paramComponents(p->type)) + " number(s)");
            continue;
        }
        desc.values.push_back(v);
    }
    if (d.hasErrors()) return d;
    auto built = Material::create(desc, **fx, mTextures);
    if (!built) return std::move(built.diagnostics());
    d.append(built.diagnostics());
    // An existing entry is replaced in place: a renderer still drawing with it keeps a valid pointer.
    auto& slot = mMaterials[key];
    if (slot) *slot = std::move(*built.take());
    else slot = built.take();
    Material* raw = slot.get();
    return Result<Material*>(raw, std::move(d));
}

Diagnostics Library::reloadEffect(const std::string& path) {
    auto it = mEffects.find(path);
    auto loaded = Effect::load(path, {mRoots, mViewportLayer, mProgramCache});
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
    return d;
}

}  // namespace tessera::effect
