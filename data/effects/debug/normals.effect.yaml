schema: effect/1
description: >
  Debug view: a line along each vertex's normal (blue) and tangent (red), drawn over the shaded view by a
  geometry stage (shaders/debug/normals.geom) that turns each triangle into lines. Shows flipped or
  missing normals and tangents of imported meshes. Turned on per object in the editor's outliner.
stages:
  vertex: shaders/debug/debug.vert
  geometry: shaders/debug/normals.geom
  fragment: shaders/debug/normals.frag
state: {cull: none, depth_test: lequal, depth_write: false}
passes:
  shadow: false   # an overlay casts nothing
parameters:
  lineLength:   {type: float, default: 0.15, range: [0.01, 2.0], ui: drag, description: "in metres"}
  normalColor:  {type: color, default: [0.3, 0.55, 1.0], ui: color}
  tangentColor: {type: color, default: [1.0, 0.3, 0.25], ui: color}
  showTangents: {type: bool, default: true}
tests:
  - name: sphere
    mesh: {type: sphere, radius: 0.8, segments: 12, rings: 6}
    camera: {position: [0.0, 0.6, 3.2], target: [0.0, 0.0, 0.0], fov: 45}
    parameters: {lineLength: 0.3}
    size: [64, 64]
