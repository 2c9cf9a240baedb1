#pragma once
// Radiance .hdr images (RGBE), the file kind of an environment image: the header checked and every scanline
// decoded here (flat and run-length scanlines mixed, as the format allows; stb_image misreads such files), so a
// broken file is an error that says what is wrong and where, not a half-black environment; and written (RLE,
// through stb_image_write) for generated assets and tests.
#include <cstdint>
#include <string>
#include <vector>

#include "tessera/asset/image_data.hpp"

namespace tessera::asset {

inline constexpr int kMaxHdrWidth = 16384;
inline constexpr int kMaxHdrHeight = 8192;

// RGB F32, top row first. Errors: not a Radiance file, a size over 16384x8192, data that ends before the
// last scanline or a malformed scanline (named). keepWidth > 0: the image is box-filtered by the largest power
// of two that leaves it at least keepWidth wide (as its mip of that level would be), decoded a scanline at a
// time, so the largest image costs its file's bytes and the smaller result, not 1.5 GiB of floats.
[[nodiscard]] Result<ImageData> loadHdrImage(const std::string& path, int keepWidth = 0);
// The same on bytes already in memory (`name` is used in messages).
[[nodiscard]] Result<ImageData> decodeHdrImage(const std::string& bytes, const std::string& name, int keepWidth = 0);
// A complete .hdr file of an RGB or RGBA F32 image (alpha dropped); empty for other images.
[[nodiscard]] std::vector<std::uint8_t> encodeHdr(const ImageData& image);

}  // namespace tessera::asset
