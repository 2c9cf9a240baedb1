#pragma once
// GPU textures made from image files, shared by every material that names the same file. A file that cannot
// be loaded gives a visible fallback (magenta checker) and a diagnostic, never a crash.
#include <map>
#include <memory>
#include <string>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/asset/model_data.hpp"
#include "tessera/core/result.hpp"
#include "tessera/describe/effect_desc.hpp"
#include "tessera/gl/objects.hpp"

namespace tessera::effect {

class TextureCache {
public:
    // `maxSize`: the device's GL_MAX_TEXTURE_SIZE; a larger image is refused with its file and size.
    explicit TextureCache(const asset::AssetRoots& roots, int maxSize = 16384) : mRoots(roots), mMaxSize(maxSize) {}

    // Builtins: "white", "black", "flat_normal", "missing". Other names are files under the asset root.
    // On failure returns the "missing" texture and adds the diagnostic at `from`.
    // smoothRadius > 0: the Gaussian-smoothed image (computed once per path and radius, then cached).
    const gl::Texture& get(const std::string& path, bool srgb, const SourcePos& from, Diagnostics& d, int smoothRadius = 0);
    const gl::Sampler& sampler(const describe::SamplerDesc& desc);
    // An image inside a model file, named as ModelTexture::image names it ("model.glb|image0"), which get()
    // then decodes from memory. Registering it again with other bytes (the model changed) re-decodes the
    // cached textures made from it in place.
    void addEmbedded(const asset::EmbeddedImage& image);
    // Hot reload in place: every cached entry made from `resolvedPath` (either colour space) gets the file's
    // new contents inside the same gl::Texture object, so materials holding a reference keep working. A file
    // that fails to load keeps the old texture; a deleted file shows the magenta fallback. Both add an error.
    // Returns how many entries were made from this file (0: nothing cached uses it).
    int reload(const std::string& resolvedPath, Diagnostics& d);
    // The cached texture get() would return, without loading anything (inspector previews); nullptr when the
    // file is not cached (it failed to load, so materials naming it show the "missing" builtin).
    [[nodiscard]] const gl::Texture* find(const std::string& path, bool srgb, int smoothRadius = 0) const;
    [[nodiscard]] bool isBuiltin(const std::string& name) const;
    // The builtins of one colour (white, black, flat_normal): every filter returns that colour, so they are
    // sampled with solidSampler() - nearest, one level, no anisotropy. Anisotropic filtering of them cost
    // llvmpipe ~40x the whole opaque pass of 1000 small objects (docs/benchmarks.md "Many objects").
    [[nodiscard]] static bool isSolid(const std::string& name);
    [[nodiscard]] const gl::Sampler& solidSampler();
    [[nodiscard]] std::size_t size() const { return mTextures.size(); }
    // Goes up whenever reload() changes a cached texture (caches of what was drawn with one compare it).
    [[nodiscard]] std::size_t revision() const { return mRevision; }

private:
    const gl::Texture& builtin(const std::string& name);
    [[nodiscard]] Result<gl::Texture> loadFile(const std::string& path, bool srgb, int smoothRadius) const;
    const asset::AssetRoots& mRoots;
    int mMaxSize = 16384;
    std::map<std::string, gl::Texture> mTextures;  // key: path + (srgb ? "#srgb" : "")
    std::map<std::string, gl::Sampler> mSamplers;
    std::map<std::string, std::shared_ptr<const std::string>> mEmbedded;  // name -> encoded bytes
    std::size_t mRevision = 0;
};

}  // namespace tessera::effect
