#include "tessera/ui/parameter_inspector.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace tessera::ui {

namespace {

using describe::ParamType;
using describe::ParameterDesc;
using describe::UiHint;

constexpr float kStackedBelow = 330.0f;  // content width (at UI scale 1) under which names go above their widgets
constexpr float kMinWidgetWidth = 140.0f;  // a slider or colour edit narrower than this is not worth keeping beside its name

// Drag speed: about 1/200 of the declared range per pixel, or a small fixed step for unbounded values.
float dragSpeed(const ParameterDesc& p) { return p.hasRange ? std::max(1e-4f, (p.rangeMax - p.rangeMin) / 200.0f) : 0.01f; }

bool editFloats(const ParameterDesc& p, const char* label, float* v, int n) {
    const bool slider = p.hasRange && p.ui != UiHint::Drag;
    if (slider) return ImGui::SliderScalarN(label, ImGuiDataType_Float, v, n, &p.rangeMin, &p.rangeMax, "%.3f");
    const float lo = p.hasRange ? p.rangeMin : 0.0f;
    const float hi = p.hasRange ? p.rangeMax : 0.0f;  // 0, 0: unbounded
    return ImGui::DragScalarN(label, ImGuiDataType_Float, v, n, dragSpeed(p), p.hasRange ? &lo : nullptr, p.hasRange ? &hi : nullptr, "%.3f",
                              p.hasRange ? ImGuiSliderFlags_AlwaysClamp : 0);
}

// One element of a parameter (the whole value for non-arrays): `v` holds paramComponents(p.type) floats.
bool editElement(const ParameterDesc& p, const char* label, float* v) {
    switch (p.type) {
        case ParamType::Bool: {
            bool b = v[0] != 0.0f;
            if (!ImGui::Checkbox(label, &b)) return false;
            v[0] = b ? 1.0f : 0.0f;
            return true;
        }
        case ParamType::Int: {
            int i = static_cast<int>(v[0]);
            const bool changed = p.hasRange && p.ui != UiHint::Drag
                                     ? ImGui::SliderInt(label, &i, static_cast<int>(p.rangeMin), static_cast<int>(p.rangeMax))
                                     : ImGui::DragInt(label, &i, 0.1f, p.hasRange ? static_cast<int>(p.rangeMin) : 0,
                                                      p.hasRange ? static_cast<int>(p.rangeMax) : 0);  // 0, 0: unbounded
            if (changed) v[0] = static_cast<float>(i);
            return changed;
        }
        case ParamType::Float:
            if (p.ui == UiHint::Checkbox) {
                bool b = v[0] != 0.0f;
                if (!ImGui::Checkbox(label, &b)) return false;
                v[0] = b ? 1.0f : 0.0f;
                return true;
            }
            return editFloats(p, label, v, 1);
        case ParamType::Color: return ImGui::ColorEdit3(label, v, ImGuiColorEditFlags_Float);
        case ParamType::Vec3:
            if (p.ui == UiHint::Color) return ImGui::ColorEdit3(label, v, ImGuiColorEditFlags_Float);
            return editFloats(p, label, v, 3);
        case ParamType::Vec4:
            if (p.ui == UiHint::Color) return ImGui::ColorEdit4(label, v, ImGuiColorEditFlags_Float);
            return editFloats(p, label, v, 4);
        case ParamType::Vec2: return editFloats(p, label, v, 2);
        case ParamType::Mat4: {
            bool changed = false;
            for (int row = 0; row < 4; ++row) {
                ImGui::PushID(row);
                changed = ImGui::DragFloat4(row == 0 ? label : "", v + row * 4, 0.01f) || changed;
                ImGui::PopID();
            }
            return changed;
        }
        case ParamType::Texture2D:
        case ParamType::TextureCube: return false;
    }
    return false;
}

void tooltip(const ParameterDesc& p) {
    if (!ImGui::IsItemHovered()) return;
    std::string text = std::string(describe::paramTypeKey(p.type));
    if (p.arraySize > 0) text += "[" + std::to_string(p.arraySize) + "]";
    if (p.hasRange) text += " in [" + std::to_string(p.rangeMin) + ", " + std::to_string(p.rangeMax) + "]";
    if (!p.define.empty()) text += "\ncompile-time switch " + p.define + " (recompiles on change)";
    if (!p.description.empty()) text += "\n" + p.description;
    ImGui::SetTooltip("%s", text.c_str());
}

}  // namespace

void sameLineIfFits(const char* next, float extra) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = ImGui::CalcTextSize(next).x + style.FramePadding.x * 2.0f + extra;
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right) ImGui::SameLine();
}

std::string ignoredBecause(const effect::Material& material, const describe::ParameterDesc& p) {
    if (p.ignoredWhen.empty()) return {};
    const std::vector<float> gate = material.value(p.ignoredWhen);
    return !gate.empty() && gate[0] != 0.0f ? "ignored: " + p.ignoredWhen + " is on" : std::string();
}

std::vector<std::string> inspectParameters(effect::Material& material) {
    std::vector<std::string> changed;
    for (const ParameterDesc& p : material.effect().desc().parameters) {
        if (p.ui == UiHint::Hidden || describe::isTexture(p.type)) continue;
        std::vector<float> value = material.value(p.name);
        const std::size_t components = describe::paramComponents(p.type);
        if (components == 0 || value.size() < components) continue;
        ImGui::PushID(p.name.c_str());
        bool edited = false;
        if (p.arraySize > 0) {
            const std::string header = p.name + " [" + std::to_string(p.arraySize) + "]";
            const bool open = ImGui::TreeNode(header.c_str());
            tooltip(p);
            if (open) {
                for (std::size_t e = 0; e * components < value.size(); ++e) {
                    const std::string label = "[" + std::to_string(e) + "]";
                    ImGui::PushID(static_cast<int>(e));
                    edited = editElement(p, label.c_str(), value.data() + e * components) || edited;
                    ImGui::PopID();
                }
                ImGui::TreePop();
            }
        } else {
            // A value the shader does not read now (a map replaces it) stays editable, dimmed, with the reason.
            const std::string ignored = ignoredBecause(material, p);
            if (!ignored.empty()) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, ImGui::GetStyle().Alpha * 0.5f);
            // In a narrow panel (a small window) the name goes on its own line above a full-width widget, so
            // neither is cut off; checkboxes keep theirs beside them.
            // Otherwise the widget is as wide as leaves its whole name beside it (issue #38 defect 10: the default
            // width cut "clearcoatRoughnessFactor" to "clearcoatRoughn"), or the name goes above it.
            const bool checkbox = p.type == ParamType::Bool || (p.type == ParamType::Float && p.ui == UiHint::Checkbox);
            const float scale = ImGui::GetIO().FontGlobalScale;
            const float avail = ImGui::GetContentRegionAvail().x;
            const float labelWidth = ImGui::CalcTextSize(p.name.c_str()).x + ImGui::GetStyle().ItemInnerSpacing.x;
            const bool stacked = !checkbox && (avail < kStackedBelow * scale || avail - labelWidth < kMinWidgetWidth * scale);
            std::string label = p.name;
            if (stacked) {
                ImGui::TextUnformatted(p.name.c_str());
                ImGui::SetNextItemWidth(-1.0f);
                label = "##" + p.name;
            } else if (!checkbox) {
                ImGui::SetNextItemWidth(std::min(avail - labelWidth, std::max(kMinWidgetWidth * scale, avail * 0.65f)));
            }
            edited = editElement(p, label.c_str(), value.data());
            tooltip(p);
            if (!ignored.empty()) {
                ImGui::PopStyleVar();
                ImGui::TextDisabled("  %s", ignored.c_str());
            }
        }
        if (edited && material.set(p.name, value)) changed.push_back(p.name);
        ImGui::PopID();
    }
    return changed;
}

std::string inspectTextures(const effect::Material& material, const effect::TextureCache& textures, float previewSize) {
    std::string hovered;
    for (const ParameterDesc& p : material.effect().desc().parameters) {
        if (!describe::isTexture(p.type)) continue;
        const std::string& path = material.texturePath(p.name);
        int radius = 0;  // the smoothed copy the material draws with, as Material chooses it
        if (!p.smoothEnabled.empty() && !material.value(p.smoothEnabled).empty() && material.value(p.smoothEnabled)[0] != 0.0f &&
            !material.value(p.smoothRadius).empty())
            radius = static_cast<int>(material.value(p.smoothRadius)[0]);
        const gl::Texture* texture = textures.find(path, p.srgb, radius);
        if (!texture) texture = textures.find("missing", false);
        if (texture && texture->target() == GL_TEXTURE_2D) {
            // GL's first row is the image's bottom: flip v so the preview reads like the file.
            ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture->id())), ImVec2(previewSize, previewSize),
                         ImVec2(0, 1), ImVec2(1, 0));
            ImGui::SameLine();
        }
        ImGui::BeginGroup();
        ImGui::TextUnformatted(p.name.c_str());
        ImGui::TextDisabled("%s", path.c_str());
        if (texture) ImGui::TextDisabled("%dx%d%s", texture->width(), texture->height(), p.srgb ? " sRGB" : "");
        ImGui::EndGroup();
        // The whole row (preview and text): a file dropped there while the mouse is over it goes into this slot.
        if (p.type == ParamType::Texture2D && ImGui::IsMouseHoveringRect(ImVec2(ImGui::GetWindowPos().x, ImGui::GetItemRectMin().y),
                                                                     ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowWidth(), ImGui::GetItemRectMax().y)))
            hovered = p.name;
    }
    return hovered;
}

}  // namespace tessera::ui
