#pragma once
// The scene file as plain data: camera, pipeline reference, lights and objects.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/core/enum_names.hpp"
#include "tessera/core/result.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/describe/material_desc.hpp"

namespace tessera::describe {

inline constexpr int kSceneSchemaVersion = 1;
// Lights of one scene: point and spot lights are found per cluster of the view (engine/render
// light_clusters.hpp), so their number costs the light assignment, not every pixel; directional lights light
// every pixel and are kept to a short list.
inline constexpr std::size_t kMaxLights = 4096;
// Objects in one scene file: bench's largest generated scene is 100 000; a million aliases of one object took 27-45 s
// and 2 GB to read before this limit (issue #39 case 7).
inline constexpr std::size_t kMaxObjects = 131072;
inline constexpr std::size_t kMaxDirectionalLights = 8;
// The seed's fixed loop: the reference lighting path (pipeline `lighting: {method: reference}`) and the
// limit of the seed's own scenes' tests.
inline constexpr std::size_t kSeedMaxLights = 8;
inline constexpr long kMaxPatchCells = 65536;  // patches in one patch_grid mesh (each tessellated up to 64 x 64)

struct Camera {
    glm::vec3 position{0.0f, 2.0f, 8.0f};
    glm::vec3 target{0.0f};
    float fovDegrees = 60.0f;
    float nearPlane = 0.1f;
    float farPlane = 500.0f;
    // Depth of field focus: the distance to `target` unless set. The blur is a thin lens's: `aperture` is the
    // f-number, the focal length follows from the field of view on a full-frame sensor (`sensorHeight` mm), so a
    // wide shot is nearly all sharp and a long lens or a wide aperture blurs, as a camera does. A focus range
    // (> 0) asks for the seed's linear model instead: full blur `focusRange` metres from the focus plane.
    float focusDistance = -1.0f;
    float focusRange = 0.0f;
    float aperture = 2.8f;
    float sensorHeight = 24.0f;
    glm::vec3 up{0.0f};             // zero: +Y (-Z when looking straight up or down); glTF cameras set theirs
    bool orthographic = false;      // glTF orthographic cameras
    float orthoHalfHeight = 1.0f;   // orthographic: half the view's height in metres
    // > 0: the width / height of the frame this camera composes (glTF's aspectRatio, or xmag / ymag). A view narrower
    // than it widens the field (fov or height) so the whole frame stays in view; a wider one shows more at the sides.
    // 0: the field is the view's vertical one whatever its shape.
    float aspectRatio = 0.0f;
    [[nodiscard]] float focus() const;
    // The thin lens's circle of confusion, as a diameter in image heights, is cocScale() * (z - S) / z for a
    // point at depth z with the focus at S: f^2 / (N (S - f)) / sensor height. 0 with a focus range (the
    // linear model), and for orthographic cameras.
    [[nodiscard]] float cocScale() const;
    [[nodiscard]] float focalLengthMm() const;

    [[nodiscard]] glm::mat4 view() const;
    [[nodiscard]] glm::mat4 projection(float aspect) const;
    // The vertical field the projection uses in a view of `aspect`: fovDegrees, widened where aspectRatio asks.
    [[nodiscard]] float fovYDegrees(float aspect) const;
};

enum class LightType { Directional, Point, Spot };
enum class CubeShadowMethod { Auto, Geometry, Instanced, SixPass };

inline constexpr int kMaxCascades = 4;      // per directional light
inline constexpr int kMaxCascadeSlots = 8;  // all directional lights of a scene together

// One bias model for every light kind, in units that do not change with distance (README "Shadows"):
// the receiver point moves `normalBias` shadow texels (their world size at the receiver) along its normal and
// `depthBias` metres towards the light; the caster's depth moves `slopeBias` times its depth slope across one
// texel away from the light (polygon offset for 2D maps, the same formula in the cube-map fragment stage).
// PCF taps each compare with the receiver plane's depth under that tap.
struct ShadowSettings {
    bool enabled = false;
    int size = 1024;
    float depthBias = 0.005f;     // metres, along the light's ray
    float normalBias = 0.0f;      // shadow texels, along the receiver's normal (for receivers far from their plane)
    float slopeBias = 1.5f;       // multiples of the caster's depth slope per texel
    float legacyBias = -1.0f;     // scene/1 `bias` in light-space depth units (converted where exact, see shadow_maps.cpp); -1 none
    int pcfRadius = 1;            // PCF kernel (2r+1)^2 taps
    float extent = 0.0f;          // directional, 1 cascade: half-size of the ortho box; 0 fits the scene bounds
    // Directional lights: cascades split the camera's view from its near plane to `distance` (0: the camera's
    // far plane), at `split` between uniform (0) and logarithmic (1) spacing, blending over the last `blend`
    // fraction of each cascade. One cascade is the single map fitted to the scene (or `extent`).
    int cascades = 1;
    float cascadeDistance = 0.0f;
    float cascadeSplit = 0.75f;
    float cascadeBlend = 0.1f;
    CubeShadowMethod method = CubeShadowMethod::Auto;
};

struct Light {
    std::string name;
    SourcePos pos;
    LightType type = LightType::Point;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};
    glm::vec3 color{1.0f};
    float power = 1.0f;
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // constant, linear, quadratic
    float range = 50.0f;
    float innerAngleDegrees = 20.0f;  // spot: full intensity inside
    float outerAngleDegrees = 30.0f;  // spot: zero outside
    ShadowSettings shadow;
};

enum class MeshKind { PatchGrid, Sphere, Box, Cylinder, Model };

struct MeshSpec {
    MeshKind kind = MeshKind::Sphere;
    SourcePos pos;
    glm::vec2 size{1.0f};      // patch grid: extent in x and z; box uses boxSize
    glm::ivec2 cells{8, 8};    // patch grid cells
    float growth = 1.0f;       // patch grid: each cell this many times the one nearer the centre
    glm::vec3 boxSize{1.0f};
    float radius = 0.5f;
    float height = 1.0f;
    int segments = 32;
    int rings = 16;
    glm::vec2 uvScale{1.0f};
    std::string model;         // model file
};

struct Transform {
    glm::vec3 position{0.0f};
    glm::vec3 rotationDegrees{0.0f};  // applied as Y, then X, then Z
    glm::vec3 scale{1.0f};
    [[nodiscard]] glm::mat4 matrix() const;
};

enum class Queue { Opaque, Transparent };

// A scene object's retune of one material of its model, by the model's material name: another material file
// (`"Tire": data/materials/rubber.material.yaml`) or parameter values over the model's own
// (`"Body": {roughnessFactor: 0.2}`, typed against the PBR effect when the model loads).
struct MaterialOverride {
    std::string name;
    SourcePos pos;
    std::string file;
    Node parameters;  // the values as written (a map), typed by readMaterialValues against the effect when the model loads
};

// `model: {file: x.glb, materials: {...}, animation: 0}`: a whole model file (glTF's node tree, materials on
// the PBR effect, lights) placed by the object's transform. The one way a scene places a model: the seed's spelling
// `mesh: {type: model, file: x.obj}, material: M` is read as a placement too (effectModelPlacement), whose parts are
// drawn with the object's material M instead (see Object::material).
// One animation a placement plays: `animation: walk`, `animation: {name: walk, speed: 1.5, offset: 0.2, wrap: clamp}`,
// or a list of them blended by weight.
struct AnimationChoice {
    std::string name;     // its name or index in the file; "none" holds the rest pose
    SourcePos pos;
    float speed = 1.0f;   // animation seconds per scene second (negative plays backwards)
    float offset = 0.0f;  // animation seconds at scene time 0
    bool loop = true;     // false: clamp, held at its first and last keys
    float weight = 1.0f;  // its share where several play (shares are normalised per node)
};

struct ModelPlacement {
    std::string file;
    SourcePos pos;
    std::vector<MaterialOverride> materials;
    std::vector<AnimationChoice> animations;  // empty: the file's first animation, if any
    bool lights = true;             // the model's KHR_lights_punctual lights join the scene's
    std::string variant;            // KHR_materials_variants: the variant shown (by name); empty: the default materials
    SourcePos variantPos;
    std::string scene;              // glTF: the file's scene to place, by name or index; empty: its default scene
};

struct Object {
    std::string name;
    SourcePos pos;
    std::optional<ModelPlacement> model;  // set: the object is a whole model (its mesh only says how the file spelt it)
    MeshSpec mesh;
    // A procedural mesh's material; for a model, empty (its own materials on the PBR effect) or the effect material
    // every part is drawn with, the model's own textures on it (the `mesh: {type: model}` spelling).
    std::string material;
    SourcePos materialPos;
    Transform transform;
    // Drawn with `material` (a procedural mesh, or a model spelt `mesh: {type: model}`), not a model's own materials.
    [[nodiscard]] bool hasMaterial() const { return !model || !material.empty(); }
    Queue queue = Queue::Opaque;
    bool castShadows = true;
};

// Light arriving from every direction (image-based lighting): a uniform radiance, a physically based sky
// that follows a directional light (the sun), or a Radiance .hdr image in equirectangular layout. The engine
// builds a cube map of it, a GGX-prefiltered mip chain and its irradiance (render/environment.hpp).
enum class EnvironmentSource { Uniform, Sky, Image };

struct Sky {
    float turbidity = 3.0f;       // Preetham's haze: 1.7 very clear .. 10 hazy
    glm::vec3 ground{0.3f};       // albedo of the ground below the horizon
    std::string sun;              // the directional light whose direction it follows; empty: the first one
    SourcePos sunPos;
    bool sunDisc = true;          // draw the sun's disc in the background (its light is the light's, not the sky's)
};

// Height fog, lit by the environment (`environment.fog`): extinction density(h) = density e^(-(h - height) / falloff)
// per metre (falloff 0: the same at every height). What it scatters towards the eye is the environment's radiance
// at the horizon in the view's direction (the sky above it), times `color`, so the far distance fades into the
// sky. shaders/include/tessera/fog.glsl.
struct Fog {
    float density = 0.0f;   // per metre at `height`; 0: no fog
    float height = 0.0f;    // metres
    float falloff = 0.0f;   // metres over which the density falls by e; 0: uniform
    glm::vec3 color{1.0f};  // tint of the scattered light
    SourcePos pos;
};

struct Environment {
    bool present = false;
    SourcePos pos;
    EnvironmentSource source = EnvironmentSource::Uniform;
    glm::vec3 color{1.0f};        // uniform: its radiance; sky and image: a tint
    float intensity = 1.0f;       // multiplies it; for the sky, the zenith's luminance
    float rotationDegrees = 0.0f; // about +Y (sky and image)
    std::string image;            // .hdr file (image source)
    SourcePos imagePos;
    Sky sky;
    Fog fog;
    int size = 128;               // cube face size in texels (power of two, 16..1024)
};

// The camera of a model viewed directly (`render model.glb`): one of the model's, or framing its bounds.
struct ModelView {
    bool active = false;
    int camera = -1;                // the model's camera by glTF index; -1: the first it has, else framed
    bool cameraGiven = false;       // --camera: an error when that camera does not exist
    bool addSun = true;             // a sun and sky unless the model brings its own lights
};

struct SceneDesc {
    std::string path;
    ModelView modelView;
    std::string pipeline;
    SourcePos pipelinePos;
    Camera camera;
    glm::vec3 ambient{0.03f};
    Environment environment;
    std::vector<Light> lights;
    std::vector<Object> objects;
    // The directional light the sky follows (named by the sky, else the first); nullptr when there is none.
    [[nodiscard]] const Light* sun() const;
    // Towards the sun: from that light, or a default 44 degrees high when there is none.
    [[nodiscard]] glm::vec3 sunDirection() const;
};

[[nodiscard]] Result<SceneDesc> parseScene(const Node& root);
void validateScene(const SceneDesc& scene, const asset::AssetRoots& roots, Diagnostics& d);
// A scene file, or a model file (.gltf, .glb, .obj, ...) viewed directly: the model at the origin, the forward
// pipeline, the default sky and sun, its camera `camera` (-1: its first, or one framing it).
[[nodiscard]] Result<SceneDesc> loadScene(const std::string& path, const asset::AssetRoots& roots, int camera = -1);
[[nodiscard]] bool isModelPath(const std::string& path);
// The placement the `mesh: {type: model, file: F}` spelling stands for: F's parts in the object's space (its node tree
// baked in, no animation, no lights), drawn with the object's material. Scene files and editors make it so.
[[nodiscard]] ModelPlacement effectModelPlacement(const std::string& file, const SourcePos& pos);
[[nodiscard]] SceneDesc modelViewerScene(const std::string& modelPath, int camera);

}  // namespace tessera::describe

namespace tessera {
template <>
struct EnumNames<describe::LightType> {
    static constexpr std::array<std::string_view, 3> kNames{"directional", "point", "spot"};
};
template <>
struct EnumNames<describe::CubeShadowMethod> {
    static constexpr std::array<std::string_view, 4> kNames{"auto", "geometry", "instanced", "six_pass"};
};
template <>
struct EnumNames<describe::MeshKind> {
    static constexpr std::array<std::string_view, 5> kNames{"patch_grid", "sphere", "box", "cylinder", "model"};
};
template <>
struct EnumNames<describe::EnvironmentSource> {
    static constexpr std::array<std::string_view, 3> kNames{"color", "sky", "image"};
};
template <>
struct EnumNames<describe::Queue> {
    static constexpr std::array<std::string_view, 2> kNames{"opaque", "transparent"};
};
}  // namespace tessera
