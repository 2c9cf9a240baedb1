schema: effect/1
kind: post
description: One level of the GGX- or Charlie-prefiltered environment (shaders/engine/env_prefilter.comp).
stages:
  compute: shaders/engine/env_prefilter.comp
parameters:
  roughness: {type: float, default: 0.5, range: [0.0, 1.0], description: "perceptual roughness of this level"}
  samples:   {type: float, default: 64.0, range: [1.0, 65536.0]}
  lodBias:   {type: float, default: 1.0, range: [-4.0, 4.0], description: "added to the PDF-based source level"}
  charlie:   {type: float, default: 0.0, range: [0.0, 1.0], description: "1: the Charlie sheen lobe (KHR_materials_sheen), sampled with its density; 0: GGX"}
