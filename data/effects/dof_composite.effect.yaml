schema: effect/1
kind: post
description: Depth of field, the full-resolution composite of the half-resolution gather (dof_half) over the sharp image.
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: shaders/post/dof_composite.frag
  compute: shaders/post/dof_composite.comp
state: {cull: none, depth_test: off, depth_write: false}
parameters:
  focusDistance: {type: float, default: 18.0, range: [0.1, 500.0], ui: drag, bind: camera.focus_distance}
  focusRange:    {type: float, default: 10.0, range: [0.1, 500.0], ui: drag, bind: camera.focus_range, description: "the linear model's range (used when cocScale is 0)"}
  cocScale:      {type: float, default: 0.0, range: [0.0, 1.0], ui: hidden, bind: camera.coc_scale, description: "thin lens: blur diameter in image heights per unit of (z - focus) / z (from the camera's aperture)"}
  maxRadius:     {type: float, default: 8.0, range: [1.0, 32.0], ui: hidden, description: "clamps the circle of confusion: any value over 1.5 pixels blends the same"}
  sceneColor:    {type: texture2d, default: black}
  sceneDepth:    {type: texture2d, default: white}
  blurred:       {type: texture2d, default: black}
