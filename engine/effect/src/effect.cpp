#include "tessera/effect/effect.hpp"

#include "tessera/core/clock.hpp"
#include <chrono>

namespace tessera::effect {

using namespace describe;  // the descriptions this module builds from

Effect::Effect(std::string path, EffectDesc desc, const EffectBuildContext& context)
    : mPath(std::move(path)),
      mDesc(std::move(desc)),
      mRoots(context.roots),
      mViewportLayer(context.capabilities.viewportLayerArray),
      mProgramCache(context.programCache),
      mLayout(materialLayout(mDesc)),
      mBlockSource(materialBlockSource(mLayout)) {}

std::vector<Define> Effect::permutation(const std::vector<Define>& switches) const {
    std::vector<Define> out;
    auto last = [&](const std::string& name) -> const Define* {
        const Define* found = nullptr;
        for (const Define& d : switches)
            if (d.name == name) found = &d;
        return found;
    };
    for (const AxisDesc& a : mDesc.axes) {
        const Define* given = last(a.name);
        out.push_back(given ? *given : Define{a.name, a.defineValue(a.defaultIndex), a.pos});
    }
    for (const Define& d : switches) {
        bool seen = false;
        for (const Define& o : out) seen = seen || o.name == d.name;
        if (!seen) out.push_back(*last(d.name));
    }
    return out;
}

bool Effect::withinBudget(const std::string& permutationKey, const std::vector<Define>& switches, Diagnostics& d) const {
    if (mDesc.variantBudget <= 0 || mPermutations.count(permutationKey) ||
        mPermutations.size() < static_cast<std::size_t>(mDesc.variantBudget))
        return true;
    std::string used;
    for (const std::string& p : mPermutations) used += (used.empty() ? "" : "; ") + (p.empty() ? std::string("defaults") : p);
    Diagnostic diag{Severity::Error, mDesc.variantBudgetPos.known() ? mDesc.variantBudgetPos : mDesc.pos,
                    "'" + mPath + "' would compile permutation '" + permutationKey + "', one more than its variant_budget of " +
                        std::to_string(mDesc.variantBudget) + " (already compiled: " + used + ")",
                    {},
                    {}};
    for (const Define& s : switches)
        if (s.pos.known()) diag.related.push_back(s.pos);
    d.add(diag);
    return false;
}

bool Effect::hasVariant(PassKind pass) const {
    for (PassKind p : variantsOf(mDesc))
        if (p == pass) return true;
    return false;
}

namespace {
// Only the compute form writes an output image; its format is part of what that program is.
std::string imageFormatOf(PassKind pass, const std::string& requested) {
    if (pass != PassKind::Compute) return {};
    return requested.empty() ? "rgba16f" : requested;
}
}  // namespace

std::string Effect::key(PassKind pass, const std::vector<Define>& switches, const std::string& outputImageFormat) const {
    std::string k = passKey(pass);
    if (!outputImageFormat.empty()) k += "@" + outputImageFormat;
    for (const Define& d : switches) k += "|" + d.name + "=" + d.value;
    return k;
}

const CompiledProgram* Effect::compiled(PassKind pass, const std::vector<Define>& switches, const std::string& outputImageFormat) const {
    const auto it = mPrograms.find(key(pass, permutation(switches), imageFormatOf(pass, outputImageFormat)));
    return it == mPrograms.end() ? nullptr : it->second.get();
}

const CompiledProgram* Effect::program(PassKind pass, const std::vector<Define>& switches, Diagnostics& d, const std::string& outputImageFormat) {
    if (!hasVariant(pass)) return nullptr;
    if (pass == PassKind::ShadowCubeInstanced && !mViewportLayer) return nullptr;
    const std::vector<Define> permuted = permutation(switches);
    const std::string image = imageFormatOf(pass, outputImageFormat);
    const std::string k = key(pass, permuted, image);
    if (auto it = mPrograms.find(k); it != mPrograms.end()) return it->second.get();
    if (auto it = mFailures.find(k); it != mFailures.end()) {
        d.append(it->second);
        return nullptr;
    }
    const std::string permutationKey = k.substr(k.find('|') == std::string::npos ? k.size() : k.find('|') + 1);
    if (!withinBudget(permutationKey, permuted, d)) return nullptr;  // not cached as a failure: a reload may raise the budget
    const auto start = std::chrono::steady_clock::now();
    auto variant = resolveVariant(mDesc, pass);
    if (!variant) {
        mFailures[k] = variant.diagnostics();
        d.append(variant.diagnostics());
        return nullptr;
    }
    // The engine's declarations before the stage's code: the Material block, and the compute form's output image.
    std::string prelude = mBlockSource;
    // Read and written: a compute form may blend into what the target holds (fog, ambient occlusion applied).
    if (!image.empty()) prelude += "layout(" + image + ") uniform image2D tessera_output;\n";
    BuildOptions options{permuted, mViewportLayer, mPath + " [" + passKey(pass) + "]", mProgramCache, prelude, {}};
    std::shared_ptr<CompiledProgram> previous;
    if (mPrevious)
        if (auto it = mPrevious->mPrograms.find(k); it != mPrevious->mPrograms.end()) previous = it->second;
    if (previous)
        options.reusable = [&](std::size_t hash, const gl::RasterState& raster) { return hash == previous->sourceHash && raster == previous->raster; };
    auto built = buildProgram(*variant, mRoots, options, mDesc.pos);
    if (!built) {
        mFailures[k] = built.diagnostics();
        d.append(built.diagnostics());
        return nullptr;
    }
    d.append(built.diagnostics());  // warnings
    // Reused: the same sources and state, so the linked program (its reflection and units) as it was.
    std::shared_ptr<CompiledProgram> stored = built->reused ? previous : std::make_shared<CompiledProgram>(built.take());
    Diagnostics contract;
    checkContract(mDesc, *stored, contract, pass == variantsOf(mDesc).front() && switches.empty());
    d.append(contract);
    if (contract.hasErrors()) {
        mFailures[k] = contract;
        return nullptr;
    }
    mDependencies.insert(stored->dependencies.begin(), stored->dependencies.end());
    if (stored == previous) ++mReusedPrograms;
    else assignUnits(*stored);
    mPermutations.insert(permutationKey);
    mVariantLog.push_back({pass, permuted, millisecondsSince(start), stored->fromCache});
    return mPrograms.emplace(k, std::move(stored)).first->second.get();
}

void Effect::assignUnits(CompiledProgram& program) const {
    CompiledProgram* stored = &program;
    // Texture units are assigned by the engine in declaration order; the program only names samplers.
    for (const ParameterSlot& slot : mSlots)
        if (slot.textureUnit >= 0)
            if (const UniformInfo* u = stored->interface.uniform(slot.name); u && u->location >= 0)
                stored->program.setUniform(u->location, slot.textureUnit);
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
        stored->program.setUniform(u.location, std::span<const int>(units.data(), static_cast<std::size_t>(u.arraySize)));
    }
}

Diagnostics Effect::buildLayout(const CompiledProgram& forward) {
    Diagnostics d;
    // Offsets come from the generated layout (material_layout.cpp); the driver's reflection must agree.
    const BlockInfo* block = forward.interface.block("Material");
    mMaterialBlockSize = mLayout.size;
    int unit = 0;
    for (const ParameterDesc& p : mDesc.parameters) {
        ParameterSlot slot{p.name, p.type, -1, 0, 0, p.arraySize, -1};
        if (isTexture(p.type)) {
            slot.textureUnit = unit++;
        } else if (const BlockMember* m = mLayout.member(p.name)) {
            slot.offset = m->offset;
            slot.matrixStride = m->matrixStride;
            slot.arrayStride = m->arrayStride;
            const UniformInfo* u = forward.interface.uniform(p.name);
            if (u && block && u->blockIndex == block->index && (u->offset != m->offset || (m->arraySize > 0 && u->arrayStride != m->arrayStride)))
                d.error(p.pos, "internal: the driver placed '" + p.name + "' at offset " + std::to_string(u->offset) +
                                   " of the Material block, the engine's std140 layout at " + std::to_string(m->offset));
        }
        mSlots.push_back(slot);
    }
    mTextureCount = unit;
    return d;
}

Result<std::unique_ptr<Effect>> Effect::load(const std::string& path, const EffectBuildContext& context) {
    auto desc = loadEffect(path, context.roots, context.capabilities);
    if (!desc) return std::move(desc.diagnostics());
    Diagnostics d = desc.diagnostics();
    if (desc->abstract) {
        d.error(desc->pos, "'" + path + "' is abstract (a base for 'extends:'): it is never compiled on its own");
        return d;
    }
    std::unique_ptr<Effect> effect(new Effect(path, desc.take(), context));
    effect->mPrevious = context.previous;
    effect->mDependencies.insert(context.roots.resolve(path));
    effect->mDependencies.insert(effect->mDesc.files.begin(), effect->mDesc.files.end());  // `extends` bases
    // Units are needed before the first program is stored; offsets come from the forward program.
    int unit = 0;
    for (const ParameterDesc& p : effect->mDesc.parameters)
        effect->mSlots.push_back({p.name, p.type, -1, 0, 0, p.arraySize, isTexture(p.type) ? unit++ : -1});
    effect->mTextureCount = unit;
    // The material block layout comes from the first form (forward, or compute for compute-only effects).
    const auto variants = variantsOf(effect->mDesc);
    const CompiledProgram* forward = variants.empty() ? nullptr : effect->program(variants.front(), {}, d);
    if (!forward) {
        if (!d.hasErrors()) d.error(effect->mDesc.pos, "the effect's first pass did not build");
        return d;
    }
    effect->mSlots.clear();
    d.append(effect->buildLayout(*forward));
    for (PassKind pass : variants) {
        if (pass == variants.front() || describe::isBuiltOnDemand(pass)) continue;
        if (pass == PassKind::ShadowCubeInstanced && !context.capabilities.viewportLayerArray) continue;
        (void)effect->program(pass, {}, d);
    }
    if (d.hasErrors()) return d;
    return Result<std::unique_ptr<Effect>>(std::move(effect), std::move(d));
}

}  // namespace tessera::effect
