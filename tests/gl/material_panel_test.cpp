// The material panel's layout and naming (issue #38 defect 10): every parameter's name fits beside its widget or
// goes above it (never cut off, "clearcoatRoughn"), and "Save as" suggests a variant name that does not pile up
// suffixes ("red_plastic_variant_variant").
#if TESSERA_HAVE_UI
#include <imgui.h>
#include <imgui_internal.h>

#include <set>

#include "gl_fixture.hpp"
#include "imgui_frames.hpp"
#include "tessera/asset/model_import.hpp"
#include "tessera/ui/material_edits.hpp"
#include "tessera/ui/parameter_inspector.hpp"
#include "tessera/ui/toasts.hpp"

namespace tessera::testing {
namespace {

class MaterialPanel : public GlTest {};

// At several panel widths, nothing the inspector lays out reaches past the window's right edge (a cut name would).
TEST_F(MaterialPanel, EveryParameterNameFitsBesideOrAboveItsWidget) {
    auto lib = freshLibrary();
    auto material = lib->material("data/materials/pbr/gold_r20.material.yaml");
    ASSERT_TRUE(material) << material.diagnostics().str();
    bool sawLongName = false;
    for (const auto& p : (*material)->effect().desc().parameters) sawLongName = sawLongName || p.name == "clearcoatRoughnessFactor";
    ASSERT_TRUE(sawLongName) << "the PBR effect has the name the defect was seen with";
    for (const float width : {300.0f, 380.0f, 420.0f, 520.0f, 700.0f}) {
        ImGuiFrames frames;
        float reached = 0.0f, edge = 0.0f;
        for (int f = 0; f < 2; ++f)
            frames.frame({0, 0}, false, [&] {
                ImGui::SetNextWindowPos(ImVec2(0, 0));
                ImGui::SetNextWindowSize(ImVec2(width, 2000.0f));
                ImGui::Begin("material", nullptr, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoSavedSettings);
                (void)ui::inspectParameters(**material);
                const ImGuiWindow* window = ImGui::GetCurrentWindow();
                reached = window->DC.CursorMaxPos.x;
                edge = window->WorkRect.Max.x;
                ImGui::End();
            });
        EXPECT_LE(reached, edge + 1.0f) << "at a panel " << width << " px wide something reaches " << reached - edge << " px past the edge";
    }
}

TEST(MaterialPanelNames, SaveAsSuggestsAVariantNameWithoutPilingUpSuffixes) {
    std::set<std::string> files;
    const auto exists = [&](const std::string& p) { return files.count(p) > 0; };
    EXPECT_EQ(ui::suggestVariantPath("data/materials/red_plastic.material.yaml", exists), "data/materials/red_plastic_variant.material.yaml");
    files.insert("data/materials/red_plastic_variant.material.yaml");
    EXPECT_EQ(ui::suggestVariantPath("data/materials/red_plastic.material.yaml", exists), "data/materials/red_plastic_variant_2.material.yaml");
    EXPECT_EQ(ui::suggestVariantPath("data/materials/red_plastic_variant.material.yaml", exists), "data/materials/red_plastic_variant_2.material.yaml")
        << "a variant's variant is numbered, not red_plastic_variant_variant";
    files.insert("data/materials/red_plastic_variant_2.material.yaml");
    EXPECT_EQ(ui::suggestVariantPath("data/materials/red_plastic_variant_2.material.yaml", exists), "data/materials/red_plastic_variant_3.material.yaml");
    EXPECT_EQ(ui::suggestVariantPath("data/materials/my_variantish.material.yaml", exists), "data/materials/my_variantish_variant.material.yaml");
}

// Issue #38 defect 6: toasts were drawn under the (focused) material panel. They are the front-most window, and the
// panel keeps the keyboard's focus.
TEST(MaterialPanelNames, ToastsShowInFrontOfAFocusedPanel) {
    ImGuiFrames frames;
    ui::Toasts toasts;
    toasts.push("saved 1 value(s) into data/materials/brick.material.yaml", false, 0.0);
    std::string front, focused;
    for (int f = 0; f < 3; ++f)
        frames.frame({640, 700}, f == 1, [&] {
            ImGui::SetNextWindowPos(ImVec2(0, 0));
            ImGui::SetNextWindowSize(ImVec2(1280, 720));
            ImGui::Begin("Material", nullptr, ImGuiWindowFlags_NoSavedSettings);  // clicked: focused, brought to front
            ImGui::End();
            toasts.draw(0.5, 1280, 720);
            ImGuiContext& g = *ImGui::GetCurrentContext();
            front = g.Windows.back()->Name;
            focused = g.NavWindow ? g.NavWindow->Name : "";
        });
    EXPECT_EQ(front, "##toasts");
    EXPECT_EQ(focused, "Material");
}

// Issue #38 defect 9: 2CylinderEngine names 34 materials with 8 names (Material_20 many times); the list could not
// tell them apart. Each label now carries its index and the nodes drawn with it, and no two labels are the same.
TEST(MaterialPanelNames, ModelMaterialsNamedAlikeAreToldApartByIndexAndNodes) {
    const std::string path = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    Result<asset::ModelData> model = asset::importModel(path);
    ASSERT_TRUE(model) << model.diagnostics().str();
    std::set<std::string> names, labels;
    for (std::size_t i = 0; i < model->materials.size(); ++i) {
        names.insert(model->materials[i].name);
        const std::string label = ui::modelMaterialLabel(path, &*model, static_cast<int>(i));
        EXPECT_NE(label.find("2CylinderEngine.glb : " + model->materials[i].name + " [materials " + std::to_string(i) + "]"), std::string::npos) << label;
        EXPECT_TRUE(labels.insert(label).second) << "two materials labelled alike: " << label;
    }
    EXPECT_LT(names.size(), model->materials.size()) << "the file repeats names (the case this is for)";
    bool namedNodes = false;
    for (const std::string& label : labels) namedNodes = namedNodes || label.find(" - node") != std::string::npos;
    EXPECT_TRUE(namedNodes);
    EXPECT_EQ(ui::modelMaterialLabel(path, &*model, -1), "2CylinderEngine.glb : default material");
}

}  // namespace
}  // namespace tessera::testing
#endif
