schema: material/1
effect: data/effects/debug/wireframe.effect.yaml
description: The editor's wireframe debug view (Renderer::setDebugViews); retune its colour and width here.
parameters: {}
