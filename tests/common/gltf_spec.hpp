#pragma once
// An independent glTF 2.0 animation and skinning evaluator for tests, in double precision, written from the spec
// (glTF 2.0 sections 3.7.3 and 3.11, Appendix C) without the engine's code: it reads the document's JSON and its
// data-URI buffer itself. Handles what the generated and sample test files use: tightly packed or strided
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
        for (const auto& b : doc["buffers"]) buffers.push_back(decode(b["uri"].get<std::string>()));
    }

    nlohmann::json doc;
    std::vector<std::string> buffers;

    // Accessor elements as doubles (normalised integers mapped to [0, 1]).
    [[nodiscard]] std::vector<double> floats(int index) const {
        const auto& a = doc["accessors"][static_cast<std::size_t>(index)];
        const auto& v = doc["bufferViews"][a["bufferView"].get<std::size_t>()];
        const std::string type = a["type"];
        const int width = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
        const int ct = a["componentType"];
        const std::size_t size = ct == 5126 ? 4 : ct == 5123 ? 2 : 1;
        const std::size_t stride = v.value("byteStride", 0) > 0 ? v["byteStride"].get<std::size_t>() : size * static_cast<std::size_t>(width);
        const std::size_t start = v.value("byteOffset", std::size_t{0}) + a.value("byteOffset", std::size_t{0});
        const std::string& bytes = buffers[v["buffer"].get<std::size_t>()];
        const bool normalized = a.value("normalized", false);
        std::vector<double> out;
        for (std::size_t i = 0; i < a["count"].get<std::size_t>(); ++i)
            for (int c = 0; c < width; ++c) {
                const char* p = bytes.data() + start + i * stride + static_cast<std::size_t>(c) * size;
                double x = 0;
                if (ct == 5126) { float f; std::memcpy(&f, p, 4); x = f; }
                else if (ct == 5123) { std::uint16_t u; std::memcpy(&u, p, 2); x = normalized ? u / 65535.0 : u; }
                else { const auto u = static_cast<std::uint8_t>(*p); x = normalized ? u / 255.0 : u; }
                out.push_back(x);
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

    // The skinned positions of primitive 0 of node n's mesh (skin of node n) at time t, in the model's space.
    [[nodiscard]] std::vector<glm::dvec3> skinned(int n, int a, double t) const {
        const auto& node = doc["nodes"][static_cast<std::size_t>(n)];
        const auto& skin = doc["skins"][node["skin"].get<std::size_t>()];
        const auto& attributes = doc["meshes"][node["mesh"].get<std::size_t>()]["primitives"][0]["attributes"];
        const std::vector<double> ibm = floats(skin["inverseBindMatrices"]);
        std::vector<glm::dmat4> joints;
        for (std::size_t j = 0; j < skin["joints"].size(); ++j)
            joints.push_back(global(skin["joints"][j].get<int>(), a, t) * glm::make_mat4(ibm.data() + 16 * j));
        const std::vector<double> p = floats(attributes["POSITION"]);
        std::vector<std::vector<double>> js, ws;
        for (int set = 0; attributes.contains("JOINTS_" + std::to_string(set)); ++set) {
            js.push_back(floats(attributes["JOINTS_" + std::to_string(set)]));
            ws.push_back(floats(attributes["WEIGHTS_" + std::to_string(set)]));
        }
        std::vector<glm::dvec3> out;
        for (std::size_t v = 0; v * 3 < p.size(); ++v) {
            glm::dmat4 m(0.0);
            for (std::size_t s = 0; s < js.size(); ++s)
                for (std::size_t i = 0; i < 4; ++i) m += ws[s][v * 4 + i] * joints[static_cast<std::size_t>(js[s][v * 4 + i])];
            out.push_back(glm::dvec3(m * glm::dvec4(p[v * 3], p[v * 3 + 1], p[v * 3 + 2], 1.0)));
        }
        return out;
    }

    [[nodiscard]] int nodeNamed(const std::string& name) const {
        for (std::size_t i = 0; i < doc["nodes"].size(); ++i)
            if (doc["nodes"][i].value("name", "") == name) return static_cast<int>(i);
        return -1;
    }

private:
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
