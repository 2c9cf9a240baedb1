#include "tessera/render/render_world.hpp"

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include <glm/gtc/matrix_inverse.hpp>

#include "tessera/effect/library.hpp"
#include "tessera/gl/loader.hpp"
#include "tessera/render/blocks.hpp"
#include "tessera/render/gpu_mesh.hpp"
#include "tessera/render/renderer.hpp"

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
}

void RenderWorld::endFrame() { mFences[static_cast<std::size_t>(mSegment)].place(); }

std::size_t RenderWorld::update(std::vector<RenderObject>& objects) {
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
        if (mWrittenValid && mWritten[slot] == o.model) continue;
        // Contiguous changed slots go up in one call.
        if (runLength > 0 && runStart + runLength != slot) flush();
        if (runLength == 0) runStart = slot;
        run.push_back({o.model, glm::inverseTranspose(o.model)});
        ++runLength;
        mWritten[slot] = o.model;
        o.worldBounds = transformBounds(o.mesh->bounds, o.model);
        boxes.push_back({glm::vec4(o.worldBounds.min, 0.0f), glm::vec4(o.worldBounds.max, 0.0f)});
    }
    flush();
    mWrittenValid = true;
    mTotalUpload += mLastUpload;
    return mLastUpload;
}

void RenderWorld::bind(gl::StateTracker& state) const { state.bindStorageBuffer(kObjectBinding, mObjects.id()); }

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

std::vector<Batch> RenderWorld::collect(const std::vector<RenderObject>& objects, describe::PassKind pass,
                                        const std::function<bool(const RenderObject&)>& wanted, const glm::mat4* cull, DrawOrder order,
                                        const glm::vec3& eye, PassCounters& counters) {
    // Sorted by ranks of first appearance in the scene's order, not by addresses: the heap's addresses change from
    // run to run, and so would the draw order, and with it which of two coplanar faces wins a pixel.
    struct Item {
        const RenderObject* object;
        int program, material, mesh;
        float distance;
    };
    std::vector<Item> items;
    std::unordered_map<const effect::Material*, const void*> programs;  // resolved once per material, not per object
    std::unordered_map<const void*, int> ranks;
    auto rank = [&ranks](const void* p) { return ranks.try_emplace(p, static_cast<int>(ranks.size())).first->second; };
    for (const RenderObject& o : objects) {
        if (o.hidden || !wanted(o)) continue;
        ++counters.candidates;
        // Displaced geometry (tessellated or animated effects) may leave its mesh's box: never culled here (its
        // effect culls its own patches).
        const bool displaced = o.mesh->patches || o.animated;
        const bool onGpu = gpuCulling && gpuCullingAvailable();
        if (culling && cull && !displaced && !onGpu && !boundsTouch(*cull, o.worldBounds)) {
            ++counters.culled;
            continue;
        }
        auto [it, inserted] = programs.try_emplace(o.material, nullptr);
        if (inserted) it->second = o.material->drawProgram(pass);
        if (!it->second) continue;  // its program failed to build: reported then, never drawn
        const glm::vec3 centre = (o.worldBounds.min + o.worldBounds.max) * 0.5f;
        items.push_back({&o, rank(it->second), rank(o.material), rank(o.mesh), glm::length(centre - eye)});
    }
    if (order == DrawOrder::BackToFront) {
        std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.distance > b.distance; });
    } else {
        // State first (fewer program, material and mesh changes), then front to back (early depth rejection).
        std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
            if (a.program != b.program) return a.program < b.program;
            if (a.material != b.material) return a.material < b.material;
            if (a.mesh != b.mesh) return a.mesh < b.mesh;
            return a.distance < b.distance;
        });
    }
    std::vector<Batch> batches;
    reserve(items.size() * 5);  // the candidates, and for GPU culling a batch table of at most 4 per item
    mScratch.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) mScratch[i] = static_cast<std::uint32_t>(items[i].object->slot);
    const GLuint first = write(mScratch.data(), mScratch.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        const RenderObject* o = items[i].object;
        if (instancing && !batches.empty()) {
            Batch& last = batches.back();
            if (last.object->mesh == o->mesh && last.object->material == o->material) {
                ++last.count;
                continue;
            }
        }
        batches.push_back({o, first + static_cast<GLuint>(i), 1});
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

void RenderWorld::draw(gl::StateTracker& state, const Batch& batch, GLenum mode, GLsizei indexCount) {
    const GpuMesh& mesh = *batch.object->mesh;
    if (batch.command < 0) {
        useInstanceSource(mesh, mInstances);
        state.drawElements(mode, indexCount, batch.count, batch.first);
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
