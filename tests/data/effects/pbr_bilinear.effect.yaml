schema: effect/1
description: >
  The PBR effect with plain bilinear sampling of its emissive texture (no mips, no anisotropy), so a test can
  compute every pixel exactly (tests/gl/pbr_features_test.cpp; llvmpipe's anisotropic trilinear filter is not
  plain bilinear even where a texture is magnified).
extends: data/effects/pbr.effect.yaml
parameters:
  emissiveTexture: {sampler: {filter: linear, wrap: repeat, anisotropy: 1}}
