// One triangle on the far plane (depth 1): drawn with depth test lequal after the opaque queue, it covers
// only what nothing else did. ndc goes to the fragment stage to rebuild the view ray.
out vec2 ndc;
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
    ndc = p;
    gl_Position = vec4(p, 1.0, 1.0);
}
