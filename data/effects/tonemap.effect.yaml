schema: effect/1
kind: post
description: >
  Camera exposure (EV100) and a tone mapper from the HDR scene target to the 8-bit output, then the exact
  sRGB transfer curve with dithering before quantisation (shaders/post/tonemap.glsl; fragment and compute forms).
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/tonemap.frag
  compute: shaders/post/tonemap.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  ev100:      {type: float, default: 0.0, range: [-10.0, 20.0], ui: drag,
               description: "exposure value at ISO 100: radiance is scaled by 1 / (1.2 * 2^EV100) (Lagarde and de Rousiers 2014); -0.263 maps 1 to 1"}
  dither:     {type: float, default: 1.0, range: [0.0, 2.0], description: "amplitude of the triangular dither, in 8-bit steps (0: off)"}
  sceneColor: {type: texture2d, default: black, sampler: {filter: linear, wrap: clamp}}
axes:
  TONEMAP:
    type: enum
    values: [aces, neutral, agx, clamp]
    default: aces
    description: "ACES (Hill's fit of the RRT and sRGB ODT), Khronos PBR Neutral, AgX (Sobotka; polynomial fit), or a plain clamp (for tests)"
