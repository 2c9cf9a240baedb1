#pragma once
// The game's command line.
#include <optional>
#include <string>
#include <vector>

namespace tessera::game {

struct GameOptions {
    std::string scene = "data/scenes/temple.scene.yaml";
    std::vector<std::string> allowedRoots;  // --allow-root: folders outside the project the data may name
    std::string root;  // empty: $TESSERA_ROOT, else the folder above the working directory holding data/ and shaders/
    int width = 1280;
    int height = 720;
    bool vsync = true;
    bool panels = true;
    bool watch = true;
    std::string material;    // shown in the inspector at start (e.g. data/materials/brick.material.yaml)
    std::string select;      // the scene object selected in the outliner at start
    float uiScale = 0.0f;    // --ui-scale; 0: the monitor's content scale
    std::string quality = "auto";  // --quality high|low|taa|auto (a pipeline preset; auto: low on a software renderer, taa on a GPU)
    bool qualityFallback = false;  // a pipeline without that preset draws as its files say (auto's choice)
    std::string screenshot;  // non-empty: render `frames` frames, write the window (panels included) here, exit
    int frames = 5;
    int camera = -1;         // a model file as the scene: its camera N (-1: its first, or one framing it)
};

// nullopt after printing the problem (or the usage, for --help) to stderr; `exitCode` says how to exit.
[[nodiscard]] std::optional<GameOptions> parseOptions(int argc, char** argv, int& exitCode);

}  // namespace tessera::game
