#include <algorithm>
#include <cstring>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <webp/encode.h>
#include <webp/types.h>

#include "tessera/asset/image_data.hpp"
#include "tessera/asset/image_filter.hpp"
#include "test_files.hpp"

namespace tessera::asset {
namespace {

using test::freshTempFolder;
using test::writeFile;

// Every byte value appears, in an order that differs per channel so swapped channels would show.
ImageData patternImage(int width, int height, int channels, PixelType type) {
    ImageData image = ImageData::allocate(width, height, channels, type);
    for (std::size_t i = 0; i < image.bytes.size(); ++i) image.bytes[i] = static_cast<std::uint8_t>((i * 37u + i / 7u) & 0xffu);
    return image;
}

TEST(ImageData, SampleAndSetSampleRoundTrip) {
    ImageData u8 = ImageData::allocate(2, 2, 3, PixelType::U8);
    u8.setSample(1, 1, 2, 1.0f);
    u8.setSample(0, 1, 0, 0.5f);
    EXPECT_FLOAT_EQ(u8.sample(1, 1, 2), 1.0f);
    EXPECT_NEAR(u8.sample(0, 1, 0), 0.5f, 0.6f / 255.0f);
    EXPECT_EQ(u8.bytes[(1 * 2 + 1) * 3 + 2], 255);
    ImageData u16 = ImageData::allocate(1, 1, 1, PixelType::U16);
    u16.setSample(0, 0, 0, 2.0f);  // clamped
    EXPECT_FLOAT_EQ(u16.sample(0, 0, 0), 1.0f);
    ImageData f32 = ImageData::allocate(1, 1, 1, PixelType::F32);
    f32.setSample(0, 0, 0, 7.5f);  // HDR values are not clamped
    EXPECT_FLOAT_EQ(f32.sample(0, 0, 0), 7.5f);
}

TEST(ImageData, EightBitPngRoundTripIsExact) {
    const auto folder = freshTempFolder();
    for (int channels = 1; channels <= 4; ++channels) {
        const ImageData image = patternImage(13, 7, channels, PixelType::U8);
        const std::string path = (folder / ("u8_" + std::to_string(channels) + ".png")).string();
        ASSERT_TRUE(writePng(path, image));
        const Result<ImageData> loaded = loadImage(path);
        ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().str();
        EXPECT_EQ(loaded->type, PixelType::U8);
        EXPECT_EQ(loaded->width, 13);
        EXPECT_EQ(loaded->height, 7);
        EXPECT_EQ(loaded->channels, channels);
        EXPECT_EQ(loaded->bytes, image.bytes);
    }
}

// WebP (glTF EXT_texture_webp) through libwebp: a lossless file decodes to its pixels exactly, with and without alpha
// (encoded here by libwebp's encoder), from a file and from memory; a damaged one is named as such.
TEST(ImageData, LosslessWebpDecodesToItsPixels) {
    const auto folder = freshTempFolder();
    for (int channels : {3, 4}) {
        ImageData image = patternImage(13, 7, channels, PixelType::U8);
        if (channels == 4)
            for (std::size_t i = 3; i < image.bytes.size(); i += 4) image.bytes[i] = std::max<std::uint8_t>(image.bytes[i], 1);  // no fully clear texel (its colour is free)
        std::uint8_t* encoded = nullptr;
        const std::size_t size = channels == 4 ? WebPEncodeLosslessRGBA(image.bytes.data(), 13, 7, 13 * 4, &encoded)
                                               : WebPEncodeLosslessRGB(image.bytes.data(), 13, 7, 13 * 3, &encoded);
        ASSERT_GT(size, 0u);
        const std::string bytes(reinterpret_cast<const char*>(encoded), size);
        WebPFree(encoded);
        const std::string path = writeFile(folder / ("pattern" + std::to_string(channels) + ".webp"), bytes);
        EXPECT_EQ(imageFileProblem(path), "");
        EXPECT_EQ(encodedImageProblem(bytes), "");
        const Result<ImageData> loaded = loadImage(path);
        ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().str();
        EXPECT_EQ(loaded->width, 13);
        EXPECT_EQ(loaded->height, 7);
        EXPECT_EQ(loaded->channels, channels);
        EXPECT_EQ(loaded->bytes, image.bytes);
        const Result<ImageData> rgba = decodeImage(bytes, "memory.webp", 4);
        ASSERT_TRUE(rgba.ok());
        EXPECT_EQ(rgba->channels, 4);
        EXPECT_EQ(rgba->bytes[0], image.bytes[0]);
        std::string damaged = bytes.substr(0, 40);
        damaged[30] ^= 0x55;
        const Result<ImageData> bad = decodeImage(damaged, "bad.webp");
        ASSERT_FALSE(bad.ok());
        EXPECT_TRUE(bad.diagnostics().contains("bad.webp")) << bad.diagnostics().str();
        EXPECT_TRUE(bad.diagnostics().contains("WebP")) << bad.diagnostics().str();
    }
}

TEST(ImageData, SixteenBitPngRoundTripIsExact) {
    const auto folder = freshTempFolder();
    for (int channels = 1; channels <= 4; ++channels) {
        ImageData image = ImageData::allocate(17, 5, channels, PixelType::U16);
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 17; ++x)
                for (int c = 0; c < channels; ++c) {
                    // High and low bytes differ, so a byte-order mistake cannot round-trip.
                    const auto value = static_cast<std::uint16_t>((x * 3851 + y * 977 + c * 12345 + 0x0102) & 0xffff);
                    std::memcpy(image.bytes.data() + ((y * 17 + x) * channels + c) * 2, &value, 2);
                }
        const std::string path = (folder / ("u16_" + std::to_string(channels) + ".png")).string();
        ASSERT_TRUE(writePng(path, image));
        std::ifstream file(path, std::ios::binary);
        std::vector<char> header(26);
        file.read(header.data(), 26);
        EXPECT_EQ(header[24], 16) << "IHDR bit depth";
        const Result<ImageData> loaded = loadImage(path);
        ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().str();
        EXPECT_EQ(loaded->type, PixelType::U16);
        EXPECT_EQ(loaded->channels, channels);
        EXPECT_EQ(loaded->bytes, image.bytes);
    }
}

TEST(ImageData, SixteenBitExtremesSurvive) {
    ImageData image = ImageData::allocate(2, 1, 1, PixelType::U16);
    image.setSample(0, 0, 0, 0.0f);
    image.setSample(1, 0, 0, 1.0f);
    const std::string path = (freshTempFolder() / "extremes.png").string();
    ASSERT_TRUE(writePng(path, image));
    const Result<ImageData> loaded = loadImage(path);
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded->sample(0, 0, 0), 0.0f);
    EXPECT_EQ(loaded->sample(1, 0, 0), 1.0f);
}

TEST(ImageData, DesiredChannelsExpandGreyToRgba) {
    ImageData image = ImageData::allocate(1, 1, 1, PixelType::U8);
    image.bytes[0] = 200;
    const std::string path = (freshTempFolder() / "grey.png").string();
    ASSERT_TRUE(writePng(path, image));
    const Result<ImageData> loaded = loadImage(path, 4);
    ASSERT_TRUE(loaded.ok());
    ASSERT_EQ(loaded->channels, 4);
    EXPECT_EQ(loaded->bytes, (std::vector<std::uint8_t>{200, 200, 200, 255}));
}

TEST(ImageData, HdrLoadsAsFloat) {
    const std::vector<float> pixels = {0.25f, 1.0f, 4.0f, 16.0f, 0.5f, 0.125f};
    const std::string path = (freshTempFolder() / "sky.hdr").string();
    ASSERT_TRUE(stbi_write_hdr(path.c_str(), 2, 1, 3, pixels.data()));
    const Result<ImageData> loaded = loadImage(path);
    ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().str();
    EXPECT_EQ(loaded->type, PixelType::F32);
    ASSERT_EQ(loaded->channels, 3);
    for (int i = 0; i < 6; ++i)  // RGBE keeps 8 bits of mantissa per pixel
        EXPECT_NEAR(loaded->sample(i / 3, 0, i % 3), pixels[static_cast<std::size_t>(i)], pixels[static_cast<std::size_t>(i)] * 0.02f + 0.01f);
}

TEST(ImageData, FloatImagesAreNotWrittenAsPng) {
    const ImageData image = ImageData::allocate(1, 1, 1, PixelType::F32);
    EXPECT_TRUE(encodePng(image).empty());
    EXPECT_FALSE(writePng((freshTempFolder() / "f.png").string(), image));
    ImageData broken = ImageData::allocate(2, 2, 3, PixelType::U8);
    broken.bytes.pop_back();
    EXPECT_TRUE(encodePng(broken).empty());
}

TEST(ImageData, EncodingIsDeterministic) {
    const ImageData image = patternImage(32, 32, 3, PixelType::U16);
    EXPECT_EQ(encodePng(image), encodePng(image));
}

TEST(ImageData, MissingFileIsNamed) {
    const Result<ImageData> loaded = loadImage("data/textures/no_such_texture.png");
    ASSERT_FALSE(loaded.ok());
    EXPECT_TRUE(loaded.diagnostics().contains("data/textures/no_such_texture.png: error: cannot open image file (it does not exist)"))
        << loaded.diagnostics().str();
}

TEST(ImageData, EmptyAndGarbageFilesAreNamed) {
    const auto folder = freshTempFolder();
    const std::string empty = writeFile(folder / "empty.png", "");
    const Result<ImageData> a = loadImage(empty);
    ASSERT_FALSE(a.ok());
    EXPECT_TRUE(a.diagnostics().contains(empty + ": error: image file is empty"));

    const std::string garbage = writeFile(folder / "garbage.png", std::string("\x89PNG\r\n\x1a\n this is not a png at all", 33));
    const Result<ImageData> b = loadImage(garbage);
    ASSERT_FALSE(b.ok());
    EXPECT_TRUE(b.diagnostics().contains(garbage + ": error: cannot decode image")) << b.diagnostics().str();

    const Result<ImageData> c = loadImage(folder.string());
    ASSERT_FALSE(c.ok());
    EXPECT_TRUE(c.diagnostics().contains("is a directory"));
}

TEST(ImageData, TruncatedPngFails) {
    const auto folder = freshTempFolder();
    const std::vector<std::uint8_t> png = encodePng(patternImage(64, 64, 3, PixelType::U8));
    const std::string path = writeFile(folder / "truncated.png", std::string(png.begin(), png.begin() + static_cast<long>(png.size() / 2)));
    const Result<ImageData> loaded = loadImage(path);
    ASSERT_FALSE(loaded.ok());
    EXPECT_TRUE(loaded.diagnostics().contains("truncated.png: error: cannot decode")) << loaded.diagnostics().str();
}

TEST(ImageData, HugeDimensionsAreRefusedBeforeAllocating) {
    // A valid 1x1 PNG whose IHDR claims 60000 x 60000 (the CRC is stb's concern only when it checks it).
    std::vector<std::uint8_t> png = encodePng(ImageData::allocate(1, 1, 4, PixelType::U16));
    const std::uint8_t big[4] = {0x00, 0x00, 0xEA, 0x60};  // 60000 big-endian
    std::memcpy(png.data() + 16, big, 4);
    std::memcpy(png.data() + 20, big, 4);
    const std::string path = writeFile(freshTempFolder() / "huge.png", std::string(png.begin(), png.end()));
    const Result<ImageData> loaded = loadImage(path);
    ASSERT_FALSE(loaded.ok());
    EXPECT_TRUE(loaded.diagnostics().contains("huge.png: error:")) << loaded.diagnostics().str();
}

// Mip levels made on the CPU (the same on every driver): sizes halve down to 1x1, odd rows and columns fold into
// the last box, sRGB colour is averaged as linear light (alpha as is), linear data as it is stored.
TEST(MipChain, HalvesToOneTexelAveragingSrgbAsLight) {
    ImageData image = ImageData::allocate(4, 2, 4, PixelType::U8);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            const bool white = (x + y) % 2 == 0;
            for (int c = 0; c < 3; ++c) image.setSample(x, y, c, white ? 1.0f : 0.0f);
            image.setSample(x, y, 3, white ? 1.0f : 0.0f);
        }
    const std::vector<ImageData> srgb = mipChain(image, true);
    ASSERT_EQ(srgb.size(), 2u);  // 2x1, 1x1
    EXPECT_EQ(srgb[0].width, 2);
    EXPECT_EQ(srgb[0].height, 1);
    EXPECT_EQ(srgb[1].width, 1);
    // Half white, half black light is 0.5 linear: sRGB 0.7354 (188 of 255), not 128; alpha stays the plain mean.
    EXPECT_EQ(srgb[0].bytes[0], 188);
    EXPECT_EQ(srgb[0].bytes[3], 128);
    EXPECT_EQ(srgb[1].bytes[0], 188);
    const std::vector<ImageData> plain = mipChain(image, false);
    EXPECT_EQ(plain[0].bytes[0], 128);
    // 5x3: 2x1 then 1x1; the second column's box takes the last three columns (x 2..4), all rows.
    ImageData odd = ImageData::allocate(5, 3, 1, PixelType::U16);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) odd.setSample(x, y, 0, x >= 2 ? 1.0f : 0.0f);
    const std::vector<ImageData> levels = mipChain(odd, false);
    ASSERT_EQ(levels.size(), 2u);
    EXPECT_EQ(levels[0].width, 2);
    EXPECT_EQ(levels[0].height, 1);
    EXPECT_EQ(levels[0].sample(0, 0, 0), 0.0f);
    EXPECT_EQ(levels[0].sample(1, 0, 0), 1.0f);
    EXPECT_NEAR(levels[1].sample(0, 0, 0), 0.5f, 1e-4f);
    EXPECT_TRUE(mipChain(ImageData::allocate(1, 1, 3, PixelType::U8), true).empty());
}

}  // namespace
}  // namespace tessera::asset
