// Radiance .hdr images: round trip, and a clear error for every broken file an environment may name.
#include <array>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <stb_image.h>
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

// A scanline as the Radiance format writes it: flat (4 bytes a pixel), or run-length encoded (a 2,2,width
// header, then each component in runs: 128+n then one byte repeated n times, or n then n bytes).
std::string flatScanline(const std::vector<std::array<unsigned char, 4>>& pixels) {
    std::string out;
    for (const auto& p : pixels) out.append(reinterpret_cast<const char*>(p.data()), 4);
    return out;
}
std::string runLengthScanline(const std::vector<std::array<unsigned char, 4>>& pixels) {
    const std::size_t width = pixels.size();
    std::string out{2, 2, static_cast<char>(width >> 8), static_cast<char>(width & 0xff)};
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t x = 0; x < width;) {
            std::size_t n = 1;
            while (x + n < width && n < 127 && pixels[x + n][c] == pixels[x][c]) ++n;
            if (n > 1) {
                out += static_cast<char>(128 + n);
                out += static_cast<char>(pixels[x][c]);
            } else {  // a literal of one
                out += static_cast<char>(1);
                out += static_cast<char>(pixels[x][c]);
            }
            x += n;
        }
    return out;
}
std::string hdrHeader(int width, int height) { return "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) + " +X " + std::to_string(width) + "\n"; }

// #39 case 14: the format lets every scanline choose flat or run-length. stb_image, meeting a flat scanline after
// run-length ones, starts the image again as flat data from there: magenta and noise instead of grey.
TEST(HdrImage, FlatAndRunLengthScanlinesMixedDecodeAsWritten) {
    const int width = 16, height = 6;
    std::string file = hdrHeader(width, height);
    for (int y = 0; y < height; ++y) {
        // Grey 0.5 * (y + 1): mantissa 128 with exponent 129 + ... (128 * 2^(e-136) = 2^(e-129)).
        std::vector<std::array<unsigned char, 4>> row(width, {64, 64, 64, static_cast<unsigned char>(130)});
        for (int x = 0; x < width; ++x) row[static_cast<std::size_t>(x)][0] = static_cast<unsigned char>(64 + y * 16);
        file += y % 3 == 1 ? flatScanline(row) : runLengthScanline(row);
    }
    const Result<ImageData> image = decodeHdrImage(file, "mixed.hdr");
    ASSERT_TRUE(image.ok()) << image.diagnostics().str();
    ASSERT_EQ(image->width, width);
    ASSERT_EQ(image->height, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            EXPECT_EQ(image->sample(x, y, 0), static_cast<float>(64 + y * 16) / 64.0f) << x << "," << y;
            EXPECT_EQ(image->sample(x, y, 1), 1.0f) << x << "," << y;
            EXPECT_EQ(image->sample(x, y, 2), 1.0f) << x << "," << y;
        }
}

// The decoder against stb_image, an implementation written elsewhere, on files stb reads right (all scanlines
// run-length, or all flat): bit for bit.
TEST(HdrImage, DecodesAsStbImageDoesWhereStbIsRight) {
    for (const bool flat : {false, true}) {
        std::string file;
        if (!flat) {
            file = bytesOf(encodeHdr(gradient(67, 23)));
        } else {
            file = hdrHeader(5, 7);  // narrower than 8: never run-length
            for (int y = 0; y < 7; ++y)
                for (int x = 0; x < 5; ++x)
                    file += std::string{static_cast<char>(x * 50), static_cast<char>(y * 30), static_cast<char>(200), static_cast<char>(120 + x + y)};
        }
        int w = 0, h = 0, channels = 0;
        float* reference = stbi_loadf_from_memory(reinterpret_cast<const stbi_uc*>(file.data()), static_cast<int>(file.size()), &w, &h, &channels, 3);
        ASSERT_NE(reference, nullptr);
        const Result<ImageData> image = decodeHdrImage(file, "g.hdr");
        ASSERT_TRUE(image.ok()) << image.diagnostics().str();
        ASSERT_EQ(image->width, w);
        ASSERT_EQ(image->height, h);
        EXPECT_EQ(std::memcmp(image->bytes.data(), reference, image->bytes.size()), 0) << (flat ? "flat" : "run-length");
        stbi_image_free(reference);
    }
}

// keepWidth: each output pixel is the mean of the block of pixels it stands for (edge blocks hold fewer).
TEST(HdrImage, WideImagesAreBoxFilteredAsTheyAreRead) {
    const std::string file = bytesOf(encodeHdr(gradient(66, 33)));
    const Result<ImageData> full = decodeHdrImage(file, "g.hdr");
    ASSERT_TRUE(full.ok());
    const Result<ImageData> small = decodeHdrImage(file, "g.hdr", 16);
    ASSERT_TRUE(small.ok()) << small.diagnostics().str();
    ASSERT_EQ(small->width, 17) << "halved twice (66 -> 16.5, at least 16 wide), the last column of blocks 2 pixels";
    ASSERT_EQ(small->height, 9);
    for (int y = 0; y < small->height; ++y)
        for (int x = 0; x < small->width; ++x)
            for (int c = 0; c < 3; ++c) {
                double sum = 0.0;
                int count = 0;
                for (int yy = y * 4; yy < std::min(33, y * 4 + 4); ++yy)
                    for (int xx = x * 4; xx < std::min(66, x * 4 + 4); ++xx, ++count) sum += full->sample(xx, yy, c);
                EXPECT_NEAR(small->sample(x, y, c), sum / count, 1e-5 * sum / count) << x << "," << y << "," << c;
            }
    const Result<ImageData> kept = decodeHdrImage(file, "g.hdr", 40);
    ASSERT_TRUE(kept.ok());
    EXPECT_EQ(kept->width, 66) << "halving would leave it narrower than 40";
}

// #39 case 21: the largest image the format check allows (16384x8192, 1.5 GiB as floats) read for a cube of
// 128 px faces is decoded a scanline at a time into 512x256; each row of blocks the mean of its 32 rows.
TEST(HdrImage, TheLargestImageIsReadIntoWhatItsConsumerSamples) {
    std::string file = hdrHeader(kMaxHdrWidth, kMaxHdrHeight);
    for (int y = 0; y < kMaxHdrHeight; ++y) {
        const std::vector<std::array<unsigned char, 4>> row(kMaxHdrWidth, {static_cast<unsigned char>(y % 256), 128, 0, 136});
        file += runLengthScanline(row);
    }
    const Result<ImageData> image = decodeHdrImage(file, "huge.hdr", 512);
    ASSERT_TRUE(image.ok()) << image.diagnostics().str();
    ASSERT_EQ(image->width, 512);
    ASSERT_EQ(image->height, 256);
    EXPECT_EQ(image->bytes.size(), 512u * 256u * 3u * sizeof(float));
    for (int y = 0; y < 256; y += 5) {
        double red = 0.0;
        for (int yy = y * 32; yy < y * 32 + 32; ++yy) red += yy % 256;
        EXPECT_NEAR(image->sample(100, y, 0), red / 32.0, 1e-3) << y;
        EXPECT_EQ(image->sample(100, y, 1), 128.0f);
        EXPECT_EQ(image->sample(100, y, 2), 0.0f);
    }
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
