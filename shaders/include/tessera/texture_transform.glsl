// KHR_texture_transform: offset, rotation and scale of a texture's coordinates, applied as the extension
// specifies (translation * rotation * scale) in glTF's uv space, whose v runs down the image; Tessera's uv
// (OpenGL's, v up) is converted there and back. `offsetScale` = (offset.x, offset.y, scale.x, scale.y).
// The rotation turns coordinates as Khronos' TextureTransformTest sample (and its sample viewer) has it:
// u' = cos*u + sin*v, v' = -sin*u + cos*v. The extension's GLSL listing, read as GLSL (column-major), would
// turn them the other way; the sample's red marker is for that reading.
#ifndef TESSERA_TEXTURE_TRANSFORM_GLSL
#define TESSERA_TEXTURE_TRANSFORM_GLSL
vec2 tessera_textureTransform(vec2 uv, vec4 offsetScale, float rotation) {
    vec2 g = vec2(uv.x, 1.0 - uv.y) * offsetScale.zw;
    float c = cos(rotation), s = sin(rotation);
    g = vec2(c * g.x + s * g.y, -s * g.x + c * g.y) + offsetScale.xy;
    return vec2(g.x, 1.0 - g.y);
}
#endif
