// Tests: the surface's world-space normal (tests/data/effects/world_position.effect.yaml).
in vec3 worldPosition;
in vec3 worldNormal;
in vec3 worldTangent;
in vec3 worldBitangent;
in vec2 uv0;
in vec2 uv1;
in vec4 vertexColor;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(normalize(worldNormal), 1.0); }
