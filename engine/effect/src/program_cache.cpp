#include "tessera/effect/program_cache.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include <glad/gl.h>

#include "tessera/core/text.hpp"
#include "tessera/gl/loader.hpp"

namespace tessera::effect {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[4] = {'T', 'S', 'P', 'B'};
constexpr std::uint32_t kFileVersion = 1;

// Two FNV-1a lanes with different offsets and byte whitening: 128 bits, enough that two different programs
// never share a file in practice, with no dependency beyond the standard library.
class Hash128 {
public:
    void add(std::string_view bytes) {
        for (unsigned char c : bytes) {
            mA = (mA ^ c) * 0x100000001b3ull;
            mB = (mB ^ static_cast<unsigned char>(c ^ 0x5c)) * 0x100000001b3ull;
        }
    }
    void add(std::uint64_t n) { add(std::string_view(reinterpret_cast<const char*>(&n), sizeof n)); }
    [[nodiscard]] std::string hex() const {
        static const char* kDigits = "0123456789abcdef";
        std::string out;
        for (std::uint64_t lane : {mA, mB})
            for (int shift = 60; shift >= 0; shift -= 4) out += kDigits[(lane >> shift) & 0xf];
        return out;
    }
    [[nodiscard]] std::uint64_t low() const { return mA; }

private:
    std::uint64_t mA = 0xcbf29ce484222325ull;
    std::uint64_t mB = 0x84222325cbf29ce4ull;
};

void put32(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }

bool get32(const std::string& in, std::size_t& at, std::uint32_t& v) {
    if (at + sizeof v > in.size()) return false;
    std::memcpy(&v, in.data() + at, sizeof v);
    at += sizeof v;
    return true;
}

std::uint64_t checksum(const std::uint8_t* data, std::size_t size) {
    Hash128 h;
    h.add(std::string_view(reinterpret_cast<const char*>(data), size));
    return h.low();
}

}  // namespace

ProgramCache::ProgramCache(std::string directory, std::string driver, int binaryFormats)
    : mDirectory(std::move(directory)), mDriver(std::move(driver)) {
    if (binaryFormats <= 0) {
        mStatus = "program cache off: the driver offers no program binary formats (GL_NUM_PROGRAM_BINARY_FORMATS = 0); compiling from source";
        return;
    }
    std::error_code error;
    fs::create_directories(mDirectory, error);
    if (error || !fs::is_directory(mDirectory)) {
        mStatus = "program cache off: cannot create '" + mDirectory + "' (" + error.message() + ")";
        return;
    }
    mEnabled = true;
    mStatus = "program cache in '" + mDirectory + "' (" + std::to_string(binaryFormats) + " binary format(s))";
}

ProgramCache ProgramCache::forCurrentContext(std::string directory) {
    const gl::DeviceInfo device = gl::queryDeviceInfo();
    return ProgramCache(std::move(directory), device.vendor + "|" + device.renderer + "|" + device.version, device.programBinaryFormats);
}

std::string ProgramCache::defaultDirectory() {
    if (const char* own = std::getenv("TESSERA_PROGRAM_CACHE"); own && *own) return own;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "tessera" / "programs").string();
    if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "tessera" / "programs").string();
    return (fs::temp_directory_path() / "tessera-programs").string();
}

std::string ProgramCache::key(const std::vector<std::pair<int, std::string>>& stages) const {
    Hash128 h;
    h.add(std::string_view("tessera program cache 1\n"));
    h.add(static_cast<std::uint64_t>(mDriver.size()));
    h.add(mDriver);
    for (const auto& [stage, text] : stages) {
        h.add(static_cast<std::uint64_t>(stage));
        h.add(static_cast<std::uint64_t>(text.size()));
        h.add(text);
    }
    return h.hex();
}

std::string ProgramCache::pathFor(const std::string& key) const { return (fs::path(mDirectory) / (key + ".bin")).string(); }

std::optional<ProgramBinary> ProgramCache::load(const std::string& key) {
    if (!mEnabled) return std::nullopt;
    const auto contents = readTextFile(pathFor(key));
    if (!contents) {
        ++mStats.misses;
        return std::nullopt;
    }
    // magic, version, key length, key, format, size, data, checksum of the data (low 32 bits twice)
    const std::string& in = *contents;
    std::size_t at = 4;
    std::uint32_t version = 0, keySize = 0, format = 0, size = 0, sumLow = 0, sumHigh = 0;
    bool ok = in.size() >= 4 && std::memcmp(in.data(), kMagic, 4) == 0 && get32(in, at, version) && version == kFileVersion &&
              get32(in, at, keySize) && at + keySize <= in.size() && in.compare(at, keySize, key) == 0;
    at += keySize;
    ok = ok && get32(in, at, format) && get32(in, at, size) && at + size + 8 == in.size();
    ProgramBinary binary;
    if (ok) {
        binary.format = format;
        binary.data.assign(in.begin() + static_cast<std::ptrdiff_t>(at), in.begin() + static_cast<std::ptrdiff_t>(at + size));
        at += size;
        ok = get32(in, at, sumLow) && get32(in, at, sumHigh) &&
             ((static_cast<std::uint64_t>(sumHigh) << 32) | sumLow) == checksum(binary.data.data(), binary.data.size());
    }
    if (!ok) {
        reject(key);
        return std::nullopt;
    }
    ++mStats.hits;
    return binary;
}

bool ProgramCache::store(const std::string& key, const ProgramBinary& binary) {
    if (!mEnabled || binary.data.empty()) return false;
    std::string out(kMagic, 4);
    put32(out, kFileVersion);
    put32(out, static_cast<std::uint32_t>(key.size()));
    out += key;
    put32(out, binary.format);
    put32(out, static_cast<std::uint32_t>(binary.data.size()));
    out.append(reinterpret_cast<const char*>(binary.data.data()), binary.data.size());
    const std::uint64_t sum = checksum(binary.data.data(), binary.data.size());
    put32(out, static_cast<std::uint32_t>(sum));
    put32(out, static_cast<std::uint32_t>(sum >> 32));
    // Atomic, so a second process starting at the same time never reads half a binary.
    if (!writeFileAtomically(pathFor(key), out)) return false;
    ++mStats.stores;
    return true;
}

void ProgramCache::reject(const std::string& key) {
    ++mStats.rejected;
    std::error_code ignored;
    fs::remove(pathFor(key), ignored);
}

}  // namespace tessera::effect
