#include "tessera/ui/light_editor.hpp"

#include <imgui.h>

#include <glm/glm.hpp>

namespace tessera::ui {

bool editLight(describe::Light& light, float convertedBias) {
    bool changed = false;
    int type = static_cast<int>(light.type);
    // ImGui's item list: the enum's names, each ended by a NUL.
    static const std::string kTypes = [] {
        std::string items;
        for (const std::string& name : enumNameList<describe::LightType>()) items += name + '\0';
        return items;
    }();
    if (ImGui::Combo("type", &type, kTypes.c_str())) {
        light.type = static_cast<describe::LightType>(type);
        changed = true;
    }
    changed = ImGui::ColorEdit3("colour", &light.color.x, ImGuiColorEditFlags_Float) || changed;
    changed = ImGui::DragFloat("power", &light.power, 0.05f, 0.0f, 1000.0f) || changed;
    if (light.type != describe::LightType::Directional) {
        changed = ImGui::DragFloat3("position", &light.position.x, 0.05f) || changed;
        changed = ImGui::DragFloat3("attenuation", &light.attenuation.x, 0.005f, 0.0f, 10.0f) || changed;
        changed = ImGui::DragFloat("range", &light.range, 0.1f, 0.1f, 1000.0f) || changed;
    }
    if (light.type != describe::LightType::Point && ImGui::DragFloat3("direction", &light.direction.x, 0.01f, -1.0f, 1.0f)) {
        if (glm::length(light.direction) < 1e-4f) light.direction = {0.0f, -1.0f, 0.0f};  // a zero vector has no direction
        changed = true;
    }
    if (light.type == describe::LightType::Spot) {
        changed = ImGui::SliderFloat("inner angle", &light.innerAngleDegrees, 1.0f, light.outerAngleDegrees) || changed;
        changed = ImGui::SliderFloat("outer angle", &light.outerAngleDegrees, light.innerAngleDegrees, 179.0f) || changed;
    }
    changed = ImGui::Checkbox("shadow", &light.shadow.enabled) || changed;
    if (light.shadow.enabled) {
        if (light.shadow.legacyBias >= 0.0f) {
            ImGui::TextDisabled("old 'bias' %.5f (light-space depth) in use", light.shadow.legacyBias);
            if (ImGui::Button("use depth bias in metres")) {
                light.shadow.depthBias = convertedBias;  // the same shadow, now in metres
                light.shadow.legacyBias = -1.0f;
                changed = true;
            }
        } else {
            changed = ImGui::DragFloat("depth bias (m)", &light.shadow.depthBias, 0.0005f, 0.0f, 10.0f, "%.4f") || changed;
        }
        changed = ImGui::DragFloat("normal bias (texels)", &light.shadow.normalBias, 0.05f, 0.0f, 8.0f, "%.2f") || changed;
        changed = ImGui::DragFloat("slope bias", &light.shadow.slopeBias, 0.05f, 0.0f, 16.0f, "%.2f") || changed;
        changed = ImGui::SliderInt("pcf radius", &light.shadow.pcfRadius, 0, 4) || changed;
    }
    return changed;
}

float convertedDepthBias(const render::Renderer& renderer, std::size_t index) {
    float converted = renderer.scene().desc().lights[index].shadow.depthBias;
    for (const render::ShadowSlot& s : renderer.scene().shadows().slots())
        if (s.lightIndex == static_cast<int>(index)) converted = s.depthBias;
    return converted;
}

}  // namespace tessera::ui
