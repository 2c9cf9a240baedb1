#pragma once
// One glTF buffer being written by the generators (lantern.cpp, animation_assets.cpp): data appended 4-byte aligned,
// a buffer view and an accessor per piece, then embedded as a base64 data URI (finish) or kept for a .glb.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tessera/asset/mesh_data.hpp"
#include "tessera/gen_assets/model_writers.hpp"

namespace tessera::gen_assets {

struct GltfBuffer {
    using Json = nlohmann::ordered_json;
    std::vector<std::uint8_t> bytes;
    Json views = Json::array();
    Json accessors = Json::array();

    void align() {
        while (bytes.size() % 4 != 0) bytes.push_back(0);
    }
    // `size` bytes as an accessor of `count` elements; returns its index.
    int add(const void* data, std::size_t size, const std::string& type, int componentType, std::size_t count, Json extra = Json::object()) {
        align();
        const std::size_t offset = bytes.size();
        bytes.resize(offset + size);
        std::memcpy(bytes.data() + offset, data, size);
        views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
        Json accessor = {{"bufferView", views.size() - 1}, {"componentType", componentType}, {"count", count}, {"type", type}};
        accessor.update(extra);
        accessors.push_back(accessor);
        return static_cast<int>(accessors.size() - 1);
    }
    template <typename T>
    int add(const std::vector<T>& data, const char* type, int componentType, std::size_t count, Json extra = Json::object()) {
        return add(data.data(), data.size() * sizeof(T), type, componentType, count, std::move(extra));
    }
    // Positions (VEC3 floats, a mesh's or a morph target's) with the min and max glTF requires of every POSITION accessor.
    int positions(const std::vector<float>& xyz) {
        Json low = Json::array(), high = Json::array();
        for (std::size_t c = 0; c < 3; ++c) {
            float lo = xyz.empty() ? 0.0f : xyz[c], hi = lo;
            for (std::size_t i = c; i < xyz.size(); i += 3) lo = std::min(lo, xyz[i]), hi = std::max(hi, xyz[i]);
            low.push_back(lo);
            high.push_back(hi);
        }
        return add(xyz, "VEC3", 5126, xyz.size() / 3, {{"min", low}, {"max", high}});
    }
    // Key times (with the min and max glTF requires of an animation input).
    int times(const std::vector<float>& t) { return add(t, "SCALAR", 5126, t.size(), {{"min", {t.front()}}, {"max", {t.back()}}}); }
    // A mesh's attributes (positions with min/max, normals, uv with glTF's v down) and 16-bit indices, as a
    // primitive without a material; meshes may share it.
    Json primitive(const asset::MeshData& mesh) {
        std::vector<float> xyz, normals, uvs;
        for (const asset::Vertex& v : mesh.vertices) {
            xyz.insert(xyz.end(), {v.position.x, v.position.y, v.position.z});
            normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
            uvs.insert(uvs.end(), {v.uv.x, 1.0f - v.uv.y});
        }
        std::vector<std::uint16_t> indices(mesh.indices.begin(), mesh.indices.end());
        const std::size_t n = mesh.vertices.size();
        const int i = add(indices, "SCALAR", 5123, indices.size());
        const int p = positions(xyz);
        const int nn = add(normals, "VEC3", 5126, n);
        const int t = add(uvs, "VEC2", 5126, n);
        return {{"attributes", {{"POSITION", p}, {"NORMAL", nn}, {"TEXCOORD_0", t}}}, {"indices", i}};
    }
    // Accessors, views and the buffer as a data URI into `gltf`.
    void finish(Json& gltf) const {
        gltf["accessors"] = accessors;
        gltf["bufferViews"] = views;
        gltf["buffers"] = Json::array({{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64Encode(bytes)}}});
    }
};

}  // namespace tessera::gen_assets
