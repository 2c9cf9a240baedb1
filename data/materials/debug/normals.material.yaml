schema: material/1
effect: data/effects/debug/normals.effect.yaml
description: The editor's normals and tangents debug view (Renderer::setDebugViews).
parameters: {}
