#include "tessera/asset/model_data.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace tessera::asset {

glm::mat4 ModelNode::local() const {
    // T * R * S composed directly (the rotation's columns scaled, the translation as the last column): posing a crowd
    // builds thousands a frame.
    glm::mat4 m = glm::mat4_cast(rotation);
    m[0] *= scale.x;
    m[1] *= scale.y;
    m[2] *= scale.z;
    m[3] = glm::vec4(translation, 1.0f);
    return m;
}

std::vector<glm::mat4> worldTransforms(const std::vector<ModelNode>& nodes) {
    std::vector<glm::mat4> world;
    worldTransforms(nodes, world);
    return world;
}

void worldTransforms(const std::vector<ModelNode>& nodes, std::vector<glm::mat4>& world) {
    world.resize(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const int parent = nodes[i].parent;
        world[i] = parent >= 0 && static_cast<std::size_t>(parent) < i ? world[static_cast<std::size_t>(parent)] * nodes[i].local()
                                                                       : nodes[i].local();
    }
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

void AnimationChannel::sample(float seconds, float* out) const {
    const auto w = static_cast<std::size_t>(width);
    const bool cubic = interpolation == Interpolation::CubicSpline;
    const std::size_t group = cubic ? 3 * w : w;  // floats per key
    // A CUBICSPLINE key is (in-tangent, value, out-tangent): its value is the middle third.
    auto value = [&](std::size_t key) { return values.data() + key * group + (cubic ? w : 0); };
    if (times.empty() || values.size() < times.size() * group) {
        std::fill(out, out + w, 0.0f);
        return;
    }
    std::size_t prev = 0;
    std::size_t next = 0;
    if (seconds >= times.back()) {
        prev = next = times.size() - 1;
    } else if (seconds > times.front()) {
        next = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), seconds) - times.begin());
        prev = next - 1;
    }
    const float span = times[next] - times[prev];
    if (prev == next || span <= 0.0f || interpolation == Interpolation::Step) {
        std::copy(value(prev), value(prev) + w, out);
        if (property == Property::Rotation) {
            const glm::quat q = glm::normalize(glm::quat(out[3], out[0], out[1], out[2]));
            out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
        }
        return;
    }
    const float t = std::clamp((seconds - times[prev]) / span, 0.0f, 1.0f);
    if (cubic) {
        // Hermite: v_k, its out-tangent b_k and the next key's in-tangent a_k+1 scaled by the key interval.
        const float t2 = t * t, t3 = t2 * t;
        const float h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
        const float* v0 = value(prev);
        const float* v1 = value(next);
        const float* b0 = values.data() + prev * group + 2 * w;
        const float* a1 = values.data() + next * group;
        for (std::size_t i = 0; i < w; ++i) out[i] = h00 * v0[i] + h10 * span * b0[i] + h01 * v1[i] + h11 * span * a1[i];
        if (property == Property::Rotation) {
            const glm::quat q = glm::normalize(glm::quat(out[3], out[0], out[1], out[2]));
            out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
        }
        return;
    }
    const float* a = value(prev);
    const float* b = value(next);
    if (property == Property::Rotation) {
        // Spherical along the shorter arc: glm::slerp's formula, the interval's angle computed once where prepared.
        glm::quat qa(a[3], a[0], a[1], a[2]);
        glm::quat qb(b[3], b[0], b[1], b[2]);
        if (glm::dot(qa, qb) < 0.0f) qb = -qb;
        glm::quat q;
        if (prev < arcs.size() && arcs[prev].w != 0.0f) {
            // Prepared (keys normalised in place): sin((1-t)a) = sin(a) cos(ta) - cos(a) sin(ta), so one sine and cosine.
            const glm::vec4& arc = arcs[prev];
            const float s = std::sin(t * arc.x), c = std::cos(t * arc.x);
            q = ((arc.y * c - arc.z * s) * qa + s * qb) * arc.w;
        } else {
            q = glm::slerp(glm::normalize(qa), glm::normalize(qb), t);
        }
        q = glm::normalize(q);
        out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
        return;
    }
    for (std::size_t i = 0; i < w; ++i) out[i] = a[i] + (b[i] - a[i]) * t;
}

void AnimationChannel::prepare() {
    arcs.clear();
    if (property != Property::Rotation || interpolation != Interpolation::Linear || width != 4 || values.size() < times.size() * 4) return;
    // The keys normalised once (glTF's rotations are unit quaternions; sample() normalised them every time).
    for (std::size_t k = 0; k < times.size(); ++k) {
        float* v = values.data() + k * 4;
        const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        if (!(length > 0.0f) || !std::isfinite(length)) return;  // left as read: sample() handles them as before
    }
    for (std::size_t k = 0; k < times.size(); ++k) {
        float* v = values.data() + k * 4;
        const glm::quat q = glm::normalize(glm::quat(v[3], v[0], v[1], v[2]));
        v[0] = q.x, v[1] = q.y, v[2] = q.z, v[3] = q.w;
    }
    arcs.resize(times.size() > 1 ? times.size() - 1 : 0, glm::vec4(0.0f));
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        const float* a = values.data() + k * 4;
        const float* b = a + 4;
        const float cosine = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
        // Nearly equal keys (glm::slerp's own threshold) stay with glm::slerp, which interpolates them linearly (w = 0).
        if (!std::isfinite(cosine) || cosine > 1.0f - glm::epsilon<float>()) continue;
        const float angle = std::acos(cosine);
        arcs[k] = {angle, std::sin(angle), std::cos(angle), 1.0f / std::sin(angle)};
    }
}

void sampleAnimation(const ModelAnimation& animation, float seconds, std::vector<ModelNode>& nodes) {
    sampleAnimationAt(animation, animationTime(animation, seconds, 1.0f, 0.0f, true), nodes);
}

float animationTime(const ModelAnimation& animation, float sceneSeconds, float speed, float offset, bool loop) {
    const float t = offset + speed * sceneSeconds;
    if (!(animation.duration > 0.0f) || !std::isfinite(t)) return 0.0f;
    if (!loop) return std::clamp(t, 0.0f, animation.duration);
    const float wrapped = std::fmod(t, animation.duration);
    return wrapped < 0.0f ? wrapped + animation.duration : wrapped;
}

void blendPoses(const std::vector<std::pair<const std::vector<ModelNode>*, float>>& poses, std::vector<ModelNode>& out) {
    float total = 0.0f;
    for (const auto& [pose, w] : poses) total += std::max(0.0f, w);
    if (poses.empty()) return;
    if (total <= 0.0f) {
        out = *poses.front().first;
        return;
    }
    for (std::size_t n = 0; n < out.size(); ++n) {
        ModelNode& node = out[n];
        glm::vec3 translation(0.0f), scale(0.0f);
        glm::quat rotation(0.0f, 0.0f, 0.0f, 0.0f);
        std::vector<float> weights;
        const glm::quat reference = (*poses.front().first)[n].rotation;
        for (const auto& [pose, w] : poses) {
            const float share = std::max(0.0f, w) / total;
            const ModelNode& from = (*pose)[n];
            translation += share * from.translation;
            scale += share * from.scale;
            const glm::quat q = glm::dot(from.rotation, reference) < 0.0f ? -from.rotation : from.rotation;
            rotation = glm::quat(rotation.w + share * q.w, rotation.x + share * q.x, rotation.y + share * q.y, rotation.z + share * q.z);
            if (weights.size() < from.weights.size()) weights.resize(from.weights.size(), 0.0f);
            for (std::size_t i = 0; i < from.weights.size(); ++i) weights[i] += share * from.weights[i];
        }
        // Visible where the poses that show it weigh at least half.
        float shown = 0.0f;
        for (const auto& [pose, w] : poses)
            if ((*pose)[n].visible) shown += std::max(0.0f, w) / total;
        node.visible = shown >= 0.5f;
        node.translation = translation;
        node.scale = scale;
        node.rotation = glm::dot(rotation, rotation) > 1e-12f ? glm::normalize(rotation) : reference;
        node.weights = std::move(weights);
    }
}

void sampleAnimationAt(const ModelAnimation& animation, float t, std::vector<ModelNode>& nodes) {
    for (const AnimationChannel& c : animation.channels) {
        if (c.node < 0 || static_cast<std::size_t>(c.node) >= nodes.size() || c.times.empty() || c.width <= 0) continue;
        ModelNode& node = nodes[static_cast<std::size_t>(c.node)];
        if (c.property == AnimationChannel::Property::Weights) {  // straight into the node's weights (no allocation once sized)
            node.weights.resize(static_cast<std::size_t>(c.width));
            c.sample(t, node.weights.data());
            continue;
        }
        float value[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        if (c.width > 4) continue;  // the import gives translation and scale 3 floats, rotation 4
        c.sample(t, value);
        switch (c.property) {
            case AnimationChannel::Property::Translation: node.translation = {value[0], value[1], value[2]}; break;
            case AnimationChannel::Property::Scale: node.scale = {value[0], value[1], value[2]}; break;
            case AnimationChannel::Property::Rotation: node.rotation = glm::quat(value[3], value[0], value[1], value[2]); break;
            case AnimationChannel::Property::Visible: node.visible = value[0] >= 0.5f; break;  // booleans key 0 and 1 (STEP)
            case AnimationChannel::Property::Weights:
            case AnimationChannel::Property::Pointer: break;
        }
    }
}

void skinMatrices(const ModelSkin& skin, const std::vector<glm::mat4>& world, std::vector<glm::mat4>& out) {
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        const int node = skin.joints[j];
        const glm::mat4 joint = node >= 0 && static_cast<std::size_t>(node) < world.size() ? world[static_cast<std::size_t>(node)] : glm::mat4(1.0f);
        out.push_back(joint * (j < skin.inverseBind.size() ? skin.inverseBind[j] : glm::mat4(1.0f)));
    }
}

}  // namespace tessera::asset
