schema: effect/1
kind: post
stages:
  vertex: shaders/engine/fullscreen.vert
  fragment: tests/data/shaders/include_error/main.frag
