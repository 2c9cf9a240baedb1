#pragma once
// CPU-side images (no GL). Loaded by stb_image: 8-bit, 16-bit and HDR (float) pixels.
#include <cstdint>
#include <string>
#include <vector>

#include "tessera/core/result.hpp"

namespace tessera::asset {

enum class PixelType { U8, U16, F32 };

struct ImageData {
    int width = 0;
    int height = 0;
    int channels = 0;  // 1..4
    PixelType type = PixelType::U8;
    std::vector<std::uint8_t> bytes;  // tightly packed rows, top row first, native endianness

    [[nodiscard]] std::size_t bytesPerChannel() const { return type == PixelType::U8 ? 1 : type == PixelType::U16 ? 2 : 4; }
    [[nodiscard]] std::size_t byteSize() const {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels) * bytesPerChannel();
    }
    // Channel value normalised to 0..1 (F32 returned as is). Asserts on out-of-range coordinates.
    [[nodiscard]] float sample(int x, int y, int channel) const;
    // The inverse of sample(): U8/U16 clamp to 0..1 and round to the nearest step; F32 stores the value as is.
    void setSample(int x, int y, int channel, float value);

    // A zero-filled image of the given shape (what generators and tests start from).
    [[nodiscard]] static ImageData allocate(int width, int height, int channels, PixelType type);
};

// Copies `rows` rows of `rowBytes` each from `in` to `out` in reverse order: images are top row first, GL's
// first row is the bottom.
void flipRows(const void* in, void* out, std::size_t rowBytes, int rows);

// Loads PNG/JPEG/TGA/BMP/HDR. 16-bit PNGs stay 16-bit, .hdr becomes F32. `desiredChannels` 0 keeps the file's.
[[nodiscard]] Result<ImageData> loadImage(const std::string& path, int desiredChannels = 0);
// The same from bytes already in memory (an image inside a .glb); `path` names it in messages.
[[nodiscard]] Result<ImageData> decodeImage(const std::string& encoded, const std::string& path, int desiredChannels = 0);
// Why an image file or encoded bytes would not decode (its header read: the format, the size limit), or "" when it
// would: what a model's texture is checked with before a material depends on it.
[[nodiscard]] std::string imageFileProblem(const std::string& path);
[[nodiscard]] std::string encodedImageProblem(const std::string& encoded);
// Writes an 8-bit or 16-bit PNG (16-bit is written big-endian as PNG requires). Returns false on failure.
[[nodiscard]] bool writePng(const std::string& path, const ImageData& image);
// The bytes writePng writes (a complete PNG file); empty for F32 or an inconsistent image. Equal images give
// equal bytes, so generators can be checked for determinism without touching the disk.
[[nodiscard]] std::vector<std::uint8_t> encodePng(const ImageData& image);

}  // namespace tessera::asset
