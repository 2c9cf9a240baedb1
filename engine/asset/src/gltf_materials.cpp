// glTF materials, core and extensions, as the PBR effect draws them (asset::ModelMaterial): the document's factors and
// textures read as written, then clamped into glTF's ranges; KHR_materials_pbrSpecularGlossiness converted.
#include <algorithm>
#include <cmath>

#include "gltf_document.hpp"
#include "gltf_json.hpp"

namespace tessera::asset::detail {

using namespace json;  // NOLINT(google-build-using-namespace): the document's value readers

ModelMaterial readGltfMaterial(const GltfTextureReader& texture, const nlohmann::json& m, std::size_t index) {
    ModelMaterial out;
    out.where = "materials[" + std::to_string(index) + "]";
    out.name = text(m, "name");
    if (out.name.empty()) out.name = "material " + std::to_string(index);
    const std::string where = out.where + " ('" + out.name + "')";
    const Json& pbr = child(m, "pbrMetallicRoughness");
    out.baseColor = numbers<4>(pbr, "baseColorFactor", glm::vec4(1.0f));
    out.metallic = number(pbr, "metallicFactor", 1.0f);
    out.roughness = number(pbr, "roughnessFactor", 1.0f);
    out.baseColorTexture = texture(child(pbr, "baseColorTexture"), where);
    out.metallicRoughnessTexture = texture(child(pbr, "metallicRoughnessTexture"), where);
    out.normalTexture = texture(child(m, "normalTexture"), where);
    out.normalScale = number(child(m, "normalTexture"), "scale", 1.0f);
    out.occlusionTexture = texture(child(m, "occlusionTexture"), where);
    out.occlusionStrength = number(child(m, "occlusionTexture"), "strength", 1.0f);
    out.emissiveTexture = texture(child(m, "emissiveTexture"), where);
    out.emissive = numbers<3>(m, "emissiveFactor", glm::vec3(0.0f));
    const std::string alpha = text(m, "alphaMode");
    out.alphaMode = alpha == "MASK" ? AlphaMode::Mask : alpha == "BLEND" ? AlphaMode::Blend : AlphaMode::Opaque;
    out.alphaCutoff = number(m, "alphaCutoff", 0.5f);
    out.doubleSided = child(m, "doubleSided").is_boolean() && child(m, "doubleSided").get<bool>();
    const Json& extensions = child(m, "extensions");
    out.emissiveStrength = number(child(extensions, "KHR_materials_emissive_strength"), "emissiveStrength", 1.0f);
    out.unlit = child(extensions, "KHR_materials_unlit").is_object();
    const Json& coat = child(extensions, "KHR_materials_clearcoat");
    if (coat.is_object()) {
        out.clearcoat = true;
        out.clearcoatFactor = number(coat, "clearcoatFactor", 0.0f);
        out.clearcoatRoughness = number(coat, "clearcoatRoughnessFactor", 0.0f);
        out.clearcoatTexture = texture(child(coat, "clearcoatTexture"), where);
        out.clearcoatRoughnessTexture = texture(child(coat, "clearcoatRoughnessTexture"), where);
        out.clearcoatNormalTexture = texture(child(coat, "clearcoatNormalTexture"), where);
        out.clearcoatNormalScale = number(child(coat, "clearcoatNormalTexture"), "scale", 1.0f);
    }
    const Json& ior = child(extensions, "KHR_materials_ior");
    const Json& specular = child(extensions, "KHR_materials_specular");
    if (ior.is_object() || specular.is_object()) {
        out.specular = true;
        out.ior = number(ior, "ior", 1.5f);
        out.specularFactor = number(specular, "specularFactor", 1.0f);
        out.specularColor = numbers<3>(specular, "specularColorFactor", glm::vec3(1.0f));
        out.specularTexture = texture(child(specular, "specularTexture"), where);
        out.specularColorTexture = texture(child(specular, "specularColorTexture"), where);
    }
    const Json& transmission = child(extensions, "KHR_materials_transmission");
    if (transmission.is_object()) {
        const Json& volume = child(extensions, "KHR_materials_volume");
        out.transmission = true;
        out.transmissionFactor = number(transmission, "transmissionFactor", 0.0f);
        out.transmissionTexture = texture(child(transmission, "transmissionTexture"), where);
        out.thickness = number(volume, "thicknessFactor", 0.0f);
        out.thicknessTexture = texture(child(volume, "thicknessTexture"), where);
        out.attenuationDistance = number(volume, "attenuationDistance", 0.0f);
        out.attenuationColor = numbers<3>(volume, "attenuationColor", glm::vec3(1.0f));
    }
    const Json& sheen = child(extensions, "KHR_materials_sheen");
    if (sheen.is_object()) {
        out.sheen = true;
        out.sheenColor = numbers<3>(sheen, "sheenColorFactor", glm::vec3(0.0f));
        out.sheenRoughness = number(sheen, "sheenRoughnessFactor", 0.0f);
        out.sheenColorTexture = texture(child(sheen, "sheenColorTexture"), where);
        out.sheenRoughnessTexture = texture(child(sheen, "sheenRoughnessTexture"), where);
    }
    out.dispersion = number(child(extensions, "KHR_materials_dispersion"), "dispersion", 0.0f);
    const Json& anisotropy = child(extensions, "KHR_materials_anisotropy");
    if (anisotropy.is_object()) {
        out.anisotropy = true;
        out.anisotropyStrength = number(anisotropy, "anisotropyStrength", 0.0f);
        out.anisotropyRotation = number(anisotropy, "anisotropyRotation", 0.0f);
        out.anisotropyTexture = texture(child(anisotropy, "anisotropyTexture"), where);
    }
    const Json& iridescence = child(extensions, "KHR_materials_iridescence");
    if (iridescence.is_object()) {
        out.iridescence = true;
        out.iridescenceFactor = number(iridescence, "iridescenceFactor", 0.0f);
        out.iridescenceIor = number(iridescence, "iridescenceIor", 1.3f);
        out.iridescenceThicknessMinimum = number(iridescence, "iridescenceThicknessMinimum", 100.0f);
        out.iridescenceThicknessMaximum = number(iridescence, "iridescenceThicknessMaximum", 400.0f);
        out.iridescenceTexture = texture(child(iridescence, "iridescenceTexture"), where);
        out.iridescenceThicknessTexture = texture(child(iridescence, "iridescenceThicknessTexture"), where);
    }
    const Json& diffuseTransmission = child(extensions, "KHR_materials_diffuse_transmission");
    if (diffuseTransmission.is_object()) {
        out.diffuseTransmission = true;
        out.diffuseTransmissionFactor = number(diffuseTransmission, "diffuseTransmissionFactor", 0.0f);
        out.diffuseTransmissionColor = numbers<3>(diffuseTransmission, "diffuseTransmissionColorFactor", glm::vec3(1.0f));
        out.diffuseTransmissionTexture = texture(child(diffuseTransmission, "diffuseTransmissionTexture"), where);
        out.diffuseTransmissionColorTexture = texture(child(diffuseTransmission, "diffuseTransmissionColorTexture"), where);
    }
    const Json& specularGlossiness = child(extensions, "KHR_materials_pbrSpecularGlossiness");
    if (specularGlossiness.is_object()) {
        // The archived specular-glossiness model as the metal-roughness one with KHR_materials_specular: a dielectric
        // (metallic 0) whose f0 is the specular colour (the core's 0.04 times specularColorFactor = specular / 0.04), roughness
        // 1 - glossiness, the diffuse colour as the base colour. The diffuse keeps what that Fresnel does not reflect, as
        // the spec-gloss model's diffuse * (1 - max(specular)) does, only per direction.
        out.specularGlossiness = true;
        out.baseColor = numbers<4>(specularGlossiness, "diffuseFactor", glm::vec4(1.0f));
        out.baseColorTexture = texture(child(specularGlossiness, "diffuseTexture"), where);
        out.metallic = 0.0f;
        out.metallicRoughnessTexture = {};
        out.roughness = 1.0f - std::clamp(number(specularGlossiness, "glossinessFactor", 1.0f), 0.0f, 1.0f);
        out.specular = true;
        out.ior = 1.5f;
        out.specularFactor = 1.0f;
        out.specularColor = glm::clamp(numbers<3>(specularGlossiness, "specularFactor", glm::vec3(1.0f)), 0.0f, 1.0f) / 0.04f;
        out.specularGlossinessTexture = texture(child(specularGlossiness, "specularGlossinessTexture"), where);
    }
    // Values outside glTF's ranges are clamped into them (the effect's ranges are the same).
    out.baseColor = glm::clamp(out.baseColor, 0.0f, 1.0f);
    out.metallic = std::clamp(out.metallic, 0.0f, 1.0f);
    out.roughness = std::clamp(out.roughness, 0.0f, 1.0f);
    out.alphaCutoff = std::clamp(out.alphaCutoff, 0.0f, 1.0f);
    out.occlusionStrength = std::clamp(out.occlusionStrength, 0.0f, 1.0f);
    out.normalScale = std::clamp(out.normalScale, 0.0f, 4.0f);
    out.emissive = glm::clamp(out.emissive, 0.0f, 1.0f);
    out.emissiveStrength = std::clamp(out.emissiveStrength, 0.0f, 1000.0f);
    out.clearcoatFactor = std::clamp(out.clearcoatFactor, 0.0f, 1.0f);
    out.clearcoatRoughness = std::clamp(out.clearcoatRoughness, 0.0f, 1.0f);
    out.clearcoatNormalScale = std::clamp(out.clearcoatNormalScale, 0.0f, 4.0f);
    out.ior = std::clamp(out.ior, 1.0f, 5.0f);
    out.specularFactor = std::clamp(out.specularFactor, 0.0f, 1.0f);
    out.specularColor = glm::clamp(out.specularColor, 0.0f, 25.0f);  // above 1 allowed (f0 is capped at 1): 1 / 0.04 reaches f0 1
    out.transmissionFactor = std::clamp(out.transmissionFactor, 0.0f, 1.0f);
    out.thickness = std::clamp(out.thickness, 0.0f, 100.0f);
    out.attenuationDistance = std::clamp(out.attenuationDistance, 0.0f, 1e6f);
    out.attenuationColor = glm::clamp(out.attenuationColor, 0.0f, 1.0f);
    out.sheenColor = glm::clamp(out.sheenColor, 0.0f, 1.0f);
    out.sheenRoughness = std::clamp(out.sheenRoughness, 0.0f, 1.0f);
    out.dispersion = std::clamp(out.dispersion, 0.0f, 20.0f);
    out.anisotropyStrength = std::clamp(out.anisotropyStrength, 0.0f, 1.0f);
    out.anisotropyRotation = std::isfinite(out.anisotropyRotation) ? std::remainder(out.anisotropyRotation, 6.2831853f) : 0.0f;
    out.iridescenceFactor = std::clamp(out.iridescenceFactor, 0.0f, 1.0f);
    out.iridescenceIor = std::clamp(out.iridescenceIor, 1.0f, 3.0f);
    out.iridescenceThicknessMinimum = std::clamp(out.iridescenceThicknessMinimum, 0.0f, 2000.0f);
    out.iridescenceThicknessMaximum = std::clamp(out.iridescenceThicknessMaximum, 0.0f, 2000.0f);
    out.diffuseTransmissionFactor = std::clamp(out.diffuseTransmissionFactor, 0.0f, 1.0f);
    out.diffuseTransmissionColor = glm::clamp(out.diffuseTransmissionColor, 0.0f, 1.0f);
    return out;
}

}  // namespace tessera::asset::detail
