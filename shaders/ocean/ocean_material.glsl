// The ocean's parameters (data/effects/ocean.effect.yaml), shared by its stages.
