#pragma once
// Asking before quitting with unsaved work: what is unsaved (the scene, each material, the pipeline), as the
// undo history and the inspector's edits say, and an ImGui modal with "Save all and quit", "Quit without
// saving" and "Cancel".
#include <string>
#include <vector>

#include <imgui.h>

#include "tessera/editor/edit_history.hpp"
#include "tessera/ui/material_edits.hpp"

namespace tessera::ui {

// The files with unsaved edits: "the scene" when its document is dirty, then every other document the history
// holds that is dirty (materials by key, the pipeline by path), then materials with inspector edits that the
// history does not know (its steps were cleared when the scene file changed shape; a model's material is
// marked live only, having no file).
// What marks an entry whose edits cannot be saved into a file (a model's material).
inline constexpr const char* kLiveOnly = " (live only)";
[[nodiscard]] std::vector<std::string> unsavedWork(const editor::EditHistory& history, const MaterialEdits& edits);

class QuitPrompt {
public:
    enum class Choice { None, SaveAll, Quit, Cancel };
    // Opens the modal (call every frame while a quit waits for an answer) listing `unsaved`; returns the
    // button pressed this frame. Entries marked live only are said to be lost; "Save all" is not offered when
    // every entry is one (it would save nothing), and is "Save the files" when some are.
    Choice draw(const std::vector<std::string>& unsaved);
    // Where a button was drawn in the last frame (screen pixels): tests click it.
    [[nodiscard]] ImVec2 buttonCentre(Choice choice) const { return mCentres[static_cast<int>(choice)]; }

private:
    ImVec2 mCentres[4] = {};
};

}  // namespace tessera::ui
