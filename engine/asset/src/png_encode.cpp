// PNG encoding. 8-bit goes through stb_image_write; 16-bit needs our own writer because stb_image_write only
// writes 8 bits per channel, and heightmaps lose visible terracing at 8 bits.
#include <array>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <stb_image_write.h>
#include <zlib.h>

#include "tessera/asset/image_data.hpp"

namespace tessera::asset {

namespace {

bool consistent(const ImageData& image) {
    return image.width > 0 && image.height > 0 && image.channels >= 1 && image.channels <= 4 &&
           image.bytes.size() == image.byteSize() && image.width <= std::numeric_limits<int>::max() / 8 / image.channels;
}

void appendBigEndian32(std::vector<std::uint8_t>& out, std::uint32_t value) {
    out.push_back(static_cast<std::uint8_t>(value >> 24));
    out.push_back(static_cast<std::uint8_t>(value >> 16));
    out.push_back(static_cast<std::uint8_t>(value >> 8));
    out.push_back(static_cast<std::uint8_t>(value));
}

void appendChunk(std::vector<std::uint8_t>& out, const char type[4], const std::vector<std::uint8_t>& payload) {
    appendBigEndian32(out, static_cast<std::uint32_t>(payload.size()));
    const std::size_t typeStart = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), payload.begin(), payload.end());
    // The CRC covers the chunk type and the payload, not the length.
    const uLong crc = crc32(0L, out.data() + typeStart, static_cast<uInt>(out.size() - typeStart));
    appendBigEndian32(out, static_cast<std::uint32_t>(crc));
}

int paeth(int a, int b, int c) {
    const int p = a + b - c;
    const int pa = std::abs(p - a);
    const int pb = std::abs(p - b);
    const int pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return a;
    return pb <= pc ? b : c;
}

// Filters one row with each of the five PNG filters and keeps the one with the smallest sum of absolute
// (signed) residuals: the heuristic the PNG specification recommends, and deterministic.
void filterRow(const std::uint8_t* row, const std::uint8_t* previous, std::size_t rowBytes, std::size_t stride,
               std::vector<std::uint8_t>& out) {
    std::array<std::vector<std::uint8_t>, 5> candidates;
    std::size_t best = 0;
    std::uint64_t bestCost = std::numeric_limits<std::uint64_t>::max();
    for (std::size_t filter = 0; filter < 5; ++filter) {
        std::vector<std::uint8_t>& filtered = candidates[filter];
        filtered.resize(rowBytes);
        std::uint64_t cost = 0;
        for (std::size_t i = 0; i < rowBytes; ++i) {
            const int a = i >= stride ? row[i - stride] : 0;
            const int b = previous ? previous[i] : 0;
            const int c = (previous && i >= stride) ? previous[i - stride] : 0;
            int predicted = 0;
            switch (filter) {
                case 0: predicted = 0; break;
                case 1: predicted = a; break;
                case 2: predicted = b; break;
                case 3: predicted = (a + b) / 2; break;
                case 4: predicted = paeth(a, b, c); break;
            }
            const auto residual = static_cast<std::uint8_t>(row[i] - predicted);
            filtered[i] = residual;
            cost += static_cast<std::uint64_t>(std::abs(static_cast<int>(static_cast<std::int8_t>(residual))));
        }
        if (cost < bestCost) {
            bestCost = cost;
            best = filter;
        }
    }
    out.push_back(static_cast<std::uint8_t>(best));
    out.insert(out.end(), candidates[best].begin(), candidates[best].end());
}

std::vector<std::uint8_t> encodePng16(const ImageData& image) {
    const std::size_t stride = static_cast<std::size_t>(image.channels) * 2;
    const std::size_t rowBytes = static_cast<std::size_t>(image.width) * stride;
    // PNG stores 16-bit samples big-endian; ImageData keeps native order.
    std::vector<std::uint8_t> bigEndian(image.bytes.size());
    for (std::size_t i = 0; i + 1 < image.bytes.size(); i += 2) {
        std::uint16_t value = 0;
        std::memcpy(&value, image.bytes.data() + i, 2);
        bigEndian[i] = static_cast<std::uint8_t>(value >> 8);
        bigEndian[i + 1] = static_cast<std::uint8_t>(value & 0xff);
    }
    std::vector<std::uint8_t> filtered;
    filtered.reserve((rowBytes + 1) * static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t* row = bigEndian.data() + static_cast<std::size_t>(y) * rowBytes;
        filterRow(row, y > 0 ? row - rowBytes : nullptr, rowBytes, stride, filtered);
    }

    uLongf compressedSize = compressBound(static_cast<uLong>(filtered.size()));
    std::vector<std::uint8_t> compressed(compressedSize);
    if (compress2(compressed.data(), &compressedSize, filtered.data(), static_cast<uLong>(filtered.size()),
                  Z_BEST_COMPRESSION) != Z_OK)
        return {};
    compressed.resize(compressedSize);

    static constexpr std::array<std::uint8_t, 5> kColourType = {0, 0, 4, 2, 6};  // by channel count
    std::vector<std::uint8_t> header;
    appendBigEndian32(header, static_cast<std::uint32_t>(image.width));
    appendBigEndian32(header, static_cast<std::uint32_t>(image.height));
    header.push_back(16);                                                       // bit depth
    header.push_back(kColourType[static_cast<std::size_t>(image.channels)]);  // colour type
    header.push_back(0);                                                        // deflate
    header.push_back(0);                                                        // adaptive filtering
    header.push_back(0);                                                        // no interlace

    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    appendChunk(png, "IHDR", header);
    appendChunk(png, "IDAT", compressed);
    appendChunk(png, "IEND", {});
    return png;
}

void appendToVector(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<std::uint8_t> encodePng(const ImageData& image) {
    if (!consistent(image)) return {};
    switch (image.type) {
        case PixelType::U8: {
            std::vector<std::uint8_t> png;
            if (!stbi_write_png_to_func(appendToVector, &png, image.width, image.height, image.channels,
                                        image.bytes.data(), image.width * image.channels))
                return {};
            return png;
        }
        case PixelType::U16: return encodePng16(image);
        case PixelType::F32: return {};
    }
    return {};
}

}  // namespace tessera::asset
