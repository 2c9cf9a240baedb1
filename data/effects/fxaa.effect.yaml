schema: effect/1
kind: post
description: >
  Fast approximate anti-aliasing (shaders/post/fxaa.glsl): one full-screen pass over the tone-mapped image that
  finds luma edges, follows each to its ends and resamples across it; fragment and compute forms. Cheap where
  MSAA is not (llvmpipe); tests/gl/antialiasing_test.cpp measures both against a supersampled reference.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/fxaa.frag
  compute: shaders/post/fxaa.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  edgeThreshold:    {type: float, default: 0.125, range: [0.03, 0.5], description: "least contrast, relative to the brightest neighbour, that is an edge"}
  edgeThresholdMin: {type: float, default: 0.0312, range: [0.0, 0.25], description: "least absolute contrast that is an edge (keeps dark noise)"}
  subpixelStrength: {type: float, default: 0.75, range: [0.0, 1.0], description: "how much sub-pixel features are smoothed"}
  sceneColor:       {type: texture2d, default: black, sampler: {filter: linear, wrap: clamp}}
