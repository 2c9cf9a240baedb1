#include "tessera/render/scene_drawer.hpp"

#include "tessera/render/gpu_mesh.hpp"
#include "tessera/render/render_object.hpp"

namespace tessera::render {

void SceneDrawer::setup() {
    mFrameBuffer = gl::Buffer("frame block", sizeof(FrameBlock));
    mShadowBuffer = gl::Buffer("shadow block", sizeof(ShadowBlock));
}

void SceneDrawer::setFrameBlock(const FrameBlock& frame) {
    mFrameBuffer.update(0, sizeof frame, &frame);
    mState.bindUniformBuffer(effect::block::kFrame, mFrameBuffer.id(), 0, sizeof(FrameBlock));
}

void SceneDrawer::setShadowBlock(const ShadowBlock& block) {
    mShadowBuffer.update(0, sizeof block, &block);
    mState.bindUniformBuffer(effect::block::kShadow, mShadowBuffer.id(), 0, sizeof(ShadowBlock));
}

void SceneDrawer::drawBatch(const Batch& batch, describe::PassKind pass, bool wireframe) {
    const RenderObject& object = *batch.object;
    // Built at load or when a switch changed (never here): a failure was reported then.
    const effect::CompiledProgram* program = object.material->drawProgram(pass);
    if (!program) return;
    mState.useProgram(program->program.id());
    gl::RasterState rs = object.material->raster(*program, pass);
    rs.wireframe = wireframe && (pass == describe::PassKind::Forward || pass == describe::PassKind::GBuffer);
    if (describe::isDepthPass(pass) && mShadowSlopeBias > 0.0f) {
        rs.polygonOffsetFactor = mShadowSlopeBias;
        rs.polygonOffsetUnits = 1.0f;
    }
    if (mPassDepthFunc != 0) rs.depthFunc = mPassDepthFunc;
    if (describe::isDepthPass(pass) && mDepthOnlyUnits > 0.0f) {
        // A depth pre-pass from the camera culls as the colour pass will (shadow variants may cull other faces).
        if (const effect::CompiledProgram* forward = object.material->drawProgram(describe::PassKind::Forward))
            rs.cullFace = object.material->raster(*forward, describe::PassKind::Forward).cullFace;
        rs.polygonOffsetUnits = mDepthOnlyUnits;
        rs.colorWrite = false;
        rs.depthWrite = true;
    }
    mState.apply(rs);
    object.material->bind(mState);
    bindEngineTextures(*program, mEngineTextures, mState);
    mWorld->bind(mState);
    mState.bindVertexArray(object.mesh->vertexArray.id());
    GLenum mode = object.mesh->primitive;
    if (object.mesh->patches) {
        mState.setPatchVertices(object.mesh->patchVertices);
        mode = GL_PATCHES;
    }
    mWorld->draw(mState, batch, mode);
}

int SceneDrawer::drawObjects(describe::PassKind pass, const std::function<bool(const RenderObject&)>& wanted, const glm::mat4* cull,
                             PassCounters& counters, DrawOrder order, bool wireframe) {
    const glm::vec3 eye = glm::vec3(mCamera.cameraPosition);
    const std::vector<Batch> batches = mWorld->collect(*mObjects, pass, wanted, cull, order, eye, counters);
    for (const Batch& b : batches) drawBatch(b, pass, wireframe);
    counters.draws += static_cast<int>(batches.size());
    return static_cast<int>(batches.size());
}

}  // namespace tessera::render
