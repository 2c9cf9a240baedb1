#include "panels.hpp"

#include <imgui.h>

#include "tessera/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

#include "tessera/editor/pipeline_save.hpp"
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

// Materials the scene draws with, in object order, each once (a deformed copy as its base).
std::vector<std::string> sceneMaterials(render::Renderer& renderer, const effect::Library& library) {
    std::vector<std::string> keys;
    for (const render::RenderObject& o : renderer.scene().objects()) {
        std::string key = keyOf(library, o.material);
        // A skinned or morphed copy is listed as the material it was made from (edits reach every copy).
        if (const std::string base = effect::Library::baseKey(key); base != key && library.materials().count(base)) key = base;
        if (!key.empty() && std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
    return keys;
}

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// What the material list shows for a library key: a glTF model's own material by the model's file and the
// material's name, an .obj's by its base material and texture, a pipeline pass's by the pass, a file by its path.
std::string displayName(const std::string& key, render::Renderer& renderer) {
    if (const auto at = key.find("#gltf:"); at != std::string::npos) {
        const std::string file = key.substr(0, at);
        const int index = std::atoi(key.substr(key.rfind(':') + 1).c_str());
        const asset::ModelData* model = nullptr;
        for (const render::ModelInstance& m : renderer.scene().models())
            if (m.data && m.data->path == file) model = m.data.get();
        return ui::modelMaterialLabel(file, model, index);
    }
    if (const auto at = key.find("#model:"); at != std::string::npos) {
        const std::string color = key.substr(at + 7, key.find('|', at) - at - 7);
        return key.substr(0, at) + " + " + (color.empty() ? std::string("a model's maps") : fileName(color));
    }
    if (const auto at = key.find('#'); at != std::string::npos) {
        const auto pass = static_cast<std::size_t>(std::atoi(key.substr(at + 1).c_str()));
        const auto& passes = renderer.frame().pipeline().passes;
        if (pass < passes.size()) return "pass '" + passes[pass].name + "' of " + fileName(key.substr(0, at));
    }
    return ui::shortMaterialName(key);
}

bool header(const char* label) {
    ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
    return ImGui::CollapsingHeader(label);
}
}  // namespace

void Panels::draw(render::HotReloader& reloader, editor::ViewCamera* camera, const ui::FrameStats& stats, ViewSettings& view, int width,
                  int height) {
    render::Renderer* renderer = reloader.renderer();
    effect::Library* library = reloader.library();
    // Side panels grow with the UI scale, and leave the view its middle on a small window (640x360).
    mSideWidth = std::min(kSideWidth * ImGui::GetIO().FontGlobalScale, 0.32f * static_cast<float>(width));
    if (renderer && library && camera) {
        // The material panel follows the outliner's selection.
        if (const int selected = mSceneEditor.selectedObject(); selected != mFollowed) {
            mFollowed = selected;
            for (const render::RenderObject& r : renderer->scene().objects())
                if (r.object == selected && r.debugView < 0) {
                    if (const std::string key = keyOf(*library, r.material); !key.empty()) mSelected = key;
                    break;
                }
        }
        sceneWindow(reloader, *renderer, *library, *camera, stats, view, height);
        outlinerWindow(*renderer, height);
        materialWindow(reloader, *renderer, *library, width, height);
        timelineWindow(*renderer, view.playback, width, height);
    }
    if (!reloader.problems().empty() || !renderer) reloadWindow(reloader, width, height);
}

void Panels::outlinerWindow(render::Renderer& renderer, int height) {
    // The left column's lower part: the scene's things, the selection's inspector, undo and save.
    const float top = std::floor(static_cast<float>(height) * 0.45f);
    ImGui::SetNextWindowPos(ImVec2(kMargin, top + kMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(mSideWidth, static_cast<float>(height) - top - 2.0f * kMargin), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Outliner")) mSceneEditor.draw(renderer.scene().desc().camera);
    ImGui::End();
}

void Panels::sceneWindow(render::HotReloader& reloader, render::Renderer& renderer, effect::Library& library, editor::ViewCamera& camera, const ui::FrameStats& stats,
                         ViewSettings& view, int height) {
    ImGui::SetNextWindowPos(ImVec2(kMargin, kMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(mSideWidth, std::floor(static_cast<float>(height) * 0.45f) - kMargin), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Scene")) return ImGui::End();
    ImGui::TextDisabled("%s", renderer.scene().desc().path.c_str());
    if (header("Frame")) {
        ImGui::Checkbox("wireframe", &view.wireframe);
        ImGui::SameLine();
        ImGui::Checkbox("vsync", &view.vsync);
        ImGui::SameLine();
        ImGui::Checkbox("GPU timers", &view.timing);
        stats.draw(renderer.frame().timings());
        // What each pass drew of the scene's objects (culling and instancing at work).
        if (ImGui::BeginTable("objects", 6, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
            for (const char* column : {"pass", "wanted", "culled", "drawn", "draws", "triangles"}) ImGui::TableSetupColumn(column);
            ImGui::TableHeadersRow();
            for (const auto& c : renderer.frame().counters()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(c.pass.c_str());
                for (int v : {c.candidates, c.culled, c.drawn, c.draws}) {
                    ImGui::TableNextColumn();
                    ImGui::Text("%d", v);
                }
                ImGui::TableNextColumn();
                ImGui::Text("%lld", c.triangles);
            }
            ImGui::EndTable();
        }
        // How the lights were found (clustered or the reference loop) and who got a shadow map; the cluster
        // counters are a few frames old (read back without a stall).
        bool clustered = renderer.frame().clusteredLighting();
        if (renderer.frame().lightClusters().ready() && ImGui::Checkbox("clustered lighting", &clustered)) renderer.frame().setClusteredLighting(clustered);
        ImGui::TextWrapped("%s", renderer.lightReport(false).str().c_str());
    }
    if (header("Camera")) {
        const glm::vec3 p = camera.position();
        ImGui::Text("position %.2f %.2f %.2f   yaw %.0f  pitch %.0f", p.x, p.y, p.z, camera.yawDegrees(), camera.pitchDegrees());
        float speed = camera.speed();
        if (ImGui::SliderFloat("speed m/s", &speed, 0.1f, 500.0f, "%.1f", ImGuiSliderFlags_Logarithmic)) camera.setSpeed(speed);
        describe::Camera lens = renderer.scene().desc().camera;
        bool lensChanged = ImGui::SliderFloat("fov", &lens.fovDegrees, 10.0f, 120.0f, "%.0f deg");
        float focus = camera.focusDistance();
        if (ImGui::SliderFloat("focus m", &focus, 0.1f, 200.0f, "%.1f", ImGuiSliderFlags_Logarithmic)) camera.setFocusDistance(focus);
        if (lens.focusRange <= 0.0f) {
            lensChanged = ImGui::SliderFloat("aperture f/", &lens.aperture, 0.5f, 22.0f, "%.1f", ImGuiSliderFlags_Logarithmic) || lensChanged;
            ImGui::TextDisabled("lens %.0f mm on a %.0f mm high sensor", lens.focalLengthMm(), lens.sensorHeight);
        }
        if (lensChanged) renderer.scene().setCamera(lens);
        ImGui::TextDisabled("right mouse: look   WASD/QE: move   Shift: fast   wheel: speed");
        ImGui::TextDisabled("Ctrl+Z / Ctrl+Shift+Z: undo / redo   Ctrl+S: save scene   F12: screenshot (Shift: with panels)");
    }
    pipelineSection(reloader, renderer, library, view);
    ImGui::End();
}

std::vector<std::string> Panels::inspectWithUndo(render::HotReloader& reloader, const std::string& key, effect::Material& material,
                                                 const std::string& label, const std::string& document) {
    std::map<std::string, std::vector<float>> before;
    for (const describe::ParameterDesc& p : material.effect().desc().parameters)
        if (!describe::isTexture(p.type)) before[p.name] = material.value(p.name);
    const std::vector<std::string> changed = ui::inspectParameters(material);
    if (effect::Library* library = reloader.library())
        for (effect::Material* copy : library->deformedCopies(key))
            for (const std::string& name : changed) copy->set(name, material.value(name));
    for (const std::string& name : changed) {
        // Undo and redo find the material by its key when they run: a reload may have rebuilt it.
        auto set = [r = &reloader, edits = &mEdits, key, name](const std::vector<float>& v) {
            effect::Library* library = r->library();
            if (!library) return;
            if (const auto it = library->materials().find(key); it != library->materials().end() && it->second->set(name, v)) {
                edits->record(key, *it->second, {name});
                for (effect::Material* copy : library->deformedCopies(key)) copy->set(name, v);
            }
        };
        mSceneEditor.history().change<std::vector<float>>(name + " of " + label, key + "/" + name, before[name], material.value(name), set, document);
    }
    if (!changed.empty()) mEdits.record(key, material, changed);
    return changed;
}

Diagnostics Panels::savePipeline(render::Renderer& renderer, effect::Library& library) {
    // What differs from the file now: its switches and the post passes' values.
    const describe::PipelineDesc& pipeline = renderer.frame().pipeline();
    editor::PipelineValues live;
    live.switches = pipeline.switches;
    for (std::size_t i = 0; i < renderer.frame().postMaterials().size() && i < pipeline.passes.size(); ++i)
        if (const effect::Material* m = renderer.frame().postMaterials()[i])
            for (const describe::ParameterDesc& p : m->effect().desc().parameters)
                if (!describe::isTexture(p.type) && p.bind == describe::EngineBinding::None) live.post.push_back({i, p, m->value(p.name)});
    auto file = describe::loadPipeline(pipeline.path, library.roots());
    Diagnostics d = file ? editor::savePipeline(library.roots().resolve(pipeline.path), pipeline.path, editor::pipelineChanges(*file, live)) : file.diagnostics();
    if (!d.hasErrors()) {
        mSceneEditor.history().markSaved(pipeline.path);
        for (effect::Material* m : renderer.frame().postMaterials())
            if (m) mEdits.forget(keyOf(library, m));
    }
    return d;
}

void Panels::pipelineSection(render::HotReloader& reloader, render::Renderer& renderer, effect::Library& library, ViewSettings& view) {
    if (!header("Pipeline")) return;
    const describe::PipelineDesc& pipeline = renderer.frame().pipeline();
    const std::string document = pipeline.path;  // undo steps and "unsaved" of the pipeline file
    ImGui::TextDisabled("%s", pipeline.path.c_str());
    // The quality preset (a view setting: the file's own values are "high"; presets are not saved edits).
    if (!pipeline.quality.empty() && ImGui::BeginCombo("quality", renderer.frame().quality().c_str())) {
        std::vector<std::string> names{"high"};
        for (const describe::QualityPreset& q : pipeline.quality) names.push_back(q.name);
        for (const std::string& n : names)
            if (ImGui::Selectable(n.c_str(), n == renderer.frame().quality())) {
                const Diagnostics d = renderer.setQuality(n);
                mMessageIsError = d.hasErrors();
                mMessage = d.empty() ? "" : d.str();
                if (!d.hasErrors()) view.quality = n;  // kept for the renderers reloads make
            }
        ImGui::EndCombo();
    }
    for (const auto& [name, on] : pipeline.switches) {
        bool value = on;
        if (ImGui::Checkbox(name.c_str(), &value)) {
            const std::string n = name;  // setSwitch may touch the list this loop reads
            auto set = [r = &reloader, n](const bool& v) {
                if (render::Renderer* current = r->renderer()) current->frame().setSwitch(n, v);
            };
            set(value);
            mSceneEditor.history().change<bool>(std::string(value ? "switch on " : "switch off ") + n, {}, !value, value, set, document);
            break;
        }
        ImGui::SameLine();
    }
    ImGui::NewLine();
    const auto& passes = pipeline.passes;
    for (std::size_t i = 0; i < renderer.frame().postMaterials().size() && i < passes.size(); ++i) {
        effect::Material* material = renderer.frame().postMaterials()[i];
        if (!material) continue;
        ImGui::PushID(static_cast<int>(i));
        const std::string name = passes[i].name.empty() ? "post " + std::to_string(i) : passes[i].name;
        if (ImGui::TreeNode("pass", "%s  (%s)", name.c_str(), passes[i].effect.c_str())) {
            (void)inspectWithUndo(reloader, keyOf(library, material), *material, "pass '" + name + "'", document);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    const bool dirty = mSceneEditor.history().dirty(document);
    ImGui::BeginDisabled(!dirty);
    if (ImGui::Button("Save pipeline")) {
        const Diagnostics d = savePipeline(renderer, library);
        mMessageIsError = d.hasErrors();
        mMessage = d.hasErrors() ? d.str() : "saved the pipeline's switches and post values into " + pipeline.path;
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled(dirty ? "unsaved pipeline edits" : "as the file says");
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
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##material", displayName(mSelected, renderer).c_str())) {
        for (const std::string& key : keys) {
            const std::size_t edits = mEdits.count(key);
            const std::string label = displayName(key, renderer) + (edits ? "  *" : "");
            ImGui::PushID(key.c_str());
            if (ImGui::Selectable(label.c_str(), key == mSelected)) mSelected = key;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", key.c_str());
            ImGui::PopID();
        }
        ImGui::EndCombo();
    }
    effect::Material& material = *library.materials().at(mSelected);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", mSelected.c_str());
    ImGui::TextDisabled("effect %s", material.effect().path().c_str());
    materialActions(mSelected, library);
    saveAsActions(mSelected, renderer, library);
    ImGui::Separator();
    const auto changed = inspectWithUndo(reloader, mSelected, material, displayName(mSelected, renderer), mSelected);
    for (const std::string& name : changed)
        if (const describe::ParameterDesc* p = material.effect().desc().parameter(name); p && !p->define.empty())
            reloader.report("switch " + name + " of " + mSelected, material.switchDiagnostics());
    mTextureSlot = {};
    if (ImGui::CollapsingHeader("Textures", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::TextDisabled("drop an image file on a slot to use it");
        if (const std::string slot = ui::inspectTextures(material, library.textures()); !slot.empty()) mTextureSlot = {mSelected, slot};
    }
    ImGui::End();
}

void Panels::saveAsActions(const std::string& key, render::Renderer& renderer, effect::Library& library) {
    if (mSaveAsFor != key) {  // a name to start from, next to the original
        mSaveAsFor = key;
        std::string base;
        if (!ui::MaterialEdits::saveable(key)) {
            base = "data/materials/";
            for (const char c : displayName(key, renderer)) base += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '_';
        }
        const std::string suggested =
            ui::suggestVariantPath(base.empty() ? key : base, [&](const std::string& p) { return pathExists(library.roots().resolve(p)); });
        std::snprintf(mSaveAsPath, sizeof mSaveAsPath, "%s", suggested.c_str());
    }
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::InputText("##save as", mSaveAsPath, sizeof mSaveAsPath);
    auto saveAs = [&](bool extend) {
        const std::string path = mSaveAsPath;
        const Diagnostics d = ui::saveMaterialAs(library, key, path, extend);
        mMessageIsError = d.hasErrors();
        mMessage = d.hasErrors() ? d.str() : "saved " + path + (extend ? " (extends " + key + ")" : " (a copy)");
        if (d.hasErrors()) return;
        // The selected object takes the new material (one undo step); the original goes back to its file.
        const int selected = mSceneEditor.selectedObject();
        bool uses = false;
        for (const render::RenderObject& r : renderer.scene().objects())
            uses = uses || (r.object == selected && r.debugView < 0 && keyOf(library, r.material) == key);
        if (ui::MaterialEdits::saveable(key)) {
            mEdits.forget(key);
            if (!library.reloadMaterial(key).hasErrors()) mSceneEditor.history().markSaved(key);
        }
        if (uses && selected >= 0 && !renderer.scene().desc().objects[static_cast<std::size_t>(selected)].model) {
            (void)mSceneEditor.setMaterial(static_cast<std::size_t>(selected), path);
            mSelected = path;
        }
    };
    ImGui::BeginDisabled(!ui::MaterialEdits::saveable(key));
    if (ImGui::Button("Save as variant")) saveAs(true);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("a new file that extends this one with the values changed here");
    ImGui::EndDisabled();
    ui::sameLineIfFits("Save as copy");
    if (ImGui::Button("Save as copy")) saveAs(false);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a new file with this material's effect and every value it draws with");
}

void Panels::materialActions(const std::string& key, effect::Library& library) {
    const std::size_t edits = mEdits.count(key);
    if (!ui::MaterialEdits::saveable(key)) {
        ImGui::TextDisabled("derived from a model: edits are live only (or save a copy)");
        return;
    }
    ImGui::BeginDisabled(edits == 0);
    if (ImGui::Button("Save to file")) {
        const Diagnostics d = mEdits.save(key, library);
        mMessageIsError = d.hasErrors();
        mMessage = d.hasErrors() ? d.str() : "saved " + std::to_string(edits) + " value(s) into " + key;
        if (!d.hasErrors()) mSceneEditor.history().markSaved(key);
    }
    ui::sameLineIfFits("Revert");
    if (ImGui::Button("Revert")) {
        mEdits.forget(key);
        const Diagnostics d = library.reloadMaterial(key);
        mMessageIsError = d.hasErrors();
        mMessage = d.hasErrors() ? d.str() : "reverted to " + key;
        if (!d.hasErrors()) mSceneEditor.history().markSaved(key);
    }
    ImGui::EndDisabled();
    ui::sameLineIfFits("no unsaved edits");
    ImGui::TextDisabled(edits ? "%zu unsaved" : "no unsaved edits", edits);
}

std::optional<std::pair<std::string, bool>> Panels::takeMessage() {
    if (mMessage.empty()) return std::nullopt;
    std::pair<std::string, bool> out{std::move(mMessage), mMessageIsError};
    mMessage.clear();
    return out;
}

void Panels::timelineWindow(render::Renderer& renderer, ui::Playback& playback, int width, int height) {
    std::vector<ui::TimelineModel> models;
    bool animated = false;
    for (const render::ModelInstance& m : renderer.scene().models()) {
        ui::TimelineModel shown;
        shown.name = renderer.scene().desc().objects[m.object].name;
        for (const asset::ModelAnimation& a : m.data->animations) shown.animations.push_back(a.name);
        if (!m.playing.empty()) {
            shown.playing = m.playing.front().animation;
            shown.duration = m.data->animations[static_cast<std::size_t>(shown.playing)].duration;
        }
        animated = animated || !shown.animations.empty();
        models.push_back(std::move(shown));
    }
    if (!animated) return;
    // Along the bottom, between the side columns.
    const float w = static_cast<float>(width) - 2.0f * (mSideWidth + 2.0f * kMargin);
    ImGui::SetNextWindowPos(ImVec2(mSideWidth + 2.0f * kMargin, static_cast<float>(height) - 7.0f * ImGui::GetFrameHeightWithSpacing()), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(std::max(320.0f, w), 6.0f * ImGui::GetFrameHeightWithSpacing()), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Timeline"))
        if (const auto chosen = mTimeline.draw(playback, models)) renderer.scene().setAnimation(chosen->first, chosen->second);
    ImGui::End();
}

void Panels::reloadWindow(const render::HotReloader& reloader, int width, int height) {
    const float w = static_cast<float>(width) - 2.0f * (mSideWidth + 2.0f * kMargin);
    ImGui::SetNextWindowPos(ImVec2(mSideWidth + 2.0f * kMargin, static_cast<float>(height) * 0.62f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(std::max(320.0f, w), static_cast<float>(height) * 0.38f - kMargin), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Hot reload")) ui::drawReloadStatus(reloader);
    ImGui::End();
}

}  // namespace tessera::game
