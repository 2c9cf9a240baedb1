schema: effect/1
description: >
  Debug view: the mesh's triangle edges drawn over the shaded view. A geometry stage gives each triangle's
  corners their pixel distances to its edges (shaders/debug/wireframe.geom); the fragment stage draws the
  nearest edge as an anti-aliased line of `lineWidth` pixels. Turned on per object in the editor's outliner
  (Renderer::setDebugViews), drawn with the transparent queue over the shaded surface.
stages:
  vertex: shaders/debug/debug.vert
  geometry: shaders/debug/wireframe.geom
  fragment: shaders/debug/wireframe.frag
state: {cull: none, depth_test: lequal, depth_write: false, blend: alpha, polygon_offset: [-1.0, -1.0]}
passes:
  shadow: false   # an overlay casts nothing
parameters:
  lineColor:   {type: color, default: [1.0, 0.8, 0.2], ui: color}
  lineWidth:   {type: float, default: 1.5, range: [0.5, 6.0], description: "in pixels"}
  lineOpacity: {type: float, default: 1.0, range: [0.0, 1.0]}
tests:
  - name: box
    mesh: {type: box, size: [1.4, 1.4, 1.4]}
    camera: {position: [2.2, 1.8, 2.6], target: [0.0, 0.0, 0.0], fov: 45}
    size: [64, 64]
  - name: sphere
    mesh: {type: sphere, radius: 1.0, segments: 12, rings: 6}
    camera: {position: [0.0, 0.6, 3.2], target: [0.0, 0.0, 0.0], fov: 45}
    parameters: {lineWidth: 1.0}
    size: [64, 64]
