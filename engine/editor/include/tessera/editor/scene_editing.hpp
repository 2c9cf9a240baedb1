#pragma once
// The scene editing model, without ImGui: the outliner's selection, every edit as one undo step
// (edit_history.hpp) applied through the renderer's edit API, the reconciliation after a hot reload (unsaved edits
// put back on top of the new renderer when the file's objects and lights are still the same ones, and a message
// when they are not), autosave (autosave.hpp) and saving into the scene file (scene_save.hpp), comments and layout
// kept. ui::SceneEditor draws it (outliner, inspectors, gizmo); tests and tools drive the same calls.
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tessera/editor/autosave.hpp"
#include "tessera/editor/edit_history.hpp"
#include "tessera/editor/scene_save.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::editor {

// A file's extension in lower case (".glb", ".png"): what dropped files are sorted by.
[[nodiscard]] std::string lowerExtension(const std::string& path);

class SceneEditing {
public:
    // Every frame, before drawing: the renderer now in use (null while the scene does not load) and its
    // generation (HotReloader::generation(): a new renderer may sit where the old one was freed).
    void attach(render::Renderer* renderer, std::uint64_t generation, const asset::AssetRoots& roots);
    bool undo();
    bool redo();
    // Every few seconds while there are unsaved scene edits: the scene as saving would write it, into a side
    // file in the user's config folder (editor/autosave.hpp). `now` in seconds.
    void autosave(double now);
    void setAutosaveFolder(std::filesystem::path folder) { mAutosave = editor::Autosave(std::move(folder)); }
    // "Quit without saving": the side file goes, and no later frame writes it again (issue #38 defect 3: the next
    // start offered to restore the edits the user had just declined).
    void discardEdits();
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
    // A model viewed on its own (no scene file) saved as scene file `path` (relative to the project root; never over an
    // existing file) that places it with `view` as the camera, the environment and sun, and `overrides` as its
    // `materials:` (issue #38: re-exporting the model keeps the artist's tweaks). Said as a message either way.
    [[nodiscard]] Diagnostics saveModelViewAs(const std::string& path, const describe::Camera& view, const std::vector<ModelOverride>& overrides);
    // A model object shown in another KHR_materials_variants variant (by name; empty: the file's default materials),
    // one undo step, saved as `model: {variant}`; an unknown one is an error and leaves it as it was.
    [[nodiscard]] Diagnostics setModelVariant(std::size_t object, const std::string& variant);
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
    // Where a new object goes and how large (unit-sized primitives are scaled by `scale`): on the ground (y = 0)
    // under the view's centre, sized to a tenth of its distance, standing on the ground; where the view looks
    // above the horizon, at the scene camera's target distance, still on the ground. Before, a new box spawned
    // 4 m ahead at eye height and filled the view.
    struct Placement {
        glm::vec3 position{0.0f};
        float scale = 1.0f;
    };
    [[nodiscard]] static Placement placeInView(const describe::Camera& view);
    // The selection's shortcuts: Delete removes it (an object, or a light of the scene file), Ctrl+D duplicates an
    // object, F2 asks the inspector to put the keyboard in its name field (renameRequested, once). False when there
    // is nothing selected it applies to.
    enum class Command { Delete, Duplicate, Rename };
    bool run(Command command);
    [[nodiscard]] bool takeRenameRequest() { return std::exchange(mRenameRequested, false); }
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
    // What F and Home frame: the selected object's world box (its parts', for a model; a selected light: a metre
    // round it), and every object's but those larger than a kilometre (an ocean to the horizon, a sky dome), which
    // would frame nothing; nullopt when there is nothing to frame.
    [[nodiscard]] std::optional<asset::Bounds> selectionBounds() const;
    [[nodiscard]] std::optional<asset::Bounds> sceneBounds() const;

protected:
    // The structural steps, with the origins kept parallel (undo and redo call these).
    Diagnostics insertObject(std::size_t index, const describe::Object& object, int origin);
    // Object `object` built again as `after` (one undo step named `step`, back to `before`); `failure` leads the message.
    Diagnostics rebuildObject(std::size_t object, const describe::Object& before, const describe::Object& after, const std::string& step,
                              const std::string& failure);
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
    std::optional<asset::AssetRoots> mRoots;
    describe::SceneDesc mSaved;      // the scene as its file says
    describe::SceneDesc mEdited;     // objects, lights and camera as edited (what a reload gets back)
    describe::Camera mCamera;        // the scene's camera as edited (the player's view is not it)
    SceneOrigins mOrigins;
    EditHistory mHistory;
    enum class Kind { None, Camera, Environment, Light, Object } mKind = Kind::None;
    std::size_t mIndex = 0;
    std::string mMessage;
    bool mMessageIsError = false;
    bool mMessageNew = false;
    Autosave mAutosave;
    double mLastAutosave = -1e9;
    std::uint64_t mAutosavedRevision = 0;
    bool mAutosaveWritten = false;
    bool mAutosavePending = false;  // a side file from an earlier session is newer than the scene
    std::string mNewMaterial = "data/materials/white_plastic.material.yaml";
    bool mRenameRequested = false;
    bool mEditsDiscarded = false;
    std::map<std::string, unsigned> mDebugViews;  // by object label
    std::set<std::string> mHidden;                // labels of hidden objects
};

}  // namespace tessera::editor
