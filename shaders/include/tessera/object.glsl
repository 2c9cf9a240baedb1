// Per-object data (render::ObjectBlock): every object of the scene in one storage buffer (binding 0), indexed
// by the per-instance attribute the engine feeds each draw, so one draw can place many instances
// (engine/render render_world.hpp). `object.model` and `object.normalMatrix` read the drawn instance's.
// Include it in the vertex stage only (the index is a vertex attribute).
struct TesseraObject {
    mat4 model;
    mat4 normalMatrix;
};
layout(std430, binding = 0) readonly buffer TesseraObjects {
    TesseraObject tessera_objects[];
};
layout(location = 7) in uint tessera_objectIndex;
#define object tessera_objects[tessera_objectIndex]
