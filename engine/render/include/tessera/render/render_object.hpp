#pragma once
// What the render layer draws: one mesh with one material at one place, as the scene's objects and their models'
// nodes make them, and the editors' debug views over them. The render world, the scene drawer and the shadow maps
// take these; none of them needs the Renderer that builds them.
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "tessera/asset/mesh_data.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::effect {
class Material;
}

namespace tessera::render {

struct GpuMesh;

struct RenderObject {
    std::string name;
    const GpuMesh* mesh = nullptr;
    effect::Material* material = nullptr;
    glm::mat4 model{1.0f};
    asset::Bounds worldBounds;
    describe::Queue queue = describe::Queue::Opaque;
    bool castShadows = true;
    bool neverCasts = false;  // a blended part of a model: in no shadow pass whatever its object says
    bool animated = false;  // its effect or its model's animation moves it with time (re-rendered into shadows every frame)
    int slot = 0;           // index of its block in the render world's object buffer
    bool moved = false;     // its model changed since the last frame (RenderWorld::update): the motion pass draws it
    int object = -1;        // the scene object that places it (index into the scene's objects)
    int instance = -1;      // the model instance it belongs to (Renderer::models()), -1 for none
    int node = -1;          // the node of that model that places it
    int modelMesh = -1;     // the mesh of that model it draws (asset::ModelData::meshes)
    std::uint32_t firstJoint = 0;  // a skinned mesh: its first matrix in the scene's joint matrices (RenderScene::jointMatrices)
    std::uint32_t morphFirst = 0;  // a morphed mesh: its slots in the scene's active morph weights (one per target)
    std::uint32_t morphCount = 0;  // of which this many are active (non-zero weight) now
    std::uint32_t morphDeltas = 0; // where its mesh's displacements start in the scene's morph deltas (target-major)
    int debugView = -1;     // >= 0: not the object itself but a debug view (DebugView) drawn over it
    bool hidden = false;    // an editor hid it: not drawn in any pass, casts nothing, not picked
    bool nodeHidden = false;  // its model hides its node or one above it now (KHR_node_visibility): the same, while so
    [[nodiscard]] bool shown() const { return !hidden && !nodeHidden; }
    [[nodiscard]] bool casts() const { return castShadows && shown(); }
};

// Debug views drawn over the shaded view, per scene object (editors): effects in data/effects/debug, with a
// geometry stage each, drawn with the transparent queue on the object's own meshes (its base meshes:
// tessellated objects have none, their patches need their own effect's tessellation).
enum class DebugView { Wireframe, Normals, Count };
inline constexpr const char* kDebugViewMaterials[] = {"data/materials/debug/wireframe.material.yaml", "data/materials/debug/normals.material.yaml"};
[[nodiscard]] constexpr unsigned debugViewBit(DebugView v) { return 1u << static_cast<unsigned>(v); }

}  // namespace tessera::render
