#include "tessera/effect/material_layout.hpp"

namespace tessera::effect {

using namespace describe;  // the descriptions this module builds from

namespace {

int roundUp(int value, int multiple) { return (value + multiple - 1) / multiple * multiple; }

// std140 (GL 4.5 spec section 7.6.2.2): base alignment and size of one value.
struct Std140 {
    int alignment;
    int size;
};

Std140 scalarLayout(ParamType type) {
    switch (type) {
        case ParamType::Float:
        case ParamType::Int:
        case ParamType::Bool: return {4, 4};
        case ParamType::Vec2: return {8, 8};
        case ParamType::Vec3:
        case ParamType::Color: return {16, 12};
        case ParamType::Vec4: return {16, 16};
        case ParamType::Mat4: return {16, 64};  // four vec4 columns
        case ParamType::Texture2D:
        case ParamType::TextureCube: return {0, 0};
    }
    return {0, 0};
}

}  // namespace

const char* glslType(ParamType type) {
    switch (type) {
        case ParamType::Float: return "float";
        case ParamType::Int: return "int";
        case ParamType::Bool: return "bool";
        case ParamType::Vec2: return "vec2";
        case ParamType::Vec3:
        case ParamType::Color: return "vec3";
        case ParamType::Vec4: return "vec4";
        case ParamType::Mat4: return "mat4";
        case ParamType::Texture2D: return "sampler2D";
        case ParamType::TextureCube: return "samplerCube";
    }
    return "float";
}

const BlockMember* MaterialLayout::member(const std::string& name) const {
    for (const BlockMember& m : members)
        if (m.name == name) return &m;
    return nullptr;
}

MaterialLayout materialLayout(const EffectDesc& effect) {
    MaterialLayout layout;
    int offset = 0;
    for (std::size_t i = 0; i < effect.parameters.size(); ++i) {
        const ParameterDesc& p = effect.parameters[i];
        if (isTexture(p.type) || !p.define.empty()) continue;
        const Std140 one = scalarLayout(p.type);
        BlockMember m{p.name, p.type, p.arraySize, 0, 0, p.type == ParamType::Mat4 ? 16 : 0, static_cast<int>(i)};
        if (p.arraySize > 0) {
            // Arrays: every element aligned (and strided) like a vec4.
            m.arrayStride = roundUp(one.size, 16);
            m.offset = roundUp(offset, 16);
            offset = m.offset + m.arrayStride * p.arraySize;
        } else {
            m.offset = roundUp(offset, one.alignment);
            offset = m.offset + one.size;
        }
        layout.members.push_back(m);
    }
    layout.size = roundUp(offset, 16);
    return layout;
}

std::string materialBlockSource(const MaterialLayout& layout) {
    if (layout.members.empty()) return {};
    std::string out = "layout(std140) uniform Material {\n";
    for (const BlockMember& m : layout.members) {
        out += "    layout(offset = " + std::to_string(m.offset) + ") " + glslType(m.type) + " " + m.name;
        if (m.arraySize > 0) out += "[" + std::to_string(m.arraySize) + "]";
        out += ";\n";
    }
    return out + "};";
}

}  // namespace tessera::effect
