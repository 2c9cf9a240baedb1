#pragma once
// The parts of an effect descriptor beyond stages, state and parameters: permutation axes with their budget,
// and descriptor tests. Private to the parser.
#include "tessera/describe/document.hpp"
#include "tessera/describe/effect_desc.hpp"

namespace tessera::describe::detail {

// A GLSL identifier: letters, digits and underscores, not starting with a digit.
[[nodiscard]] bool isIdentifier(const std::string& name);

[[nodiscard]] std::vector<AxisDesc> readAxes(const Node& node, Diagnostics& d);
[[nodiscard]] std::vector<DescriptorTest> readTests(const Node& node, Diagnostics& d);
// Cross-checks once everything is read and the defaults are resolved (part of validateEffect): axis names against defines, parameters mapped to axes, the
// budget against the number of permutations, test parameters against the declared ones.
void checkSections(const EffectDesc& e, Diagnostics& d);

}  // namespace tessera::describe::detail
