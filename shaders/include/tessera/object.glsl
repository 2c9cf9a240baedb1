// Per-object data (render::ObjectBlock): every object of the scene in one storage buffer (binding 0), indexed
// by the per-instance attribute the engine feeds each draw, so one draw can place many instances
// (engine/render render_world.hpp). `object.model` and `object.normalMatrix` read the drawn instance's.
// Include it in the vertex stage only (the index is a vertex attribute).
struct TesseraObject {
    mat4 model;
    mat4 normalMatrix;
    uvec4 deform;  // x: first joint matrix in TesseraJoints (skinned); y, z: first and count of active morph targets
    mat4 motion;   // world now -> world in the last frame: last frame's model * inverse(model) (identity when still)
};
layout(std430, binding = 0) readonly buffer TesseraObjects {
    TesseraObject tessera_objects[];
};
layout(location = 7) in uint tessera_objectIndex;
#define object tessera_objects[tessera_objectIndex]

#if defined(TESSERA_MORPHED)
// Morph targets (render::RenderWorld): every displacement of every morphed mesh (binding 9), and per object its active
// targets (binding 10): object.deform.y the first, .z how many; each (offset of its displacements, weight bits).
struct TesseraMorphDelta {
    vec4 position;
    vec4 normal;
    vec4 tangent;
    vec4 uv;     // xy: TEXCOORD_0, zw: TEXCOORD_1
    vec4 color;  // COLOR_0
};
layout(std430, binding = 9) readonly buffer TesseraMorphDeltas {
    TesseraMorphDelta tessera_morphDeltas[];
};
layout(std430, binding = 10) readonly buffer TesseraMorphWeights {
    uvec2 tessera_morphWeights[];
};
// The sum of the active targets' weighted displacements of this vertex (position, normal, tangent; texture
// coordinates and colour), summed once: the stage reads inPosition, inNormal, inUv, ... each as often as it likes.
vec3 tessera_morphOffset[3];
vec4 tessera_morphUvOffset;
vec4 tessera_morphColorOffset;
bool tessera_morphSummed = false;
void tessera_sumMorphs() {
    if (tessera_morphSummed) return;
    tessera_morphSummed = true;
    tessera_morphOffset[0] = vec3(0.0);
    tessera_morphOffset[1] = vec3(0.0);
    tessera_morphOffset[2] = vec3(0.0);
    tessera_morphUvOffset = vec4(0.0);
    tessera_morphColorOffset = vec4(0.0);
    for (uint i = 0u; i < object.deform.z; ++i) {
        uvec2 target = tessera_morphWeights[object.deform.y + i];
        float w = uintBitsToFloat(target.y);
        TesseraMorphDelta d = tessera_morphDeltas[target.x + uint(gl_VertexID)];
        tessera_morphOffset[0] += w * d.position.xyz;
        tessera_morphOffset[1] += w * d.normal.xyz;
        tessera_morphOffset[2] += w * d.tangent.xyz;
        tessera_morphUvOffset += w * d.uv;
        tessera_morphColorOffset += w * d.color;
    }
}
vec2 tessera_morphedUv() { tessera_sumMorphs(); return tessera_restUv + tessera_morphUvOffset.xy; }
vec2 tessera_morphedUv1() { tessera_sumMorphs(); return tessera_restUv1 + tessera_morphUvOffset.zw; }
vec4 tessera_morphedColor() { tessera_sumMorphs(); return tessera_restColor + tessera_morphColorOffset; }
vec3 tessera_morphedPosition() { tessera_sumMorphs(); return tessera_restPosition + tessera_morphOffset[0]; }
vec3 tessera_morphedNormal() { tessera_sumMorphs(); return tessera_restNormal + tessera_morphOffset[1]; }
vec3 tessera_morphedTangent() { tessera_sumMorphs(); return tessera_restTangent + tessera_morphOffset[2]; }
// glTF morphs no bitangent: it follows the morphed normal and tangent, with the rest frame's handedness.
vec3 tessera_morphedBitangent() {
    float handedness = dot(cross(tessera_restNormal, tessera_restTangent), tessera_restBitangent) < 0.0 ? -1.0 : 1.0;
    return cross(tessera_morphedNormal(), tessera_morphedTangent()) * handedness;
}
#elif defined(TESSERA_SKINNED)
vec3 tessera_morphedPosition() { return tessera_restPosition; }
vec3 tessera_morphedNormal() { return tessera_restNormal; }
vec3 tessera_morphedTangent() { return tessera_restTangent; }
vec3 tessera_morphedBitangent() { return tessera_restBitangent; }
#endif

#if defined(TESSERA_SKINNED)
// Joint matrices of every skinned object, model space (render::RenderWorld, binding 8): world(joint) * inverse bind.
// object.model then places the posed mesh as it places a rigid one.
layout(std430, binding = 8) readonly buffer TesseraJoints {
    mat4 tessera_jointMatrices[];
};
// The vertex's blended joint matrix, blended once (see tessera_sumMorphs).
mat4 tessera_skin;
bool tessera_skinBlended = false;
mat4 tessera_skinMatrix() {
    if (tessera_skinBlended) return tessera_skin;
    tessera_skinBlended = true;
    uint first = object.deform.x;
    mat4 m = tessera_weights0.x * tessera_jointMatrices[first + tessera_joints0.x] +
             tessera_weights0.y * tessera_jointMatrices[first + tessera_joints0.y] +
             tessera_weights0.z * tessera_jointMatrices[first + tessera_joints0.z] +
             tessera_weights0.w * tessera_jointMatrices[first + tessera_joints0.w];
    if (tessera_weights1 != vec4(0.0))
        m += tessera_weights1.x * tessera_jointMatrices[first + tessera_joints1.x] +
             tessera_weights1.y * tessera_jointMatrices[first + tessera_joints1.y] +
             tessera_weights1.z * tessera_jointMatrices[first + tessera_joints1.z] +
             tessera_weights1.w * tessera_jointMatrices[first + tessera_joints1.w];
    // A vertex no joint weighs stays at rest.
    tessera_skin = tessera_weights0 == vec4(0.0) && tessera_weights1 == vec4(0.0) ? mat4(1.0) : m;
    return tessera_skin;
}
vec3 tessera_deformedPosition() { return (tessera_skinMatrix() * vec4(tessera_morphedPosition(), 1.0)).xyz; }
// Normals by the cofactor matrix (the inverse transpose times the determinant: right for joints that scale unevenly,
// without a division), its sign kept for mirroring joints; unit length as a rigid mesh's are.
vec3 tessera_deformedNormal() {
    mat3 m = mat3(tessera_skinMatrix());
    mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    vec3 n = cofactor * tessera_morphedNormal();
    return (dot(m[0], cofactor[0]) < 0.0 ? -1.0 : 1.0) * n * inversesqrt(max(dot(n, n), 1e-30));
}
vec3 tessera_deformedTangent() { return mat3(tessera_skinMatrix()) * tessera_morphedTangent(); }
vec3 tessera_deformedBitangent() { return mat3(tessera_skinMatrix()) * tessera_morphedBitangent(); }
#elif defined(TESSERA_MORPHED)
vec3 tessera_deformedPosition() { return tessera_morphedPosition(); }
vec3 tessera_deformedNormal() { return tessera_morphedNormal(); }
vec3 tessera_deformedTangent() { return tessera_morphedTangent(); }
vec3 tessera_deformedBitangent() { return tessera_morphedBitangent(); }
#endif
