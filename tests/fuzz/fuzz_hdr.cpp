// libFuzzer target: the Radiance .hdr decoder (header, flat and run-length scanlines mixed, the box filter of
// wide images). The first byte picks the width it keeps (0: full size, else 1 to 255 pixels), the rest is the file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tessera/asset/hdr_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    (void)tessera::asset::decodeHdrImage(bytes, "f.hdr", data[0]);
    return 0;
}
