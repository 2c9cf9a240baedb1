#include "tessera/asset/model_data.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace tessera::asset {

glm::mat4 ModelNode::local() const {
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

std::vector<glm::mat4> worldTransforms(const std::vector<ModelNode>& nodes) {
    std::vector<glm::mat4> world(nodes.size(), glm::mat4(1.0f));
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const int parent = nodes[i].parent;
        world[i] = parent >= 0 && static_cast<std::size_t>(parent) < i ? world[static_cast<std::size_t>(parent)] * nodes[i].local()
                                                                       : nodes[i].local();
    }
    return world;
}

std::vector<glm::mat4> ModelData::worldTransforms() const { return asset::worldTransforms(nodes); }

Bounds ModelData::bounds() const {
    Bounds out{glm::vec3(1e30f), glm::vec3(-1e30f)};
    const std::vector<glm::mat4> world = worldTransforms();
    for (std::size_t n = 0; n < nodes.size(); ++n)
        for (int m : nodes[n].meshes) {
            if (m < 0 || static_cast<std::size_t>(m) >= meshes.size() || meshes[static_cast<std::size_t>(m)].vertices.empty()) continue;
            const Bounds b = meshes[static_cast<std::size_t>(m)].bounds();
            for (int c = 0; c < 8; ++c) {
                const glm::vec3 corner{(c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z};
                const glm::vec3 p = glm::vec3(world[n] * glm::vec4(corner, 1.0f));
                out.min = glm::min(out.min, p);
                out.max = glm::max(out.max, p);
            }
        }
    return out;
}

std::vector<MeshData> ModelData::flattened(std::vector<int>& materials) const {
    std::vector<MeshData> out;
    materials.clear();
    const std::vector<glm::mat4> world = worldTransforms();
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        const glm::mat3 linear(world[n]);
        const glm::mat3 normal = glm::transpose(glm::inverse(linear));
        for (int m : nodes[n].meshes) {
            if (m < 0 || static_cast<std::size_t>(m) >= meshes.size() || meshes[static_cast<std::size_t>(m)].indices.empty()) continue;
            MeshData mesh = meshes[static_cast<std::size_t>(m)];
            for (Vertex& v : mesh.vertices) {
                v.position = glm::vec3(world[n] * glm::vec4(v.position, 1.0f));
                v.normal = glm::normalize(normal * v.normal);
                v.tangent = glm::normalize(linear * v.tangent);
                v.bitangent = glm::normalize(linear * v.bitangent);
            }
            if (glm::determinant(linear) < 0.0f)  // a mirroring node: keep triangles front-facing
                for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
            out.push_back(std::move(mesh));
            materials.push_back(static_cast<std::size_t>(m) < meshMaterial.size() ? meshMaterial[static_cast<std::size_t>(m)] : -1);
        }
    }
    return out;
}

void sampleAnimation(const ModelAnimation& animation, float seconds, std::vector<ModelNode>& nodes) {
    const float t = animation.duration > 0.0f ? std::fmod(std::max(0.0f, seconds), animation.duration) : 0.0f;
    for (const AnimationChannel& c : animation.channels) {
        if (c.node < 0 || static_cast<std::size_t>(c.node) >= nodes.size() || c.times.empty()) continue;
        // The last key at or before t, and how far towards the next one t is.
        std::size_t prev = 0;
        std::size_t next = 0;
        if (t >= c.times.back()) {
            prev = next = c.times.size() - 1;
        } else if (t > c.times.front()) {
            next = static_cast<std::size_t>(std::upper_bound(c.times.begin(), c.times.end(), t) - c.times.begin());
            prev = next - 1;
        }
        const float span = c.times[next] - c.times[prev];
        const float f = c.step || span <= 0.0f ? 0.0f : std::clamp((t - c.times[prev]) / span, 0.0f, 1.0f);
        ModelNode& node = nodes[static_cast<std::size_t>(c.node)];
        const glm::vec4 a = c.values[prev];
        const glm::vec4 b = c.values[next];
        switch (c.property) {
            case AnimationChannel::Property::Translation: node.translation = glm::mix(glm::vec3(a), glm::vec3(b), f); break;
            case AnimationChannel::Property::Scale: node.scale = glm::mix(glm::vec3(a), glm::vec3(b), f); break;
            case AnimationChannel::Property::Rotation:
                node.rotation = glm::normalize(glm::slerp(glm::quat(a.w, a.x, a.y, a.z), glm::quat(b.w, b.x, b.y, b.z), f));
                break;
        }
    }
}

}  // namespace tessera::asset
