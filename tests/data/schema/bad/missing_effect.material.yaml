# a material that names no effect and extends nothing: at the root
schema: material/1
parameters: {smoothness: 0.5}
