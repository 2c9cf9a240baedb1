#pragma once
// Executes draw lists: the engine's frame and shadow blocks, each batch's state (program, raster state,
// material, engine textures, the object buffer) and its draw. Scene passes and shadow maps both draw through
// it; neither the shadow maps nor the render world know the FrameRenderer that runs the passes. What a draw binds
// besides its material comes in as data (EngineTextures, the scene to draw), never by a call back.
#include <functional>
#include <vector>

#include "tessera/effect/material.hpp"
#include "tessera/gl/objects.hpp"
#include "tessera/gl/render_state.hpp"
#include "tessera/render/blocks.hpp"
#include "tessera/render/engine_textures.hpp"
#include "tessera/render/render_world.hpp"

namespace tessera::render {

struct RenderObject;

class SceneDrawer {
public:
    explicit SceneDrawer(gl::StateTracker& state) : mState(state) {}
    void setup();
    // The scene drawn from now on (the frame sets it before its first pass).
    void setScene(RenderWorld& world, const std::vector<RenderObject>& objects) {
        mWorld = &world;
        mObjects = &objects;
    }
    // The engine's textures every draw binds where its program reads them (the frame sets them, and again when one
    // changes: the scene depth after the copy pass).
    void setEngineTextures(const EngineTextures& textures) { mEngineTextures = textures; }

    void setFrameBlock(const FrameBlock& frame);
    void setShadowBlock(const ShadowBlock& block);
    // Slope-scaled depth bias (polygon offset factor) applied to shadow pass draws; 0 turns it off.
    void setShadowSlopeBias(float factor) { mShadowSlopeBias = factor; }
    // For the scene pass drawn now: a depth test over the materials' (0: theirs), and depth-only draws pushed
    // back by `depthOnlyUnits` (polygon offset units) so a later pass with `lequal` passes its own surfaces.
    void setPassDepth(GLenum depthFunc, float depthOnlyUnits) {
        mPassDepthFunc = depthFunc;
        mDepthOnlyUnits = depthOnlyUnits;
    }
    // The main camera's frame (shadow passes take its tessellation inputs) and where it is (draw order).
    void setCamera(const FrameBlock& frame) { mCamera = frame; }
    [[nodiscard]] const FrameBlock& camera() const { return mCamera; }

    // One batch with the given pass variant.
    void drawBatch(const Batch& batch, describe::PassKind pass, bool wireframe);
    // Collects and draws the objects `wanted` accepts that touch `cull` (null: no test); returns the draw calls.
    int drawObjects(describe::PassKind pass, const std::function<bool(const RenderObject&)>& wanted, const glm::mat4* cull, PassCounters& counters,
                    DrawOrder order = DrawOrder::State, bool wireframe = false);

    [[nodiscard]] gl::StateTracker& state() { return mState; }
    [[nodiscard]] RenderWorld& world() { return *mWorld; }

private:
    gl::StateTracker& mState;
    RenderWorld* mWorld = nullptr;
    const std::vector<RenderObject>* mObjects = nullptr;
    EngineTextures mEngineTextures;
    gl::Buffer mFrameBuffer;
    gl::Buffer mShadowBuffer;
    float mShadowSlopeBias = 0.0f;
    GLenum mPassDepthFunc = 0;
    float mDepthOnlyUnits = 0.0f;
    FrameBlock mCamera;
};

}  // namespace tessera::render
