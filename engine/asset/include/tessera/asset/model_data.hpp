#pragma once
// What a model file brings, CPU side (no GL): meshes, the node tree that places them, materials in glTF's
// metallic-roughness terms, punctual lights, cameras and node animations. Filled by asset::importModel.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "tessera/asset/mesh_data.hpp"

namespace tessera::asset {

// Texture paths a model file names for one of its materials (absolute or relative to the model file's folder,
// already resolved to a path that can be opened; empty when the file names none). What `bind: model.*`
// parameters of an effect receive (the seed's lit effect on an OBJ).
struct ModelMaterialTextures {
    std::string name;
    std::string color;
    std::string normal;
    std::string ambientOcclusion;
    std::string roughness;
};

enum class TextureWrap { Repeat, Clamp, Mirror };
enum class TextureFilter { Nearest, Linear, Trilinear };  // Trilinear: linear within and between mip levels

// A glTF sampler (wrapS/wrapT, magFilter/minFilter), in the engine's terms.
struct TextureSampling {
    TextureWrap wrapU = TextureWrap::Repeat;
    TextureWrap wrapV = TextureWrap::Repeat;
    TextureFilter minify = TextureFilter::Trilinear;
    TextureFilter magnify = TextureFilter::Linear;  // Nearest or Linear
};

// One glTF textureInfo: which image, which UV set, KHR_texture_transform (in glTF's uv space, origin top left).
struct ModelTexture {
    std::string image;  // a file path, or the name of an image in ModelData::images; empty: no texture
    int uvSet = 0;
    glm::vec2 offset{0.0f};
    glm::vec2 scale{1.0f};
    float rotation = 0.0f;  // radians
    TextureSampling sampling;
    [[nodiscard]] bool present() const { return !image.empty(); }
};

enum class AlphaMode { Opaque, Mask, Blend };

// A glTF 2.0 material with the extensions the PBR effect implements.
struct ModelMaterial {
    std::string name;
    std::string where;  // "materials[2]", for messages
    glm::vec4 baseColor{1.0f};
    float metallic = 1.0f;
    float roughness = 1.0f;
    float normalScale = 1.0f;
    float occlusionStrength = 1.0f;
    glm::vec3 emissive{0.0f};
    float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    bool unlit = false;             // KHR_materials_unlit
    bool clearcoat = false;         // KHR_materials_clearcoat present
    float clearcoatFactor = 0.0f;
    float clearcoatRoughness = 0.0f;
    float clearcoatNormalScale = 1.0f;
    bool specular = false;          // KHR_materials_ior or KHR_materials_specular present
    float ior = 1.5f;               // KHR_materials_ior
    float specularFactor = 1.0f;    // KHR_materials_specular
    glm::vec3 specularColor{1.0f};
    bool transmission = false;      // KHR_materials_transmission present (KHR_materials_volume only counts with it)
    float transmissionFactor = 0.0f;
    float thickness = 0.0f;         // KHR_materials_volume, in the mesh's units (0: thin-walled)
    float attenuationDistance = 0.0f;  // 0: infinite (glTF's default)
    glm::vec3 attenuationColor{1.0f};
    bool sheen = false;             // KHR_materials_sheen present
    glm::vec3 sheenColor{0.0f};
    float sheenRoughness = 0.0f;
    float dispersion = 0.0f;        // KHR_materials_dispersion (with transmission)
    bool anisotropy = false;        // KHR_materials_anisotropy present
    float anisotropyStrength = 0.0f;
    float anisotropyRotation = 0.0f;  // radians
    bool iridescence = false;       // KHR_materials_iridescence present
    float iridescenceFactor = 0.0f;
    float iridescenceIor = 1.3f;
    float iridescenceThicknessMinimum = 100.0f;  // nanometres
    float iridescenceThicknessMaximum = 400.0f;
    bool diffuseTransmission = false;  // KHR_materials_diffuse_transmission present
    float diffuseTransmissionFactor = 0.0f;
    glm::vec3 diffuseTransmissionColor{1.0f};
    bool specularGlossiness = false;   // converted from KHR_materials_pbrSpecularGlossiness (drawn through `specular`)
    bool vertexColors = false;      // a primitive using it has COLOR_0 (set per mesh by the importer)
    ModelTexture baseColorTexture, metallicRoughnessTexture, normalTexture, occlusionTexture, emissiveTexture;
    ModelTexture clearcoatTexture, clearcoatRoughnessTexture, clearcoatNormalTexture;
    ModelTexture specularTexture, specularColorTexture;
    ModelTexture transmissionTexture, thicknessTexture;
    ModelTexture sheenColorTexture, sheenRoughnessTexture;
    ModelTexture anisotropyTexture, iridescenceTexture, iridescenceThicknessTexture;
    ModelTexture diffuseTransmissionTexture, diffuseTransmissionColorTexture;
    ModelTexture specularGlossinessTexture;  // KHR_materials_pbrSpecularGlossiness: RGB specular, A glossiness
};

// A node of the model's tree. Its local transform is translation * rotation * scale.
struct ModelNode {
    std::string name;
    int parent = -1;                // index into ModelData::nodes; -1 for a root
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    std::vector<int> meshes;        // indices into ModelData::meshes
    std::vector<float> weights;     // morph target weights (the mesh's defaults, the node's, then animated)
    bool visible = true;            // KHR_node_visibility: false hides it and every node below it (animatable)
    [[nodiscard]] glm::mat4 local() const;
};

struct ModelCamera {
    std::string name;
    int node = -1;                  // the node that places it (it looks down its -Z, +Y up)
    bool orthographic = false;
    float yfov = 0.8f;              // radians (perspective)
    float aspect = 0.0f;            // aspectRatio (perspective) or xmag / ymag (orthographic): the frame it composes; 0: the viewport's
    float ymag = 1.0f;              // half height (orthographic)
    float znear = 0.1f;
    float zfar = 0.0f;              // 0: infinite (perspective)
};

enum class ModelLightType { Directional, Point, Spot };

// KHR_lights_punctual as written: intensity in candela (point, spot) or lux (directional).
struct ModelLight {
    std::string name;
    int node = -1;                  // the node that places it (it points down its -Z)
    ModelLightType type = ModelLightType::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;             // 0: infinite
    float innerCone = 0.0f;         // radians
    float outerCone = 0.7853982f;
};

// Keyframes of one node property, as glTF's animation samplers hold them. Values per key: translation and scale
// xyz, rotation a quaternion (x, y, z, w), weights one per morph target (`width` of them). CUBICSPLINE keys hold
// three such groups each: the in-tangent, the value, the out-tangent (glTF 2.0, Appendix C).
// KHR_animation_pointer: a channel that animates a material, light or camera property instead of a node's.
struct AnimationPointer {
    enum class Kind { Material, Light, Camera };
    Kind kind = Kind::Material;
    int index = -1;                 // into pbrMaterials, lights or cameras (document order)
    // Material: the PBR effect's parameter (baseColorFactor, baseColorUvTransform, ...); light: color, intensity,
    // range, innerCone, outerCone; camera: yfov, znear, zfar, xmag, ymag.
    std::string property;
    int component = 0;              // the first component of `property` the value writes (a texture transform's scale: 2)
};

struct AnimationChannel {
    enum class Property { Translation, Rotation, Scale, Weights, Pointer, Visible };  // Visible: KHR_node_visibility through a pointer
    enum class Interpolation { Step, Linear, CubicSpline };
    int node = -1;                  // -1 for a pointer
    Property property = Property::Translation;
    AnimationPointer pointer;       // what a Pointer channel animates
    Interpolation interpolation = Interpolation::Linear;
    int width = 3;                  // floats per value: 3, 4, the morph target count, or the pointer property's
    std::vector<float> times;       // seconds, increasing
    std::vector<float> values;      // times.size() * width (x3 for CUBICSPLINE)
    // LINEAR rotations: per key interval, the angle a between its two keys along the shorter arc, sin a, cos a and
    // 1 / sin a (prepare() fills it and normalises the keys; sample() works without, computing them each time).
    std::vector<glm::vec4> arcs;
    // The value at `seconds` (held before the first key and after the last), `width` floats into `out`.
    void sample(float seconds, float* out) const;
    // What sample() can compute once: the arcs of a LINEAR rotation. Called by the importers once the keys are read.
    void prepare();
};

struct ModelAnimation {
    std::string name;
    float duration = 0.0f;          // seconds: the last key of any channel
    std::vector<AnimationChannel> channels;
};

// A skin (glTF 2.0 skins): the nodes that are its joints and, per joint, the inverse bind matrix that takes a vertex
// from the skinned mesh's space into the joint's at rest. A skinned vertex is sum_i w_i * world(joint_i) * IBM_i * p,
// in the model's space: the skinned mesh's own node transform is not used (the spec's rule).
struct ModelSkin {
    std::vector<int> joints;             // indices into ModelData::nodes
    std::vector<glm::mat4> inverseBind;  // one per joint
    std::vector<Bounds> jointBounds;     // per joint: the mesh's vertices it moves, at rest (min > max: none)
    Bounds unweightedBounds{glm::vec3(1e30f), glm::vec3(-1e30f)};  // the vertices no joint weighs (they stay at rest)
    std::size_t influences = 0;          // non-zero (vertex, joint) weights over the mesh (what exact bounds cost)
};

// An image stored inside the model file (a .glb's binary chunk, a data URI): still encoded (PNG, JPEG).
struct EmbeddedImage {
    std::string name;               // what ModelTexture::image says: "<model path>|image<N>"
    std::shared_ptr<const std::string> encoded;
};

struct ModelData {
    std::string path;
    bool gltf = false;                            // materials came from the glTF document itself
    std::vector<MeshData> meshes;                 // triangles, with normals, UVs, tangents and bitangents, in node space
    std::vector<int> meshMaterial;                // index into materials, per mesh; -1 for the default material
    std::vector<ModelSkin> meshSkins;             // per mesh: its joints (none for a rigid mesh); see MeshData::skin
    std::vector<ModelMaterialTextures> materials; // the maps per material (for effects that `bind: model.*`)
    std::vector<ModelMaterial> pbrMaterials;      // the same materials in glTF terms
    std::vector<ModelNode> nodes;                 // parents before children
    std::vector<ModelCamera> cameras;
    std::vector<ModelLight> lights;
    std::vector<ModelAnimation> animations;
    std::vector<EmbeddedImage> images;
    std::vector<std::string> files;               // every file it was read from (the model, .bin buffers, .mtl)
    // KHR_materials_variants: the variants' names, and per mesh the material each variant gives it (an index into
    // pbrMaterials; -1: the mesh keeps its own). Empty without the extension.
    std::vector<std::string> variants;
    std::vector<std::vector<int>> meshVariants;

    // Node world transforms (root to leaf products) at rest, or with the animation sampled at `seconds`.
    [[nodiscard]] std::vector<glm::mat4> worldTransforms() const;
    // Every mesh instance with its node's rest transform baked into the vertices (for effects that take one
    // mesh per material, the seed's lit effect on an OBJ), with its material index in `materials`.
    [[nodiscard]] std::vector<MeshData> flattened(std::vector<int>& materials) const;
    // The bounds of every mesh instance at rest, in model space; min > max when there is nothing.
    [[nodiscard]] Bounds bounds() const;
};

// Node locals (and morph weights) with `animation` sampled at `seconds` (looping over its duration), in place.
void sampleAnimation(const ModelAnimation& animation, float seconds, std::vector<ModelNode>& nodes);
// The same at `seconds` of the animation itself (before its first key and after its last the ends hold).
void sampleAnimationAt(const ModelAnimation& animation, float seconds, std::vector<ModelNode>& nodes);
// The animation's own time at scene time `sceneSeconds`: offset + speed * t, wrapped into [0, duration) or clamped to it.
[[nodiscard]] float animationTime(const ModelAnimation& animation, float sceneSeconds, float speed, float offset, bool loop);
// Poses blended by weight, node by node: translation, scale and morph weights averaged, rotations averaged on the
// same hemisphere and normalised. Weights are normalised (all 0: the first pose). Every pose has `out`'s nodes.
void blendPoses(const std::vector<std::pair<const std::vector<ModelNode>*, float>>& poses, std::vector<ModelNode>& out);
// Joint matrices of `skin` for node world transforms `world` (model space): world[joint] * inverseBind, appended.
void skinMatrices(const ModelSkin& skin, const std::vector<glm::mat4>& world, std::vector<glm::mat4>& out);
// World transforms of `nodes` (parents before children).
[[nodiscard]] std::vector<glm::mat4> worldTransforms(const std::vector<ModelNode>& nodes);
// The same into `out` (resized; no allocation once it has the size): what a frame uses.
void worldTransforms(const std::vector<ModelNode>& nodes, std::vector<glm::mat4>& out);

}  // namespace tessera::asset
