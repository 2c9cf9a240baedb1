#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tessera/ui/parameter_inspector.hpp"
#include "tessera/ui/reload_view.hpp"

namespace tessera::game {

namespace {
constexpr float kSideWidth = 370.0f;  // at UI scale 1, on a window wide enough
constexpr float kMargin = 8.0f;

// The library key a material is stored under (inspector edits are kept by key).
std::string keyOf(const effect::Library& library, const effect::Material* material) {
    for (const auto& [key, m] : library.materials())
        if (m.get() == material) return key;
    return {};
}

// Materials the scene draws with, in object order, each once.
std::vector<std::string> sceneMaterials(render::Renderer& renderer, const effect::Library& library) {
    std::vector<std::string> keys;
    for (const render::RenderObject& o : renderer.objects()) {
        const std::string key = keyOf(library, o.material);
        if (!key.empty() && std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
    return keys;
}

bool header(const char* label) {
    ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
    return ImGui::CollapsingHeader(label);
}
}  // namespace

void Panels::draw(render::HotReloader& reloader, CameraController* camera, const ui::FrameStats& stats, ViewSettings& view, int width,
                  int height) {
    render::Renderer* renderer = reloader.renderer();
    effect::Library* library = reloader.library();
    // Side panels grow with the UI scale, and leave the view its middle on a small window (640x360).
    mSideWidth = std::min(kSideWidth * ImGui::GetIO().FontGlobalScale, 0.32f * static_cast<float>(width));
    if (renderer && library && camera) {
        // The material panel follows the outliner's selection.
        if (const int selected = mSceneEditor.selectedObject(); selected != mFollowed) {
            mFollowed = selected;
            for (const render::RenderObject& r : renderer->objects())
                if (r.object == selected) {
                    if (const std::string key = keyOf(*library, r.material); !key.empty()) mSelected = key;
                    break;
                }
        }
        sceneWindow(*renderer, *library, *camera, stats, view, height);
        outlinerWindow(*renderer, height);
        materialWindow(reloader, *renderer, *library, width, height);
    }
    if (!reloader.problems().empty() || !renderer) reloadWindow(reloader, width, height);
}

void Panels::outlinerWindow(render::Renderer& renderer, int height) {
    // The left column's lower part: the scene's things, the selection's inspector, undo and save.
    const float top = std::floor(static_cast<float>(height) * 0.45f);
    ImGui::SetNextWindowPos(ImVec2(kMargin, top + kMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(mSideWidth, static_cast<float>(height) - top - 2.0f * kMargin), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Outliner")) mSceneEditor.draw(renderer.scene().camera);
    ImGui::End();
}

void Panels::sceneWindow(render::Renderer& renderer, effect::Library& library, CameraController& camera, const ui::FrameStats& stats,
                         ViewSettings& view, int height) {
    ImGui::SetNextWindowPos(ImVec2(kMargin, kMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(mSideWidth, std::floor(static_cast<float>(height) * 0.45f) - kMargin), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Scene")) return ImGui::End();
    ImGui::TextDisabled("%s", renderer.scene().path.c_str());
    if (header("Frame")) {
        ImGui::Checkbox("wireframe", &view.wireframe);
        ImGui::SameLine();
        ImGui::Checkbox("vsync", &view.vsync);
        ImGui::SameLine();
        ImGui::Checkbox("GPU timers", &view.timing);
        stats.draw(renderer.timings());
        // What each pass drew of the scene's objects (culling and instancing at work).
        if (ImGui::BeginTable("objects", 5, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
            for (const char* column : {"pass", "wanted", "culled", "drawn", "draws"}) ImGui::TableSetupColumn(column);
            ImGui::TableHeadersRow();
            for (const auto& c : renderer.counters()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(c.pass.c_str());
                for (int v : {c.candidates, c.culled, c.drawn, c.draws}) {
                    ImGui::TableNextColumn();
                    ImGui::Text("%d", v);
                }
            }
            ImGui::EndTable();
        }
        // How the lights were found (clustered or the reference loop) and who got a shadow map; the cluster
        // counters are a few frames old (read back without a stall).
        bool clustered = renderer.clusteredLighting();
        if (renderer.lightClusters().ready() && ImGui::Checkbox("clustered lighting", &clustered)) renderer.setClusteredLighting(clustered);
        ImGui::TextWrapped("%s", renderer.lightReport(false).str().c_str());
    }
    if (header("Camera")) {
        const glm::vec3 p = camera.position();
        ImGui::Text("position %.2f %.2f %.2f   yaw %.0f  pitch %.0f", p.x, p.y, p.z, camera.yawDegrees(), camera.pitchDegrees());
        float speed = camera.speed();
        if (ImGui::SliderFloat("speed m/s", &speed, 0.1f, 500.0f, "%.1f", ImGuiSliderFlags_Logarithmic)) camera.setSpeed(speed);
        ImGui::SliderFloat("fov", &renderer.scene().camera.fovDegrees, 10.0f, 120.0f, "%.0f deg");
        float focus = camera.focusDistance();
        if (ImGui::SliderFloat("focus m", &focus, 0.1f, 200.0f, "%.1f", ImGuiSliderFlags_Logarithmic)) camera.setFocusDistance(focus);
        ImGui::TextDisabled("right mouse: look   WASD/QE: move   Shift: fast   wheel: speed");
        ImGui::TextDisabled("Ctrl+Z / Ctrl+Shift+Z: undo / redo   Ctrl+S: save scene   F12: screenshot");
    }
    postSection(renderer, library);
    ImGui::End();
}

void Panels::postSection(render::Renderer& renderer, effect::Library& library) {
    if (!header("Post")) return;
    const auto& passes = renderer.pipeline().passes;
    for (std::size_t i = 0; i < renderer.postMaterials().size() && i < passes.size(); ++i) {
        effect::Material* material = renderer.postMaterials()[i];
        if (!material) continue;
        ImGui::PushID(static_cast<int>(i));
        const std::string name = passes[i].name.empty() ? "post " + std::to_string(i) : passes[i].name;
        if (ImGui::TreeNode("pass", "%s  (%s)", name.c_str(), passes[i].effect.c_str())) {
            const auto changed = ui::inspectParameters(*material);
            if (!changed.empty()) mEdits.record(keyOf(library, material), *material, changed);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    ImGui::TextDisabled("post values live in the pipeline file: edits here are not saved");
}

void Panels::materialWindow(render::HotReloader& reloader, render::Renderer& renderer, effect::Library& library, int width, int height) {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(width) - mSideWidth - kMargin, kMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(mSideWidth, static_cast<float>(height) - 2.0f * kMargin), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Material")) return ImGui::End();
    const std::vector<std::string> keys = sceneMaterials(renderer, library);
    if (keys.empty()) {
        ImGui::TextDisabled("the scene has no materials");
        return ImGui::End();
    }
    if (std::find(keys.begin(), keys.end(), mSelected) == keys.end()) mSelected = keys.front();
    if (ImGui::BeginCombo("material", mSelected.c_str())) {
        for (const std::string& key : keys) {
            const std::size_t edits = mEdits.count(key);
            const std::string label = key + (edits ? "  *" : "");
            if (ImGui::Selectable(label.c_str(), key == mSelected)) mSelected = key;
        }
        ImGui::EndCombo();
    }
    effect::Material& material = *library.materials().at(mSelected);
    ImGui::TextDisabled("effect %s", material.effect().path().c_str());
    materialActions(mSelected, library);
    ImGui::Separator();
    const auto changed = ui::inspectParameters(material);
    if (!changed.empty()) mEdits.record(mSelected, material, changed);
    for (const std::string& name : changed)
        if (const describe::ParameterDesc* p = material.effect().desc().parameter(name); p && !p->define.empty())
            reloader.report("switch " + name + " of " + mSelected, material.switchDiagnostics());
    if (ImGui::CollapsingHeader("Textures", ImGuiTreeNodeFlags_DefaultOpen)) ui::inspectTextures(material, library.textures());
    ImGui::End();
}

void Panels::materialActions(const std::string& key, effect::Library& library) {
    const std::size_t edits = mEdits.count(key);
    if (!ui::MaterialEdits::saveable(key)) {
        ImGui::TextDisabled("derived from a model: edits are live only");
        return;
    }
    ImGui::BeginDisabled(edits == 0);
    if (ImGui::Button("Save to file")) {
        const Diagnostics d = mEdits.save(key, library);
        mMessageIsError = d.hasErrors();
        mMessage = d.hasErrors() ? d.str() : "saved " + std::to_string(edits) + " value(s) into " + key;
    }
    ImGui::SameLine();
    if (ImGui::Button("Revert")) {
        mEdits.forget(key);
        const Diagnostics d = library.reloadMaterial(key);
        mMessageIsError = d.hasErrors();
        mMessage = d.hasErrors() ? d.str() : "reverted to " + key;
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled(edits ? "%zu unsaved" : "no unsaved edits", edits);
    if (!mMessage.empty()) ImGui::TextColored(mMessageIsError ? ImVec4(1, 0.45f, 0.4f, 1) : ImVec4(0.55f, 0.9f, 0.55f, 1), "%s", mMessage.c_str());
}

void Panels::reloadWindow(const render::HotReloader& reloader, int width, int height) {
    const float w = static_cast<float>(width) - 2.0f * (mSideWidth + 2.0f * kMargin);
    ImGui::SetNextWindowPos(ImVec2(mSideWidth + 2.0f * kMargin, static_cast<float>(height) * 0.62f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(std::max(320.0f, w), static_cast<float>(height) * 0.38f - kMargin), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Hot reload")) ui::drawReloadStatus(reloader);
    ImGui::End();
}

}  // namespace tessera::game
