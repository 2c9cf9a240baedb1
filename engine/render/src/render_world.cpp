#include "tessera/render/render_world.hpp"

#include <limits>
#include "tessera/render/sort_key.hpp"

#include <algorithm>
#include <cstring>
#include <optional>
#include <span>
#include <unordered_map>

#include <glm/gtc/matrix_inverse.hpp>

#include "tessera/core/clock.hpp"
#include "tessera/effect/library.hpp"
#include "tessera/gl/loader.hpp"
#include "tessera/render/blocks.hpp"
#include "tessera/render/gpu_mesh.hpp"
#include "tessera/render/render_object.hpp"

namespace tessera::render {

bool boundsTouch(const glm::mat4& viewProjection, const asset::Bounds& b) {
    int outside[6] = {};
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 c = viewProjection * glm::vec4((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z, 1.0f);
        outside[0] += c.x < -c.w;
        outside[1] += c.x > c.w;
        outside[2] += c.y < -c.w;
        outside[3] += c.y > c.w;
        outside[4] += c.z < -c.w;
        outside[5] += c.z > c.w;
    }
    for (int o : outside)
        if (o == 8) return false;
    return true;
}

asset::Bounds transformBounds(const asset::Bounds& b, const glm::mat4& m) {
    if (m[0][3] == 0.0f && m[1][3] == 0.0f && m[2][3] == 0.0f && m[3][3] == 1.0f) {
        // Affine (every model transform): the centre moved, the half extent through |M| (Arvo), a third of the corners' cost.
        const glm::vec3 centre = (b.min + b.max) * 0.5f, half = (b.max - b.min) * 0.5f;
        const glm::vec3 c = glm::vec3(m * glm::vec4(centre, 1.0f));
        const glm::vec3 e = glm::abs(glm::vec3(m[0])) * half.x + glm::abs(glm::vec3(m[1])) * half.y + glm::abs(glm::vec3(m[2])) * half.z;
        return {c - e, c + e};
    }
    asset::Bounds out{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner{(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
        const glm::vec3 p = glm::vec3(m * glm::vec4(corner, 1.0f));
        out.min = glm::min(out.min, p);
        out.max = glm::max(out.max, p);
    }
    return out;
}

namespace {
// Adds the time from its construction to its destruction to `total` (milliseconds).
struct AddTime {
    double& total;
    Clock::time_point start = Clock::now();
    explicit AddTime(double& t) : total(t) {}
    AddTime(const AddTime&) = delete;
    AddTime& operator=(const AddTime&) = delete;
    ~AddTime() { total += millisecondsSince(start); }
};
constexpr const char* kCullEffect = "data/effects/engine/cull_objects.effect.yaml";
struct WorldBox {
    glm::vec4 lo, hi;
};
struct IndirectCommand {
    GLuint count, instanceCount, firstIndex;
    GLint baseVertex;
    GLuint baseInstance;
};
}  // namespace

Diagnostics RenderWorld::build(const std::vector<RenderObject>& objects, const std::vector<const GpuMesh*>& meshes, gl::StateTracker& state,
                               effect::Library* library) {
    Diagnostics d;
    mState = &state;
    mObjects = gl::Buffer("object blocks", sizeof(ObjectBlock) * std::max<std::size_t>(1, objects.size()));
    mBounds = gl::Buffer("object world boxes", sizeof(WorldBox) * std::max<std::size_t>(1, objects.size()));
    mWritten.assign(objects.size(), glm::mat4(0.0f));
    mMoving.assign(objects.size(), false);
    mWrittenValid = false;
    mMeshes = meshes;
    // Every object once per view is the common case: room for the camera and a few shadow views per frame.
    grow(std::max<std::size_t>(1024, objects.size() * 4));
    mLibrary = library;  // the GPU culling program is built when first wanted (gpuCullingAvailable)
    return d;
}

bool RenderWorld::gpuCullingAvailable() {
    if (mCullMaterial) return true;
    if (!mLibrary || mCullTried) return false;
    mCullTried = true;
    auto material = mLibrary->passMaterial("engine#cull_objects", kCullEffect, {});
    if (material && (*material)->drawProgram(describe::PassKind::Compute)) mCullMaterial = *material;
    else mCullProblems = material.diagnostics();
    return mCullMaterial != nullptr;
}

void RenderWorld::grow(std::size_t needed) {
    for (gl::Fence& f : mFences) f.wait();  // the old ring may still be read
    mSegmentSize = needed;
    mInstances = gl::Buffer::persistent("instance object indices", mSegmentSize * kSegments * sizeof(std::uint32_t));
    mVisible = gl::Buffer("visible object indices", mSegmentSize * kSegments * sizeof(std::uint32_t));
    for (const GpuMesh* mesh : mMeshes) {
        mesh->vertexArray.instanceAttribute(kInstanceLocation, mInstances);
        mesh->instanceSource = mInstances.id();
    }
    mSegment = 0;
    mCursor = 0;
}

void RenderWorld::beginFrame() {
    mSegment = (mSegment + 1) % kSegments;
    mFences[static_cast<std::size_t>(mSegment)].wait();
    mCursor = 0;
    mCommandCursor = 0;
    mCpuMs = 0.0;
}

void RenderWorld::endFrame() { mFences[static_cast<std::size_t>(mSegment)].place(); }

std::size_t RenderWorld::update(std::vector<RenderObject>& objects) {
    const AddTime account(mCpuMs);
    mLastUpload = 0;
    if (objects.size() != mWritten.size()) return 0;  // build() was not called for these objects
    std::size_t runStart = 0, runLength = 0;
    std::vector<ObjectBlock> run;
    std::vector<WorldBox> boxes;
    auto flush = [&] {
        if (runLength == 0) return;
        mObjects.update(runStart * sizeof(ObjectBlock), runLength * sizeof(ObjectBlock), run.data());
        mBounds.update(runStart * sizeof(WorldBox), runLength * sizeof(WorldBox), boxes.data());
        mLastUpload += runLength * sizeof(ObjectBlock);
        run.clear();
        boxes.clear();
        runLength = 0;
    };
    for (std::size_t i = 0; i < objects.size(); ++i) {
        RenderObject& o = objects[i];
        const std::size_t slot = static_cast<std::size_t>(o.slot);
        // A skinned object's bounds follow its pose (RenderScene::poseModels): written every frame.
        const bool skinned = o.mesh && (o.mesh->skinned || o.mesh->morphTargets > 0);  // deformed: bounds and active targets change
        o.moved = mWrittenValid && mWritten[slot] != o.model;
        // One that moved last frame is written again still (its motion back to identity).
        if (mWrittenValid && !skinned && !o.moved && !mMoving[slot]) continue;
        // Contiguous changed slots go up in one call.
        if (runLength > 0 && runStart + runLength != slot) flush();
        if (runLength == 0) runStart = slot;
        const glm::mat4 motion = o.moved ? mWritten[slot] * glm::inverse(o.model) : glm::mat4(1.0f);
        run.push_back({o.model, glm::inverseTranspose(o.model), glm::uvec4(o.firstJoint, o.morphFirst, o.morphCount, 0), motion});
        ++runLength;
        mWritten[slot] = o.model;
        mMoving[slot] = o.moved;
        if (!skinned) o.worldBounds = transformBounds(o.mesh->bounds, o.model);
        boxes.push_back({glm::vec4(o.worldBounds.min, 0.0f), glm::vec4(o.worldBounds.max, 0.0f)});
    }
    flush();
    mWrittenValid = true;
    mTotalUpload += mLastUpload;
    return mLastUpload;
}

namespace {
// Writes the runs of `now` that differ from `written` (grown to `now`'s size: a fresh buffer then, all written).
template <typename T>
std::size_t writeChanged(gl::Buffer& buffer, std::vector<T>& written, const std::vector<T>& now, const char* label, const T& unwritten) {
    if (now.empty()) return 0;
    if (written.size() != now.size()) {
        buffer = gl::Buffer(label, now.size() * sizeof(T));
        written.assign(now.size(), unwritten);
    }
    std::size_t bytes = 0;
    for (std::size_t i = 0; i < now.size();) {
        if (now[i] == written[i]) {
            ++i;
            continue;
        }
        std::size_t end = i + 1;
        while (end < now.size() && now[end] != written[end]) ++end;
        buffer.update(i * sizeof(T), (end - i) * sizeof(T), now.data() + i);
        std::copy(now.begin() + static_cast<std::ptrdiff_t>(i), now.begin() + static_cast<std::ptrdiff_t>(end), written.begin() + static_cast<std::ptrdiff_t>(i));
        bytes += (end - i) * sizeof(T);
        i = end;
    }
    return bytes;
}
}  // namespace

std::size_t RenderWorld::updateDeformers(const std::vector<glm::mat4>& joints, const std::vector<MorphDelta>& morphDeltas,
                                         const std::vector<glm::uvec2>& morphWeights) {
    std::size_t written = writeChanged(mJoints, mWrittenJoints, joints, "joint matrices", glm::mat4(std::numeric_limits<float>::quiet_NaN()));
    written += writeChanged(mMorphWeights, mWrittenMorphWeights, morphWeights, "active morph targets", glm::uvec2(~0u));
    // Displacements never change once loaded; a model placed later adds to them.
    if (!morphDeltas.empty() && morphDeltas.size() != mMorphDeltaCount) {
        mMorphDeltas = gl::Buffer("morph target displacements", std::span<const MorphDelta>(morphDeltas));
        mMorphDeltaCount = morphDeltas.size();
        written += morphDeltas.size() * sizeof(MorphDelta);
    }
    mLastUpload += written;
    mTotalUpload += written;
    return written;
}

void RenderWorld::bind(gl::StateTracker& state) const {
    state.bindStorageBuffer(kObjectBinding, mObjects.id());
    if (mJoints) state.bindStorageBuffer(kJointBinding, mJoints.id());
    if (mMorphDeltas) state.bindStorageBuffer(kMorphDeltaBinding, mMorphDeltas.id());
    if (mMorphWeights) state.bindStorageBuffer(kMorphWeightBinding, mMorphWeights.id());
}

void RenderWorld::reserve(std::size_t count) {
    if (mCursor + count <= mSegmentSize) return;
    // More instances this frame than the ring holds: a larger ring (rare; after it, frames fit). What this
    // frame drew so far keeps reading the old one.
    gl::finish();
    grow(std::max(mSegmentSize * 2, mCursor + count));
}

GLuint RenderWorld::write(const std::uint32_t* indices, std::size_t count) {
    reserve(count);
    const std::size_t first = static_cast<std::size_t>(mSegment) * mSegmentSize + mCursor;
    if (count > 0) std::memcpy(mInstances.mapped() + first * sizeof(std::uint32_t), indices, count * sizeof(std::uint32_t));  // an empty list has no data()
    mCursor += count;
    return static_cast<GLuint>(first);
}

GLuint RenderWorld::repeat(const RenderObject& object, int count) {
    mScratch.assign(static_cast<std::size_t>(std::max(1, count)), static_cast<std::uint32_t>(object.slot));
    return write(mScratch.data(), mScratch.size());
}

ViewFrustum::ViewFrustum(const glm::mat4& m) {
    const glm::vec4 r0(m[0][0], m[1][0], m[2][0], m[3][0]), r1(m[0][1], m[1][1], m[2][1], m[3][1]), r2(m[0][2], m[1][2], m[2][2], m[3][2]),
        r3(m[0][3], m[1][3], m[2][3], m[3][3]);
    planes = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
}

bool ViewFrustum::touches(const asset::Bounds& b) const {
    const glm::vec3 centre = (b.min + b.max) * 0.5f, half = (b.max - b.min) * 0.5f;
    for (const glm::vec4& p : planes)
        if (glm::dot(glm::vec3(p), centre) + glm::dot(glm::abs(glm::vec3(p)), half) + p.w < 0.0f) return false;
    return true;
}

// Back to front: by distance, far first. By state: program, material, mesh, then front to back. Ties fall to the
// scene's order, so the unstable std::sort gives what a stable sort would. One 64-bit key an item where the ranks
// fit (sort_key.hpp's fields), else the state packed alone and the distance compared as a float.
void RenderWorld::sortItems(std::vector<Item>& items, DrawOrder order, int programs, int materials, int meshes) {
    if (order == DrawOrder::BackToFront) {
        for (Item& i : items) i.key = sort_key::farFirstKey(i.distance);
        sort_key::radixSort(items, mSortSpare);
        return;
    }
    if (sort_key::fitsNarrow(programs, materials, meshes)) {
        for (Item& i : items) i.key = sort_key::stateKey(i.program, i.material, i.mesh, i.distance);
        sort_key::radixSort(items, mSortSpare);
        return;
    }
    for (Item& i : items) i.key = sort_key::wideStateKey(i.program, i.material, i.mesh);
    std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
        if (a.key != b.key) return a.key < b.key;
        if (a.distance != b.distance) return a.distance < b.distance;
        return a.index < b.index;
    });
}

int RenderWorld::rankOf(std::vector<Rank>& table, std::uint32_t serial, int& next) const {
    if (serial >= table.size()) table.resize(serial + 1);
    Rank& r = table[serial];
    if (r.generation != mGeneration) r = {mGeneration, next++, nullptr, 0};
    return r.rank;
}

std::vector<Batch> RenderWorld::collect(const std::vector<RenderObject>& objects, describe::PassKind pass,
                                        const std::function<bool(const RenderObject&)>& wanted, const glm::mat4* cull, DrawOrder order,
                                        const glm::vec3& eye, PassCounters& counters) {
    const AddTime account(mCpuMs);
    // Sorted by ranks of first appearance in the scene's order, not by addresses: the heap's addresses change from
    // run to run, and so would the draw order, and with it which of two coplanar faces wins a pixel. The ranks of
    // this call live in tables indexed by material and mesh serial, valid for one generation (one call).
    ++mGeneration;
    int nextMaterial = 0, nextMesh = 0;
    std::vector<const void*>& programs = mProgramRanks;  // programs in order of first appearance (few)
    programs.clear();
    std::vector<Item>& items = mItems;
    items.clear();
    const bool onGpu = gpuCulling && gpuCullingAvailable();
    const std::optional<ViewFrustum> frustum = culling && cull && !onGpu ? std::optional<ViewFrustum>(*cull) : std::nullopt;
    for (std::size_t index = 0; index < objects.size(); ++index) {
        const RenderObject& o = objects[index];
        if (!o.shown() || !wanted(o)) continue;
        ++counters.candidates;
        // Displaced geometry (tessellated or animated effects) may leave its mesh's box: never culled here (its
        // effect culls its own patches).
        const bool displaced = o.mesh->patches || o.animated;
        if (frustum && !displaced && !frustum->touches(o.worldBounds)) {
            ++counters.culled;
            continue;
        }
        const std::uint32_t serial = o.material->serial();
        const int material = rankOf(mMaterialRanks, serial, nextMaterial);
        Rank& m = mMaterialRanks[serial];
        if (!m.program) {
            // Resolved once per material and call: its program for this pass, and that program's rank.
            const void* program = o.material->drawProgram(pass);
            if (!program) continue;  // its program failed to build: reported then, never drawn
            auto it = std::find(programs.begin(), programs.end(), program);
            m.programRank = static_cast<int>(it - programs.begin());
            if (it == programs.end()) programs.push_back(program);
            m.program = program;
        }
        const int lod = onGpu ? 0 : lodOf(o, eye);
        const int mesh = rankOf(mMeshRanks, o.mesh->serial * kMaxLods + static_cast<std::uint32_t>(lod), nextMesh);
        const glm::vec3 centre = (o.worldBounds.min + o.worldBounds.max) * 0.5f;
        items.push_back({0, glm::length(centre - eye), static_cast<std::uint32_t>(index), m.programRank, material, mesh, &o, lod});
    }
    sortItems(items, order, static_cast<int>(programs.size()), nextMaterial, nextMesh);
    std::vector<Batch> batches;
    reserve(items.size() * 5);  // the candidates, and for GPU culling a batch table of at most 4 per item
    mScratch.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) mScratch[i] = static_cast<std::uint32_t>(items[i].object->slot);
    const GLuint first = write(mScratch.data(), mScratch.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        const RenderObject* o = items[i].object;
        const int lod = items[i].lod;
        // Patches become triangles in the tessellator, which the CPU does not count.
        if (!o->mesh->patches)
            counters.triangles += o->mesh->lods.empty() ? o->mesh->indexCount / 3 : o->mesh->lods[static_cast<std::size_t>(lod)].indexCount / 3;
        if (instancing && !batches.empty()) {
            Batch& last = batches.back();
            if (last.object->mesh == o->mesh && last.object->material == o->material && last.lod == lod) {
                ++last.count;
                continue;
            }
        }
        batches.push_back({o, first + static_cast<GLuint>(i), 1, -1, lod});
    }
    if (gpuCulling && gpuCullingAvailable() && !batches.empty()) {
        cullOnGpu(batches, cull, counters);
        return batches;
    }
    counters.drawn += static_cast<int>(items.size());
    return batches;
}

void RenderWorld::cullOnGpu(std::vector<Batch>& batches, const glm::mat4* cull, PassCounters& counters) {
    // The batch table goes into the ring after the candidates: first, count, index count, flags.
    mScratch.clear();
    for (const Batch& b : batches) {
        const bool displaced = b.object->mesh->patches || b.object->animated;
        mScratch.insert(mScratch.end(), {b.first, static_cast<std::uint32_t>(b.count), static_cast<std::uint32_t>(b.object->mesh->indexCount),
                                         displaced ? 1u : 0u});
    }
    const GLuint table = write(mScratch.data(), mScratch.size());
    if (static_cast<std::size_t>(mCommandCursor) + batches.size() > mCommandCapacity) {
        // Written and read by the GPU only: a larger buffer takes over from here (the old one lives until
        // the commands that use it have run).
        mCommandCapacity = std::max<std::size_t>(mCommandCapacity * 2, static_cast<std::size_t>(mCommandCursor) + batches.size() + 256);
        mCommands = gl::Buffer("indirect draw commands", mCommandCapacity * sizeof(IndirectCommand));
        mCommandCursor = 0;
    }
    const int firstCommand = mCommandCursor;
    mCommandCursor += static_cast<int>(batches.size());
    const glm::mat4 matrix = cull ? *cull : glm::mat4(1.0f);
    mCullMaterial->set("cullMatrix", std::vector<float>(&matrix[0][0], &matrix[0][0] + 16));
    mCullMaterial->set("cullOn", {culling && cull ? 1.0f : 0.0f});
    mCullMaterial->set("batchTable", {static_cast<float>(table)});
    mCullMaterial->set("firstCommand", {static_cast<float>(firstCommand)});
    const effect::CompiledProgram* program = mCullMaterial->drawProgram(describe::PassKind::Compute);
    gl::StateTracker& state = *mState;
    state.useProgram(program->program.id());
    mCullMaterial->bind(state);
    state.bindStorageBuffer(1, mBounds.id());
    state.bindStorageBuffer(2, mInstances.id());
    state.bindStorageBuffer(3, mVisible.id());
    state.bindStorageBuffer(4, mCommands.id());
    state.dispatch(static_cast<GLuint>(batches.size()), 1, 1);
    state.memoryBarrier(GL_COMMAND_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    for (std::size_t i = 0; i < batches.size(); ++i) batches[i].command = firstCommand + static_cast<int>(i);
    counters.gpuCommands.emplace_back(firstCommand, static_cast<int>(batches.size()));
}

void RenderWorld::useInstanceSource(const GpuMesh& mesh, const gl::Buffer& buffer) const {
    if (mesh.instanceSource == buffer.id()) return;
    mesh.vertexArray.instanceBuffer(buffer);
    mesh.instanceSource = buffer.id();
}

int RenderWorld::lodOf(const RenderObject& o, const glm::vec3& eye) const {
    const GpuMesh& mesh = *o.mesh;
    if (!(lodPixelError > 0.0f && lodPixelScale > 0.0f) || mesh.lods.size() < 2 || mesh.patches || o.animated) return 0;
    // The error grows with the object's largest scale and shrinks with its distance: from the eye to the nearest
    // point of its world bounds (the mesh may come closer than its centre).
    const float scale = std::max({glm::length(glm::vec3(o.model[0])), glm::length(glm::vec3(o.model[1])), glm::length(glm::vec3(o.model[2]))});
    const float distance = glm::length(glm::clamp(eye, o.worldBounds.min, o.worldBounds.max) - eye);
    if (distance <= 0.0f) return 0;
    const float pixelsPerUnit = scale * lodPixelScale / distance;
    for (std::size_t k = mesh.lods.size() - 1; k > 0; --k)
        if (mesh.lods[k].error * pixelsPerUnit <= lodPixelError) return static_cast<int>(std::min<std::size_t>(k, kMaxLods - 1));
    return 0;
}

void RenderWorld::draw(gl::StateTracker& state, const Batch& batch, GLenum mode) {
    const GpuMesh& mesh = *batch.object->mesh;
    if (batch.command < 0) {
        useInstanceSource(mesh, mInstances);
        const bool leveled = !mesh.lods.empty() && batch.lod > 0;
        const GLsizei count = leveled ? mesh.lods[static_cast<std::size_t>(batch.lod)].indexCount : mesh.indexCount;
        const GLuint firstIndex = leveled ? mesh.lods[static_cast<std::size_t>(batch.lod)].firstIndex : 0;
        state.drawElements(mode, count, batch.count, batch.first, firstIndex);
        return;
    }
    useInstanceSource(mesh, mVisible);
    state.drawElementsIndirect(mode, mCommands.id(), static_cast<std::size_t>(batch.command) * sizeof(IndirectCommand));
}

void RenderWorld::resolveGpuCounters(std::vector<PassCounters>& counters) const {
    for (PassCounters& c : counters) {
        if (c.gpuCommands.empty()) continue;
        int drawn = 0;
        for (const auto& [first, count] : c.gpuCommands) {
            std::vector<IndirectCommand> commands(static_cast<std::size_t>(count));
            mCommands.read(static_cast<std::size_t>(first) * sizeof(IndirectCommand), commands.size() * sizeof(IndirectCommand), commands.data());
            for (const IndirectCommand& command : commands) drawn += static_cast<int>(command.instanceCount);
        }
        c.drawn = drawn;
        c.culled = c.candidates - drawn;
    }
}

}  // namespace tessera::render
