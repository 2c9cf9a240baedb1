// libFuzzer target: the document readers (YAML and JSON, with positions, aliases and limits) and every
// descriptor parser on what they produce. The first byte picks the syntax and the descriptor kind; the rest is
// the file. Any crash, hang, leak or sanitizer report is a bug (scripts/fuzz.sh runs it).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/material_desc.hpp"
#include "tessera/describe/pipeline_desc.hpp"
#include "tessera/describe/scene_desc.hpp"

using namespace tessera::describe;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::uint8_t selector = data[0];
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    static const char* const kNames[] = {"f.scene.yaml", "f.effect.yaml", "f.material.yaml", "f.pipeline.yaml",
                                         "f.scene.json", "f.effect.json", "f.material.json", "f.pipeline.json"};
    auto document = parseDocument(kNames[selector % 8], text);
    if (!document) return 0;
    switch (selector % 4) {
        case 0: (void)parseScene(*document); break;
        case 1: (void)parseEffect(*document); break;
        case 2: (void)parseMaterialHeader(*document); break;
        case 3: (void)parsePipeline(*document); break;
    }
    return 0;
}
