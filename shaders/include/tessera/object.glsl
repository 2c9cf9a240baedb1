// Per-object block (ObjectBlock).
layout(std140) uniform Object {
    mat4 model;
    mat4 normalMatrix;
} object;
