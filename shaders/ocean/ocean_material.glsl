// The ocean's parameters (data/effects/ocean.effect.yaml), shared by its stages.
layout(std140) uniform Material {
    vec4 waves[8];       // direction x, direction z, amplitude, wavelength
    vec4 waveShapes[8];  // steepness, phase speed
    int waveCount;
    int normalMode;      // 0 exact, 1 the seed's closed form
    int debugView;       // 0 shaded, 1 grid xz (flat), 2 position (flat), 3 normal (flat)
    vec4 tessDistances;
    int tessMode;
    float tessEdgePixels;
    vec3 deepColor;
    vec3 shallowColor;
    vec3 foamColor;
    float foamThreshold;
    float specularPower;
    float specularStrength;
    float absorption;    // per metre of water between the surface and the ground behind it
    float minAlpha;
    float heightAlpha;   // how much lower water (troughs) is more opaque
};
