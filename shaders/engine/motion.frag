// Fragment stage of the derived `motion` variant (temporal anti-aliasing): the point's motion on screen since the last
// frame, in NDC without this frame's jitter (now minus then), for the resolve to find its history by
// (shaders/post/taa.glsl). Only objects that moved are drawn; everywhere else the resolve takes the camera's motion.
#include "tessera/frame.glsl"
in vec4 tessera_motionNow;
in vec4 tessera_motionBefore;
out vec4 tessera_motion;
void main() {
    vec2 now = tessera_motionNow.xy / tessera_motionNow.w - frame.temporal.xy;
    vec2 before = tessera_motionBefore.xy / tessera_motionBefore.w;
    tessera_motion = vec4(now - before, 0.0, 1.0);
}
