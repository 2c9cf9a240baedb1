#include "tessera/ui/quit_prompt.hpp"

#include <algorithm>

namespace tessera::ui {

std::vector<std::string> unsavedWork(const editor::EditHistory& history, const MaterialEdits& edits) {
    std::vector<std::string> out;
    if (history.dirty()) out.push_back("the scene");
    // A model's material has no file of its own to save into (issue #38 defect 2: "Save all and quit" dropped such
    // edits without a word): marked, so the prompt says they are lost.
    for (const std::string& document : history.documents())
        if (!document.empty() && history.dirty(document)) out.push_back(MaterialEdits::saveable(document) ? document : document + kLiveOnly);
    // Inspector edits the history does not know (it was cleared when the scene file changed shape under the
    // editor): unsaved as far as anyone can tell.
    const std::vector<std::string> known = history.documents();
    for (const std::string& key : edits.materials())
        if (edits.count(key) > 0 && std::find(known.begin(), known.end(), key) == known.end())
            out.push_back(MaterialEdits::saveable(key) ? key : key + kLiveOnly);
    return out;
}

QuitPrompt::Choice QuitPrompt::draw(const std::vector<std::string>& unsaved) {
    ImGui::OpenPopup("Unsaved edits");
    const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal("Unsaved edits", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return Choice::None;
    ImGui::TextUnformatted("Unsaved edits in:");
    for (const std::string& u : unsaved) ImGui::BulletText("%s", u.c_str());
    const auto liveOnly = static_cast<std::size_t>(std::count_if(unsaved.begin(), unsaved.end(), [](const std::string& u) { return u.ends_with(kLiveOnly); }));
    if (liveOnly > 0)
        ImGui::TextWrapped("Edits marked live only have no file to go into and are lost on quitting: keep them with Save as variant or copy "
                           "in the material panel, or, for a model opened on its own, Save as scene in the scene panel (its edits as overrides).");
    Choice choice = Choice::None;
    mCentres[static_cast<int>(Choice::SaveAll)] = ImVec2(0.0f, 0.0f);
    auto button = [&](const char* label, Choice c) {
        if (ImGui::Button(label)) choice = c;
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        mCentres[static_cast<int>(c)] = ImVec2((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
    };
    // Never offered where nothing can be saved; where some can, it says it saves only those.
    if (liveOnly < unsaved.size()) {
        button(liveOnly > 0 ? "Save the files and quit" : "Save all and quit", Choice::SaveAll);
        ImGui::SameLine();
    }
    button("Quit without saving", Choice::Quit);
    ImGui::SameLine();
    button("Cancel", Choice::Cancel);
    if (choice != Choice::None) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return choice;
}

}  // namespace tessera::ui
