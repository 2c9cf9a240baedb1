#pragma once
// Owns every loaded effect, material and texture, keyed by path. Pointers it hands out stay valid until the
// library is destroyed or the entry is replaced by a hot reload (replace* below).
#include <map>
#include <memory>
#include <string>

#include "tessera/asset/model_import.hpp"
#include "tessera/describe/capabilities.hpp"
#include "tessera/describe/scene_desc.hpp"
#include "tessera/effect/material.hpp"
#include "tessera/gl/loader.hpp"

namespace tessera::effect {

// The effect a model's own materials are made on.
extern const char* const kModelEffect;

// The capabilities validation checks descriptors against, from the context's device.
[[nodiscard]] describe::Capabilities capabilitiesOf(const gl::DeviceInfo& device);

class Library {
public:
    Library(asset::AssetRoots roots, const describe::Capabilities& capabilities);

    [[nodiscard]] Result<Effect*> effect(const std::string& path);
    [[nodiscard]] Result<Material*> material(const std::string& path);
    // A model's own textures on a scene material: the material with colour/normal/AO/roughness maps replaced
    // by the file's where the effect declares colorMap/normalMap/aoMap/roughnessMap (and their use flags).
    [[nodiscard]] Result<Material*> modelMaterial(const std::string& basePath, const asset::ModelMaterialTextures& textures);
    // Material `index` of a model (-1: glTF's default material) on the PBR effect (kModelEffect), under `key`,
    // with a scene's retune: another material file, or values over the model's. Made anew on every call (the
    // model may have changed), replacing the entry in place.
    [[nodiscard]] Result<Material*> gltfMaterial(const std::string& key, const asset::ModelData& model, int index,
                                                 const describe::MaterialOverride* retune);
    // `base` for a skinned and/or morphed mesh: the same description with TESSERA_SKINNED / TESSERA_MORPHED defined in
    // every pass variant (the engine's vertex input then deforms the mesh: shaders/include/tessera/vertex_input.glsl),
    // under the key `<base path>#skinned`, `#morphed` or `#skinned+morphed`, made anew on every call as gltfMaterial's are.
    [[nodiscard]] Result<Material*> deformedMaterial(const Material& base, bool skinned, bool morphed);
    // The copy of a PBR material with UNLIT on ("#unlit"): glTF draws points and lines without normals unlit.
    [[nodiscard]] Result<Material*> unlitMaterial(const Material& base);
    // The deformed copies made of the material under `key` (what an edit of it must reach too); `baseKey` the key a
    // copy was made from (the key itself for any other).
    [[nodiscard]] std::vector<Material*> deformedCopies(const std::string& key) const;
    [[nodiscard]] static std::string baseKey(const std::string& key);
    // A material owned by a pipeline pass: the effect with the pass's parameter values. `outputImageFormat`:
    // the GLSL image format of the target the pass's compute form writes (empty: rgba16f).
    [[nodiscard]] Result<Material*> passMaterial(const std::string& key, const std::string& effectPath,
                                                 const std::vector<describe::MaterialValue>& values, const std::string& outputImageFormat = {},
                                                 const std::vector<describe::AxisChoice>& axes = {});
    [[nodiscard]] TextureCache& textures() { return mTextures; }
    [[nodiscard]] const asset::AssetRoots& roots() const { return mRoots; }
    [[nodiscard]] const describe::Capabilities& capabilities() const { return mCapabilities; }
    [[nodiscard]] bool viewportLayerSupported() const { return mCapabilities.viewportLayerArray; }
    // Program binaries on disk for effects loaded from now on; null (the default) turns the cache off. The
    // cache must outlive the library.
    void setProgramCache(ProgramCache* cache) { mProgramCache = cache; }
    [[nodiscard]] ProgramCache* programCache() const { return mProgramCache; }

    // Hot reload: rebuild off to the side; only on success the new object replaces the old one in place
    // (the same address), so everything pointing at it keeps working.
    [[nodiscard]] Diagnostics reloadEffect(const std::string& path);
    [[nodiscard]] Diagnostics reloadMaterial(const std::string& path);
    [[nodiscard]] const std::map<std::string, std::unique_ptr<Effect>>& effects() const { return mEffects; }
    [[nodiscard]] const std::map<std::string, std::unique_ptr<Material>>& materials() const { return mMaterials; }

private:
    [[nodiscard]] Result<std::unique_ptr<Material>> buildMaterial(const std::string& path, const asset::ModelMaterialTextures* modelTextures = nullptr);
    // Builds `desc` (keyed by its path) and puts it in the library, replacing an entry of that key in place.
    [[nodiscard]] Result<Material*> replaceMaterial(const describe::MaterialDesc& desc, Effect& fx, Diagnostics d);
    static void addModelTextures(describe::MaterialDesc& desc, const describe::EffectDesc& effect, const asset::ModelMaterialTextures& textures);
    asset::AssetRoots mRoots;
    describe::Capabilities mCapabilities;
    ProgramCache* mProgramCache = nullptr;
    TextureCache mTextures;
    std::map<std::string, std::unique_ptr<Effect>> mEffects;
    std::map<std::string, std::unique_ptr<Material>> mMaterials;
};

}  // namespace tessera::effect
