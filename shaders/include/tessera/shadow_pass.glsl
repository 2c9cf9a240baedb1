// How the last vertex-processing stage hands its world-space position to whichever pass is running.
// Call tessera_emitPosition(world) instead of writing gl_Position; forward and shadow passes then share
// every geometry stage, so displaced geometry casts exactly its own shadow.
#include "tessera/frame.glsl"

layout(std140) uniform Shadow {
    mat4 faceViewProjection[6];
    vec4 lightPositionFar;  // xyz, w = far plane
    ivec4 faceInfo;         // x: face (six-pass), y: face mask (layered), z: first layer of this cube in the array
    ivec4 faceList[2];      // instanced: face per instance
    vec4 bias;              // x: slope bias, y: 2 / map size
} shadow;

#if defined(TESSERA_PASS_SHADOW_CUBE_INSTANCED) || defined(TESSERA_PASS_SHADOW_CUBE_FACE)
#if defined(TESSERA_LAST_VERTEX_STAGE)
out vec3 tessera_shadowWorld;
#endif
#endif

// The motion pass (temporal anti-aliasing): where the point is now and where it was in the last frame, in clip space
// (shaders/engine/motion.frag turns them into motion). Rigid motion comes from the object's block in a vertex stage;
// a point made in a later stage (tessellated terrain, the ocean) or moved by joints or morph targets counts as still.
#if defined(TESSERA_PASS_MOTION) && defined(TESSERA_LAST_VERTEX_STAGE)
out vec4 tessera_motionNow;
out vec4 tessera_motionBefore;
#endif

// Instanced cube pass: the face of this instance travels from the vertex stage through tessellation.
#if defined(TESSERA_PASS_SHADOW_CUBE_INSTANCED)
#if defined(TESSERA_STAGE_VERTEX) && !defined(TESSERA_LAST_VERTEX_STAGE)
flat out int tessera_faceVertex;
#elif defined(TESSERA_STAGE_TESS_CONTROL)
flat in int tessera_faceVertex[];
patch out int tessera_facePatch;
#elif defined(TESSERA_STAGE_TESS_EVALUATION)
patch in int tessera_facePatch;
#endif
#endif

// Tessellation control stages call this once per invocation (no-op outside the instanced cube pass).
void tessera_forwardFace() {
#if defined(TESSERA_PASS_SHADOW_CUBE_INSTANCED) && defined(TESSERA_STAGE_TESS_CONTROL)
    if (gl_InvocationID == 0) tessera_facePatch = tessera_faceVertex[0];
#endif
}

#if defined(TESSERA_STAGE_VERTEX)
int tessera_instanceFace() { return shadow.faceList[gl_InstanceID / 4][gl_InstanceID % 4]; }
#endif

#if defined(TESSERA_STAGE_VERTEX) || defined(TESSERA_STAGE_TESS_EVALUATION)
#if defined(TESSERA_STAGE_TESS_EVALUATION)
// Shared patch edges must project to bit-identical positions (see tessellation.glsl).
precise gl_Position;
#endif
void tessera_emitPosition(vec3 world) {
#if defined(TESSERA_PASS_SHADOW_CUBE_INSTANCED) && defined(TESSERA_STAGE_VERTEX) && !defined(TESSERA_LAST_VERTEX_STAGE)
    tessera_faceVertex = tessera_instanceFace();
#endif
#if !defined(TESSERA_LAST_VERTEX_STAGE)
    gl_Position = vec4(world, 1.0);  // an intermediate stage: later stages project
#elif defined(TESSERA_PASS_SHADOW_CUBE_LAYERED)
    gl_Position = vec4(world, 1.0);  // the engine's geometry stage projects into each face
#elif defined(TESSERA_PASS_SHADOW_CUBE_INSTANCED)
#if defined(TESSERA_STAGE_VERTEX)
    int face = tessera_instanceFace();
#else
    int face = tessera_facePatch;
#endif
    gl_Layer = shadow.faceInfo.z + face;
    gl_Position = shadow.faceViewProjection[face] * vec4(world, 1.0);
    tessera_shadowWorld = world;
#elif defined(TESSERA_PASS_SHADOW_CUBE_FACE)
    gl_Position = shadow.faceViewProjection[shadow.faceInfo.x] * vec4(world, 1.0);
    tessera_shadowWorld = world;
#elif defined(TESSERA_PASS_MOTION)
    gl_Position = frame.viewProjection * vec4(world, 1.0);
    tessera_motionNow = gl_Position;
#if defined(TESSERA_STAGE_VERTEX) && defined(object)
    vec3 before = (object.motion * vec4(world, 1.0)).xyz;
#else
    vec3 before = world;
#endif
    tessera_motionBefore = frame.previousViewProjection * vec4(before, 1.0);
#else
    gl_Position = frame.viewProjection * vec4(world, 1.0);
#endif
}
#endif
