# parameters as a list: at the list
schema: material/1
effect: data/effects/lit.effect.yaml
parameters: [1, 2]
