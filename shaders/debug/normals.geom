// Geometry stage of the normals view: at each corner of each triangle a line along its normal (and, with
// showTangents, one along its tangent), `lineLength` metres long, from the surface outwards.
#include "tessera/frame.glsl"

layout(triangles) in;
layout(line_strip, max_vertices = 12) out;

in vec3 debugWorld[];
in vec3 debugNormal[];
in vec3 debugTangent[];
flat out vec3 lineTint;

void emitLine(vec3 from, vec3 direction, vec3 tint) {
    if (dot(direction, direction) < 0.5) return;  // no such vector in this mesh
    lineTint = tint;
    gl_Position = frame.viewProjection * vec4(from, 1.0);
    EmitVertex();
    lineTint = tint;
    gl_Position = frame.viewProjection * vec4(from + direction * lineLength, 1.0);
    EmitVertex();
    EndPrimitive();
}

void main() {
    for (int i = 0; i < 3; ++i) {
        emitLine(debugWorld[i], debugNormal[i], normalColor);
        if (showTangents) emitLine(debugWorld[i], debugTangent[i], tangentColor);
    }
}
