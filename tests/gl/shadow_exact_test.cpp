// Exact-answer shadow tests: every pixel of a render compared with a CPU ray cast of the same scene
// (ray_caster.hpp: boxes, the documented light formulas, exact visibility), in the hard cases: occluders a
// few centimetres above their receiver, walls the light grazes, filtering on.
//
// Stated tolerances: a pixel is compared when every pixel within kEdgeMargin (2 px, Chebyshev) shows the same
// surface lit by the same lights in the CPU answer; it must match within 3/255 (of linear HDR radiance) in
// every channel. Shadow edges are measured to sub-pixel precision along image rows (the lit fraction summed
// over a window, which a symmetric PCF blur does not move) and compared with the edge found by bisection
// on the CPU: mean error at most 0.35 px, every edge within 1.5 px.
#include <cstdio>
#include <sstream>

#include "gl_fixture.hpp"
#include "ray_caster.hpp"
#if TESSERA_HAVE_UI
#include <imgui_internal.h>  // GImGui->HoveredId: where the panel's slider is

#include "imgui_frames.hpp"
#include "tessera/ui/light_editor.hpp"
#include "tessera/ui/scene_editor.hpp"
#endif

namespace tessera::testing {
namespace {

constexpr int kEdgeMargin = 2;
constexpr double kTolerance = 3.0 / 255.0;
constexpr int kEdgeWindow = 5;  // pixels on each side of a measured edge
const glm::dvec3 kAlbedo{0.8};  // tests/data/materials/matte.material.yaml

struct ExactResult {
    int compared = 0, wrong = 0;
    int shadowCompared = 0, shadowWrong = 0;  // pixels where a light is blocked (inside a shadow)
    int litWrong = 0;                         // pixels every light reaches, rendered wrong (acne, light bleeding)
    double worst = 0.0;                       // largest difference, in 1/255
    int edges = 0;
    double edgeMean = 0.0, edgeMax = 0.0;     // |render edge - CPU edge| in pixels
    std::vector<int> shadowByOccluder, shadowWrongByOccluder;  // per box index of the first occluder
    [[nodiscard]] std::string str() const {
        std::ostringstream s;
        s << compared << " pixels compared, " << wrong << " wrong (worst " << worst << "/255); inside shadows " << shadowCompared
          << " compared, " << shadowWrong << " wrong; fully lit but wrong " << litWrong << "; " << edges << " edges measured, mean error "
          << edgeMean << " px, max " << edgeMax << " px";
        return s.str();
    }
};

class ShadowExact : public GlTest {
protected:
    struct Pixel {
        ReferencePixel ref;
        double added[describe::kSeedMaxLights] = {};  // what light i adds (channel 0) where it is not blocked
        int occluder = -1;
    };

    ExactResult run(const std::string& scenePath, const std::string& name, int width, int height,
                    const std::function<void(render::Renderer&)>& tweak = {}) {
        auto renderer = render::Renderer::create(library(), state(), scenePath, logger());
        EXPECT_TRUE(renderer.ok()) << renderer.diagnostics().str();
        if (!renderer) return {};
        render::Renderer& r = **renderer;
        if (tweak) tweak(r);
        return compare(r, name, width, height);
    }

    // One frame of a renderer as it is, every pixel against the ray cast of its scene.
    ExactResult compare(render::Renderer& r, const std::string& name, int width, int height) {
        ExactResult result;
        render::FrameSettings settings{width, height};
        r.render(settings);
        int w = 0, h = 0;
        const std::vector<float> hdr = r.frame().readTargetFloat("hdr", w, h);
        EXPECT_EQ(w, width);
        EXPECT_EQ(h, height);
        if (hdr.empty()) return result;

        const describe::SceneDesc& scene = r.scene().desc();
        const RayCaster caster(scene);
        EXPECT_TRUE(caster.ok()) << "exact-answer scenes are made of boxes";
        const std::vector<ReferencePixel> ref = referenceImage(caster, scene, width, height, kAlbedo);
        std::vector<Pixel> px(ref.size());
        const glm::dmat4 inverse =
            glm::inverse(glm::dmat4(scene.camera.projection(float(width) / float(height))) * glm::dmat4(scene.camera.view()));
        auto hitAt = [&](double x, double y) {
            glm::dvec3 o, d;
            pixelRay(inverse, x, y, width, height, o, d);
            return caster.cast(o, d);
        };
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                Pixel& p = px[std::size_t(y * width + x)];
                p.ref = ref[std::size_t(y * width + x)];
                if (p.ref.surface < 0) continue;
                const auto hit = hitAt(x + 0.5, y + 0.5);
                for (std::size_t i = 0; i < std::min(scene.lights.size(), describe::kSeedMaxLights); ++i) {
                    glm::dvec3 L;
                    const glm::dvec3 radiance = RayCaster::incoming(scene.lights[i], hit->position, L);
                    p.added[i] = radiance.x * kAlbedo.x * std::max(glm::dot(hit->normal, L), 0.0);
                    if ((p.ref.shadowed >> i & 1u) && p.occluder < 0) {
                        const glm::dvec3 toLight = scene.lights[i].type == describe::LightType::Directional
                                                       ? -glm::dvec3(scene.lights[i].direction)
                                                       : glm::normalize(glm::dvec3(scene.lights[i].position) - hit->position);
                        if (const auto blocker = caster.cast(hit->position, toLight, 1e-7)) p.occluder = blocker->surface / 6;
                    }
                }
            }
        auto same = [&](const Pixel& a, const Pixel& b) {
            return a.ref.surface == b.ref.surface && a.ref.visible == b.ref.visible && a.ref.shadowed == b.ref.shadowed;
        };
        auto at = [&](int x, int y) -> const Pixel& { return px[std::size_t(y * width + x)]; };

        asset::ImageData rendered = asset::ImageData::allocate(width, height, 4, asset::PixelType::U8);
        asset::ImageData expected = rendered, verdict = rendered;
        auto put = [](asset::ImageData& img, int x, int y, glm::dvec3 c) {
            for (int k = 0; k < 3; ++k)
                img.bytes[std::size_t((y * img.width + x) * 4 + k)] = static_cast<std::uint8_t>(std::clamp(c[k], 0.0, 1.0) * 255.0 + 0.5);
            img.bytes[std::size_t((y * img.width + x) * 4 + 3)] = 255;
        };
        result.shadowByOccluder.assign(scene.objects.size(), 0);
        result.shadowWrongByOccluder.assign(scene.objects.size(), 0);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const Pixel& p = at(x, y);
                const float* v = &hdr[std::size_t((y * width + x) * 4)];
                put(rendered, x, y, {v[0], v[1], v[2]});
                put(expected, x, y, p.ref.color);
                bool interior = p.ref.surface >= 0 && x >= kEdgeMargin && y >= kEdgeMargin && x < width - kEdgeMargin && y < height - kEdgeMargin;
                for (int dy = -kEdgeMargin; interior && dy <= kEdgeMargin; ++dy)
                    for (int dx = -kEdgeMargin; interior && dx <= kEdgeMargin; ++dx) interior = same(p, at(x + dx, y + dy));
                if (!interior) {
                    put(verdict, x, y, {0.1, 0.1, 0.35});
                    continue;
                }
                double diff = 0.0;
                for (int k = 0; k < 3; ++k) diff = std::max(diff, std::abs(double(v[k]) - p.ref.color[k]));
                const bool bad = diff > kTolerance;
                ++result.compared;
                result.wrong += bad;
                result.worst = std::max(result.worst, diff * 255.0);
                if (p.ref.shadowed) {
                    ++result.shadowCompared;
                    result.shadowWrong += bad;
                    if (p.occluder >= 0) {
                        ++result.shadowByOccluder[std::size_t(p.occluder)];
                        result.shadowWrongByOccluder[std::size_t(p.occluder)] += bad;
                    }
                } else if (p.ref.visible) {
                    result.litWrong += bad;
                }
                put(verdict, x, y, bad ? glm::dvec3(1.0, 0.1, 0.1) : glm::dvec3(0.5 * p.ref.color.x + 0.1));
            }

        // Sub-pixel shadow edges along rows: a single change of one light's visibility between x and x + 1,
        // the same surface and the same lights on either side for kEdgeWindow pixels, and an edge that crosses
        // the rows above and below within a pixel (steep enough that the blur along the row stays in the window).
        std::vector<double> errors;
        for (int y = 1; y + 1 < height; ++y)
            for (int x = kEdgeWindow; x + kEdgeWindow < width; ++x) {
                const Pixel& left = at(x, y);
                const Pixel& right = at(x + 1, y);
                if (left.ref.surface < 0 || left.ref.surface != right.ref.surface || left.ref.shadowed == right.ref.shadowed) continue;
                const unsigned changed = left.ref.shadowed ^ right.ref.shadowed;
                if (changed & (changed - 1)) continue;
                const int light = __builtin_ctz(changed);
                bool clean = true;
                for (int k = 0; k < kEdgeWindow && clean; ++k)
                    clean = same(at(x - k, y), left) && same(at(x + 1 + k, y), right) && at(x - k, y).added[light] > 0.1 &&
                            at(x + 1 + k, y).added[light] > 0.1;
                auto crossesNear = [&](int row) {
                    for (int dx = -1; dx <= 1; ++dx)
                        if (!same(at(x + dx, row), at(x + dx + 1, row)) && same(at(x + dx, row), left)) return true;
                    return false;
                };
                if (!clean || !crossesNear(y - 1) || !crossesNear(y + 1)) continue;
                const bool leftLit = !(left.ref.shadowed & changed);
                double lit = 0.0;
                for (int k = -kEdgeWindow + 1; k <= kEdgeWindow; ++k) {
                    const Pixel& p = at(x + k, y);
                    const double without = p.ref.color.x - ((p.ref.visible & changed) ? p.added[light] : 0.0);
                    lit += std::clamp((double(hdr[std::size_t((y * width + x + k) * 4)]) - without) / p.added[light], 0.0, 1.0);
                }
                const double renderEdge = x - kEdgeWindow + 1 + (leftLit ? lit : 2.0 * kEdgeWindow - lit);
                // The CPU edge: bisection between the two pixel centres on the visibility of the hit point.
                const describe::Light& l = scene.lights[std::size_t(light)];
                double a = x + 0.5, b = x + 1.5;
                for (int it = 0; it < 30; ++it) {
                    const double m = 0.5 * (a + b);
                    const auto hit = hitAt(m, y + 0.5);
                    const bool seen = hit && caster.sees(l, hit->position);
                    (seen == leftLit ? a : b) = m;
                }
                errors.push_back(std::abs(renderEdge - 0.5 * (a + b)));
            }
        result.edges = static_cast<int>(errors.size());
        for (double e : errors) {
            result.edgeMean += e / double(errors.size());
            result.edgeMax = std::max(result.edgeMax, e);
        }
        // One picture to look at: the render, the CPU answer, and the verdict (red: wrong, blue: not compared).
        asset::ImageData sheet = asset::ImageData::allocate(width * 3, height, 4, asset::PixelType::U8);
        for (int y = 0; y < height; ++y)
            for (int i = 0; i < 3; ++i) {
                const asset::ImageData& part = i == 0 ? rendered : i == 1 ? expected : verdict;
                std::copy_n(&part.bytes[std::size_t(y * width * 4)], width * 4, &sheet.bytes[std::size_t((y * width * 3 + i * width) * 4)]);
            }
        writeArtifact(sheet, "shadow_exact." + name);
        std::fprintf(stderr, "[exact %s] %s\n", name.c_str(), result.str().c_str());
        return result;
    }

    static void expectExact(const ExactResult& r, int minShadowPixels, const std::string& what) {
        EXPECT_GE(r.shadowCompared, minShadowPixels) << what << ": too few shadow pixels to judge (" << r.str() << ")";
        EXPECT_EQ(r.wrong, 0) << what << ": " << r.str();
        EXPECT_GE(r.edges, 20) << what << ": " << r.str();
        EXPECT_LE(r.edgeMean, 0.35) << what << ": " << r.str();
        // One edge may sit up to 1.5 px off: at grazing incidence a shadow texel (and the PCF penumbra) spans
        // more than a pixel of the floor, and the edge moves in steps of it.
        EXPECT_LE(r.edgeMax, 1.5) << what << ": " << r.str();
    }
};

// The temple's spot settings, unchanged, on plates 5 to 80 cm above a floor 6.7 m from the light.
TEST_F(ShadowExact, SpotShadowsOfOccludersNearTheReceiverMatchARayCast) {
    auto temple = describe::loadScene("data/scenes/temple.scene.yaml", roots());
    ASSERT_TRUE(temple.ok()) << temple.diagnostics().str();
    const describe::Light& templeSpot = temple->lights[2];
    ASSERT_EQ(templeSpot.type, describe::LightType::Spot);
    const ExactResult r = run("tests/data/scenes/shadow_exact/spot.scene.yaml", "spot", 256, 256, [&](render::Renderer& renderer) {
        editLight(renderer, 0, [&](describe::Light& l) { l.shadow = templeSpot.shadow; });
    });
    for (std::size_t plate = 1; plate < r.shadowByOccluder.size(); ++plate)
        std::fprintf(stderr, "[exact spot] plate %zu: %d shadow pixels compared, %d wrong\n", plate, r.shadowByOccluder[plate],
                     r.shadowWrongByOccluder[plate]);
    // Every plate, the 5 cm one included, must cast its shadow.
    for (std::size_t plate = 1; plate < r.shadowByOccluder.size(); ++plate) {
        EXPECT_GE(r.shadowByOccluder[plate], 20) << "plate " << plate;
        EXPECT_EQ(r.shadowWrongByOccluder[plate], 0) << "plate " << plate << " (" << r.shadowByOccluder[plate] << " shadow pixels)";
    }
    expectExact(r, 300, "spot");
}

// A lone spot's cone dragged from 95 to 105 degrees and back: across kMaxSpot2DAngle its shadow moves from the 2D
// array to a cube map and back, and must stay exact all the way (issue #34: the editor's own rule of 90 degrees laid
// nothing out again there, so the spot kept a 2D pool's slot the budget no longer gave it and lost its shadow).
// Through the edit API, then through the light panel's slider dragged by the mouse.
TEST_F(ShadowExact, ASpotConeDraggedAcrossTheCubeMapLimitKeepsItsExactShadow) {
    auto created = render::Renderer::create(library(), state(), "tests/data/scenes/shadow_exact/spot.scene.yaml", logger());
    ASSERT_TRUE(created.ok()) << created.diagnostics().str();
    render::Renderer& r = **created;
    auto expectShadowAt = [&](float outer, const std::string& how) {
        const std::string name = "spot_cone_" + how + "_" + std::to_string(outer);
        const ExactResult result = compare(r, name, 192, 192);
        EXPECT_EQ(r.scene().shadows().shadowedLights(), std::vector<int>{0}) << name << ": the spot has no shadow map";
        EXPECT_EQ(r.lightReport(false).shadowed, 1) << name;
        expectExact(result, 150, name);
    };
    // A cone this wide spreads the temple's 1024 texels over a frustum three times the width of its own 34 degrees:
    // the PCF penumbra of the 5 cm plate then reaches past the comparison's 2-pixel margin (1-3 lit pixels 3-8/255
    // dark at 94.6-99 degrees). Twice the texels keep this test about the layout.
    describe::Light spot = r.scene().desc().lights[0];
    spot.shadow.size = 2048;
    for (const float outer : {95.0f, 105.0f, 95.0f, 99.5f, 100.5f, 95.0f}) {
        spot.outerAngleDegrees = outer;
        r.scene().setLight(0, spot);
        ASSERT_EQ(render::usesCubeMap(r.scene().desc().lights[0]), outer > render::kMaxSpot2DAngle);
        expectShadowAt(outer, "api");
    }
#if TESSERA_HAVE_UI
    // The panel: the light's widgets in a window, the "outer angle" slider found under the mouse, then dragged as an
    // artist drags it, every change handed to the editor as scene_editor_view.cpp does.
    ui::SceneEditor editor;
    editor.attach(&r, 1, roots());
    ImGuiFrames frames;
    ImGuiID sliderId = 0;
    bool hovered = false;
    auto panel = [&](glm::vec2 mouse, bool down) {
        hovered = false;
        frames.frame(mouse, down, [&] {
            ImGui::SetNextWindowPos(ImVec2(0, 0));
            ImGui::SetNextWindowSize(ImVec2(600, 600));
            ImGui::Begin("light", nullptr, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
            sliderId = ImGui::GetID("outer angle");
            describe::Light l = r.scene().desc().lights[0];
            if (ui::editLight(l, ui::convertedDepthBias(r, 0))) editor.setLight(0, l);
            hovered = GImGui->HoveredId == sliderId;  // this frame's (GetHoveredID falls back to the last frame's)
            ImGui::End();
        });
    };
    std::optional<float> sliderY;
    for (float y = 1.0f; y < 600.0f && !sliderY; y += 2.0f) {
        panel({200.0f, y}, false);
        if (hovered) sliderY = y + 1.0f;
    }
    ASSERT_TRUE(sliderY) << "no outer angle slider under the mouse";
    float left = -1.0f, right = -1.0f;
    for (float x = 0.0f; x < 600.0f; x += 1.0f) {
        panel({x, *sliderY}, false);
        if (hovered && left < 0.0f) left = x;
        if (hovered) right = x;
    }
    ASSERT_GT(right - left, 100.0f);
    // Press at the left end (the cone narrows to the inner angle: still a 2D map), drag right until past 105 degrees.
    auto drag = [&](float from, float step, const std::function<bool(float)>& done) {
        float x = from;
        panel({x, *sliderY}, true);
        while (!done(r.scene().desc().lights[0].outerAngleDegrees) && x >= left && x <= right) {
            x += step;
            panel({x, *sliderY}, true);
        }
        panel({x, *sliderY}, false);
        return x;
    };
    bool passed95 = false;
    const float end = drag(left + 1.0f, 1.0f, [&](float a) {
        passed95 = passed95 || (a >= 94.0f && a <= 96.0f);
        return a >= 105.0f;
    });
    EXPECT_TRUE(passed95) << "the drag went from a narrow cone through 95 degrees";
    ASSERT_GE(r.scene().desc().lights[0].outerAngleDegrees, 105.0f);
    ASSERT_TRUE(render::usesCubeMap(r.scene().desc().lights[0]));
    expectShadowAt(r.scene().desc().lights[0].outerAngleDegrees, "panel");
    drag(end, -1.0f, [](float a) { return a <= 95.0f; });
    ASSERT_LE(r.scene().desc().lights[0].outerAngleDegrees, 95.0f);
    ASSERT_GT(r.scene().desc().lights[0].outerAngleDegrees, 90.0f);
    ASSERT_FALSE(render::usesCubeMap(r.scene().desc().lights[0]));
    expectShadowAt(r.scene().desc().lights[0].outerAngleDegrees, "panel");
#endif
}

// A point light 0.4 m from two walls: the walls are seen at grazing angles. PCF off and on, every cube method.
TEST_F(ShadowExact, PointLightShadowsOnGrazingWallsMatchARayCastWithAndWithoutPcf) {
    std::vector<render::CubeMethod> methods{render::CubeMethod::Geometry, render::CubeMethod::SixPass};
    if (headless().device.viewportLayerArray) methods.push_back(render::CubeMethod::Instanced);
    for (int pcf : {0, 1})
        for (render::CubeMethod method : methods) {
            const std::string name = std::string("point_pcf") + std::to_string(pcf) + "_" + render::cubeMethodName(method);
            const ExactResult r = run("tests/data/scenes/shadow_exact/point_room.scene.yaml", name, 256, 256, [&](render::Renderer& renderer) {
                editLight(renderer, 0, [&](describe::Light& l) { l.shadow.pcfRadius = pcf; });
                renderer.scene().setCubeMethod(method);
            });
            EXPECT_EQ(r.litWrong, 0) << name << ": lit wall pixels rendered darker or brighter than the ray cast";
            expectExact(r, 500, name);
        }
}

TEST_F(ShadowExact, DirectionalShadowsOfALowSunMatchARayCast) {
    for (int pcf : {0, 1}) {
        const std::string name = "directional_pcf" + std::to_string(pcf);
        const ExactResult r = run("tests/data/scenes/shadow_exact/directional.scene.yaml", name, 256, 256,
                                  [&](render::Renderer& renderer) { editLight(renderer, 0, [&](describe::Light& l) { l.shadow.pcfRadius = pcf; }); });
        expectExact(r, 500, name);
    }
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// Cascades: the near 10 cm cube (object 1) and the far block (object 3) both cast their exact shadows.
TEST_F(ShadowExact, CascadesShadowANearSmallOccluderAndAFarOneExactly) {
    const std::string scene = "tests/data/scenes/shadow_exact/cascades.scene.yaml";
    const ExactResult r = run(scene, "cascades", 256, 256);
    std::fprintf(stderr, "[exact cascades] near cube: %d shadow pixels (%d wrong), far block: %d (%d wrong)\n", r.shadowByOccluder[1],
                 r.shadowWrongByOccluder[1], r.shadowByOccluder[3], r.shadowWrongByOccluder[3]);
    EXPECT_GE(r.shadowByOccluder[1], 20) << "the near cube's shadow";
    EXPECT_GE(r.shadowByOccluder[3], 20) << "the far block's shadow";
    expectExact(r, 100, "cascades");
    // Control: one map fitted to the 300 m floor loses the small cube's shadow (most of its pixels lit).
    const ExactResult single = run(scene, "cascades_single", 256, 256, [](render::Renderer& renderer) {
        editLight(renderer, 0, [&](describe::Light& l) { l.shadow.cascades = 1; });
    });
    EXPECT_GT(single.shadowWrongByOccluder[1], single.shadowByOccluder[1] / 2) << single.str();
}

// Cascades follow the camera in whole texels: a small camera move changes each cascade's map only by an
// integer number of texels (no shimmer), and a still camera re-renders nothing.
TEST_F(ShadowExact, CascadesMoveInWholeTexelsAndStayCachedForAStillCamera) {
    auto renderer = render::Renderer::create(library(), state(), "tests/data/scenes/shadow_exact/cascades.scene.yaml", logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    render::FrameSettings settings{64, 64};
    r.render(settings);
    const render::ShadowSlot before = [&] {
        const auto& s = r.scene().shadows().slots()[0];
        render::ShadowSlot copy;
        copy.viewProjection = s.viewProjection;
        copy.cascades = s.cascades;
        copy.size = s.size;
        return copy;
    }();
    ASSERT_EQ(before.cascades, 3);
    const int renders = r.scene().shadows().slots()[0].renders;
    r.render(settings);
    EXPECT_EQ(r.scene().shadows().slots()[0].renders, renders) << "still camera: cascades cached";
    // Moved 1.4 m and turned: every cascade moves (several texels), always by whole texels.
    editCamera(r, [&](describe::Camera& c) { c.position += glm::vec3(1.37f, 0.0f, -0.71f); });
    editCamera(r, [&](describe::Camera& c) { c.target += glm::vec3(2.9f, 0.3f, -0.4f); });
    r.render(settings);
    const auto& after = r.scene().shadows().slots()[0];
    for (int c = 0; c < 3; ++c) {
        const glm::mat4& a = before.viewProjection[std::size_t(c)];
        const glm::mat4& b = after.viewProjection[std::size_t(c)];
        for (const glm::vec3 p : {glm::vec3(0.0f), glm::vec3(3.0f, 0.0f, -5.0f), glm::vec3(-20.0f, 1.0f, -40.0f)}) {
            const glm::vec2 texels = (glm::vec2(a * glm::vec4(p, 1.0f)) - glm::vec2(b * glm::vec4(p, 1.0f))) * 0.5f * float(before.size);
            EXPECT_NEAR(texels.x, std::round(texels.x), 0.02) << "cascade " << c;
            EXPECT_NEAR(texels.y, std::round(texels.y), 0.02) << "cascade " << c;
            EXPECT_GE(std::abs(texels.x) + std::abs(texels.y), 1.0f) << "cascade " << c << " did not follow the camera";
        }
    }
}

// scene/1's `bias` (light-space depth) still loads, with a warning, converted exactly for point lights.
TEST_F(ShadowExact, OldBiasKeyIsConvertedToMetres) {
    auto renderer = render::Renderer::create(library(), state(), "tests/data/scenes/shadow_exact/point_room.scene.yaml", logger());
    ASSERT_TRUE(renderer.ok());
    render::Renderer& r = **renderer;
    editLight(r, 0, [&](describe::Light& l) { l.shadow.legacyBias = 0.002f; });  // what `bias: 0.002` reads as
    r.render({32, 32});
    EXPECT_NEAR(r.scene().shadows().slots()[0].depthBias, 0.002f * 20.0f, 1e-6f) << "point light: bias * range (its far plane)";
    // Directional: the old map was an ortho box of depth 4 r - 0.01 around the casters (r: half their diagonal).
    auto sun = render::Renderer::create(library(), state(), "tests/data/scenes/shadow_exact/directional.scene.yaml", logger());
    ASSERT_TRUE(sun.ok());
    editLight(*(*sun), 0, [&](describe::Light& l) { l.shadow.legacyBias = 0.001f; });
    (*sun)->render({32, 32});
    asset::Bounds b{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (const render::RenderObject& o : (*sun)->scene().objects()) {
        b.min = glm::min(b.min, o.worldBounds.min);
        b.max = glm::max(b.max, o.worldBounds.max);
    }
    const float radius = glm::length(b.max - b.min) * 0.5f;
    EXPECT_NEAR((*sun)->scene().shadows().slots()[0].depthBias, 0.001f * (4.0f * radius - 0.01f), 1e-5f);
}

}  // namespace
}  // namespace tessera::testing
