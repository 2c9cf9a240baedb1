// tessera_gen_scene (build/bin/gen_scene): writes a generated benchmark/test scene.
//   gen_scene OUT.scene.yaml [KEY=VALUE]...
// Keys: objects=N (1000), layout=grid|scatter, view=overview|inside, meshes=1..4, materials=1..5, surface=seed|pbr,
//       lights=N (extra small point and spot lights), shadowed_lights=N (of them with shadows),
//       light_ranges=fixed|scaled (scaled: range ~ 1/sqrt(N) beyond 64 lights), shadows=on|off
//       (the sun and the lamp), spacing=M, seed=S, pipeline=FILE.
// Paths inside are relative to the project root: render or bench it from there (or with --root).
#include <cstdio>
#include <string>

#include "scene_gen.hpp"
#include "tessera/core/text.hpp"

int main(int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') {
        std::fprintf(stderr, "usage: gen_scene OUT.scene.yaml [objects=N] [layout=grid|scatter] [view=overview|inside] [meshes=N] [materials=N] [surface=seed|pbr] "
                             "[lights=N] [shadowed_lights=N] [light_ranges=fixed|scaled] [shadows=on|off] [spacing=M] [seed=S] [pipeline=FILE]\n");
        return 2;
    }
    tessera::tools::SceneGenOptions options;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        const auto eq = a.find('=');
        if (eq == std::string::npos || !tessera::tools::setSceneGenOption(options, a.substr(0, eq), a.substr(eq + 1))) {
            std::fprintf(stderr, "gen_scene: cannot use '%s' (see the usage: gen_scene without arguments)\n", a.c_str());
            return 2;
        }
    }
    if (!tessera::writeFileAtomically(argv[1], tessera::tools::generateScene(options))) {
        std::fprintf(stderr, "gen_scene: cannot write %s\n", argv[1]);
        return 1;
    }
    std::printf("%s: %d objects\n", argv[1], options.objects);
    return 0;
}
