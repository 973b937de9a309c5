// Shared lighting helpers. Include at the top level of a program file with
//     @include include/lighting.glsl
// and paste into a stage with `@include_block lighting`.
@block lighting
// Lambert diffuse with a constant ambient floor.
vec3 shade_lambert(vec3 n, vec3 l, vec3 albedo, float ambient) {
    return albedo * (ambient + (1.0 - ambient) * max(dot(n, l), 0.0));
}

// Blinn-Phong specular term.
float specular_blinn(vec3 n, vec3 l, vec3 v, float shininess) {
    vec3 h = normalize(l + v);
    return pow(max(dot(n, h), 0.0), shininess);
}
@end
