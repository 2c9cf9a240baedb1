#pragma once
// Writing the editor's scene changes back into the scene file: the camera, the lights, the objects'
// names, materials and transforms, objects and lights added or removed. Only the changed values' text changes
// (describe/yaml_edit.hpp); comments, blank lines and layout stay. The patched text is parsed again and every
// value written is compared with what was meant before anything is written, atomically.
#include <string>
#include <string_view>
#include <vector>

#include "tessera/core/result.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::editor {

// Where each item of the edited scene came from: its index in the file's list, kNew for one the editor
// added, kNotInFile for one a model brought (its lights: they are the model's, not the scene file's).
inline constexpr int kNew = -1;
inline constexpr int kNotInFile = -2;

struct SceneOrigins {
    std::vector<int> objects;  // parallel to the edited scene's objects
    std::vector<int> lights;   // parallel to its lights
    // Every item as it is in the file: objects 0..n-1, lights 0..m-1, then `modelLights` lights of models.
    [[nodiscard]] static SceneOrigins identity(std::size_t objects, std::size_t fileLights, std::size_t modelLights = 0);
};

// The text of the scene file with `current`'s changes against `saved` (the scene as that text says).
[[nodiscard]] Result<std::string> patchScene(std::string_view text, const std::string& displayPath, const describe::SceneDesc& saved,
                                             const describe::SceneDesc& current, const SceneOrigins& origins);

// patchScene on the file at `path` (read now), checked, then written atomically. Errors leave the file as it was.
[[nodiscard]] Diagnostics saveScene(const std::string& path, const describe::SceneDesc& saved, const describe::SceneDesc& current,
                                    const SceneOrigins& origins);

// One material of a model retuned in a scene's `model: {materials: ...}`: the file's name for it, or "#INDEX" where the
// file names several alike; each parameter with its YAML value text.
struct ModelOverride {
    std::string material;
    std::vector<std::pair<std::string, std::string>> values;
};

// A model viewed directly (describe::modelViewerScene) as the text of a scene file that places it: `view` as the
// camera, the environment, ambient and the lights that are not the model's (`sceneLights` of `live`'s), and the model
// object with `overrides` as its materials. Read back by the scene parser before it is returned.
[[nodiscard]] Result<std::string> modelViewSceneText(const describe::SceneDesc& live, const describe::Camera& view, const std::vector<std::size_t>& sceneLights,
                                                     const std::vector<ModelOverride>& overrides, const std::string& displayPath);

// YAML text of values as the scene files write them.
[[nodiscard]] std::string yamlVec3(const glm::vec3& v);
[[nodiscard]] std::string yamlString(const std::string& s);  // plain when it reads back as itself, else quoted

}  // namespace tessera::editor
