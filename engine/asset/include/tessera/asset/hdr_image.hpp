#pragma once
// Radiance .hdr images (RGBE), the file kind of an environment image: loaded through stb_image after a check
// of the header and of every scanline, so a broken file is an error that says what is wrong and where, not a
// half-black environment; and written (RLE) for generated assets and tests.
#include <cstdint>
#include <string>
#include <vector>

#include "tessera/asset/image_data.hpp"

namespace tessera::asset {

inline constexpr int kMaxHdrWidth = 16384;
inline constexpr int kMaxHdrHeight = 8192;

// RGB F32, top row first. Errors: not a Radiance file, a size over 16384x8192, data that ends before the
// last scanline (with the scanline), anything stb cannot decode.
[[nodiscard]] Result<ImageData> loadHdrImage(const std::string& path);
// The same checks on bytes already in memory (`name` is used in messages).
[[nodiscard]] Result<ImageData> decodeHdrImage(const std::string& bytes, const std::string& name);
// A complete .hdr file of an RGB or RGBA F32 image (alpha dropped); empty for other images.
[[nodiscard]] std::vector<std::uint8_t> encodeHdr(const ImageData& image);

}  // namespace tessera::asset
