// Picking: the scene object under one pixel, found on the GPU with the objects' own depth-only geometry
// (tessellated terrain, displaced water, posed models), without reading anything back in the frame it is asked.
#include <algorithm>
#include <set>

#include "frame_passes.hpp"
#include "tessera/render/frame_renderer.hpp"
#include "tessera/render/render_scene.hpp"

namespace tessera::render {

namespace {

// The ray from `origin` along `direction` (t in [0, 1]) meets the box.
bool rayMeetsBox(const glm::vec3& origin, const glm::vec3& direction, const asset::Bounds& box) {
    const glm::vec3 pad = glm::max((box.max - box.min) * 1e-3f, glm::vec3(1e-4f));  // flat boxes (a plane) stay hittable
    float t0 = 0.0f, t1 = 1.0f;
    for (int a = 0; a < 3; ++a) {
        const float lo = box.min[a] - pad[a], hi = box.max[a] + pad[a];
        if (std::abs(direction[a]) < 1e-12f) {
            if (origin[a] < lo || origin[a] > hi) return false;
            continue;
        }
        float ta = (lo - origin[a]) / direction[a], tb = (hi - origin[a]) / direction[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

}  // namespace

void FrameRenderer::requestPick(RenderScene& scene, int x, int y) {
    mPickQueries.clear();
    mPicked.reset();
    mPickCandidates = 0;
    const int w = mTargets.width(), h = mTargets.height();
    if (w <= 0 || h <= 0 || x < 0 || y < 0 || x >= w || y >= h) {
        mPicked = -1;
        return;
    }
    const FrameBlock frame = cameraFrame(scene.desc().camera, w, h, mFrameTime, &mTemporal);  // as the last frame's scene passes saw it (same tessellation)
    // The pixel centre's ray, near plane to far plane; only objects whose world box it meets can cover the pixel.
    const float ndcX = (static_cast<float>(x) + 0.5f) / static_cast<float>(w) * 2.0f - 1.0f;
    const float ndcY = 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(h) * 2.0f;
    glm::vec4 nearPoint = frame.inverseViewProjection * glm::vec4(ndcX, ndcY, -1.0f, 1.0f);
    glm::vec4 farPoint = frame.inverseViewProjection * glm::vec4(ndcX, ndcY, 1.0f, 1.0f);
    nearPoint /= nearPoint.w;
    farPoint /= farPoint.w;
    std::set<const RenderObject*> candidates;
    for (const RenderObject& r : scene.objects())
        if (r.object >= 0 && r.debugView < 0 && r.shown() && r.mesh->primitive == GL_TRIANGLES && r.material->drawProgram(describe::PassKind::Shadow) &&
            rayMeetsBox(glm::vec3(nearPoint), glm::vec3(farPoint - nearPoint), r.worldBounds))
            candidates.insert(&r);
    mPickCandidates = static_cast<int>(candidates.size());
    if (candidates.empty()) {
        mPicked = -1;
        return;
    }
    if (mPickDepth.id() == 0 || mPickDepth.width() != w || mPickDepth.height() != h) {
        mPickDepth = gl::Texture("pick depth", GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h, 1);
        mPickFramebuffer = gl::Framebuffer("pick");
        mPickFramebuffer.attach(GL_DEPTH_ATTACHMENT, mPickDepth);
        mPickFramebuffer.drawBuffers({});
    }
    gl::DebugGroup group("pick");
    mState.bindFramebuffer(mPickFramebuffer.id());
    mState.viewport(0, 0, w, h);
    mState.scissor(std::array<int, 4>{x, h - 1 - y, 1, 1});
    gl::RasterState open;
    open.depthWrite = true;
    mState.apply(open);
    mPickFramebuffer.clearDepth(1.0f);
    mDrawer.setScene(scene.mWorld, scene.objects());
    mDrawer.setFrameBlock(frame);
    mDrawer.setCamera(frame);
    mDrawer.setShadowSlopeBias(0.0f);
    PassCounters counters{"pick"};
    // The nearest depth of all candidates, then each candidate where it equals that depth: the same program
    // and geometry both times, so the visible one passes exactly.
    mDrawer.setPassDepth(GL_LESS, 1.0f);
    mDrawer.drawObjects(describe::PassKind::Shadow, [&](const RenderObject& o) { return candidates.count(&o) > 0; }, nullptr, counters);
    mDrawer.setPassDepth(GL_EQUAL, 1.0f);
    for (const RenderObject* candidate : candidates) {
        PickQuery q{candidate->object, gl::Query("pick", GL_ANY_SAMPLES_PASSED)};
        q.query.begin();
        mDrawer.drawObjects(describe::PassKind::Shadow, [&](const RenderObject& o) { return &o == candidate; }, nullptr, counters);
        q.query.end();
        mPickQueries.push_back(std::move(q));
    }
    mDrawer.setPassDepth(0, 0.0f);
    mState.scissor(std::nullopt);
}

std::optional<int> FrameRenderer::pickResult(bool wait) {
    if (mPicked) {
        const int picked = *mPicked;
        mPicked.reset();
        return picked;
    }
    if (mPickQueries.empty()) return std::nullopt;
    if (!wait)
        for (const PickQuery& q : mPickQueries)
            if (!q.query.available()) return std::nullopt;
    int picked = -1;
    for (const PickQuery& q : mPickQueries)
        if (q.query.result() != 0 && (picked < 0 || q.object > picked)) picked = q.object;  // a tie (coplanar): the later object
    mPickQueries.clear();
    return picked;
}

}  // namespace tessera::render
