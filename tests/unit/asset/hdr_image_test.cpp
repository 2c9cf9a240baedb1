// Radiance .hdr images: round trip, and a clear error for every broken file an environment may name.
#include <cmath>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "tessera/asset/model_import.hpp"

#include "tessera/asset/hdr_image.hpp"
#include "tessera/gen_assets/textures.hpp"
#include "test_files.hpp"

namespace tessera::asset {
namespace {

using test::freshTempFolder;
using test::writeFile;

std::string bytesOf(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

ImageData gradient(int width, int height) {
    ImageData image = ImageData::allocate(width, height, 3, PixelType::F32);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) image.setSample(x, y, c, 0.01f + static_cast<float>(x * 7 + y * 3 + c) * 0.37f);
    return image;
}

TEST(HdrImage, RoundTripKeepsRadianceWithinRgbePrecision) {
    const ImageData image = gradient(40, 20);  // wide enough for run-length encoded scanlines
    const std::string path = writeFile(freshTempFolder() / "g.hdr", bytesOf(encodeHdr(image)));
    const Result<ImageData> loaded = loadHdrImage(path);
    ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().str();
    ASSERT_EQ(loaded->width, 40);
    ASSERT_EQ(loaded->height, 20);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 40; ++x)
            for (int c = 0; c < 3; ++c) {
                // RGBE keeps 8 bits of mantissa for the largest channel: relative to it, 1/256.
                float largest = 0.0f;
                for (int k = 0; k < 3; ++k) largest = std::max(largest, image.sample(x, y, k));
                EXPECT_NEAR(loaded->sample(x, y, c), image.sample(x, y, c), largest / 128.0f) << x << "," << y << "," << c;
            }
}

TEST(HdrImage, TheGeneratedEnvironmentLoads) {
    const Result<ImageData> loaded = loadHdrImage("data/environments/studio_sky.hdr");
    ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().str();
    EXPECT_EQ(loaded->width, 256);
    EXPECT_EQ(loaded->height, 128);
    float brightest = 0.0f;
    for (int y = 0; y < loaded->height; ++y)
        for (int x = 0; x < loaded->width; ++x) brightest = std::max(brightest, loaded->sample(x, y, 0));
    EXPECT_GT(brightest, 30.0f) << "the sun disc";
}

void expectError(const std::string& bytes, const std::string& fragment) {
    const Result<ImageData> r = decodeHdrImage(bytes, "broken.hdr");
    ASSERT_FALSE(r.ok()) << "accepted a broken file expected to say '" << fragment << "'";
    EXPECT_TRUE(r.diagnostics().contains(fragment)) << r.diagnostics().str();
    EXPECT_TRUE(r.diagnostics().contains("broken.hdr")) << r.diagnostics().str();
}

TEST(HdrImage, BrokenFilesSayWhatIsWrong) {
    const std::string good = bytesOf(encodeHdr(gradient(64, 32)));
    // Truncated in the pixel data: the scanline where it ends is named.
    expectError(good.substr(0, good.size() / 2), "truncated file");
    expectError(good.substr(0, good.size() - 1), "scanline 32 of 32");
    // Truncated in the header.
    expectError("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n", "header ends");
    // Not an HDR file at all (a PNG's signature).
    expectError(std::string("\x89PNG\r\n\x1a\n", 8) + std::string(100, '\0'), "not a Radiance .hdr file");
    // Dimensions no environment can have, claimed by a tiny file.
    expectError("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 200000\n", "200000x100000");
    expectError("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 0 +X 8\n", "8x0");
    // An orientation we do not read, and a pixel format that is not RGBE.
    expectError("#?RADIANCE\n\n+Y 4 +X 8\n", "resolution line");
    expectError("#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 4 +X 8\n", "unsupported FORMAT=32-bit_rle_xyze");
    // A run-length scanline whose header claims another width.
    std::string lying = good;
    const std::size_t data = lying.find("+X 64\n") + 6;
    lying[data + 3] = 63;
    expectError(lying, "says it is 63 pixels wide");
}

TEST(HdrImage, MissingAndSpecialPathsAreErrors) {
    const Result<ImageData> missing = loadHdrImage("no/such/file.hdr");
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(missing.diagnostics().contains("does not exist"));
    const Result<ImageData> folder = loadHdrImage(freshTempFolder().string());
    ASSERT_FALSE(folder.ok());
    EXPECT_TRUE(folder.diagnostics().contains("it is a directory"));
}

// Issue #20: a FIFO named as an image or a model would block a plain open forever.
TEST(HostileFiles, FifosAreRefusedBeforeOpening) {
    const auto folder = freshTempFolder();
    const std::string fifo = (folder / "pipe.png").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const Result<ImageData> image = loadImage(fifo);
    ASSERT_FALSE(image.ok());
    EXPECT_TRUE(image.diagnostics().contains("it is a FIFO, not a regular file")) << image.diagnostics().str();
    const Result<ImageData> hdr = loadHdrImage(fifo);
    ASSERT_FALSE(hdr.ok());
    EXPECT_TRUE(hdr.diagnostics().contains("it is a FIFO")) << hdr.diagnostics().str();
    const std::string modelFifo = (folder / "pipe.obj").string();
    ASSERT_EQ(::mkfifo(modelFifo.c_str(), 0600), 0);
    const auto model = importModel(modelFifo);
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(model.diagnostics().contains("not a regular file")) << model.diagnostics().str();
}

}  // namespace
}  // namespace tessera::asset
