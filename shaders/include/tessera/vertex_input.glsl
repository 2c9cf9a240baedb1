// Vertex attributes of every engine mesh (engine/render GpuMesh).
#if defined(TESSERA_SKINNED) || defined(TESSERA_MORPHED)
// A skinned or morphed mesh (the engine defines TESSERA_SKINNED / TESSERA_MORPHED for every pass variant of a
// material on one): the stage reads inPosition, inNormal, inTangent and inBitangent as usual and gets them deformed,
// morph targets first, then the joints, as glTF orders them (tessera/object.glsl computes them), so no effect writes
// a skinned or morphed copy of itself.
layout(location = 0) in vec3 tessera_restPosition;
layout(location = 1) in vec3 tessera_restNormal;
layout(location = 3) in vec3 tessera_restTangent;
layout(location = 4) in vec3 tessera_restBitangent;
#if defined(TESSERA_SKINNED)
layout(location = 8) in uvec4 tessera_joints0;   // indices into the mesh's skin (glTF JOINTS_0, JOINTS_1)
layout(location = 9) in uvec4 tessera_joints1;
layout(location = 10) in vec4 tessera_weights0;  // summing to one with tessera_weights1
layout(location = 11) in vec4 tessera_weights1;
#endif
#define inPosition tessera_deformedPosition()
#define inNormal tessera_deformedNormal()
#define inTangent tessera_deformedTangent()
#define inBitangent tessera_deformedBitangent()
#else
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 3) in vec3 inTangent;
layout(location = 4) in vec3 inBitangent;
#endif
#if defined(TESSERA_MORPHED)
// Morph targets move texture coordinates and colours too (glTF TEXCOORD_0/1, COLOR_0 targets).
layout(location = 2) in vec2 tessera_restUv;
layout(location = 5) in vec2 tessera_restUv1;
layout(location = 6) in vec4 tessera_restColor;
#define inUv tessera_morphedUv()
#define inUv1 tessera_morphedUv1()
#define inColor tessera_morphedColor()
#else
layout(location = 2) in vec2 inUv;
layout(location = 5) in vec2 inUv1;    // second texture coordinate set (the first where a mesh has one)
layout(location = 6) in vec4 inColor;  // vertex colour, linear RGBA (white where a mesh has none)
#endif
