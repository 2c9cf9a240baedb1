schema: effect/1
kind: post
description: >
  Temporal anti-aliasing, the resolve (shaders/post/taa.glsl): this frame's jittered image blended with the last
  resolve found again by reprojection, the history dropped where the depth says the point was hidden and clamped
  into this frame's neighbourhood (YCoCg). Needs the pipeline's jitter (`jitter_if`) and a copy of its output
  into the history after it; fragment and compute forms. tests/gl/temporal_aa_test.cpp measures it.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/taa.frag
  compute: shaders/post/taa.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  feedback:       {type: float, default: 0.03125, range: [0.01, 1.0], description: "weight of this frame where the point stands still, once the history is full (1/32: one cycle of the jitter)"}
  movingFeedback: {type: float, default: 0.2, range: [0.01, 1.0], description: "weight of this frame where the point moves a pixel or more a frame"}
  edgeFeedback:   {type: float, default: 0.6, range: [0.01, 1.0], description: "weight of this frame beside an object that moves otherwise than the pixel (its old edge may be in the history)"}
  depthRejection: {type: float, default: 0.02, range: [0.001, 1.0], description: "relative depth difference at which the history was another surface (dropped)"}
  clipWidth:      {type: float, default: 1.25, range: [0.5, 4.0], description: "the history is kept within this many standard deviations of this frame's 3x3 neighbourhood (and its min/max box)"}
  encoded:        {type: float, default: 0.0, range: [0.0, 1.0], description: "1: sceneColor is the tone-mapped, sRGB-encoded image (decoded, averaged in linear light); 0: linear HDR"}
  sceneColor:     {type: texture2d, default: black, sampler: {filter: nearest, wrap: clamp}}
  sceneDepth:     {type: texture2d, default: white, sampler: {filter: nearest, wrap: clamp}}
  history:        {type: texture2d, default: black, sampler: {filter: nearest, wrap: clamp}}
  motion:         {type: texture2d, default: black, sampler: {filter: nearest, wrap: clamp}, description: "the motion pass's target (objects that moved); black: the camera's motion everywhere"}
  motionDepth:    {type: texture2d, default: white, sampler: {filter: nearest, wrap: clamp}}
