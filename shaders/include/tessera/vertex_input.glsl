// Vertex attributes of every engine mesh (engine/render GpuMesh).
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec3 inTangent;
layout(location = 4) in vec3 inBitangent;
layout(location = 5) in vec2 inUv1;    // second texture coordinate set (the first where a mesh has one)
layout(location = 6) in vec4 inColor;  // vertex colour, linear RGBA (white where a mesh has none)
