// Fragment stage of the wireframe view: the line colour where the pixel is within half the line width of an
// edge (edgeDistance from the geometry stage, in pixels), faded over one pixel, nothing elsewhere.
noperspective in vec3 edgeDistance;
out vec4 fragColor;

void main() {
    float nearest = min(edgeDistance.x, min(edgeDistance.y, edgeDistance.z));
    float coverage = clamp(0.5 * lineWidth + 0.5 - nearest, 0.0, 1.0);
    if (coverage <= 0.0) discard;
    fragColor = vec4(lineColor, coverage * lineOpacity);
}
