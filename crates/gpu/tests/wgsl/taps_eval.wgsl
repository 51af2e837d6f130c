// Test kernel: evaluates mapping_bilinear_taps at image points (composed
// after shaders/mapping.wgsl). Output per point: 4 x (i, j) and 4 weights.

@group(0) @binding(0) var<uniform> params: MappingParams;
@group(0) @binding(1) var<storage, read> uvs: array<vec2<f32>>;
@group(0) @binding(2) var<storage, read_write> out_ij: array<vec4<u32>>;
@group(0) @binding(3) var<storage, read_write> out_w: array<vec4<f32>>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * 64u * 1024u;
    if i < arrayLength(&uvs) {
        let t = mapping_bilinear_taps(params, uvs[i]);
        out_ij[2u * i] = vec4<u32>(t.ij[0], t.ij[1]);
        out_ij[2u * i + 1u] = vec4<u32>(t.ij[2], t.ij[3]);
        out_w[i] = t.w;
    }
}
