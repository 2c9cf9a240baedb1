#include "tessera/effect/texture_cache.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "tessera/asset/image_data.hpp"
#include "tessera/asset/image_filter.hpp"

namespace tessera::effect {

using namespace describe;  // the descriptions this module builds from

namespace {
gl::Texture solid(const std::string& label, std::array<std::uint8_t, 4> rgba, bool checker) {
    constexpr int kSize = 8;
    std::vector<std::uint8_t> pixels(kSize * kSize * 4);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            for (int c = 0; c < 4; ++c) {
                const bool dark = checker && ((x / 2 + y / 2) % 2 == 1);
                pixels[static_cast<std::size_t>((y * kSize + x) * 4 + c)] = dark && c < 3 ? 0 : rgba[static_cast<std::size_t>(c)];
            }
    gl::Texture t(label, GL_TEXTURE_2D, GL_RGBA8, kSize, kSize, 1);
    t.upload(0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return t;
}

GLenum internalFormatFor(const asset::ImageData& image, bool srgb) {
    const int c = image.channels;
    switch (image.type) {
        case asset::PixelType::U8:
            if (srgb) return c == 4 ? GL_SRGB8_ALPHA8 : GL_SRGB8;
            return c == 1 ? GL_R8 : c == 2 ? GL_RG8 : c == 3 ? GL_RGB8 : GL_RGBA8;
        case asset::PixelType::U16: return c == 1 ? GL_R16 : c == 2 ? GL_RG16 : c == 3 ? GL_RGB16 : GL_RGBA16;
        case asset::PixelType::F32: return c == 1 ? GL_R32F : c == 2 ? GL_RG32F : c == 3 ? GL_RGB32F : GL_RGBA32F;
    }
    return GL_RGBA8;
}
}  // namespace

bool TextureCache::isBuiltin(const std::string& name) const { return isSolid(name) || name == "missing"; }

bool TextureCache::isSolid(const std::string& name) { return name == "white" || name == "black" || name == "flat_normal"; }

const gl::Sampler& TextureCache::solidSampler() { return sampler({describe::Filter::Nearest, describe::Wrap::Clamp, 1.0f}); }

const gl::Texture& TextureCache::builtin(const std::string& name) {
    auto it = mTextures.find(name);
    if (it != mTextures.end()) return it->second;
    gl::Texture t;
    if (name == "white") t = solid("builtin white", {255, 255, 255, 255}, false);
    else if (name == "black") t = solid("builtin black", {0, 0, 0, 255}, false);
    else if (name == "flat_normal") t = solid("builtin flat normal", {128, 128, 255, 255}, false);
    else t = solid("builtin missing", {255, 0, 255, 255}, true);
    return mTextures.emplace(name, std::move(t)).first->second;
}

Result<gl::Texture> TextureCache::loadFile(const std::string& path, bool srgb, int smoothRadius) const {
    const auto embedded = mEmbedded.find(path);
    if (embedded == mEmbedded.end() && !mRoots.contains(path)) return Result<gl::Texture>::failure({}, "texture " + mRoots.outside(path));
    auto image = embedded != mEmbedded.end() ? asset::decodeImage(*embedded->second, path) : asset::loadImage(mRoots.resolve(path));
    if (!image) {
        std::string message = "cannot load texture '" + path + "'";
        if (!image.diagnostics().empty()) message += ": " + image.diagnostics().items().front().message;
        return Result<gl::Texture>::failure({}, message);
    }
    if (image->width > mMaxSize || image->height > mMaxSize)
        return Result<gl::Texture>::failure({}, "cannot load texture '" + path + "': it is " + std::to_string(image->width) + "x" +
                                                    std::to_string(image->height) + ", over this device's limit of " + std::to_string(mMaxSize) +
                                                    " texels a side (GL_MAX_TEXTURE_SIZE)");
    if (smoothRadius > 0) image.value() = asset::gaussianBlur(*image, smoothRadius);
    const asset::ImageData& img = *image;
    const int levels = 1 + static_cast<int>(std::floor(std::log2(static_cast<double>(std::max(img.width, img.height)))));
    gl::Texture t(path, GL_TEXTURE_2D, internalFormatFor(img, srgb), img.width, img.height, levels);
    const GLenum format = img.channels == 1 ? GL_RED : img.channels == 2 ? GL_RG : img.channels == 3 ? GL_RGB : GL_RGBA;
    const GLenum type = img.type == asset::PixelType::U8 ? GL_UNSIGNED_BYTE : img.type == asset::PixelType::U16 ? GL_UNSIGNED_SHORT : GL_FLOAT;
    // Images are stored top row first; GL's first row is the bottom (v = 0). Flip so v runs up the image
    // as every DCC tool assumes.
    asset::ImageData flipped = img;
    asset::flipRows(img.bytes.data(), flipped.bytes.data(), img.byteSize() / static_cast<std::size_t>(img.height), img.height);
    t.upload(0, img.width, img.height, format, type, flipped.bytes.data());
    // The mip levels are made here, the same on every driver (asset::mipChain says why).
    const std::vector<asset::ImageData> mips = asset::mipChain(flipped, srgb);
    for (std::size_t level = 0; level < mips.size() && static_cast<int>(level) + 1 < levels; ++level)
        t.upload(static_cast<int>(level) + 1, mips[level].width, mips[level].height, format, type, mips[level].bytes.data());
    if (img.channels == 1) {
        // Single-channel maps (AO, roughness, heights) read as grey in every channel.
        t.parameter(GL_TEXTURE_SWIZZLE_G, GL_RED);
        t.parameter(GL_TEXTURE_SWIZZLE_B, GL_RED);
    }
    return t;
}

const gl::Texture& TextureCache::get(const std::string& path, bool srgb, const SourcePos& from, Diagnostics& d, int smoothRadius) {
    if (isBuiltin(path)) return builtin(path);
    const std::string key = path + (srgb ? "#srgb" : "") + (smoothRadius > 0 ? "#smooth" + std::to_string(smoothRadius) : "");
    if (auto it = mTextures.find(key); it != mTextures.end()) return it->second;
    auto loaded = loadFile(path, srgb, smoothRadius);
    if (!loaded) {
        // An error fails the material's load; the fallback only stands in where the caller goes on (a reload).
        d.add({Severity::Error, from, loaded.diagnostics().items().front().message, {}, {}});
        return builtin("missing");
    }
    return mTextures.emplace(key, loaded.take()).first->second;
}

const gl::Texture* TextureCache::find(const std::string& path, bool srgb, int smoothRadius) const {
    const std::string key = isBuiltin(path) ? path : path + (srgb ? "#srgb" : "") + (smoothRadius > 0 ? "#smooth" + std::to_string(smoothRadius) : "");
    const auto it = mTextures.find(key);
    return it == mTextures.end() ? nullptr : &it->second;
}

namespace {
// Symbolic links resolved where they exist, so a watcher's path and a descriptor's path compare equal.
std::string comparable(const std::string& path) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    return (error ? std::filesystem::path(path) : canonical).lexically_normal().string();
}
}  // namespace

int TextureCache::reload(const std::string& resolvedPath, Diagnostics& d) {
    const std::string wanted = comparable(resolvedPath);
    int entries = 0;
    for (auto& [key, texture] : mTextures) {
        if (isBuiltin(key)) continue;
        // key: path, then "#srgb" and "#smoothN" when those apply (paths never contain '#').
        const std::size_t hash = key.find('#');
        const std::string path = key.substr(0, hash);
        if (comparable(mRoots.resolve(path)) != wanted) continue;
        const bool srgb = key.find("#srgb") != std::string::npos;
        const std::size_t smooth = key.find("#smooth");
        const int smoothRadius = smooth == std::string::npos ? 0 : std::atoi(key.c_str() + smooth + 7);
        ++entries;
        ++mRevision;
        std::error_code error;
        if (!std::filesystem::exists(wanted, error)) {
            // Deleted: show it, loudly, rather than keep drawing a file that is gone.
            texture = solid("missing " + path, {255, 0, 255, 255}, true);
            d.error({path}, "texture '" + path + "' was deleted (showing the magenta fallback)");
            continue;
        }
        auto loaded = loadFile(path, srgb, smoothRadius);
        if (!loaded) {
            d.error({path}, loaded.diagnostics().items().front().message + " (keeping the previous version)");
            continue;
        }
        texture = loaded.take();  // move-assigned into the same map node: references stay valid
    }
    return entries;
}

void TextureCache::addEmbedded(const asset::EmbeddedImage& image) {
    auto [it, added] = mEmbedded.try_emplace(image.name, image.encoded);
    if (added || *it->second == *image.encoded) return;
    it->second = image.encoded;
    for (auto& [key, texture] : mTextures) {
        if (key.substr(0, key.find('#')) != image.name) continue;
        auto loaded = loadFile(image.name, key.find("#srgb") != std::string::npos, 0);
        if (loaded) texture = loaded.take();  // in place: references stay valid
        ++mRevision;
    }
}

const gl::Sampler& TextureCache::sampler(const SamplerDesc& desc) {
    const Wrap wrapV = desc.wrapV.value_or(desc.wrap);
    const Filter magnify = desc.magnify.value_or(desc.filter == Filter::Nearest ? Filter::Nearest : Filter::Linear);
    const std::string key = std::to_string(static_cast<int>(desc.filter)) + "/" + std::to_string(static_cast<int>(desc.wrap)) + "/" +
                            std::to_string(static_cast<int>(wrapV)) + "/" + std::to_string(static_cast<int>(magnify)) + "/" +
                            std::to_string(desc.anisotropy);
    if (auto it = mSamplers.find(key); it != mSamplers.end()) return it->second;
    gl::Sampler s("sampler " + key);
    auto wrapMode = [](Wrap w) -> GLint { return w == Wrap::Repeat ? GL_REPEAT : w == Wrap::Clamp ? GL_CLAMP_TO_EDGE : GL_MIRRORED_REPEAT; };
    s.parameter(GL_TEXTURE_WRAP_S, wrapMode(desc.wrap));
    s.parameter(GL_TEXTURE_WRAP_T, wrapMode(wrapV));
    s.parameter(GL_TEXTURE_WRAP_R, wrapMode(desc.wrap));
    const GLint mag = magnify == Filter::Nearest ? GL_NEAREST : GL_LINEAR;
    const GLint min = desc.filter == Filter::Nearest ? GL_NEAREST : desc.filter == Filter::Linear ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR;
    s.parameter(GL_TEXTURE_MAG_FILTER, mag);
    s.parameter(GL_TEXTURE_MIN_FILTER, min);
    // No anisotropy where either filter is NEAREST: llvmpipe filters such a texture linearly (along the footprint) when
    // it is set, so a glTF sampler's nearest texels (pixel art, lookup tables) came out blurred.
    if (desc.filter != Filter::Nearest && magnify != Filter::Nearest && desc.anisotropy > 1.0f && (GLAD_GL_ARB_texture_filter_anisotropic || GLAD_GL_EXT_texture_filter_anisotropic))
        s.parameterf(GL_TEXTURE_MAX_ANISOTROPY, desc.anisotropy);
    return mSamplers.emplace(key, std::move(s)).first->second;
}


}  // namespace tessera::effect
