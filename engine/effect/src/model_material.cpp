// Materials made from a model file's own: a glTF material (asset::ModelMaterial) as values, axes and render
// state of the PBR effect, with the scene's per-material overrides on top.
#include <array>

#include "tessera/effect/library.hpp"

namespace tessera::effect {

using namespace describe;  // the descriptions this module builds from

namespace {

Filter filterOf(asset::TextureFilter f) {
    switch (f) {
        case asset::TextureFilter::Nearest: return Filter::Nearest;
        case asset::TextureFilter::Linear: return Filter::Linear;
        case asset::TextureFilter::Trilinear: return Filter::Trilinear;
    }
    return Filter::Trilinear;
}

Wrap wrapOf(asset::TextureWrap w) {
    switch (w) {
        case asset::TextureWrap::Repeat: return Wrap::Repeat;
        case asset::TextureWrap::Clamp: return Wrap::Clamp;
        case asset::TextureWrap::Mirror: return Wrap::Mirror;
    }
    return Wrap::Repeat;
}

struct Values {
    std::vector<MaterialValue>& out;
    SourcePos pos;
    void number(const std::string& name, std::vector<float> v) { out.push_back({name, pos, std::move(v), {}, {}, {}}); }
    // `prefix` as the PBR effect names a texture's parameters: <prefix>Texture, <prefix>UvTransform, ...;
    // `use` its switch ("" for the coat's textures, which CLEARCOAT switches).
    void texture(const std::string& prefix, const std::string& use, const asset::ModelTexture& t) {
        if (!t.present()) return;
        SamplerDesc sampler;
        sampler.filter = filterOf(t.sampling.minify);
        sampler.magnify = filterOf(t.sampling.magnify);
        sampler.wrap = wrapOf(t.sampling.wrapU);
        sampler.wrapV = wrapOf(t.sampling.wrapV);
        out.push_back({prefix + "Texture", pos, {}, t.image, {}, sampler});
        if (!use.empty()) number(use, {1.0f});
        number(prefix + "UvTransform", {t.offset.x, t.offset.y, t.scale.x, t.scale.y});
        number(prefix + "UvRotation", {t.rotation});
        number(prefix + "UvSet", {static_cast<float>(t.uvSet)});
    }
};

}  // namespace

const char* const kModelEffect = "data/effects/pbr.effect.yaml";

Result<Material*> Library::gltfMaterial(const std::string& key, const asset::ModelData& model, int index,
                                        const describe::MaterialOverride* retune) {
    if (retune && !retune->file.empty()) {
        auto file = material(retune->file);
        if (!file) file.diagnostics().add({Severity::Note, retune->pos, "while loading the material that replaces '" + retune->name + "'", {}, {}});
        return file;
    }
    for (const asset::EmbeddedImage& image : model.images) mTextures.addEmbedded(image);
    static const asset::ModelMaterial kDefault = [] {
        asset::ModelMaterial m;  // glTF 2.0 section 3.9.6: white, metallic 1, roughness 1
        m.name = "default";
        m.where = "the default material";
        return m;
    }();
    const asset::ModelMaterial& m = index >= 0 && static_cast<std::size_t>(index) < model.pbrMaterials.size()
                                        ? model.pbrMaterials[static_cast<std::size_t>(index)]
                                        : kDefault;
    auto fx = effect(kModelEffect);
    if (!fx) return std::move(fx.diagnostics());
    MaterialDesc desc;
    desc.path = key;
    desc.pos = SourcePos{model.path};
    desc.effect = kModelEffect;
    desc.files = {model.path};
    Values v{desc.values, desc.pos};
    v.number("baseColorFactor", {m.baseColor.r, m.baseColor.g, m.baseColor.b, m.baseColor.a});
    v.number("metallicFactor", {m.metallic});
    v.number("roughnessFactor", {m.roughness});
    v.number("normalScale", {m.normalScale});
    v.number("occlusionStrength", {m.occlusionStrength});
    v.number("emissiveFactor", {m.emissive.r, m.emissive.g, m.emissive.b});
    v.number("emissiveStrength", {m.emissiveStrength});
    v.number("alphaCutoff", {m.alphaCutoff});
    v.number("useVertexColor", {m.vertexColors ? 1.0f : 0.0f});
    v.texture("baseColor", "useBaseColorTexture", m.baseColorTexture);
    v.texture("metallicRoughness", "useMetallicRoughnessTexture", m.metallicRoughnessTexture);
    v.texture("normal", "useNormalTexture", m.normalTexture);
    v.texture("occlusion", "useOcclusionTexture", m.occlusionTexture);
    v.texture("emissive", "useEmissiveTexture", m.emissiveTexture);
    if (m.clearcoat) {
        v.number("clearcoatFactor", {m.clearcoatFactor});
        v.number("clearcoatRoughnessFactor", {m.clearcoatRoughness});
        v.number("clearcoatNormalScale", {m.clearcoatNormalScale});
        v.texture("clearcoat", "", m.clearcoatTexture);
        v.texture("clearcoatRoughness", "", m.clearcoatRoughnessTexture);
        v.texture("clearcoatNormal", "useClearcoatNormalTexture", m.clearcoatNormalTexture);
    }
    if (m.specular) {
        v.number("ior", {m.ior});
        v.number("specularFactor", {m.specularFactor});
        v.number("specularColorFactor", {m.specularColor.r, m.specularColor.g, m.specularColor.b});
        v.texture("specular", "useSpecularTexture", m.specularTexture);
        v.texture("specularColor", "useSpecularColorTexture", m.specularColorTexture);
    }
    if (m.transmission) {
        v.number("transmissionFactor", {m.transmissionFactor});
        v.number("thicknessFactor", {m.thickness});
        v.number("attenuationDistance", {m.attenuationDistance});
        v.number("attenuationColor", {m.attenuationColor.r, m.attenuationColor.g, m.attenuationColor.b});
        v.texture("transmission", "useTransmissionTexture", m.transmissionTexture);
        v.texture("thickness", "useThicknessTexture", m.thicknessTexture);
        if (!m.specular) v.number("ior", {m.ior});
    }
    if (m.sheen) {
        v.number("sheenColorFactor", {m.sheenColor.r, m.sheenColor.g, m.sheenColor.b});
        v.number("sheenRoughnessFactor", {m.sheenRoughness});
        v.texture("sheenColor", "useSheenColorTexture", m.sheenColorTexture);
        v.texture("sheenRoughness", "useSheenRoughnessTexture", m.sheenRoughnessTexture);
    }
    if (m.transmission && m.dispersion > 0.0f) v.number("dispersion", {m.dispersion});
    if (m.specularGlossiness) v.texture("specularGlossiness", "useSpecularGlossinessTexture", m.specularGlossinessTexture);
    if (m.anisotropy) {
        v.number("anisotropyStrength", {m.anisotropyStrength});
        v.number("anisotropyRotation", {m.anisotropyRotation});
        v.texture("anisotropy", "useAnisotropyTexture", m.anisotropyTexture);
    }
    if (m.iridescence) {
        v.number("iridescenceFactor", {m.iridescenceFactor});
        v.number("iridescenceIor", {m.iridescenceIor});
        v.number("iridescenceThicknessMinimum", {m.iridescenceThicknessMinimum});
        v.number("iridescenceThicknessMaximum", {m.iridescenceThicknessMaximum});
        v.texture("iridescence", "useIridescenceTexture", m.iridescenceTexture);
        v.texture("iridescenceThickness", "useIridescenceThicknessTexture", m.iridescenceThicknessTexture);
    }
    if (m.diffuseTransmission) {
        v.number("diffuseTransmissionFactor", {m.diffuseTransmissionFactor});
        v.number("diffuseTransmissionColorFactor", {m.diffuseTransmissionColor.r, m.diffuseTransmissionColor.g, m.diffuseTransmissionColor.b});
        v.texture("diffuseTransmission", "useDiffuseTransmissionTexture", m.diffuseTransmissionTexture);
        v.texture("diffuseTransmissionColor", "useDiffuseTransmissionColorTexture", m.diffuseTransmissionColorTexture);
    }
    Diagnostics d = fx.diagnostics();
    if (retune) {
        // Typed as a material file's values are (a bool takes true/false, a texture a path), then checked.
        const std::vector<MaterialValue> values =
            retune->parameters.isMap() ? readMaterialValues(retune->parameters, (*fx)->desc(), kModelEffect, d) : std::vector<MaterialValue>{};
        validateMaterialValues(values, (*fx)->desc(), kModelEffect, d);
        desc.values.insert(desc.values.end(), values.begin(), values.end());
    }
    const char* alpha = m.alphaMode == asset::AlphaMode::Mask ? "mask" : m.alphaMode == asset::AlphaMode::Blend ? "blend" : "opaque";
    const std::vector<AxisChoice> axes = {{"ALPHA_MODE", desc.pos, alpha, desc.pos},
                                          {"CLEARCOAT", desc.pos, m.clearcoat ? "true" : "false", desc.pos},
                                          {"SPECULAR", desc.pos, m.specular ? "true" : "false", desc.pos},
                                          {"TRANSMISSION", desc.pos, m.transmission ? "true" : "false", desc.pos},
                                          {"SHEEN", desc.pos, m.sheen ? "true" : "false", desc.pos},
                                          {"ANISOTROPY", desc.pos, m.anisotropy ? "true" : "false", desc.pos},
                                          {"IRIDESCENCE", desc.pos, m.iridescence ? "true" : "false", desc.pos},
                                          {"DIFFUSE_TRANSMISSION", desc.pos, m.diffuseTransmission ? "true" : "false", desc.pos},
                                          {"UNLIT", desc.pos, m.unlit ? "true" : "false", desc.pos}};
    resolveAxisChoices(axes, (*fx)->desc(), kModelEffect, desc.switches, d);
    RenderStateOverride state;
    if (m.doubleSided) state.cull = CullMode::None;
    // Mask: the cut-out edge is anti-aliased on a multisampled target (shaders/include/tessera/pbr_inputs.glsl).
    if (m.alphaMode == asset::AlphaMode::Mask) state.alphaToCoverage = true;
    if (m.alphaMode == asset::AlphaMode::Blend) {
        state.blend = BlendMode::Alpha;
        state.depthWrite = false;
    }
    desc.state = state;
    if (d.hasErrors()) return d;
    return replaceMaterial(desc, **fx, std::move(d));  // made again on every load: the model may have changed
}

Result<Material*> Library::deformedMaterial(const Material& base, bool skinned, bool morphed) {
    MaterialDesc desc = base.desc();
    desc.path = base.path() + (skinned && morphed ? "#skinned+morphed" : skinned ? "#skinned" : "#morphed");
    if (skinned) desc.switches.push_back({"TESSERA_SKINNED", "1", desc.pos});
    if (morphed) desc.switches.push_back({"TESSERA_MORPHED", "1", desc.pos});
    return replaceMaterial(desc, base.effect(), {});
}

Result<Material*> Library::unlitMaterial(const Material& base) {
    MaterialDesc desc = base.desc();
    desc.path = base.path() + "#unlit";
    bool set = false;
    for (Define& s : desc.switches)
        if (s.name == "UNLIT") s.value = "1", set = true;
    if (!set) desc.switches.push_back({"UNLIT", "1", desc.pos});
    return replaceMaterial(desc, base.effect(), {});
}

}  // namespace tessera::effect
