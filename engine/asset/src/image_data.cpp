#include "tessera/asset/image_data.hpp"

#include <cstdio>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string_view>

#include <stb_image.h>
#include <webp/decode.h>

#include "tessera/core/text.hpp"

namespace tessera::asset {

namespace {

// Refuse decoded images above 1 GiB: a hostile header can claim 16k x 16k RGBA16, and the allocation alone
// would take the process down (or trip ASan) before stb notices the data is missing.
constexpr std::uint64_t kMaxDecodedBytes = 1ull << 30;

std::size_t pixelOffset(const ImageData& image, int x, int y, int channel) {
    return ((static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) *
                static_cast<std::size_t>(image.channels) +
            static_cast<std::size_t>(channel)) *
           image.bytesPerChannel();
}

Result<ImageData> fail(const std::string& path, std::string message) {
    return Result<ImageData>::failure(SourcePos{path}, std::move(message));
}

// stb keeps its last failure in a global; read it right after the failing call.
std::string stbReason() {
    const char* reason = stbi_failure_reason();
    return reason ? reason : "unknown reason";
}

// stb returns malloc'd pixels; copying into the vector keeps ImageData a plain value type.
template <typename Pixel>
ImageData takePixels(Pixel* pixels, int width, int height, int channels, PixelType type) {
    ImageData image;
    image.width = width;
    image.height = height;
    image.channels = channels;
    image.type = type;
    image.bytes.resize(image.byteSize());
    std::memcpy(image.bytes.data(), pixels, image.bytes.size());
    stbi_image_free(pixels);
    return image;
}

}  // namespace

float ImageData::sample(int x, int y, int channel) const {
    TESSERA_ASSERT(x >= 0 && x < width && y >= 0 && y < height && channel >= 0 && channel < channels);
    TESSERA_ASSERT(bytes.size() == byteSize());
    const std::size_t offset = pixelOffset(*this, x, y, channel);
    switch (type) {
        case PixelType::U8: return static_cast<float>(bytes[offset]) / 255.0f;
        case PixelType::U16: {
            std::uint16_t value = 0;
            std::memcpy(&value, bytes.data() + offset, sizeof value);
            return static_cast<float>(value) / 65535.0f;
        }
        case PixelType::F32: {
            float value = 0.0f;
            std::memcpy(&value, bytes.data() + offset, sizeof value);
            return value;
        }
    }
    return 0.0f;
}

void ImageData::setSample(int x, int y, int channel, float value) {
    TESSERA_ASSERT(x >= 0 && x < width && y >= 0 && y < height && channel >= 0 && channel < channels);
    TESSERA_ASSERT(bytes.size() == byteSize());
    const std::size_t offset = pixelOffset(*this, x, y, channel);
    // NaN would make the float-to-integer conversion undefined; treat it as 0.
    const float unit = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
    switch (type) {
        case PixelType::U8: bytes[offset] = static_cast<std::uint8_t>(std::lround(unit * 255.0f)); return;
        case PixelType::U16: {
            const auto stored = static_cast<std::uint16_t>(std::lround(unit * 65535.0f));
            std::memcpy(bytes.data() + offset, &stored, sizeof stored);
            return;
        }
        case PixelType::F32: std::memcpy(bytes.data() + offset, &value, sizeof value); return;
    }
}

ImageData ImageData::allocate(int width, int height, int channels, PixelType type) {
    TESSERA_ASSERT(width > 0 && height > 0 && channels >= 1 && channels <= 4);
    ImageData image;
    image.width = width;
    image.height = height;
    image.channels = channels;
    image.type = type;
    image.bytes.assign(image.byteSize(), 0);
    return image;
}

namespace {

// WebP (glTF EXT_texture_webp), which stb_image does not read: a RIFF container of type WEBP, decoded by libwebp.
bool isWebp(std::string_view bytes) { return bytes.size() >= 12 && bytes.substr(0, 4) == "RIFF" && bytes.substr(8, 4) == "WEBP"; }

std::string webpProblem(std::string_view bytes) {
    int width = 0, height = 0;
    if (!WebPGetInfo(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), &width, &height)) return "it cannot be decoded (not a valid WebP image)";
    return {};
}

Result<ImageData> decodeWebp(const std::string& encoded, const std::string& path, int desiredChannels) {
    const auto* data = reinterpret_cast<const std::uint8_t*>(encoded.data());
    WebPBitstreamFeatures features;
    if (WebPGetFeatures(data, encoded.size(), &features) != VP8_STATUS_OK) return fail(path, "cannot decode WebP image: its header is not valid");
    const int fileChannels = features.has_alpha ? 4 : 3;
    const int channels = desiredChannels != 0 ? desiredChannels : fileChannels;
    if (features.width <= 0 || features.height <= 0 ||
        static_cast<std::uint64_t>(features.width) * static_cast<std::uint64_t>(features.height) * 4u > kMaxDecodedBytes)
        return fail(path, "image is " + std::to_string(features.width) + "x" + std::to_string(features.height) +
                              ", over the 1 GiB limit for decoded images");
    int w = 0, h = 0;
    std::uint8_t* rgba = WebPDecodeRGBA(data, encoded.size(), &w, &h);
    if (!rgba) return fail(path, "cannot decode WebP image: its data is not valid");
    ImageData image = ImageData::allocate(w, h, channels, PixelType::U8);
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * static_cast<std::size_t>(h); ++i) {
        const std::uint8_t* p = rgba + 4 * i;
        std::uint8_t* out = image.bytes.data() + static_cast<std::size_t>(channels) * i;
        if (channels <= 2) {  // grey (and alpha), as stb_image makes them: the luma of RGB
            out[0] = static_cast<std::uint8_t>((77u * p[0] + 150u * p[1] + 29u * p[2]) >> 8);
            if (channels == 2) out[1] = p[3];
        } else {
            std::copy_n(p, channels, out);
        }
    }
    WebPFree(rgba);
    return image;
}

}  // namespace

Result<ImageData> loadImage(const std::string& path, int desiredChannels) {
    TESSERA_ASSERT(desiredChannels >= 0 && desiredChannels <= 4);
    // One read, then every stb call works on the same bytes (no reopening between probing and decoding). Only
    // a regular file is read (a FIFO would block forever, /dev/zero never end).
    std::string why;
    const std::optional<std::string> contents = readRegularFile(path, kMaxImageFileBytes, why);
    if (!contents) return fail(path, "cannot open image file (" + why + ")");
    return decodeImage(*contents, path, desiredChannels);
}

std::string encodedImageProblem(const std::string& encoded) {
    if (encoded.empty()) return "it is empty";
    if (encoded.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) return "it is over 2 GiB";
    if (isWebp(encoded)) return webpProblem(encoded);
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(encoded.data()), static_cast<int>(encoded.size()), &width, &height, &channels))
        return "it cannot be decoded (" + stbReason() + ")";
    return {};
}

std::string imageFileProblem(const std::string& path) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) return "it cannot be opened";
    char header[4096];
    const std::size_t got = std::fread(header, 1, sizeof header, file);
    if (isWebp(std::string_view(header, got))) {
        std::fclose(file);
        return webpProblem(std::string_view(header, got));
    }
    std::rewind(file);
    int width = 0, height = 0, channels = 0;
    const bool ok = stbi_info_from_file(file, &width, &height, &channels) != 0;
    std::fclose(file);
    return ok ? std::string() : "it cannot be decoded (" + stbReason() + ")";
}

Result<ImageData> decodeImage(const std::string& encoded, const std::string& path, int desiredChannels) {
    TESSERA_ASSERT(desiredChannels >= 0 && desiredChannels <= 4);
    if (encoded.empty()) return fail(path, "image file is empty");
    if (encoded.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        return fail(path, "image file is too large (over 2 GiB)");
    if (isWebp(encoded)) return decodeWebp(encoded, path, desiredChannels);
    const auto* data = reinterpret_cast<const stbi_uc*>(encoded.data());
    const int length = static_cast<int>(encoded.size());

    int width = 0;
    int height = 0;
    int fileChannels = 0;
    if (!stbi_info_from_memory(data, length, &width, &height, &fileChannels))
        return fail(path, "cannot decode image: " + stbReason());
    const bool isHdr = stbi_is_hdr_from_memory(data, length) != 0;
    const bool is16 = !isHdr && stbi_is_16_bit_from_memory(data, length) != 0;
    const int channels = desiredChannels != 0 ? desiredChannels : fileChannels;
    const std::uint64_t bytesPerChannel = isHdr ? 4 : is16 ? 2 : 1;
    const std::uint64_t decodedBytes = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) *
                                       static_cast<std::uint64_t>(channels) * bytesPerChannel;
    if (width <= 0 || height <= 0 || decodedBytes > kMaxDecodedBytes)
        return fail(path, "image is " + std::to_string(width) + "x" + std::to_string(height) + " with " +
                              std::to_string(channels) + " channels, over the 1 GiB limit for decoded images");

    int w = 0;
    int h = 0;
    int ignored = 0;
    if (isHdr) {
        float* pixels = stbi_loadf_from_memory(data, length, &w, &h, &ignored, channels);
        if (!pixels) return fail(path, "cannot decode HDR image: " + stbReason());
        return takePixels(pixels, w, h, channels, PixelType::F32);
    }
    if (is16) {
        stbi_us* pixels = stbi_load_16_from_memory(data, length, &w, &h, &ignored, channels);
        if (!pixels) return fail(path, "cannot decode 16-bit image: " + stbReason());
        return takePixels(pixels, w, h, channels, PixelType::U16);
    }
    stbi_uc* pixels = stbi_load_from_memory(data, length, &w, &h, &ignored, channels);
    if (!pixels) return fail(path, "cannot decode image: " + stbReason());
    return takePixels(pixels, w, h, channels, PixelType::U8);
}

bool writePng(const std::string& path, const ImageData& image) {
    const std::vector<std::uint8_t> png = encodePng(image);
    if (png.empty()) return false;
    return writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

void flipRows(const void* in, void* out, std::size_t rowBytes, int rows) {
    const auto* from = static_cast<const std::uint8_t*>(in);
    auto* to = static_cast<std::uint8_t*>(out);
    for (int y = 0; y < rows; ++y)
        std::copy_n(from + static_cast<std::size_t>(rows - 1 - y) * rowBytes, rowBytes, to + static_cast<std::size_t>(y) * rowBytes);
}

}  // namespace tessera::asset
