#include "tessera/asset/hdr_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <stb_image_write.h>

#include "tessera/core/text.hpp"

namespace tessera::asset {

namespace {

Result<ImageData> fail(const std::string& name, std::string message) { return Result<ImageData>::failure(SourcePos{name}, std::move(message)); }

// The header (lines up to an empty one, then the resolution line) as the Radiance format defines it.
struct Header {
    int width = 0;
    int height = 0;
    std::size_t dataStart = 0;
    std::string error;
};

Header readHeader(const std::string& bytes) {
    Header h;
    if (bytes.rfind("#?RADIANCE\n", 0) != 0 && bytes.rfind("#?RGBE\n", 0) != 0) {
        h.error = "not a Radiance .hdr file (it must start with '#?RADIANCE'); an environment image holds linear radiance";
        return h;
    }
    std::size_t at = 0;
    bool formatOk = false;
    int lineNumber = 0;
    while (true) {
        const std::size_t end = bytes.find('\n', at);
        if (end == std::string::npos) {
            h.error = "the header ends before its blank line and resolution (truncated file)";
            return h;
        }
        const std::string line = bytes.substr(at, end - at);
        ++lineNumber;
        at = end + 1;
        if (line.empty()) break;
        if (line.rfind("FORMAT=", 0) == 0) {
            if (line != "FORMAT=32-bit_rle_rgbe") {
                h.error = "header line " + std::to_string(lineNumber) + ": unsupported " + line + " (only FORMAT=32-bit_rle_rgbe)";
                return h;
            }
            formatOk = true;
        }
        if (lineNumber > 1000) {
            h.error = "the header has no end (no blank line in its first 1000 lines)";
            return h;
        }
    }
    (void)formatOk;  // optional in practice: many writers omit it
    const std::size_t end = bytes.find('\n', at);
    const std::string resolution = bytes.substr(at, end == std::string::npos ? std::string::npos : end - at);
    std::istringstream in(resolution);
    std::string ySign, xSign;
    long long height = 0, width = 0;
    if (!(in >> ySign >> height >> xSign >> width) || ySign != "-Y" || xSign != "+X") {
        h.error = "the resolution line '" + resolution.substr(0, 40) + "' is not '-Y <height> +X <width>' (the only orientation supported)";
        return h;
    }
    if (width <= 0 || height <= 0 || width > kMaxHdrWidth || height > kMaxHdrHeight) {
        h.error = "the image is " + std::to_string(width) + "x" + std::to_string(height) + "; environment images must be 1x1 to " +
                  std::to_string(kMaxHdrWidth) + "x" + std::to_string(kMaxHdrHeight);
        return h;
    }
    h.width = static_cast<int>(width);
    h.height = static_cast<int>(height);
    h.dataStart = end == std::string::npos ? bytes.size() : end + 1;
    return h;
}

// One pixel of RGBE as stb_image converts it (no half-unit offset), so images read the same as before: the
// mantissas times 2^(exponent - 136), exponent 0 being black.
struct RgbeScale {
    float table[256];
    RgbeScale() {
        table[0] = 0.0f;
        for (int e = 1; e < 256; ++e) table[e] = std::ldexp(1.0f, e - (128 + 8));
    }
};
const RgbeScale kRgbeScale;

void addRgbe(const unsigned char* rgbe, float* rgb) {
    const float scale = kRgbeScale.table[rgbe[3]];
    rgb[0] += static_cast<float>(rgbe[0]) * scale;
    rgb[1] += static_cast<float>(rgbe[1]) * scale;
    rgb[2] += static_cast<float>(rgbe[2]) * scale;
}

// Decodes every scanline, each flat or run-length encoded on its own as the Radiance format allows (stb_image,
// meeting a flat scanline after run-length ones, restarts the image from its first pixel with the rest of the data
// read as flat: case 14 of #39), and box-filters `factor` x `factor` blocks into `out` (factor 1: the pixels as
// they are). The first scanline that the data does not complete, or that is malformed, is the error.
std::string decodeScanlines(const std::string& bytes, const Header& h, int factor, ImageData& out) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    std::size_t at = h.dataStart;
    const std::size_t size = bytes.size();
    const auto width = static_cast<std::size_t>(h.width);
    std::vector<unsigned char> row(width * 4);
    std::vector<float> sums(static_cast<std::size_t>(out.width) * 3, 0.0f);
    auto* pixels = reinterpret_cast<float*>(out.bytes.data());
    for (int y = 0; y < h.height; ++y) {
        const std::string where = "scanline " + std::to_string(y + 1) + " of " + std::to_string(h.height);
        if (at + 4 > size) return "the data ends at " + where + " (truncated file)";
        const bool rle = h.width >= 8 && h.width < 32768 && data[at] == 2 && data[at + 1] == 2 && (data[at + 2] & 0x80) == 0;
        if (!rle) {
            if (at + width * 4 > size) return "the data ends at " + where + " (truncated file)";
            std::memcpy(row.data(), data + at, width * 4);
            at += width * 4;
        } else {
            if (((data[at + 2] << 8) | data[at + 3]) != h.width)
                return where + " says it is " + std::to_string((data[at + 2] << 8) | data[at + 3]) + " pixels wide, the image " + std::to_string(h.width);
            at += 4;
            for (std::size_t component = 0; component < 4; ++component) {
                std::size_t filled = 0;
                while (filled < width) {
                    if (at >= size) return "the data ends at " + where + " (truncated file)";
                    std::size_t count = data[at++];
                    const bool run = count > 128;
                    if (run) count -= 128;
                    if (count == 0) return where + " has an empty run (corrupt data)";
                    if (filled + count > width) return where + " has a run past its end (corrupt data)";
                    if (at + (run ? 1 : count) > size) return "the data ends at " + where + " (truncated file)";
                    for (std::size_t i = 0; i < count; ++i) row[(filled + i) * 4 + component] = run ? data[at] : data[at + i];
                    at += run ? 1 : count;
                    filled += count;
                }
            }
        }
        for (std::size_t x = 0; x < width; ++x) addRgbe(&row[x * 4], &sums[(x / static_cast<std::size_t>(factor)) * 3]);
        if ((y + 1) % factor != 0 && y + 1 != h.height) continue;
        // A block's mean over the pixels it holds (the last row and column of blocks may hold fewer).
        const int blockRows = (y % factor) + 1;
        float* outRow = pixels + static_cast<std::size_t>(y / factor) * static_cast<std::size_t>(out.width) * 3;
        for (int ox = 0; ox < out.width; ++ox) {
            const int blockColumns = std::min(factor, h.width - ox * factor);
            const float count = static_cast<float>(blockRows * blockColumns);
            for (int c = 0; c < 3; ++c) {
                float& sum = sums[static_cast<std::size_t>(ox) * 3 + static_cast<std::size_t>(c)];
                outRow[ox * 3 + c] = count == 1.0f ? sum : sum / count;
                sum = 0.0f;
            }
        }
    }
    return {};
}

}  // namespace

Result<ImageData> decodeHdrImage(const std::string& bytes, const std::string& name, int keepWidth) {
    const Header header = readHeader(bytes);
    if (!header.error.empty()) return fail(name, header.error);
    // Halved while the result stays at least keepWidth wide: what a consumer that samples no finer needs, in
    // a fraction of the memory (a 16384x8192 image is 1.5 GiB of floats).
    int factor = 1;
    while (keepWidth > 0 && header.width / (factor * 2) >= keepWidth) factor *= 2;
    ImageData image = ImageData::allocate((header.width + factor - 1) / factor, (header.height + factor - 1) / factor, 3, PixelType::F32);
    if (const std::string error = decodeScanlines(bytes, header, factor, image); !error.empty()) return fail(name, error);
    return image;
}

Result<ImageData> loadHdrImage(const std::string& path, int keepWidth) {
    // A header says at most 16384x8192 pixels of 4 bytes; more than that plus a header is not an image we take.
    std::string why;
    const std::optional<std::string> contents = readRegularFile(path, std::size_t{kMaxHdrWidth} * kMaxHdrHeight * 4 + 65536, why);
    if (!contents) return fail(path, "cannot open the HDR image (" + why + ")");
    return decodeHdrImage(*contents, path, keepWidth);
}

std::vector<std::uint8_t> encodeHdr(const ImageData& image) {
    if (image.type != PixelType::F32 || image.channels < 3 || image.bytes.size() != image.byteSize() || image.width <= 0) return {};
    std::vector<std::uint8_t> out;
    auto write = [](void* context, void* data, int size) {
        auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
        bytes->insert(bytes->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
    };
    if (!stbi_write_hdr_to_func(write, &out, image.width, image.height, image.channels, reinterpret_cast<const float*>(image.bytes.data()))) return {};
    return out;
}

}  // namespace tessera::asset
