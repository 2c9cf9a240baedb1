// KHR_texture_transform: offset, rotation and scale of a texture's coordinates, applied as the extension
// specifies (translation * rotation * scale) in glTF's uv space, whose v runs down the image; Tessera's uv
// (OpenGL's, v up) is converted there and back. `offsetScale` = (offset.x, offset.y, scale.x, scale.y).
#ifndef TESSERA_TEXTURE_TRANSFORM_GLSL
#define TESSERA_TEXTURE_TRANSFORM_GLSL
vec2 tessera_textureTransform(vec2 uv, vec4 offsetScale, float rotation) {
    vec2 g = vec2(uv.x, 1.0 - uv.y) * offsetScale.zw;
    float c = cos(rotation), s = sin(rotation);
    g = vec2(c * g.x - s * g.y, s * g.x + c * g.y) + offsetScale.xy;  // mat3(c, s, 0, -s, c, 0, 0, 0, 1) * g
    return vec2(g.x, 1.0 - g.y);
}
#endif
