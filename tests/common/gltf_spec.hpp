#pragma once
// An independent glTF 2.0 animation and skinning evaluator for tests, in double precision, written from the spec
// (glTF 2.0 sections 3.7.3 and 3.11, Appendix C) without the engine's code: it reads the document's JSON and its
// buffers itself (data URIs, or files beside the document). Handles what the generated and sample test files use: tightly packed or strided
// accessors of float, unsigned byte and unsigned short (normalised or not), TRS nodes and matrices.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

namespace tessera::test {

class GltfSpec {
public:
    explicit GltfSpec(const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        doc = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
        const std::string folder = path.find('/') == std::string::npos ? std::string() : path.substr(0, path.rfind('/') + 1);
        for (const auto& b : doc["buffers"]) {
            const std::string uri = b["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0) {
                buffers.push_back(decode(uri));
            } else {
                std::ifstream file(folder + uri, std::ios::binary);
                buffers.push_back(std::string(std::istreambuf_iterator<char>(file), {}));
            }
        }
    }

    nlohmann::json doc;
    std::vector<std::string> buffers;

    // Accessor elements as doubles (normalised integers mapped to [0, 1]).
    [[nodiscard]] std::vector<double> floats(int index) const {
        const auto& a = doc["accessors"][static_cast<std::size_t>(index)];
        const std::string type = a["type"];
        const int width = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
        const std::size_t count = a["count"].get<std::size_t>();
        const int ct = a["componentType"].get<int>();
        const bool normalized = a.value("normalized", false);
        std::vector<double> out(count * static_cast<std::size_t>(width), 0.0);  // no bufferView: zeros
        if (a.contains("bufferView"))
            read(a["bufferView"].get<std::size_t>(), a.value("byteOffset", 0), count, width, ct, normalized, out.data());
        if (a.contains("sparse")) {  // substitutions at listed elements
            const auto& sparse = a["sparse"];
            const std::size_t n = sparse["count"].get<std::size_t>();
            std::vector<double> at(n), values(n * static_cast<std::size_t>(width));
            read(sparse["indices"]["bufferView"].get<std::size_t>(), sparse["indices"].value("byteOffset", 0), n, 1, sparse["indices"]["componentType"].get<int>(), false, at.data());
            read(sparse["values"]["bufferView"].get<std::size_t>(), sparse["values"].value("byteOffset", 0), n, width, ct, normalized, values.data());
            for (std::size_t i = 0; i < n; ++i)
                for (int c = 0; c < width; ++c)
                    out[static_cast<std::size_t>(at[i]) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)] = values[i * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)];
        }
        return out;
    }

    // Channel `c` of animation `a` at time t (clamped to its keys), as the spec's Appendix C states.
    [[nodiscard]] std::vector<double> sample(int a, int c, double t) const {
        const auto& anim = doc["animations"][static_cast<std::size_t>(a)];
        const auto& channel = anim["channels"][static_cast<std::size_t>(c)];
        const auto& sampler = anim["samplers"][channel["sampler"].get<std::size_t>()];
        const std::string mode = sampler.value("interpolation", "LINEAR");
        const std::string path = channel["target"]["path"];
        const std::vector<double> times = floats(sampler["input"]);
        const std::vector<double> values = floats(sampler["output"]);
        const std::size_t keys = times.size();
        const std::size_t per = mode == "CUBICSPLINE" ? 3 : 1;
        const std::size_t w = values.size() / keys / per;
        auto value = [&](std::size_t k, std::size_t part) {  // part: 0 in-tangent, 1 value, 2 out-tangent (cubic)
            const std::size_t at = (k * per + (per == 3 ? part : 0)) * w;
            return std::vector<double>(values.begin() + static_cast<std::ptrdiff_t>(at), values.begin() + static_cast<std::ptrdiff_t>(at + w));
        };
        if (t <= times.front()) return normalizedIf(path, value(0, 1));
        if (t >= times.back()) return normalizedIf(path, value(keys - 1, 1));
        std::size_t k = 0;
        while (!(t >= times[k] && t < times[k + 1])) ++k;
        const double td = times[k + 1] - times[k];
        const double u = (t - times[k]) / td;
        if (mode == "STEP") return normalizedIf(path, value(k, 1));
        std::vector<double> out(w);
        if (mode == "LINEAR") {
            const std::vector<double> a0 = value(k, 1), b0 = value(k + 1, 1);
            if (path == "rotation") {
                std::vector<double> b1 = b0;
                double d = 0;
                for (std::size_t i = 0; i < 4; ++i) d += a0[i] * b0[i];
                if (d < 0) {
                    for (double& x : b1) x = -x;
                    d = -d;
                }
                const double theta = std::acos(std::min(1.0, d));
                const double s = std::sin(theta);
                const double wa = s < 1e-12 ? 1 - u : std::sin((1 - u) * theta) / s;
                const double wb = s < 1e-12 ? u : std::sin(u * theta) / s;
                for (std::size_t i = 0; i < 4; ++i) out[i] = wa * a0[i] + wb * b1[i];
                return normalizedIf(path, out);
            }
            for (std::size_t i = 0; i < w; ++i) out[i] = a0[i] + (b0[i] - a0[i]) * u;
            return out;
        }
        const double u2 = u * u, u3 = u2 * u;
        const std::vector<double> vk = value(k, 1), bk = value(k, 2), vk1 = value(k + 1, 1), ak1 = value(k + 1, 0);
        for (std::size_t i = 0; i < w; ++i)
            out[i] = (2 * u3 - 3 * u2 + 1) * vk[i] + td * (u3 - 2 * u2 + u) * bk[i] + (-2 * u3 + 3 * u2) * vk1[i] + td * (u3 - u2) * ak1[i];
        return normalizedIf(path, out);
    }

    // Node n's local matrix with animation `a` (-1: none) at time t.
    [[nodiscard]] glm::dmat4 local(int n, int a, double t) const {
        const auto& node = doc["nodes"][static_cast<std::size_t>(n)];
        if (node.contains("matrix")) {
            std::vector<double> m = node["matrix"].get<std::vector<double>>();
            return glm::make_mat4(m.data());
        }
        std::vector<double> tr = node.value("translation", std::vector<double>{0, 0, 0});
        std::vector<double> ro = node.value("rotation", std::vector<double>{0, 0, 0, 1});
        std::vector<double> sc = node.value("scale", std::vector<double>{1, 1, 1});
        if (a >= 0) {
            const auto& channels = doc["animations"][static_cast<std::size_t>(a)]["channels"];
            for (std::size_t c = 0; c < channels.size(); ++c) {
                if (channels[c]["target"].value("node", -1) != n) continue;
                const std::string path = channels[c]["target"]["path"];
                if (path == "translation") tr = sample(a, static_cast<int>(c), t);
                if (path == "rotation") ro = sample(a, static_cast<int>(c), t);
                if (path == "scale") sc = sample(a, static_cast<int>(c), t);
            }
        }
        const glm::dquat q(ro[3], ro[0], ro[1], ro[2]);
        return glm::translate(glm::dmat4(1.0), glm::dvec3(tr[0], tr[1], tr[2])) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), glm::dvec3(sc[0], sc[1], sc[2]));
    }

    // Node n's global matrix (the product down from its scene root).
    [[nodiscard]] glm::dmat4 global(int n, int a, double t) const {
        glm::dmat4 m = local(n, a, t);
        for (int p = parent(n); p >= 0; p = parent(p)) m = local(p, a, t) * m;
        return m;
    }

    [[nodiscard]] int parent(int n) const {
        for (std::size_t i = 0; i < doc["nodes"].size(); ++i)
            for (const auto& c : doc["nodes"][i].value("children", nlohmann::json::array()))
                if (c.get<int>() == n) return static_cast<int>(i);
        return -1;
    }

    // Node n's skin's joint matrices at time t: global(joint) * inverse bind matrix (glTF 2.0, 3.7.3.3).
    [[nodiscard]] std::vector<glm::dmat4> jointMatrices(int n, int a, double t) const {
        const auto& skin = doc["skins"][doc["nodes"][static_cast<std::size_t>(n)]["skin"].get<std::size_t>()];
        const std::vector<double> ibm = floats(skin["inverseBindMatrices"]);
        std::vector<glm::dmat4> joints;
        for (std::size_t j = 0; j < skin["joints"].size(); ++j)
            joints.push_back(global(skin["joints"][j].get<int>(), a, t) * glm::make_mat4(ibm.data() + 16 * j));
        return joints;
    }

    // Per vertex of primitive 0 of node n's mesh, the weighted sum of its joints' matrices at time t (every JOINTS_n set).
    [[nodiscard]] std::vector<glm::dmat4> blendedJoints(int n, int a, double t) const {
        const auto& node = doc["nodes"][static_cast<std::size_t>(n)];
        const auto& attributes = doc["meshes"][node["mesh"].get<std::size_t>()]["primitives"][0]["attributes"];
        const std::vector<glm::dmat4> joints = jointMatrices(n, a, t);
        std::vector<std::vector<double>> js, ws;
        for (int set = 0; attributes.contains("JOINTS_" + std::to_string(set)); ++set) {
            js.push_back(floats(attributes["JOINTS_" + std::to_string(set)]));
            ws.push_back(floats(attributes["WEIGHTS_" + std::to_string(set)]));
        }
        std::vector<glm::dmat4> out(js.empty() ? 0 : js[0].size() / 4, glm::dmat4(0.0));
        for (std::size_t v = 0; v < out.size(); ++v)
            for (std::size_t s = 0; s < js.size(); ++s)
                for (std::size_t i = 0; i < 4; ++i) out[v] += ws[s][v * 4 + i] * joints[static_cast<std::size_t>(js[s][v * 4 + i])];
        return out;
    }

    // The skinned positions of primitive 0 of node n's mesh (skin of node n) at time t, in the model's space: morph
    // targets first, then the joints (glTF 2.0, 3.7.3.3).
    [[nodiscard]] std::vector<glm::dvec3> skinned(int n, int a, double t) const {
        const std::vector<glm::dmat4> m = blendedJoints(n, a, t);
        std::vector<glm::dvec3> out = morphed(n, a, t);
        for (std::size_t v = 0; v < out.size() && v < m.size(); ++v) out[v] = glm::dvec3(m[v] * glm::dvec4(out[v], 1.0));
        return out;
    }

    // Node n's morph weights with animation `a` (-1: none) at time t: the animated ones, else the node's, else its mesh's.
    [[nodiscard]] std::vector<double> weights(int n, int a, double t) const {
        const auto& node = doc["nodes"][static_cast<std::size_t>(n)];
        if (a >= 0) {
            const auto& channels = doc["animations"][static_cast<std::size_t>(a)]["channels"];
            for (std::size_t c = 0; c < channels.size(); ++c)
                if (channels[c]["target"].value("node", -1) == n && channels[c]["target"]["path"] == "weights") return sample(a, static_cast<int>(c), t);
        }
        if (node.contains("weights")) return node["weights"].get<std::vector<double>>();
        const auto& mesh = doc["meshes"][node["mesh"].get<std::size_t>()];
        if (!mesh["primitives"][0].contains("targets")) return {};
        if (mesh.contains("weights")) return mesh["weights"].get<std::vector<double>>();
        return std::vector<double>(mesh["primitives"][0].value("targets", nlohmann::json::array()).size(), 0.0);
    }

    // The posed triangles of node n in the model's space: skinned where the node has a skin, else morphed and placed
    // by the node's global transform.
    [[nodiscard]] std::vector<glm::dvec3> posed(int n, int a, double t) const {
        if (doc["nodes"][static_cast<std::size_t>(n)].contains("skin")) return skinned(n, a, t);
        std::vector<glm::dvec3> out = morphed(n, a, t);
        const glm::dmat4 m = global(n, a, t);
        for (glm::dvec3& p : out) p = glm::dvec3(m * glm::dvec4(p, 1.0));
        return out;
    }
    [[nodiscard]] std::vector<int> indices(int n) const {
        const auto& primitive = doc["meshes"][doc["nodes"][static_cast<std::size_t>(n)]["mesh"].get<std::size_t>()]["primitives"][0];
        std::vector<int> out;
        if (primitive.contains("indices"))
            for (double i : floats(primitive["indices"])) out.push_back(static_cast<int>(i));
        else
            for (std::size_t i = 0; i < doc["accessors"][primitive["attributes"]["POSITION"].get<std::size_t>()]["count"].get<std::size_t>(); ++i)
                out.push_back(static_cast<int>(i));
        return out;
    }

    // Primitive 0 of node n's mesh with its morph targets weighted (in the mesh's space): `attribute` POSITION,
    // NORMAL (normalised) or TANGENT (xyz, normalised).
    [[nodiscard]] std::vector<glm::dvec3> morphed(int n, int a, double t, const std::string& attribute = "POSITION") const {
        const auto& primitive = doc["meshes"][doc["nodes"][static_cast<std::size_t>(n)]["mesh"].get<std::size_t>()]["primitives"][0];
        const std::vector<double> base = floats(primitive["attributes"][attribute]);
        const std::size_t width = attribute == "TANGENT" ? 4 : 3;
        std::vector<glm::dvec3> out;
        for (std::size_t v = 0; v * width < base.size(); ++v) out.emplace_back(base[v * width], base[v * width + 1], base[v * width + 2]);
        const std::vector<double> w = weights(n, a, t);
        const auto& targets = primitive.value("targets", nlohmann::json::array());
        for (std::size_t k = 0; k < targets.size() && k < w.size(); ++k) {
            if (!targets[k].contains(attribute)) continue;
            const std::vector<double> d = floats(targets[k][attribute]);
            for (std::size_t v = 0; v < out.size(); ++v) out[v] += w[k] * glm::dvec3(d[v * 3], d[v * 3 + 1], d[v * 3 + 2]);
        }
        if (attribute != "POSITION")
            for (glm::dvec3& x : out) x = glm::normalize(x);
        return out;
    }

    // The skinned normals of primitive 0 of node n at time t (morphed first), normalised: the blended joint matrix's
    // inverse transpose applied to each normal.
    [[nodiscard]] std::vector<glm::dvec3> skinnedNormals(int n, int a, double t) const {
        const std::vector<glm::dmat4> m = blendedJoints(n, a, t);
        std::vector<glm::dvec3> out = morphed(n, a, t, "NORMAL");
        for (std::size_t v = 0; v < out.size() && v < m.size(); ++v) out[v] = glm::normalize(glm::transpose(glm::inverse(glm::dmat3(m[v]))) * out[v]);
        return out;
    }

    [[nodiscard]] int nodeNamed(const std::string& name) const {
        for (std::size_t i = 0; i < doc["nodes"].size(); ++i)
            if (doc["nodes"][i].value("name", "") == name) return static_cast<int>(i);
        return -1;
    }

private:
    void read(std::size_t view, int byteOffset, std::size_t count, int width, int ct, bool normalized, double* out) const {
        const auto& v = doc["bufferViews"][view];
        const std::size_t size = ct == 5126 || ct == 5125 ? 4 : ct == 5123 ? 2 : 1;
        const std::size_t stride = v.value("byteStride", 0) > 0 ? v["byteStride"].get<std::size_t>() : size * static_cast<std::size_t>(width);
        const std::size_t start = static_cast<std::size_t>(v.value("byteOffset", 0)) + static_cast<std::size_t>(byteOffset);
        const std::string& bytes = buffers[v["buffer"].get<std::size_t>()];
        for (std::size_t i = 0; i < count; ++i)
            for (int c = 0; c < width; ++c) {
                const char* p = bytes.data() + start + i * stride + static_cast<std::size_t>(c) * size;
                double x = 0;
                if (ct == 5126) { float f; std::memcpy(&f, p, 4); x = f; }
                else if (ct == 5125) { std::uint32_t u; std::memcpy(&u, p, 4); x = u; }
                else if (ct == 5123) { std::uint16_t u; std::memcpy(&u, p, 2); x = normalized ? u / 65535.0 : u; }
                else { const auto u = static_cast<std::uint8_t>(*p); x = normalized ? u / 255.0 : u; }
                out[i * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)] = x;
            }
    }
    static std::vector<double> normalizedIf(const std::string& path, std::vector<double> v) {
        if (path != "rotation") return v;
        const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        for (double& x : v) x /= l;
        return v;
    }
    static std::string decode(const std::string& uri) {
        const std::string payload = uri.substr(uri.find(',') + 1);
        std::string out;
        unsigned bits = 0;
        int count = 0;
        for (char c : payload) {
            const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
            const char* at = std::strchr(table, c);
            if (!at || c == '\0') continue;
            bits = (bits << 6) | static_cast<unsigned>(at - table);
            count += 6;
            if (count >= 8) {
                count -= 8;
                out += static_cast<char>((bits >> count) & 0xFF);
            }
        }
        return out;
    }
};

}  // namespace tessera::test
