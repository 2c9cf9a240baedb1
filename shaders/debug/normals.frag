// Fragment stage of the normals view: the line's colour (normals and tangents each have their own).
flat in vec3 lineTint;
out vec4 fragColor;

void main() { fragColor = vec4(lineTint, 1.0); }
