#pragma once
// The scene's objects as the GPU sees them, built once per scene load:
// - every object's block (model and normal matrix) in one storage buffer, written only where a transform
//   changed since the last frame (the bytes are counted);
// - draw lists per view: the objects a pass wants, culled against the view's frustum, sorted by state (program,
//   material, mesh, then front to back) and cut into batches of one mesh + material, each drawn once,
//   instanced, its instances' object indices written to a persistently mapped, fenced ring;
// - counters per pass (candidates, culled, drawn, draw calls) for render --stats, the game and bench.
// The one-by-one path (batches of one, `instancing = false`) draws the same sorted items one draw each: the
// reference the instanced path must match pixel for pixel.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/asset/mesh_data.hpp"
#include "tessera/core/diagnostic.hpp"
#include "tessera/describe/effect_desc.hpp"
#include "tessera/gl/objects.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/render/blocks.hpp"

namespace tessera::effect {
class Library;
class Material;
}  // namespace tessera::effect

namespace tessera::render {

struct RenderObject;
struct GpuMesh;

// Conservative frustum test: false only when all 8 corners of `b` lie outside one clip plane of `viewProjection`.
[[nodiscard]] bool boundsTouch(const glm::mat4& viewProjection, const asset::Bounds& b);
// The same test by the six planes of the clip volume (world space, inside: dot(xyz, p) + w >= 0), extracted once
// per view: a box is out when its corner furthest inside one plane is outside it. The render world culls by it.
struct ViewFrustum {
    std::array<glm::vec4, 6> planes;
    explicit ViewFrustum(const glm::mat4& viewProjection);
    [[nodiscard]] bool touches(const asset::Bounds& b) const;
};
// The axis-aligned box of `b` moved by `m`.
[[nodiscard]] asset::Bounds transformBounds(const asset::Bounds& b, const glm::mat4& m);

struct PassCounters {
    std::string pass;
    int candidates = 0;  // objects the pass wanted (its queue, shadow casters in range)
    int culled = 0;      // of those, outside the view
    int drawn = 0;       // instances drawn (GPU culling: known after RenderWorld::resolveGpuCounters)
    int draws = 0;       // draw calls
    long long triangles = 0;  // drawn (CPU path; GPU culling: of the candidates), at the levels of detail chosen; patch meshes not counted
    std::vector<std::pair<int, int>> gpuCommands;  // GPU culling: (first command, count) of each list
};

// One draw: `count` instances of `object`'s mesh and material, their object indices at `first` in the ring.
struct Batch {
    const RenderObject* object = nullptr;
    GLuint first = 0;
    GLsizei count = 0;
    int command = -1;  // GPU culling: its indirect command (the GPU wrote how many of `count` are drawn)
    int lod = 0;       // the mesh's level of detail (GpuMesh::lods)
};

enum class DrawOrder { State, BackToFront };

class RenderWorld {
public:
    static constexpr GLuint kInstanceLocation = 7;  // shaders/include/tessera/object.glsl
    static constexpr int kObjectBinding = 0;        // its storage buffer binding
    static constexpr int kJointBinding = 8;         // the joint matrices' (shaders/include/tessera/object.glsl)
    static constexpr int kMorphDeltaBinding = 9;    // morph targets' displacements
    static constexpr int kMorphWeightBinding = 10;  // each morphed object's active targets
    static constexpr std::uint32_t kMaxLods = 8;    // levels of detail a mesh may have (its own included)

    // Buffers for `objects`, and the per-instance attribute on every mesh's vertex array. The library builds
    // the GPU culling program when it is first wanted.
    Diagnostics build(const std::vector<RenderObject>& objects, const std::vector<const GpuMesh*>& meshes, gl::StateTracker& state,
                      effect::Library* library = nullptr);
    // Start of a frame: the ring segment about to be reused is waited for (its fence).
    void beginFrame();
    // End of a frame: a fence after its draws.
    void endFrame();
    // Writes the blocks of objects whose matrix changed since they were last written (and refreshes their
    // world bounds); the first call writes all. Returns the bytes written.
    std::size_t update(std::vector<RenderObject>& objects);
    // What deforms meshes: the joint matrices of every skinned object (RenderObject::firstJoint indexes them), morph
    // targets' displacements (written when their count changes) and each morphed object's active targets (offset into
    // the displacements, weight as float bits). Only the parts that changed since the last call are written.
    // Returns the bytes written.
    std::size_t updateDeformers(const std::vector<glm::mat4>& joints, const std::vector<MorphDelta>& morphDeltas,
                                const std::vector<glm::uvec2>& morphWeights);
    [[nodiscard]] std::size_t bytesUploaded() const { return mLastUpload; }
    // CPU time this frame in update() and collect(): the per-object part of submission (culling, sorting, batching).
    [[nodiscard]] double cpuMs() const { return mCpuMs; }
    [[nodiscard]] std::size_t totalBytesUploaded() const { return mTotalUpload; }
    void bind(gl::StateTracker& state) const;

    // The batches of the objects `wanted` accepts that touch `viewProjection` (no test when `cull` is null),
    // drawn with pass variant `pass`. Fills `counters` (except draws, which the executor counts).
    std::vector<Batch> collect(const std::vector<RenderObject>& objects, describe::PassKind pass, const std::function<bool(const RenderObject&)>& wanted,
                               const glm::mat4* cull, DrawOrder order, const glm::vec3& eye, PassCounters& counters);
    // `count` copies of one object's index (the instanced cube-shadow method: one instance per face).
    [[nodiscard]] GLuint repeat(const RenderObject& object, int count);

    // Draws a batch's instances (at its level of detail): indirect with the GPU's count for GPU-culled batches.
    void draw(gl::StateTracker& state, const Batch& batch, GLenum mode);
    // The coarsest level of detail of the object's mesh whose error, seen from `eye`, stays within lodPixelError
    // pixels (0 when levels are off or the mesh has none). Every view of a frame (the camera, each shadow view) asks
    // with the camera's eye, so an object casts the shadow of the shape the camera sees.
    [[nodiscard]] int lodOf(const RenderObject& object, const glm::vec3& eye) const;
    // GPU culling: reads back (a stall: tools and tests only) how many instances each list drew.
    void resolveGpuCounters(std::vector<PassCounters>& counters) const;

    // Instancing off: every batch holds one object (the reference path). Culling off: nothing is culled.
    // GPU culling: the frustum test runs in a compute pass that writes each batch's indirect draw; the CPU
    // path stays the fallback and the reference.
    bool instancing = true;
    bool culling = true;
    bool gpuCulling = false;
    // Levels of detail: on when both are positive. lodPixelScale is the main view's pixels per radian (its height
    // over 2 tan(fov / 2)), set each frame by the renderer; lodPixelError the pipeline's `lod_pixel_error`. The GPU
    // culling path draws every mesh whole (its compute pass chooses no level).
    float lodPixelError = 0.0f;
    float lodPixelScale = 0.0f;
    // Builds the GPU culling program (data/effects/engine/cull_objects.effect.yaml) on first call; false, with
    // gpuCullingProblems() saying why, when it cannot (the CPU path then draws).
    [[nodiscard]] bool gpuCullingAvailable();
    [[nodiscard]] const Diagnostics& gpuCullingProblems() const { return mCullProblems; }

private:
    GLuint write(const std::uint32_t* indices, std::size_t count);
    void reserve(std::size_t count);  // room for `count` more indices in this frame's segment
    void grow(std::size_t needed);
    void cullOnGpu(std::vector<Batch>& batches, const glm::mat4* cull, PassCounters& counters);
    void useInstanceSource(const GpuMesh& mesh, const gl::Buffer& buffer) const;
    // collect()'s per-call tables, kept between calls so a frame allocates nothing: a material's or mesh's rank
    // of first appearance (valid while `generation` is the call's), and for materials their program and its rank.
    struct Rank {
        std::uint64_t generation = 0;
        int rank = 0;
        const void* program = nullptr;
        int programRank = 0;
    };
    struct Item {
        std::uint64_t key;    // what sortItems orders by
        float distance;       // of the bounds' centre from the eye
        std::uint32_t index;  // in the scene's order
        int program, material, mesh;  // ranks (mesh: of the mesh at its level of detail)
        const RenderObject* object;
        int lod;
    };
    int rankOf(std::vector<Rank>& table, std::uint32_t serial, int& next) const;
    // By sort_key's keys: back to front, or by program, material, mesh, then front to back; ties in scene order.
    void sortItems(std::vector<Item>& items, DrawOrder order, int programs, int materials, int meshes);
    std::vector<Item> mSortSpare;  // the radix sort's second buffer, kept: a frame allocates nothing
    std::vector<Rank> mMaterialRanks, mMeshRanks;
    std::vector<const void*> mProgramRanks;
    std::vector<Item> mItems;
    std::uint64_t mGeneration = 0;

    gl::Buffer mObjects;      // ObjectBlock per object slot
    gl::Buffer mJoints;       // joint matrices of skinned objects
    std::vector<glm::mat4> mWrittenJoints;
    gl::Buffer mMorphDeltas, mMorphWeights;
    std::size_t mMorphDeltaCount = 0;
    std::vector<glm::uvec2> mWrittenMorphWeights;
    std::vector<glm::mat4> mWritten;  // the matrix each slot was last written with
    std::vector<bool> mMoving;        // per slot: written last with a motion other than identity (it moved that frame)
    bool mWrittenValid = false;
    std::size_t mLastUpload = 0, mTotalUpload = 0;
    double mCpuMs = 0.0;

    static constexpr int kSegments = 3;  // frames in flight in the instance ring
    gl::Buffer mInstances;               // persistent, coherent: kSegments segments of mSegmentSize indices
    std::size_t mSegmentSize = 0;        // indices per segment
    int mSegment = 0;
    std::size_t mCursor = 0;             // indices written in the current segment
    std::array<gl::Fence, kSegments> mFences;
    std::vector<const GpuMesh*> mMeshes;
    std::vector<std::uint32_t> mScratch;

    // GPU culling: world boxes per slot, the visible indices (same positions as the ring's candidates), and
    // one indirect command per batch (written by the GPU only).
    gl::StateTracker* mState = nullptr;
    effect::Library* mLibrary = nullptr;
    effect::Material* mCullMaterial = nullptr;
    bool mCullTried = false;
    Diagnostics mCullProblems;
    gl::Buffer mBounds;
    gl::Buffer mVisible;
    gl::Buffer mCommands;
    std::size_t mCommandCapacity = 0;
    int mCommandCursor = 0;
};

}  // namespace tessera::render
