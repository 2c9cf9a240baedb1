#pragma once
// The scene editor: an outliner of the camera, lights and objects, the selected item's inspector, undo/redo of
// every change it makes (editor/edit_history.hpp) and saving those changes into the scene file
// (editor/scene_save.hpp), comments and layout kept. Edits go to the live scene of whatever renderer is
// attached; a hot reload that replaces the renderer gets them back on top when the file's objects and lights
// are still the same ones, and says so when it cannot.
#include <filesystem>
#include <map>
#include <set>
#include <optional>
#include <string>
#include <vector>

#include "tessera/editor/autosave.hpp"
#include "tessera/editor/edit_history.hpp"
#include "tessera/editor/scene_save.hpp"
#include "tessera/render/renderer.hpp"
#include "tessera/ui/gizmo.hpp"

namespace tessera::ui {

// A file's extension in lower case (".glb", ".png"): what dropped files are sorted by.
[[nodiscard]] std::string lowerExtension(const std::string& path);

class SceneEditor {
public:
    // Every frame, before drawing: the renderer now in use (null while the scene does not load) and its
    // generation (HotReloader::generation(): a new renderer may sit where the old one was freed).
    void attach(render::Renderer* renderer, std::uint64_t generation, const asset::AssetRoots& roots);
    // The outliner and inspector (inside a window the caller began). `view`: the camera the player looks
    // through, which "use this view" records as the scene's camera.
    void draw(const describe::Camera& view);
    bool undo();
    bool redo();
    // Every few seconds while there are unsaved scene edits: the scene as saving would write it, into a side
    // file in the user's config folder (editor/autosave.hpp). `now` in seconds.
    void autosave(double now);
    void setAutosaveFolder(std::filesystem::path folder) { mAutosave = editor::Autosave(std::move(folder)); }
    [[nodiscard]] const editor::Autosave& autosaveStore() const { return mAutosave; }
    [[nodiscard]] Diagnostics save();
    [[nodiscard]] bool dirty() const { return mHistory.dirty(); }
    [[nodiscard]] const editor::EditHistory& history() const { return mHistory; }
    // For edits of other files (material and post values, pipeline switches: their documents), so one Ctrl+Z
    // undoes every edit in the order it was made.
    [[nodiscard]] editor::EditHistory& history() { return mHistory; }
    // The last save's or reload's outcome, once (for a toast); empty when there is nothing new.
    [[nodiscard]] std::optional<std::pair<std::string, bool>> takeMessage();

    // Edits as the UI makes them (public so tests and tools drive the same paths the widgets do).
    void setTransform(std::size_t object, const describe::Transform& to, bool merge = true);
    void setLight(std::size_t light, const describe::Light& to, bool merge = true);
    void setSceneCamera(const describe::Camera& to);
    // The light from everywhere: the environment's colour, intensity, rotation and sky turbidity, and the ambient.
    void setEnvironment(const describe::Environment& to, const glm::vec3& ambient);
    void setName(std::size_t object, const std::string& name);
    // Another material for an object (its render objects are built again); errors leave it as it was.
    [[nodiscard]] Diagnostics setMaterial(std::size_t object, const std::string& material);
    // Objects and lights added, duplicated or removed; each one undo step, selected when added.
    [[nodiscard]] Diagnostics addObject(describe::Object object);
    [[nodiscard]] Diagnostics duplicateObject(std::size_t object);
    void removeObject(std::size_t object);
    void addLight(describe::Light light);
    // A model file (.gltf/.glb: its node tree and PBR materials; .obj and other Assimp formats: a mesh with
    // the material new primitives use) placed at `at`. The file must lie inside the asset roots.
    [[nodiscard]] Diagnostics addModel(const std::string& file, const glm::vec3& at);
    // Files dropped onto the window: models are added in front of `view`; anything else is named and left.
    // Returns how many objects were added.
    int dropFiles(const std::vector<std::string>& paths, const describe::Camera& view);
    void removeLight(std::size_t light);
    // A primitive mesh (sphere, box, cylinder) or a model file (kind Model, `file`) at `at`, named uniquely.
    [[nodiscard]] describe::Object newObject(describe::MeshKind kind, const glm::vec3& at, const std::string& material, const std::string& file = {}) const;
    [[nodiscard]] describe::Light newLight(describe::LightType type, const glm::vec3& at) const;
    // Debug views over an object (render::DebugView bits): a view setting, kept by the object's label through
    // reloads and rebuilds, not an undo step and not saved.
    void setDebugViews(std::size_t object, unsigned views);
    // Hides an object (not drawn, casting nothing, not picked) or shows it: a view setting like the debug views.
    void setHidden(std::size_t object, bool hidden);
    // The selection (outliner, picking): objects and lights by index.
    void selectObject(std::size_t object);
    void selectLight(std::size_t light);
    [[nodiscard]] int selectedObject() const { return mKind == Kind::Object ? static_cast<int>(mIndex) : -1; }
    void clearSelection() { mKind = Kind::None; }
    // Over the view (ImGui's background list): the selected object's world box, a selected light's position,
    // a point light's range (three circles) or a spot light's cone. `viewProjection` of the frame drawn.
    void drawOverlay(const glm::mat4& viewProjection, int width, int height) const;
    // drawOverlay and the gizmo on the selection (an object, a point or spot light): move, rotate (objects and
    // spot lights) or scale (objects) along the world's or the selection's own axes (Ctrl: in steps of
    // 0.25 m, 15 degrees, 0.1x), one undo step per drag. The game's keys 1/2/3 pick the mode, 4 the axes.
    void manipulate(const glm::mat4& viewProjection, int width, int height);
    void setGizmo(GizmoMode mode, GizmoSpace space) { mGizmoMode = mode, mGizmoSpace = space; }
    [[nodiscard]] GizmoMode gizmoMode() const { return mGizmoMode; }
    [[nodiscard]] GizmoSpace gizmoSpace() const { return mGizmoSpace; }
    // The cursor is on a gizmo arrow (or dragging one): a click there is not a pick.
    [[nodiscard]] bool gizmoHasMouse() const { return mGizmo.hovered() || mGizmo.dragging(); }

private:
    void drawInspector(const describe::Camera& view);
    void drawAddMenu(const describe::Camera& view);
    void drawGizmoChoice();
    void drawModelNodes(const asset::ModelData& model);  // a glTF model's node tree, in the outliner
    // The structural steps, with the origins kept parallel (undo and redo call these).
    Diagnostics insertObject(std::size_t index, const describe::Object& object, int origin);
    std::pair<describe::Object, int> takeObject(std::size_t index);
    void insertLight(std::size_t index, const describe::Light& light, int origin);
    std::pair<describe::Light, int> takeLight(std::size_t index);
    // After a reload re-read the file: the unsaved structure and values back on top of the new renderer.
    void reapply(const describe::SceneDesc& file);
    [[nodiscard]] std::string uniqueName(const std::string& base) const;
    bool step(bool forward);  // undo (false) or redo (true), with its message
    void say(std::string message, bool error);  // the message takeMessage() hands out next
    [[nodiscard]] static std::string labelOf(const std::string& name, const char* kind, std::size_t i);
    void remember();  // copies the edited state (re-applied after a reload)
    void reapplyViewSettings();  // debug views and hidden objects, onto a new renderer or a rebuilt object
    [[nodiscard]] describe::SceneDesc editedScene() const;

    render::Renderer* mRenderer = nullptr;
    std::uint64_t mGeneration = ~std::uint64_t{0};
    std::string mScenePath;          // as the scene names itself (messages)
    std::string mSceneFile;          // resolved (what is written)
    std::string mMaterialsFolder;    // data/materials, resolved: the material list
    std::vector<std::string> mMaterialFiles;  // read when the material list opens
    std::optional<asset::AssetRoots> mRoots;
    describe::SceneDesc mSaved;      // the scene as its file says
    describe::SceneDesc mEdited;     // objects, lights and camera as edited (what a reload gets back)
    describe::Camera mCamera;        // the scene's camera as edited (the player's view is not it)
    editor::SceneOrigins mOrigins;
    editor::EditHistory mHistory;
    enum class Kind { None, Camera, Environment, Light, Object } mKind = Kind::None;
    std::size_t mIndex = 0;
    std::string mMessage;
    bool mMessageIsError = false;
    bool mMessageNew = false;
    char mModelPath[256] = "data/models/pastry.obj";
    Gizmo mGizmo;
    GizmoMode mGizmoMode = GizmoMode::Translate;
    GizmoSpace mGizmoSpace = GizmoSpace::World;
    editor::Autosave mAutosave;
    double mLastAutosave = -1e9;
    std::uint64_t mAutosavedRevision = 0;
    bool mAutosaveWritten = false;
    bool mAutosavePending = false;  // a side file from an earlier session is newer than the scene
    std::string mNewMaterial = "data/materials/white_plastic.material.yaml";
    std::map<std::string, unsigned> mDebugViews;  // by object label
    std::set<std::string> mHidden;                // labels of hidden objects
};

}  // namespace tessera::ui
