#pragma once
// Saving an artist's edits back into a hand-written YAML file without reformatting it: only the value text
// of the edited keys changes; every other line, comment, blank line, alignment and trailing comment stays
// byte for byte. A round trip through a YAML emitter would lose all of that, so this is line based and
// understands only the block-mapping layout our data files use (and says so when it meets anything else).
#include <string>
#include <string_view>
#include <vector>

#include "tessera/core/result.hpp"
#include "tessera/describe/effect_desc.hpp"

namespace tessera::describe {

// A value as YAML text. `text` is the inline form ("0.5", "[1, 0.5, 0.2]", "true", "[[1, 2], [3, 4]]").
// For array parameters `elements` holds one inline text per element as well, so a value the file writes as
// a block sequence (one "- [..]" line per element, like the ocean's waves) keeps that layout.
struct YamlValue {
    std::string text;
    std::vector<std::string> elements;
};

struct YamlEdit {
    std::string key;
    YamlValue value;
};

// Rewrites the values of `edits` under the top-level block mapping `section` (e.g. "parameters"). A key that is
// not there is appended at the end of the section; a missing section is appended at the end of the file.
// Fails, naming the line, on layouts it does not edit (a non-empty flow mapping as the section, tabs).
[[nodiscard]] Result<std::string> patchYamlSection(std::string_view text, std::string_view section, const std::vector<YamlEdit>& edits,
                                                   const std::string& displayPath);

// Shortest text that reads back as the same float ("0.1", "24", "1e-05").
[[nodiscard]] std::string formatYamlNumber(float value);
// A parameter value as the material file writes it: numbers, ints, true/false, flow sequences for vectors.
[[nodiscard]] YamlValue formatParameterValue(const ParameterDesc& parameter, const std::vector<float>& values);

}  // namespace tessera::describe
