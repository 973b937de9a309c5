// feature: compute_shader storage_buffer
// cannot: essl300 compute_shader
// cannot: glsl330 compute_shader
// The sokol instancing-compute sample's update pass: particles in a storage buffer, one compute program.
@module sokol_compute

@cs cs
layout(binding=0) uniform cs_params {
    float dt;
    int num_particles;
};

struct particle {
    vec4 pos;
    vec4 vel;
};

layout(binding=0) buffer cs_ssbo {
    particle prt[];
};

layout(local_size_x=64, local_size_y=1, local_size_z=1) in;

void main() {
    uint idx = gl_GlobalInvocationID.x;
    if (idx >= num_particles) {
        return;
    }
    vec4 pos = prt[idx].pos;
    vec4 vel = prt[idx].vel;
    vel.y -= 1.0 * dt;
    pos += vel * dt;
    if (pos.y < -2.0) {
        pos.y = -pos.y;
        vel *= vec4(0.8, -0.8, 0.8, 0.0);
    }
    prt[idx].pos = pos;
    prt[idx].vel = vel;
}
@end

@program compute cs
