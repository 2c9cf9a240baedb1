// Per-object data (render::ObjectBlock): every object of the scene in one storage buffer (binding 0), indexed
// by the per-instance attribute the engine feeds each draw, so one draw can place many instances
// (engine/render render_world.hpp). `object.model` and `object.normalMatrix` read the drawn instance's.
// Include it in the vertex stage only (the index is a vertex attribute).
struct TesseraObject {
    mat4 model;
    mat4 normalMatrix;
    uvec4 skin;  // x: the object's first joint matrix in TesseraJoints (skinned meshes)
};
layout(std430, binding = 0) readonly buffer TesseraObjects {
    TesseraObject tessera_objects[];
};
layout(location = 7) in uint tessera_objectIndex;
#define object tessera_objects[tessera_objectIndex]

#if defined(TESSERA_SKINNED)
// Joint matrices of every skinned object, model space (render::RenderWorld, binding 8): world(joint) * inverse bind.
// object.model then places the posed mesh as it places a rigid one.
layout(std430, binding = 8) readonly buffer TesseraJoints {
    mat4 tessera_jointMatrices[];
};
mat4 tessera_skinMatrix() {
    uint first = object.skin.x;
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
    return tessera_weights0 == vec4(0.0) && tessera_weights1 == vec4(0.0) ? mat4(1.0) : m;
}
vec3 tessera_skinnedPosition() { return (tessera_skinMatrix() * vec4(tessera_restPosition, 1.0)).xyz; }
// Normals by the inverse transpose (joints may scale unevenly); tangents by the matrix itself.
vec3 tessera_skinnedNormal() { return transpose(inverse(mat3(tessera_skinMatrix()))) * tessera_restNormal; }
vec3 tessera_skinnedTangent() { return mat3(tessera_skinMatrix()) * tessera_restTangent; }
vec3 tessera_skinnedBitangent() { return mat3(tessera_skinMatrix()) * tessera_restBitangent; }
#endif
