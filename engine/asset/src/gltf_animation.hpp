#pragma once
// glTF animations and accessors read from the document (see gltf_animation.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gltf_document.hpp"

namespace tessera::asset::detail {

// The one accessor reader: accessor `index`, `width` components per element (its type must have that many),
// normalised integers mapped as glTF says, other integers exact, a missing bufferView as zeros, sparse
// substitutions applied (as an importer reads them). nullopt with `why` when it cannot be read.
[[nodiscard]] std::optional<std::vector<double>> accessorValues(const GltfJson& doc, std::int64_t index, int width, const GltfBuffers& buffers,
                                                                std::string& why);
// The same as floats (animation keys, morph weights).
[[nodiscard]] std::optional<std::vector<float>> accessorFloats(const GltfJson& doc, std::int64_t index, int width, const GltfBuffers& buffers,
                                                               std::string& why);

// Why a key's value would pose its node wrongly (the node vanished at those times), or empty: non-finite numbers,
// a translation past the coordinate limit, a scale past a million, a rotation of no length.
[[nodiscard]] std::string badKeyValue(AnimationChannel::Property property, const float* value, int width);

// Fills model.animations from the document (every interpolation, the weights path) and each node's rest morph
// weights (the node's, else its mesh's). `gltfNode` maps model nodes to glTF nodes (matchGltfNodes).
void readGltfAnimations(const std::string& path, const GltfJson& doc, const std::vector<int>& gltfNode, const GltfBuffers& buffers, ModelData& model,
                        Diagnostics& out);

}  // namespace tessera::asset::detail
