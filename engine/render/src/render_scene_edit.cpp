// The edit API of RenderScene: editors change the scene: objects moved, added and removed, lights added and removed. Each
// keeps the render objects, model instances and light indices consistent and rebuilds what depends on them.
#include <algorithm>

#include "tessera/asset/model_data.hpp"
#include "tessera/render/render_scene.hpp"

namespace tessera::render {

Diagnostics RenderScene::insertObject(std::size_t index, describe::Object object) {
    index = std::min(index, mScene.objects.size());
    auto shift = [&](int by) {
        for (RenderObject& r : mObjects)
            if (r.object >= static_cast<int>(index)) r.object += by;
        for (ModelInstance& m : mModels)
            if (m.object >= index) m.object = static_cast<std::size_t>(static_cast<long>(m.object) + by);
    };
    shift(1);
    mScene.objects.insert(mScene.objects.begin() + static_cast<std::ptrdiff_t>(index), std::move(object));
    const std::size_t objects = mObjects.size(), models = mModels.size(), lights = mScene.lights.size();
    Diagnostics d;
    buildObject(index, d);
    if (d.hasErrors()) {  // as it was: nothing of the object stays
        mObjects.resize(objects);
        mModels.resize(models);
        mScene.lights.resize(lights);
        mScene.objects.erase(mScene.objects.begin() + static_cast<std::ptrdiff_t>(index));
        shift(-1);
        return d;
    }
    if (mModels.size() > models) poseModels(0.0f);
    d.append(rebuildWorld(mScene.lights.size() != lights));
    return d;
}

void RenderScene::removeObject(std::size_t index) {
    if (index >= mScene.objects.size()) return;
    // Its model's lights leave the scene's lights; the other models' light indices close the gap.
    std::vector<std::size_t> lightsGone;
    std::vector<int> newInstance(mModels.size(), -1);
    std::vector<ModelInstance> kept;
    for (std::size_t m = 0; m < mModels.size(); ++m) {
        if (mModels[m].object == index) {
            for (const auto& [light, l] : mModels[m].lights) lightsGone.push_back(light);
            continue;
        }
        newInstance[m] = static_cast<int>(kept.size());
        kept.push_back(std::move(mModels[m]));
    }
    mModels = std::move(kept);
    std::sort(lightsGone.rbegin(), lightsGone.rend());
    for (const std::size_t light : lightsGone) mScene.lights.erase(mScene.lights.begin() + static_cast<std::ptrdiff_t>(light));
    for (ModelInstance& m : mModels) {
        if (m.object > index) --m.object;
        for (auto& [light, l] : m.lights)
            light -= static_cast<std::size_t>(std::count_if(lightsGone.begin(), lightsGone.end(), [&](std::size_t g) { return g < light; }));
    }
    std::erase_if(mObjects, [&](const RenderObject& r) { return r.object == static_cast<int>(index); });
    for (std::size_t i = 0; i < mObjects.size(); ++i) {
        RenderObject& r = mObjects[i];
        r.slot = static_cast<int>(i);
        if (r.object > static_cast<int>(index)) --r.object;
        if (r.instance >= 0) r.instance = newInstance[static_cast<std::size_t>(r.instance)];
    }
    mScene.objects.erase(mScene.objects.begin() + static_cast<std::ptrdiff_t>(index));
    (void)rebuildWorld(!lightsGone.empty());
}

Diagnostics RenderScene::setDebugViews(std::size_t object, unsigned views) {
    if (object >= mScene.objects.size()) return {};
    const int o = static_cast<int>(object);
    std::erase_if(mObjects, [&](const RenderObject& r) { return r.object == o && r.debugView >= 0; });
    Diagnostics d;
    std::vector<RenderObject> overlays;
    for (int v = 0; v < static_cast<int>(DebugView::Count); ++v) {
        if (!(views & debugViewBit(static_cast<DebugView>(v)))) continue;
        auto material = mLibrary.material(kDebugViewMaterials[v]);
        d.append(material.diagnostics());
        if (!material) continue;
        for (const RenderObject& r : mObjects) {
            if (r.object != o || r.mesh->patches || r.mesh->primitive != GL_TRIANGLES) continue;  // the views' geometry stages take triangles
            RenderObject overlay = r;
            overlay.material = *material;
            // Over a skinned or morphed part, the view's own deformed copy: it draws the pose, not the rest shape.
            if (r.mesh->skinned || r.mesh->morphTargets > 0) {
                auto deformed = mLibrary.deformedMaterial(**material, r.mesh->skinned, r.mesh->morphTargets > 0);
                d.append(deformed.diagnostics());
                if (!deformed) continue;
                overlay.material = *deformed;
            }
            overlay.queue = describe::Queue::Transparent;
            overlay.castShadows = false;
            overlay.animated = false;
            overlay.debugView = v;  // hidden as its object is
            overlays.push_back(std::move(overlay));
        }
    }
    mObjects.insert(mObjects.end(), overlays.begin(), overlays.end());
    for (std::size_t i = 0; i < mObjects.size(); ++i) mObjects[i].slot = static_cast<int>(i);
    d.append(rebuildWorld(false));
    return d;
}

bool RenderScene::readsEngineTexture(const std::string& name) const {
    for (const RenderObject& r : mObjects) {
        if (!r.shown() || !r.material) continue;
        if (const effect::CompiledProgram* program = r.material->drawProgram(describe::PassKind::Forward); program && program->engineUnit(name) >= 0) return true;
    }
    return false;
}

bool RenderScene::modelLight(std::size_t light) const {
    for (const ModelInstance& m : mModels)
        for (const auto& [index, unused] : m.lights)
            if (index == light) return true;
    return false;
}

void RenderScene::setHidden(std::size_t object, bool hidden) {
    for (RenderObject& r : mObjects)
        if (r.object == static_cast<int>(object)) r.hidden = hidden;
}

bool RenderScene::hidden(std::size_t object) const {
    for (const RenderObject& r : mObjects)
        if (r.object == static_cast<int>(object)) return r.hidden;
    return false;
}

unsigned RenderScene::debugViews(std::size_t object) const {
    unsigned views = 0;
    for (const RenderObject& r : mObjects)
        if (r.object == static_cast<int>(object) && r.debugView >= 0) views |= debugViewBit(static_cast<DebugView>(r.debugView));
    return views;
}

void RenderScene::setLight(std::size_t index, const describe::Light& light) {
    if (index >= mScene.lights.size()) return;
    const bool layout = shadowLayoutChanged(mScene.lights[index], light);
    mScene.lights[index] = light;
    if (layout) layOutShadows();
}

void RenderScene::insertLight(std::size_t index, describe::Light light) {
    index = std::min(index, mScene.lights.size());
    for (ModelInstance& m : mModels)
        for (auto& [l, modelLight] : m.lights)
            if (l >= index) ++l;
    mScene.lights.insert(mScene.lights.begin() + static_cast<std::ptrdiff_t>(index), std::move(light));
    layOutShadows();
}

void RenderScene::removeLight(std::size_t index) {
    if (index >= mScene.lights.size()) return;
    for (ModelInstance& m : mModels) {
        std::erase_if(m.lights, [&](const std::pair<std::size_t, int>& l) { return l.first == index; });
        for (auto& [l, modelLight] : m.lights)
            if (l > index) --l;
    }
    mScene.lights.erase(mScene.lights.begin() + static_cast<std::ptrdiff_t>(index));
    layOutShadows();
}

void RenderScene::setTransform(std::size_t object, const describe::Transform& transform) {
    if (object >= mScene.objects.size()) return;
    mScene.objects[object].transform = transform;
    transformChanged(object);  // a model's instance takes it from the scene in the next frame's pose
}

void RenderScene::setObjectName(std::size_t object, const std::string& name) {
    if (object < mScene.objects.size()) mScene.objects[object].name = name;
}

void RenderScene::setCastShadows(std::size_t object, bool casts) {
    if (object >= mScene.objects.size()) return;
    mScene.objects[object].castShadows = casts;
    for (RenderObject& r : mObjects)
        if (r.object == static_cast<int>(object) && r.debugView < 0) r.castShadows = casts && !r.neverCasts;
}

void RenderScene::setAnimation(std::size_t model, int animation) {
    if (model >= mModels.size()) return;
    ModelInstance& instance = mModels[model];
    const bool valid = animation >= 0 && static_cast<std::size_t>(animation) < instance.data->animations.size();
    // What the old animation pointed at goes back to the file's values (materials as made, lights, cameras).
    for (const ModelInstance::Playing& p : instance.playing)
        for (const asset::AnimationChannel& c : instance.data->animations[static_cast<std::size_t>(p.animation)].channels) {
            if (c.property != asset::AnimationChannel::Property::Pointer || c.pointer.kind != asset::AnimationPointer::Kind::Material) continue;
            if (static_cast<std::size_t>(c.pointer.index) >= instance.materials.size()) continue;
            for (effect::Material* m : instance.materials[static_cast<std::size_t>(c.pointer.index)])
                for (const describe::MaterialValue& v : m->desc().values)
                    if (v.name == c.pointer.property && !v.values.empty()) m->set(v.name, v.values);
        }
    instance.lightState = instance.data->lights;
    instance.cameraState = instance.data->cameras;
    for (const auto& [light, modelLight] : instance.lights) applyModelLight(instance.lightState[static_cast<std::size_t>(modelLight)], mScene.lights[light]);
    instance.playing.clear();
    if (valid) instance.playing.push_back({animation});
    instance.pointers = playsPointers(instance);
    instance.pose = instance.data->nodes;  // the rest pose until the next frame poses it
    instance.blended.clear();
    if (describe::Object& o = mScene.objects[instance.object]; o.model)
        o.model->animations = {describe::AnimationChoice{valid ? instance.data->animations[static_cast<std::size_t>(animation)].name : "none", o.model->pos}};
    for (RenderObject& r : mObjects)
        if (r.instance == static_cast<int>(model)) r.animated = valid || r.material->effect().desc().animated;
}

Diagnostics RenderScene::setMaterial(std::size_t object, effect::Material* material) {
    Diagnostics d;
    if (object >= mScene.objects.size() || !material) return d;
    const describe::EffectDesc& effect = material->effect().desc();
    for (const RenderObject& r : mObjects)
        if (r.object == static_cast<int>(object) && r.debugView < 0 &&
            (r.mesh->patches != effect.tessellated() || (r.mesh->patches && r.mesh->patchVertices != effect.patchVertices))) {
            d.error(mScene.objects[object].materialPos, "object '" + mScene.objects[object].name + "': material '" + material->path() + "' " +
                                                            (effect.tessellated() ? "is tessellated and its mesh is not a patch_grid of " +
                                                                                        std::to_string(effect.patchVertices) + " control points"
                                                                                  : "is not tessellated and its mesh is a patch_grid"));
            return d;
        }
    for (RenderObject& r : mObjects)
        if (r.object == static_cast<int>(object) && r.debugView < 0) {
            r.material = material;
            r.animated = material->effect().desc().animated || (r.instance >= 0 && !mModels[static_cast<std::size_t>(r.instance)].playing.empty());
        }
    d.append(rebuildWorld(false));
    return d;
}

void RenderScene::setEnvironment(const describe::Environment& environment, const glm::vec3& ambient) {
    mScene.environment = environment;  // EnvironmentLighting::update compares its inputs every frame
    mScene.ambient = ambient;
}

void RenderScene::transformChanged(std::size_t object) {
    if (object >= mScene.objects.size()) return;
    const glm::mat4 model = mScene.objects[object].transform.matrix();
    for (RenderObject& r : mObjects) {
        if (r.object != static_cast<int>(object) || r.instance >= 0) continue;
        r.model = model;  // the render world writes the block of a changed matrix in the next frame
        r.worldBounds = transformBounds(r.mesh->bounds, model);
    }
}

}  // namespace tessera::render
