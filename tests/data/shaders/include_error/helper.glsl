// A helper with a deliberate type error on line 4.
vec3 helperColor() {
    vec3 c = vec3(1.0);
    float broken = c;
    return c;
}
