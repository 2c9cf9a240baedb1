// RenderScene, the part that deforms model meshes each frame: morph weights (the active targets listed for the
// vertex stage), joint matrices, and bounds that follow the pose.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "tessera/render/render_scene.hpp"

namespace tessera::render {

void RenderScene::deform(RenderObject& r, const ModelInstance& instance) {
    const asset::MeshData& mesh = instance.data->meshes[static_cast<std::size_t>(r.modelMesh)];
    const auto vertexCount = static_cast<std::uint32_t>(r.mesh->vertexCount);
    // Morphed: the node's weights; the active (non-zero) targets listed for the vertex stage.
    if (r.mesh->morphTargets > 0) {
        const std::vector<float>& weights = instance.pose[static_cast<std::size_t>(r.node)].weights;
        r.morphCount = 0;
        for (std::size_t t = 0; t < mesh.morphTargets.size(); ++t) {
            const float w = t < weights.size() && std::isfinite(weights[t]) ? weights[t] : 0.0f;
            if (w == 0.0f) continue;
            std::uint32_t bits = 0;
            std::memcpy(&bits, &w, sizeof bits);
            mMorphWeights[r.morphFirst + r.morphCount++] = {r.morphDeltas + static_cast<std::uint32_t>(t) * vertexCount, bits};
        }
    }
    if (!r.mesh->skinned) {
        r.model = instance.placement * instance.world[static_cast<std::size_t>(r.node)];
        return;
    }
    // The joints pose it in the model's space (the mesh's own node is not used: glTF's rule), written in place.
    const asset::ModelSkin& skin = instance.data->meshSkins[static_cast<std::size_t>(r.modelMesh)];
    glm::mat4* out = mJointMatrices.data() + r.firstJoint;
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        const auto node = static_cast<std::size_t>(skin.joints[j]);
        const glm::mat4& joint = node < instance.world.size() ? instance.world[node] : glm::mat4(1.0f);
        out[j] = j < skin.inverseBind.size() ? joint * skin.inverseBind[j] : joint;
    }
    r.model = instance.placement;
}

void RenderScene::deformedBounds(RenderObject& r, const ModelInstance& instance, std::size_t& exactBoundsBudget) {
    const asset::MeshData& mesh = instance.data->meshes[static_cast<std::size_t>(r.modelMesh)];
    const auto vertexCount = static_cast<std::uint32_t>(r.mesh->vertexCount);
    auto activeTarget = [&](std::uint32_t i, float& w) {
        std::memcpy(&w, &mMorphWeights[r.morphFirst + i].y, sizeof w);
        return (mMorphWeights[r.morphFirst + i].x - r.morphDeltas) / vertexCount;
    };
    // `grown`: the rest box plus each active target's displacement range times its weight (what bounds a pose when
    // exact bounds cost too much).
    asset::Bounds grown = r.mesh->bounds;
    std::size_t cost = mesh.vertices.size();
    for (std::uint32_t i = 0; i < r.morphCount && r.mesh->morphTargets > 0; ++i) {
        float w = 0.0f;
        const asset::MorphTarget& target = mesh.morphTargets[activeTarget(i, w)];
        grown.min += glm::min(w * target.lowest, w * target.highest);
        grown.max += glm::max(w * target.lowest, w * target.highest);
        cost += target.moved.size();
    }
    const asset::ModelSkin* skin = r.mesh->skinned ? &instance.data->meshSkins[static_cast<std::size_t>(r.modelMesh)] : nullptr;
    const glm::mat4* joints = skin ? mJointMatrices.data() + r.firstJoint : nullptr;
    const std::size_t jointCount = skin ? skin->joints.size() : 0;
    if (skin) cost += skin->influences;
    // Exact bounds (the deformed vertices' own box) while this frame's budget lasts: a sum of target ranges is loose
    // when targets move different parts (a face rig), a union of joints' shares when influences spread. A vertex no
    // joint weighs stays where it rests.
    if (cost <= exactBoundsBudget && !mesh.skin.empty() == (skin != nullptr)) {
        exactBoundsBudget -= cost;
        std::vector<glm::vec3>& p = mMorphScratch;
        p.resize(mesh.vertices.size());
        for (std::size_t v = 0; v < p.size(); ++v) p[v] = mesh.vertices[v].position;
        for (std::uint32_t i = 0; i < r.morphCount && r.mesh->morphTargets > 0; ++i) {
            float w = 0.0f;
            const asset::MorphTarget& target = mesh.morphTargets[activeTarget(i, w)];
            for (std::uint32_t v : target.moved) p[v] += w * target.position[v];
        }
        asset::Bounds b{glm::vec3(1e30f), glm::vec3(-1e30f)};
        for (std::size_t v = 0; v < p.size(); ++v) {
            glm::vec3 x = p[v];
            if (skin) {
                const asset::SkinInfluences& s = mesh.skin[v];
                glm::mat4 m(0.0f);
                float total = 0.0f;
                for (int set = 0; set < 2; ++set)
                    for (int k = 0; k < 4; ++k)
                        if (s.weights[set][k] > 0.0f && s.joints[set][k] < jointCount) m += s.weights[set][k] * joints[s.joints[set][k]], total += s.weights[set][k];
                if (total > 0.0f) x = glm::vec3(m * glm::vec4(x, 1.0f));
            }
            b.min = glm::min(b.min, x);
            b.max = glm::max(b.max, x);
        }
        r.worldBounds = b.min.x <= b.max.x ? transformBounds(b, r.model) : transformBounds(grown, r.model);
        return;
    }
    if (!skin) {
        r.worldBounds = transformBounds(grown, r.model);
        return;
    }
    // The union of each joint's share of the mesh (grown by the morph), moved by that joint, and the rest box of the
    // vertices no joint weighs.
    asset::Bounds b{glm::vec3(1e30f), glm::vec3(-1e30f)};
    const glm::vec3 low = grown.min - r.mesh->bounds.min, high = grown.max - r.mesh->bounds.max;
    const glm::mat4& placement = instance.placement;
    for (std::size_t j = 0; j < jointCount && j < skin->jointBounds.size(); ++j) {
        if (skin->jointBounds[j].min.x > skin->jointBounds[j].max.x) continue;
        const asset::Bounds moved = transformBounds({skin->jointBounds[j].min + low, skin->jointBounds[j].max + high}, placement * joints[j]);
        b.min = glm::min(b.min, moved.min);
        b.max = glm::max(b.max, moved.max);
    }
    if (skin->unweightedBounds.min.x <= skin->unweightedBounds.max.x) {
        const asset::Bounds rest = transformBounds({skin->unweightedBounds.min + low, skin->unweightedBounds.max + high}, placement);
        b.min = glm::min(b.min, rest.min);
        b.max = glm::max(b.max, rest.max);
    }
    r.worldBounds = b.min.x <= b.max.x ? b : transformBounds(grown, placement);
}

}  // namespace tessera::render
