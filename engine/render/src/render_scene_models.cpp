// RenderScene, the part that places whole models: import, render objects per node,
// posing by time, the model viewer's camera and lights.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>

#include "tessera/asset/model_import.hpp"
#include "tessera/core/text.hpp"
#include "tessera/render/render_scene.hpp"

namespace tessera::render {


namespace {
// glTF's photometric units are the scene's: a point or spot light's intensity (candela) is its power at 1 m
// with inverse-square falloff, a directional light's (lux) its power. An infinite range ends where the light
// has fallen to 1/1000 of a unit.
describe::Light sceneLight(const asset::ModelLight& l, const std::string& prefix) {
    describe::Light out;
    out.name = prefix + l.name;
    out.type = l.type == asset::ModelLightType::Directional ? describe::LightType::Directional
               : l.type == asset::ModelLightType::Spot      ? describe::LightType::Spot
                                                             : describe::LightType::Point;
    RenderScene::applyModelLight(l, out);
    return out;
}

// What the model camera `c` (as animated now) sets on the view: its projection.
void applyModelCamera(const asset::ModelCamera& c, describe::Camera& camera) {
    camera.orthographic = c.orthographic;
    camera.orthoHalfHeight = c.ymag;
    camera.fovDegrees = glm::degrees(c.yfov);
    camera.aspectRatio = c.aspect;  // the frame it composes stays whole in a narrower view
    camera.nearPlane = c.znear;
}

// A node that places a light or camera has no direction when its transform flattens space (a zero scale somewhere in
// its chain): normalising its -Z gave NaN, and a directional light turned every PBR object of the scene black.
bool hasDirection(const glm::mat4& world) {
    const float det = glm::determinant(glm::mat3(world));
    return std::isfinite(det) && std::abs(det) > 1e-12f;
}

// A light or camera looks down its node's -Z; `fallback` where the node has no direction.
glm::vec3 nodeForward(const glm::mat4& world, const glm::vec3& fallback) {
    return hasDirection(world) ? glm::normalize(glm::vec3(world * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f))) : fallback;
}

// What a placement plays: each choice by name or index ("none": nothing), the file's first animation when it names none.
std::vector<ModelInstance::Playing> chooseAnimations(const describe::ModelPlacement& placement, const asset::ModelData& model, Diagnostics& d) {
    std::vector<ModelInstance::Playing> out;
    if (placement.animations.empty()) {
        if (!model.animations.empty()) out.push_back({});
        return out;
    }
    for (const describe::AnimationChoice& choice : placement.animations) {
        if (choice.name == "none") continue;
        int found = -1;
        for (std::size_t a = 0; a < model.animations.size() && found < 0; ++a)
            if (model.animations[a].name == choice.name || std::to_string(a) == choice.name) found = static_cast<int>(a);
        if (found < 0) {
            std::vector<std::string> names;
            for (const asset::ModelAnimation& a : model.animations) names.push_back(a.name);
            std::string message = "model '" + placement.file + "' has no animation '" + choice.name + "' (it has " + std::to_string(model.animations.size()) + ")";
            if (auto near = nearest(choice.name, names)) message += " (did you mean '" + *near + "'?)";
            d.error(choice.pos, message);
            continue;
        }
        out.push_back({found, choice.speed, choice.offset, choice.weight, choice.loop});
    }
    return out;
}
}  // namespace

// One import per resolved file and chosen scene.
std::string RenderScene::importKey(const describe::ModelPlacement& placement) const {
    const std::string file = mLibrary.roots().resolve(placement.file);
    return placement.scene.empty() ? file : file + "#scene=" + placement.scene;
}

// A model file's import, once per resolved path: its messages come at the first placement (a failed import's errors
// at every placement, each of which fails).
RenderScene::ImportedModel& RenderScene::imported(const describe::ModelPlacement& placement, Diagnostics& d) {
    auto [it, first] = mImported.try_emplace(importKey(placement));
    ImportedModel& entry = it->second;
    if (first) {
        auto result = asset::importModel(mLibrary.roots().resolve(placement.file), {.roots = &mLibrary.roots(), .scene = placement.scene});
        entry.problems = result.diagnostics();
        if (result) {
            entry.data = std::make_shared<const asset::ModelData>(result.take());
            mFiles.insert(mFiles.end(), entry.data->files.begin(), entry.data->files.end());
        }
    }
    if (!entry.data) {
        for (const Diagnostic& diag : entry.problems.items())
            d.add({diag.severity, placement.pos, "cannot load model '" + placement.file + "': " + diag.message, {diag.pos}, {}});
    } else if (first) {
        for (const Diagnostic& diag : entry.problems.items())
            d.add({diag.severity, diag.pos.known() ? diag.pos : placement.pos, diag.message, {}, {}});
    }
    return entry;
}

// Every model a scene places comes through here, whichever way the file spelt it (describe::ModelPlacement).
void RenderScene::loadModel(std::size_t objectIndex, Diagnostics& d) {
    const describe::Object& o = mScene.objects[objectIndex];
    const describe::ModelPlacement& placement = *o.model;
    const ImportedModel& model = imported(placement, d);
    if (!model.data) return;
    ModelInstance instance;
    instance.object = objectIndex;
    instance.data = model.data;
    instance.pose = instance.data->nodes;
    instance.playing = chooseAnimations(placement, *instance.data, d);
    instance.lightState = instance.data->lights;
    instance.cameraState = instance.data->cameras;
    instance.pointers = playsPointers(instance);
    if (o.material.empty()) placeModelNodes(o, instance, static_cast<int>(mModels.size()), d);
    else placeWithEffectMaterial(o, *instance.data, d);
    if (placement.lights) addModelLights(o, instance, d);
    mModels.push_back(std::move(instance));
}

// The model's own materials on the PBR effect (or the scene's retune by material name), a render object per mesh of
// each node, posed with the node tree each frame.
void RenderScene::placeModelNodes(const describe::Object& o, ModelInstance& instance, int instanceIndex, Diagnostics& d) {
    const describe::ModelPlacement& placement = *o.model;
    const asset::ModelData& model = *instance.data;
    std::vector<std::string> names;
    for (const asset::ModelMaterial& m : model.pbrMaterials) names.push_back(m.name);
    // A retune names a material, or one glTF material by its index ("#3": files that name several alike).
    auto byIndex = [&](const std::string& name) {
        if (name.size() < 2 || name[0] != '#' || name.find_first_not_of("0123456789", 1) != std::string::npos) return -1;
        const long index = std::strtol(name.c_str() + 1, nullptr, 10);
        return index >= 0 && static_cast<std::size_t>(index) < names.size() ? static_cast<int>(index) : -1;
    };
    for (const describe::MaterialOverride& retune : placement.materials)
        if (byIndex(retune.name) < 0 && std::find(names.begin(), names.end(), retune.name) == names.end()) {
            std::string message = "model '" + placement.file + "' has no material '" + retune.name + "'";
            if (auto near = nearest(retune.name, names)) message += " (did you mean '" + *near + "'?)";
            d.error(retune.pos, message);
        }
    // Keyed by (material index, variant: bit 0 skinned, bit 1 morphed, bit 2 unlit); each copy listed for pointer animation.
    std::map<std::pair<int, int>, effect::Material*> materials;
    instance.materials.assign(model.pbrMaterials.size(), {});
    std::function<effect::Material*(int, int)> materialFor;
    auto make = [&](int index, int deform) -> effect::Material* {
        const describe::MaterialOverride* retune = nullptr;
        for (const describe::MaterialOverride& r : placement.materials)  // by name, then (the more precise) by index
            if (index >= 0 && static_cast<std::size_t>(index) < names.size() && r.name == names[static_cast<std::size_t>(index)] && !retune) retune = &r;
        for (const describe::MaterialOverride& r : placement.materials)
            if (index >= 0 && byIndex(r.name) == index) retune = &r;
        if (deform & 4) {  // points or lines without normals: glTF draws them unlit
            effect::Material* lit = materialFor(index, deform & 3);
            if (!lit) return materials[{index, deform}] = nullptr;
            auto made = mLibrary.unlitMaterial(*lit);
            d.append(made.diagnostics());
            return materials[{index, deform}] = made ? *made : nullptr;
        }
        if (deform != 0) {
            effect::Material* rigid = materialFor(index, 0);
            if (!rigid) return materials[{index, deform}] = nullptr;
            auto made = mLibrary.deformedMaterial(*rigid, (deform & 1) != 0, (deform & 2) != 0);
            d.append(made.diagnostics());
            return materials[{index, deform}] = made ? *made : nullptr;
        }
        const std::string key = modelMaterialKey(model.path, o.name, static_cast<std::size_t>(index));
        auto made = mLibrary.gltfMaterial(key, model, index, retune);
        d.append(made.diagnostics());
        return materials[{index, 0}] = made ? *made : nullptr;
    };
    materialFor = [&](int index, int deform) -> effect::Material* {
        if (auto it = materials.find({index, deform}); it != materials.end()) return it->second;
        effect::Material* m = make(index, deform);
        if (m && index >= 0 && static_cast<std::size_t>(index) < instance.materials.size()) instance.materials[static_cast<std::size_t>(index)].push_back(m);
        return m;
    };
    // Meshes once per file (nodes and placements share them), then a render object per mesh of each node.
    ImportedModel& file = mImported.at(importKey(placement));
    if (!file.uploaded) {
        file.uploaded = true;
        file.meshes.assign(model.meshes.size(), nullptr);
        file.morphDeltas.assign(model.meshes.size(), 0);
        const std::string fileName = std::filesystem::path(model.path).filename().string();
        for (std::size_t m = 0; m < model.meshes.size(); ++m) {
            const asset::MeshData& mesh = model.meshes[m];
            if (mesh.indices.empty()) continue;
            mMeshes.push_back(std::make_unique<GpuMesh>(GpuMesh::upload(mesh, fileName + "/" + mesh.name)));
            file.meshes[m] = mMeshes.back().get();
            file.morphDeltas[m] = static_cast<std::uint32_t>(mMorphDeltas.size());
            for (const asset::MorphTarget& target : mesh.morphTargets)
                for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
                    mMorphDeltas.push_back({glm::vec4(v < target.position.size() ? target.position[v] : glm::vec3(0.0f), 0.0f),
                                            glm::vec4(v < target.normal.size() ? target.normal[v] : glm::vec3(0.0f), 0.0f),
                                            glm::vec4(v < target.tangent.size() ? target.tangent[v] : glm::vec3(0.0f), 0.0f),
                                            glm::vec4(v < target.uv0.size() ? target.uv0[v] : glm::vec2(0.0f), v < target.uv1.size() ? target.uv1[v] : glm::vec2(0.0f)),
                                            v < target.color.size() ? target.color[v] : glm::vec4(0.0f)});
        }
    }
    const std::vector<const GpuMesh*>& gpu = file.meshes;
    const std::vector<std::uint32_t>& deltas = file.morphDeltas;
    // KHR_materials_variants: the placement's variant swaps the materials of the meshes it maps.
    int variant = -1;
    if (!placement.variant.empty()) {
        for (std::size_t v = 0; v < model.variants.size(); ++v)
            if (model.variants[v] == placement.variant) variant = static_cast<int>(v);
        if (variant < 0) {
            std::string message = "model '" + placement.file + "' has no variant '" + placement.variant + "'";
            if (model.variants.empty()) message += " (it has none: KHR_materials_variants is not in the file)";
            else if (auto near = nearest(placement.variant, model.variants)) message += " (did you mean '" + *near + "'?)";
            else {
                message += " (it has:";
                for (const std::string& name : model.variants) message += " '" + name + "'";
                message += ")";
            }
            d.error(placement.variantPos, message);
        }
    }
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
        for (int m : model.nodes[n].meshes) {
            if (m < 0 || static_cast<std::size_t>(m) >= gpu.size() || !gpu[static_cast<std::size_t>(m)]) continue;
            int materialIndex = model.meshMaterial[static_cast<std::size_t>(m)];
            if (variant >= 0 && static_cast<std::size_t>(m) < model.meshVariants.size() && model.meshVariants[static_cast<std::size_t>(m)][static_cast<std::size_t>(variant)] >= 0)
                materialIndex = model.meshVariants[static_cast<std::size_t>(m)][static_cast<std::size_t>(variant)];
            const bool skinned = gpu[static_cast<std::size_t>(m)]->skinned && static_cast<std::size_t>(m) < model.meshSkins.size() &&
                                 !model.meshSkins[static_cast<std::size_t>(m)].joints.empty();
            const bool morphed = gpu[static_cast<std::size_t>(m)]->morphTargets > 0;
            const bool unlit = !model.meshes[static_cast<std::size_t>(m)].hasNormals;
            effect::Material* material = materialFor(materialIndex, (skinned ? 1 : 0) | (morphed ? 2 : 0) | (unlit ? 4 : 0));
            if (!material) continue;
            if (material->effect().desc().tessellated()) {
                d.error(placement.pos, "object '" + o.name + "': a model's material cannot use a tessellated effect");
                continue;
            }
            RenderObject r;
            r.name = o.name + "/" + (model.nodes[n].name.empty() ? "node " + std::to_string(n) : model.nodes[n].name);
            r.mesh = gpu[static_cast<std::size_t>(m)];
            r.material = material;
            const asset::ModelMaterial* source = materialIndex >= 0 ? &model.pbrMaterials[static_cast<std::size_t>(materialIndex)] : nullptr;
            const bool blend = source && source->alphaMode == asset::AlphaMode::Blend;
            // Transmission reads the opaque scene's colour (a copy pass before the transparent queue): drawn after it.
            r.queue = blend || (source && source->transmission) ? describe::Queue::Transparent : o.queue;
            r.neverCasts = blend || r.mesh->primitive != GL_TRIANGLES;  // points and lines cast nothing
            r.castShadows = o.castShadows && !r.neverCasts;
            r.animated = !instance.playing.empty() || material->effect().desc().animated;
            r.slot = static_cast<int>(mObjects.size());
            r.instance = instanceIndex;
            r.object = static_cast<int>(instance.object);
            r.node = static_cast<int>(n);
            r.modelMesh = m;
            if (skinned) {
                r.firstJoint = static_cast<std::uint32_t>(mJointMatrices.size());
                mJointMatrices.resize(mJointMatrices.size() + model.meshSkins[static_cast<std::size_t>(m)].joints.size(), glm::mat4(1.0f));
            }
            if (morphed) {
                r.morphDeltas = deltas[static_cast<std::size_t>(m)];
                r.morphFirst = static_cast<std::uint32_t>(mMorphWeights.size());
                mMorphWeights.resize(mMorphWeights.size() + model.meshes[static_cast<std::size_t>(m)].morphTargets.size(), glm::uvec2(0));
            }
            mObjects.push_back(r);
        }
}

// The object's effect material on every part, each part's textures from the model's own material (an .obj's maps):
// the meshes baked into the object's space (one rigid piece, placed by the object's transform alone).
void RenderScene::placeWithEffectMaterial(const describe::Object& o, const asset::ModelData& model, Diagnostics& d) {
    auto material = mLibrary.material(o.material);
    d.append(material.diagnostics());
    if (!material) {
        d.add({Severity::Note, o.materialPos, "while loading material of object '" + o.name + "'", {}, {}});
        return;
    }
    for (const asset::EmbeddedImage& image : model.images) mLibrary.textures().addEmbedded(image);
    std::vector<int> meshMaterial;
    const std::vector<asset::MeshData> meshes = model.flattened(meshMaterial);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        effect::Material* used = *material;
        const int materialIndex = meshMaterial[i];
        if (materialIndex >= 0 && static_cast<std::size_t>(materialIndex) < model.materials.size()) {
            auto derived = mLibrary.modelMaterial(o.material, model.materials[static_cast<std::size_t>(materialIndex)]);
            d.append(derived.diagnostics());
            if (derived) used = *derived;
        }
        if (const GpuMesh* uploaded = uploadMesh(o, meshes[i], d)) placeMesh(o, uploaded, used, d);
    }
}

// KHR_lights_punctual joins the scene's lights (posed with the model each frame).
void RenderScene::addModelLights(const describe::Object& o, ModelInstance& instance, Diagnostics& d) {
    const describe::ModelPlacement& placement = *o.model;
    const asset::ModelData& model = *instance.data;
    for (std::size_t l = 0; l < model.lights.size(); ++l) {
        const bool directional = model.lights[l].type == asset::ModelLightType::Directional;
        if (directional && std::count_if(mScene.lights.begin(), mScene.lights.end(), [](const describe::Light& x) {
                               return x.type == describe::LightType::Directional;
                           }) >= static_cast<long>(describe::kMaxDirectionalLights)) {
            d.warning(placement.pos, "model '" + placement.file + "': light " + std::to_string(l) + " is directional and the scene already has " +
                                         std::to_string(describe::kMaxDirectionalLights) + "; it is left out");
            continue;
        }
        if (mScene.lights.size() >= describe::kMaxLights) {
            d.warning(placement.pos, "model '" + placement.file + "' has " + std::to_string(model.lights.size()) + " lights; the scene holds " +
                                         std::to_string(describe::kMaxLights) + ", so " + std::to_string(model.lights.size() - l) + " are left out");
            break;
        }
        instance.lights.emplace_back(mScene.lights.size(), static_cast<int>(l));
        mScene.lights.push_back(sceneLight(model.lights[l], o.name + "/"));
        mScene.lights.back().pos = placement.pos;
        mScene.lights.back().direction = glm::vec3(0.0f, 0.0f, -1.0f);  // until its node has a direction
        const int node = model.lights[l].node;
        if (node >= 0 && static_cast<std::size_t>(node) < instance.pose.size() &&
            !hasDirection(asset::worldTransforms(instance.pose)[static_cast<std::size_t>(node)]))
            d.warning(placement.pos, "model '" + placement.file + "': light " + std::to_string(l) + " ('" + model.lights[l].name + "') is on node " +
                                         std::to_string(node) + ", whose transform has a zero scale: it has no direction, so it points down -Z");
    }
}


// The instance's pose at scene time `time`: each animation it plays sampled, blended by weight. A channel overwrites
// what it animates every frame and nothing else changes, so poses start at rest once (load, setAnimation) and are
// never copied again.
void RenderScene::animate(ModelInstance& instance, float time) {
    const asset::ModelData& model = *instance.data;
    if (instance.playing.empty()) return;
    auto sampled = [&](const ModelInstance::Playing& p, std::vector<asset::ModelNode>& pose) {
        const asset::ModelAnimation& a = model.animations[static_cast<std::size_t>(p.animation)];
        asset::sampleAnimationAt(a, asset::animationTime(a, time, p.speed, p.offset, p.loop), pose);
    };
    if (instance.playing.size() == 1) {
        sampled(instance.playing.front(), instance.pose);
        return;
    }
    if (instance.blended.size() != instance.playing.size()) instance.blended.assign(instance.playing.size(), model.nodes);
    std::vector<std::pair<const std::vector<asset::ModelNode>*, float>> weighted;
    for (std::size_t i = 0; i < instance.blended.size(); ++i) {
        sampled(instance.playing[i], instance.blended[i]);
        weighted.emplace_back(&instance.blended[i], instance.playing[i].weight);
    }
    asset::blendPoses(weighted, instance.pose);
}

void RenderScene::applyModelLight(const asset::ModelLight& l, describe::Light& out) {
    out.color = glm::max(l.color, glm::vec3(0.0f));
    out.power = std::max(l.intensity, 0.0f);
    out.attenuation = {0.0f, 0.0f, 1.0f};
    const float brightest = out.power * std::max({out.color.r, out.color.g, out.color.b});
    out.range = l.range > 0.0f ? l.range : std::clamp(std::sqrt(brightest * 1000.0f), 1.0f, 1000.0f);
    const float inner = std::clamp(l.innerCone, 0.0f, 1.5707963f), outer = std::clamp(l.outerCone, inner, 1.5707963f);
    out.innerAngleDegrees = glm::degrees(inner) * 2.0f;  // the scene gives full cone angles
    out.outerAngleDegrees = std::max(glm::degrees(outer) * 2.0f, out.innerAngleDegrees + 0.01f);
}

bool RenderScene::playsPointers(const ModelInstance& instance) {
    for (const ModelInstance::Playing& p : instance.playing)
        for (const asset::AnimationChannel& c : instance.data->animations[static_cast<std::size_t>(p.animation)].channels)
            if (c.property == asset::AnimationChannel::Property::Pointer) return true;
    return false;
}

void RenderScene::animatePointers(ModelInstance& instance, float time) {
    using K = asset::AnimationPointer::Kind;
    const asset::ModelData& model = *instance.data;
    bool cameraChanged = false;
    // Several animations playing: each writes what it points at in turn (the last one listed wins where two overlap).
    for (const ModelInstance::Playing& p : instance.playing) {
        const asset::ModelAnimation& a = model.animations[static_cast<std::size_t>(p.animation)];
        const float t = asset::animationTime(a, time, p.speed, p.offset, p.loop);
        for (const asset::AnimationChannel& c : a.channels) {
            if (c.property != asset::AnimationChannel::Property::Pointer || c.width <= 0 || c.width > 4 || c.times.empty()) continue;
            float v[4] = {0.0f, 0.0f, 0.0f, 0.0f};
            c.sample(t, v);
            const auto index = static_cast<std::size_t>(c.pointer.index);
            const std::string& property = c.pointer.property;
            if (c.pointer.kind == K::Material && index < instance.materials.size()) {
                for (effect::Material* m : instance.materials[index]) {
                    std::vector<float> value = m->value(property);
                    const auto first = static_cast<std::size_t>(c.pointer.component);
                    if (value.size() < first + static_cast<std::size_t>(c.width)) continue;  // not a parameter of this material
                    if (std::equal(v, v + c.width, value.begin() + static_cast<std::ptrdiff_t>(first))) continue;
                    std::copy(v, v + c.width, value.begin() + static_cast<std::ptrdiff_t>(first));
                    m->set(property, value);
                }
            } else if (c.pointer.kind == K::Light && index < instance.lightState.size()) {
                asset::ModelLight& l = instance.lightState[index];
                if (property == "color") l.color = {v[0], v[1], v[2]};
                else if (property == "intensity") l.intensity = v[0];
                else if (property == "range") l.range = v[0];
                else if (property == "innerCone") l.innerCone = v[0];
                else if (property == "outerCone") l.outerCone = v[0];
                for (const auto& [light, modelLight] : instance.lights)
                    if (static_cast<std::size_t>(modelLight) == index) applyModelLight(l, mScene.lights[light]);
            } else if (c.pointer.kind == K::Camera && index < instance.cameraState.size()) {
                asset::ModelCamera& camera = instance.cameraState[index];
                if (property == "yfov") camera.yfov = std::clamp(v[0], 1e-3f, 3.14f);
                else if (property == "znear") camera.znear = std::max(v[0], 1e-6f);
                else if (property == "zfar") camera.zfar = std::max(v[0], 0.0f);
                else if (property == "ymag") camera.ymag = std::max(std::abs(v[0]), 1e-6f);
                cameraChanged = cameraChanged || static_cast<int>(index) == mViewCamera;
            }
        }
    }
    // The view follows the model camera it looks through (a model view's first model).
    if (cameraChanged && mScene.modelView.active && !mModels.empty() && &instance == &mModels.front()) {
        const asset::ModelCamera& c = instance.cameraState[static_cast<std::size_t>(mViewCamera)];
        applyModelCamera(c, mScene.camera);
        if (c.zfar > 0.0f) mScene.camera.farPlane = c.zfar;
    }
}

void RenderScene::poseModels(float time) {
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); };
    // World transforms once per instance (parents before children), so a deep tree costs its nodes, not nodes x depth.
    auto start = Clock::now();
    for (ModelInstance& instance : mModels) {
        const asset::ModelData& model = *instance.data;
        animate(instance, time);
        if (instance.pointers) animatePointers(instance, time);
        // The object's transform is read every frame: moving it (an inspector, an editor) moves the whole tree.
        instance.placement = mScene.objects[instance.object].transform.matrix();
        const glm::mat4& placement = instance.placement;
        asset::worldTransforms(instance.pose, instance.world);
        instance.shown.resize(instance.pose.size());
        for (std::size_t n = 0; n < instance.pose.size(); ++n) {  // parents first
            const int parent = instance.pose[n].parent;
            instance.shown[n] = instance.pose[n].visible && (parent < 0 || static_cast<std::size_t>(parent) >= n || instance.shown[static_cast<std::size_t>(parent)]);
        }
        for (const auto& [light, index] : instance.lights) {
            const asset::ModelLight& l = model.lights[static_cast<std::size_t>(index)];
            const glm::mat4 m = placement * instance.world[static_cast<std::size_t>(l.node)];
            mScene.lights[light].position = glm::vec3(m[3]);
            mScene.lights[light].direction = nodeForward(m, mScene.lights[light].direction);  // keeps the last while flattened
        }
    }
    mPoseTimes.animateMs = since(start);
    start = Clock::now();
    for (RenderObject& r : mObjects) {
        if (r.instance < 0) continue;
        const ModelInstance& instance = mModels[static_cast<std::size_t>(r.instance)];
        if (r.modelMesh >= 0 && (r.mesh->skinned || r.mesh->morphTargets > 0)) deform(r, instance);
        else r.model = instance.placement * instance.world[static_cast<std::size_t>(r.node)];
        r.nodeHidden = r.node >= 0 && static_cast<std::size_t>(r.node) < instance.shown.size() && !instance.shown[static_cast<std::size_t>(r.node)];
    }
    mPoseTimes.jointsMs = since(start);
    start = Clock::now();
    std::size_t exactBoundsBudget = mExactBoundsBudget;
    for (RenderObject& r : mObjects) {
        if (r.instance < 0) continue;
        if (r.modelMesh >= 0 && (r.mesh->skinned || r.mesh->morphTargets > 0)) deformedBounds(r, mModels[static_cast<std::size_t>(r.instance)], exactBoundsBudget);
        else r.worldBounds = transformBounds(r.mesh->bounds, r.model);
    }
    mPoseTimes.boundsMs = since(start);
}

void RenderScene::viewModel(Diagnostics& d) {
    if (mModels.empty()) return;
    const ModelInstance& instance = mModels.front();
    const asset::ModelData& model = *instance.data;
    // The sun and sky stand in for lights the model does not bring.
    if (!instance.lights.empty()) {
        mScene.lights.erase(mScene.lights.begin());  // the viewer's sun, placed first
        for (ModelInstance& m : mModels)
            for (auto& [light, index] : m.lights) --light;
        mScene.environment.sky.sunDisc = false;
    }
    poseModels(0.0f);
    asset::Bounds bounds{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (const RenderObject& r : mObjects) {
        bounds.min = glm::min(bounds.min, r.worldBounds.min);
        bounds.max = glm::max(bounds.max, r.worldBounds.max);
    }
    const glm::vec3 center = (bounds.min + bounds.max) * 0.5f;
    const float radius = std::max(1e-3f, glm::length(bounds.max - bounds.min) * 0.5f);
    describe::Camera& camera = mScene.camera;
    int index = mScene.modelView.camera;
    if (index < 0)
        for (std::size_t c = 0; c < model.cameras.size() && index < 0; ++c)
            if (model.cameras[c].node >= 0) index = static_cast<int>(c);
    if (mScene.modelView.cameraGiven && (index >= static_cast<int>(model.cameras.size()) || model.cameras[static_cast<std::size_t>(index)].node < 0)) {
        d.error(SourcePos{mScene.path}, "the model has no camera " + std::to_string(index) + " (it has " + std::to_string(model.cameras.size()) +
                                            " placed in its scene; cameras count from 0)");
        return;
    }
    if (index >= 0) {
        const asset::ModelCamera& c = model.cameras[static_cast<std::size_t>(index)];
        const glm::mat4 world = mScene.objects[instance.object].transform.matrix() * asset::worldTransforms(instance.pose)[static_cast<std::size_t>(c.node)];
        if (!hasDirection(world)) {
            d.warning(SourcePos{mScene.path}, "the model's camera " + std::to_string(index) + " is on node " + std::to_string(c.node) +
                                                  ", whose transform has a zero scale (no direction): the view frames the model instead");
            index = -1;
        }
    }
    if (index >= 0) {
        const asset::ModelCamera& c = model.cameras[static_cast<std::size_t>(index)];
        const glm::mat4 world = mScene.objects[instance.object].transform.matrix() * asset::worldTransforms(instance.pose)[static_cast<std::size_t>(c.node)];
        camera.position = glm::vec3(world[3]);
        const glm::vec3 forward = nodeForward(world, glm::vec3(0.0f, 0.0f, -1.0f));
        camera.target = camera.position + forward * std::max(glm::dot(center - camera.position, forward), radius * 0.1f);
        camera.up = glm::normalize(glm::vec3(world * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f)));
        applyModelCamera(c, camera);
        camera.farPlane = c.zfar > 0.0f ? c.zfar : std::max(1000.0f, glm::length(center - camera.position) + radius * 4.0f);
        mViewCamera = index;
        return;
    }
    // No camera: one in front, a little above and to the right, the whole bounding sphere in view.
    camera.fovDegrees = 45.0f;
    camera.aspectRatio = 0.0f;
    const float distance = radius / std::sin(glm::radians(camera.fovDegrees) * 0.5f) * 1.05f;
    camera.target = center;
    camera.position = center + glm::normalize(glm::vec3(0.3f, 0.25f, 1.0f)) * distance;
    camera.nearPlane = std::max(1e-4f, distance - radius * 1.5f) * 0.5f;
    camera.farPlane = distance + radius * 4.0f;
}

}  // namespace tessera::render
