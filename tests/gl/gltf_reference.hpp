#pragma once
// A minimal glTF reader for tests: the JSON and the bytes of its buffers (a .glb's binary chunk, .bin files,
// data URIs), and float accessors. Independent of the engine's importer (which goes through Assimp), so the
// tests can compare what the engine draws with what the file says.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

namespace tessera::testing {

struct GltfFile {
    nlohmann::json json;
    std::vector<std::string> buffers;

    static GltfFile load(const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        GltfFile f;
        std::string binary;
        if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
            std::uint32_t jsonBytes = 0;
            std::memcpy(&jsonBytes, bytes.data() + 12, 4);
            f.json = nlohmann::json::parse(bytes.substr(20, jsonBytes));
            const std::size_t next = 20 + jsonBytes;
            std::uint32_t binBytes = 0;
            if (next + 8 <= bytes.size()) std::memcpy(&binBytes, bytes.data() + next, 4);
            binary = bytes.substr(next + 8, binBytes);
        } else {
            f.json = nlohmann::json::parse(bytes);
        }
        const std::filesystem::path folder = std::filesystem::path(path).parent_path();
        for (const auto& b : f.json["buffers"]) {
            if (!b.contains("uri")) {
                f.buffers.push_back(binary);
                continue;
            }
            std::ifstream file(folder / b["uri"].get<std::string>(), std::ios::binary);
            f.buffers.emplace_back((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        }
        return f;
    }

    // Accessor `index` as floats (FLOAT components only), `components` per element.
    [[nodiscard]] std::vector<float> floats(int index) const {
        const auto& a = json["accessors"][static_cast<std::size_t>(index)];
        const auto& v = json["bufferViews"][a["bufferView"].get<std::size_t>()];
        const std::string type = a["type"];
        const int components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
        const std::size_t count = a["count"];
        const std::size_t stride = v.value("byteStride", std::size_t(components * 4));
        const std::size_t offset = v.value("byteOffset", std::size_t(0)) + a.value("byteOffset", std::size_t(0));
        const std::string& buffer = buffers[v["buffer"].get<std::size_t>()];
        std::vector<float> out(count * static_cast<std::size_t>(components));
        for (std::size_t i = 0; i < count; ++i) std::memcpy(&out[i * components], buffer.data() + offset + i * stride, components * 4);
        return out;
    }

    // A node's local TRS as a matrix (translation * rotation * scale, or its `matrix`).
    [[nodiscard]] glm::dmat4 local(int node) const {
        const auto& n = json["nodes"][static_cast<std::size_t>(node)];
        if (n.contains("matrix")) {
            glm::dmat4 m;
            for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = n["matrix"][static_cast<std::size_t>(i)].get<double>();
            return m;
        }
        glm::dvec3 t(0.0), s(1.0);
        glm::dquat r(1.0, 0.0, 0.0, 0.0);
        if (n.contains("translation")) t = {n["translation"][0].get<double>(), n["translation"][1].get<double>(), n["translation"][2].get<double>()};
        if (n.contains("scale")) s = {n["scale"][0].get<double>(), n["scale"][1].get<double>(), n["scale"][2].get<double>()};
        if (n.contains("rotation")) r = glm::dquat(n["rotation"][3].get<double>(), n["rotation"][0].get<double>(), n["rotation"][1].get<double>(), n["rotation"][2].get<double>());
        glm::dmat4 m(1.0);
        m[3] = glm::dvec4(t, 1.0);
        return m * glm::dmat4(glm::mat4_cast(r)) * glm::dmat4(glm::dmat3(s.x, 0, 0, 0, s.y, 0, 0, 0, s.z));
    }
    // The world transform of `node` (its parents found by searching the children lists).
    [[nodiscard]] glm::dmat4 world(int node) const {
        for (std::size_t p = 0; p < json["nodes"].size(); ++p)
            for (const auto& c : json["nodes"][p].value("children", nlohmann::json::array()))
                if (c.get<int>() == node) return world(static_cast<int>(p)) * local(node);
        return local(node);
    }
    [[nodiscard]] int node(const std::string& name) const {
        for (std::size_t i = 0; i < json["nodes"].size(); ++i)
            if (json["nodes"][i].value("name", "") == name) return static_cast<int>(i);
        return -1;
    }
};

}  // namespace tessera::testing
