#include "tessera/asset/hdr_image.hpp"

#include <cstring>
#include <filesystem>
#include <sstream>

#include <stb_image.h>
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

// Walks every scanline (flat or run-length encoded) without decoding; the first one that the data does not
// complete, or that is malformed, is the error.
std::string checkScanlines(const std::string& bytes, const Header& h) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    std::size_t at = h.dataStart;
    const std::size_t size = bytes.size();
    for (int y = 0; y < h.height; ++y) {
        const std::string where = "scanline " + std::to_string(y + 1) + " of " + std::to_string(h.height);
        if (at + 4 > size) return "the data ends at " + where + " (truncated file)";
        const bool rle = h.width >= 8 && h.width < 32768 && data[at] == 2 && data[at + 1] == 2 && (data[at + 2] & 0x80) == 0;
        if (!rle) {
            const std::size_t bytesNeeded = static_cast<std::size_t>(h.width) * 4;
            if (at + bytesNeeded > size) return "the data ends at " + where + " (truncated file)";
            at += bytesNeeded;
            continue;
        }
        if (((data[at + 2] << 8) | data[at + 3]) != h.width) return where + " says it is " + std::to_string((data[at + 2] << 8) | data[at + 3]) +
                                                                  " pixels wide, the image " + std::to_string(h.width);
        at += 4;
        for (int component = 0; component < 4; ++component) {
            int filled = 0;
            while (filled < h.width) {
                if (at >= size) return "the data ends at " + where + " (truncated file)";
                int count = data[at++];
                if (count > 128) {
                    count -= 128;
                    if (at >= size) return "the data ends at " + where + " (truncated file)";
                    ++at;
                } else {
                    if (count == 0) return where + " has an empty run (corrupt data)";
                    if (at + static_cast<std::size_t>(count) > size) return "the data ends at " + where + " (truncated file)";
                    at += static_cast<std::size_t>(count);
                }
                filled += count;
                if (filled > h.width) return where + " has a run past its end (corrupt data)";
            }
        }
    }
    return {};
}

}  // namespace

Result<ImageData> decodeHdrImage(const std::string& bytes, const std::string& name) {
    const Header header = readHeader(bytes);
    if (!header.error.empty()) return fail(name, header.error);
    if (const std::string error = checkScanlines(bytes, header); !error.empty()) return fail(name, error);
    int w = 0, h = 0, channels = 0;
    float* pixels = stbi_loadf_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &w, &h, &channels, 3);
    if (!pixels) {
        const char* reason = stbi_failure_reason();
        return fail(name, std::string("cannot decode the HDR image: ") + (reason ? reason : "unknown reason"));
    }
    ImageData image = ImageData::allocate(w, h, 3, PixelType::F32);
    std::memcpy(image.bytes.data(), pixels, image.bytes.size());
    stbi_image_free(pixels);
    return image;
}

Result<ImageData> loadHdrImage(const std::string& path) {
    // A header says at most 16384x8192 pixels of 4 bytes; more than that plus a header is not an image we take.
    std::string why;
    const std::optional<std::string> contents = readRegularFile(path, std::size_t{kMaxHdrWidth} * kMaxHdrHeight * 4 + 65536, why);
    if (!contents) return fail(path, "cannot open the HDR image (" + why + ")");
    return decodeHdrImage(*contents, path);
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
