// Scene hard case: the reference cube (shaders/cube.glsl) drawn under the extreme transform of
// cube_scale_small.scene.toml (toolchain/precision/scenes.py sweeps it). The normal matrix is
// transpose(inverse(model)) in the vertex stage (naga writes its own inverse for WGSL).
@include ../cube.glsl
