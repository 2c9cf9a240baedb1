#pragma once
// Reading values out of a glTF document's JSON without throwing: a missing key, a wrong type or a non-finite number
// gives the fallback. Shared by the document readers (gltf_document.cpp, gltf_instances.cpp).
#include <cmath>
#include <cstdint>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace tessera::asset::detail::json {

using Json = nlohmann::json;

inline float number(const Json& object, const char* key, float fallback) {
    if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return fallback;
    const double v = object[key].get<double>();
    return std::isfinite(v) ? static_cast<float>(v) : fallback;
}

template <int N>
glm::vec<N, float> numbers(const Json& object, const char* key, glm::vec<N, float> fallback) {
    if (!object.is_object() || !object.contains(key) || !object[key].is_array() || object[key].size() != N) return fallback;
    glm::vec<N, float> out = fallback;
    for (int i = 0; i < N; ++i) {
        const Json& v = object[key][static_cast<std::size_t>(i)];
        if (!v.is_number() || !std::isfinite(v.get<double>())) return fallback;
        out[i] = static_cast<float>(v.get<double>());
    }
    return out;
}

inline int integer(const Json& object, const char* key, int fallback) {
    if (!object.is_object() || !object.contains(key) || !object[key].is_number_integer()) return fallback;
    const auto v = object[key].get<std::int64_t>();
    return v < 0 || v > 1'000'000'000 ? fallback : static_cast<int>(v);
}

inline std::string text(const Json& object, const char* key) {
    if (!object.is_object() || !object.contains(key) || !object[key].is_string()) return {};
    return object[key].get<std::string>();
}

inline const Json& child(const Json& object, const char* key) {
    static const Json kNull;
    if (!object.is_object() || !object.contains(key)) return kNull;
    return object[key];
}

inline const Json& element(const Json& root, const char* array, int index) {
    static const Json kNull;
    const Json& a = child(root, array);
    if (!a.is_array() || index < 0 || static_cast<std::size_t>(index) >= a.size()) return kNull;
    return a[static_cast<std::size_t>(index)];
}

}  // namespace tessera::asset::detail::json
