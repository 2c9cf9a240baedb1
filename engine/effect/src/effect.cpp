#include "tessera/effect/effect.hpp"

namespace tessera::effect {

Effect::Effect(std::string path, EffectDesc desc, const EffectBuildContext& context)
    : mPath(std::move(path)), mDesc(std::move(desc)), mRoots(context.roots), mViewportLayer(context.viewportLayerSupported) {}

bool Effect::hasVariant(PassKind pass) const {
    for (PassKind p : variantsOf(mDesc))
        if (p == pass) return true;
    return false;
}

std::string Effect::key(PassKind pass, const std::vector<Define>& switches) const {
    std::string k = passKey(pass);
    for (const Define& d : switches) k += "|" + d.name + "=" + d.value;
    return k;
}

const CompiledProgram* Effect::program(PassKind pass, const std::vector<Define>& switches, Diagnostics& d) {
    if (!hasVariant(pass)) return nullptr;
    if (pass == PassKind::ShadowCubeInstanced && !mViewportLayer) return nullptr;
    const std::string k = key(pass, switches);
    if (auto it = mPrograms.find(k); it != mPrograms.end()) return it->second.get();
    if (auto it = mFailures.find(k); it != mFailures.end()) {
        d.append(it->second);
        return nullptr;
    }
    auto variant = resolveVariant(mDesc, pass);
    if (!variant) {
        mFailures[k] = variant.diagnostics();
        d.append(variant.diagnostics());
        return nullptr;
    }
    BuildOptions options{switches, mViewportLayer, mPath + " [" + passKey(pass) + "]"};
    auto built = buildProgram(*variant, mRoots, options, mDesc.pos);
    if (!built) {
        mFailures[k] = built.diagnostics();
        d.append(built.diagnostics());
        return nullptr;
    }
    Diagnostics contract;
    checkContract(mDesc, *built, contract, pass == PassKind::Forward && switches.empty());
    d.append(contract);
    if (contract.hasErrors()) {
        mFailures[k] = contract;
        return nullptr;
    }
    mDependencies.insert(built->dependencies.begin(), built->dependencies.end());
    auto stored = std::make_unique<CompiledProgram>(built.take());
    // Texture units are assigned by the engine in declaration order; the program only names samplers.
    for (const ParameterSlot& slot : mSlots)
        if (slot.textureUnit >= 0)
            if (const UniformInfo* u = stored->interface.uniform(slot.name); u && u->location >= 0)
                glProgramUniform1i(stored->program.id(), u->location, slot.textureUnit);
    int unit = mTextureCount;
    for (const UniformInfo& u : stored->interface.uniforms) {
        const bool sampler = u.type == GL_SAMPLER_2D || u.type == GL_SAMPLER_CUBE || u.type == GL_SAMPLER_2D_SHADOW ||
                             u.type == GL_SAMPLER_CUBE_SHADOW || u.type == GL_SAMPLER_2D_ARRAY || u.type == GL_SAMPLER_2D_ARRAY_SHADOW ||
                             u.type == GL_SAMPLER_CUBE_MAP_ARRAY_SHADOW || u.type == GL_SAMPLER_CUBE_MAP_ARRAY;
        // (tessera_sceneDepth and other engine samplers follow the same rule)
        if (!sampler || u.location < 0 || u.name.rfind("tessera_", 0) != 0) continue;
        stored->engineUnits.emplace_back(u.name, unit);
        std::vector<GLint> units;
        for (GLint i = 0; i < u.arraySize; ++i) units.push_back(unit++);
        glProgramUniform1iv(stored->program.id(), u.location, u.arraySize, units.data());
    }
    return mPrograms.emplace(k, std::move(stored)).first->second.get();
}

Diagnostics Effect::buildLayout(const CompiledProgram& forward) {
    Diagnostics d;
    const BlockInfo* block = forward.interface.block("Material");
    mMaterialBlockSize = block ? block->dataSize : 0;
    int unit = 0;
    for (const ParameterDesc& p : mDesc.parameters) {
        ParameterSlot slot{p.name, p.type, -1, 0, 0, p.arraySize, -1};
        if (isTexture(p.type)) {
            slot.textureUnit = unit++;
        } else if (p.define.empty()) {
            if (const UniformInfo* u = forward.interface.uniform(p.name); u && block && u->blockIndex == block->index) {
                slot.offset = u->offset;
                slot.matrixStride = u->matrixStride;
                slot.arrayStride = u->arrayStride;
            }
        }
        mSlots.push_back(slot);
    }
    mTextureCount = unit;
    return d;
}

Result<std::unique_ptr<Effect>> Effect::load(const std::string& path, const EffectBuildContext& context) {
    auto desc = loadEffect(path, context.roots);
    if (!desc) return std::move(desc.diagnostics());
    Diagnostics d = desc.diagnostics();
    std::unique_ptr<Effect> effect(new Effect(path, desc.take(), context));
    effect->mDependencies.insert(context.roots.resolve(path));
    // Units are needed before the first program is stored; offsets come from the forward program.
    int unit = 0;
    for (const ParameterDesc& p : effect->mDesc.parameters)
        effect->mSlots.push_back({p.name, p.type, -1, 0, 0, p.arraySize, isTexture(p.type) ? unit++ : -1});
    effect->mTextureCount = unit;
    const CompiledProgram* forward = effect->program(PassKind::Forward, {}, d);
    if (!forward) {
        if (!d.hasErrors()) d.error(effect->mDesc.pos, "forward pass did not build");
        return d;
    }
    effect->mSlots.clear();
    d.append(effect->buildLayout(*forward));
    for (PassKind pass : variantsOf(effect->mDesc)) {
        if (pass == PassKind::Forward) continue;
        if (pass == PassKind::ShadowCubeInstanced && !context.viewportLayerSupported) continue;
        (void)effect->program(pass, {}, d);
    }
    if (d.hasErrors()) return d;
    return Result<std::unique_ptr<Effect>>(std::move(effect), std::move(d));
}

}  // namespace tessera::effect
