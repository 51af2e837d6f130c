// Haar-wavelet shading: B_v = (s_v / Q) · Σ_j q_vj ℓ_{k_vj} for every vertex v,
// the WGSL copy of probelight_wavelet::shade (the CPU kernel is the
// specification; see src/wavelet_shade.rs for the layouts).
//
// Generated constants (src/wavelet_shade.rs, wavelet_constants_wgsl):
//   WORDS      bitmap words of the cube's D coefficients, ceil(D / 32)
//   MAX_TERMS  lighting terms the workgroup-memory table holds
//   BLOCK      vertices per sliced-ELL block (64)

struct Chunk {
    // vertices in this chunk
    vertices: u32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
};

// light[0] = K (terms), light[1..4] padding; then
//   sparse (workgroup path): bitmap[WORDS], prefix[WORDS], K × vec4 values (f32 bits)
//   dense (global path):     D × vec4 values (f32 bits)
@group(0) @binding(0) var<storage, read> light: array<u32>;
// sliced ELL words of this chunk: block b's word j of lane i at block_start[b] + j·BLOCK + i
@group(0) @binding(1) var<storage, read> words: array<u32>;
// block_start[b], and block_start[blocks] = words.len()
@group(0) @binding(2) var<storage, read> block_start: array<u32>;
// s_v / Q per vertex of the chunk
@group(0) @binding(3) var<storage, read> steps: array<f32>;
@group(0) @binding(4) var<storage, read_write> out: array<vec4<f32>>;
@group(0) @binding(5) var<uniform> chunk: Chunk;

const HEADER: u32 = 4u;

var<workgroup> wg_bits: array<u32, WORDS>;
var<workgroup> wg_prefix: array<u32, WORDS>;
var<workgroup> wg_vals: array<vec4<f32>, MAX_TERMS>;

fn light_value(base: u32) -> vec4<f32> {
    return vec4<f32>(bitcast<f32>(light[base]), bitcast<f32>(light[base + 1u]), bitcast<f32>(light[base + 2u]), 0.0);
}

// Where vertex v's words start (its lane in its block) and the block's width: rows shorter
// than the width are padded with word 0 (index 0, q = 0: adds nothing).
fn row_range(v: u32) -> vec2<u32> {
    let b = v / BLOCK;
    let a = block_start[b];
    let width = (block_start[b + 1u] - a) / BLOCK;
    return vec2<u32>(a + v % BLOCK, width);
}

fn unpack_q(w: u32) -> f32 {
    return f32(bitcast<i32>(w) >> 16u);
}

// The light vector in workgroup memory: bit k of the bitmap says whether ℓ_k is kept,
// its rank (prefix count of the word + bits below it) where its value is.
@compute @workgroup_size(256)
fn shade_workgroup(@builtin(local_invocation_index) li: u32, @builtin(workgroup_id) wg: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let k_terms = min(light[0], MAX_TERMS);
    for (var i = li; i < WORDS; i += 256u) {
        wg_bits[i] = light[HEADER + i];
        wg_prefix[i] = light[HEADER + WORDS + i];
    }
    for (var i = li; i < k_terms; i += 256u) {
        wg_vals[i] = light_value(HEADER + 2u * WORDS + 4u * i);
    }
    workgroupBarrier();
    let v = (wg.y * nwg.x + wg.x) * 256u + li;
    if (v >= chunk.vertices) {
        return;
    }
    let r = row_range(v);
    var acc = vec4<f32>(0.0);
    for (var j = 0u; j < r.y; j += 1u) {
        let w = words[r.x + j * BLOCK];
        let k = w & 0xFFFFu;
        let bits = wg_bits[k >> 5u];
        let bit = k & 31u;
        if (((bits >> bit) & 1u) != 0u) {
            let idx = wg_prefix[k >> 5u] + countOneBits(bits & ((1u << bit) - 1u));
            acc += unpack_q(w) * wg_vals[idx];
        }
    }
    out[v] = vec4<f32>(acc.xyz * steps[v], 0.0);
}

// The light vector as a dense table in a storage buffer (more terms than workgroup memory holds).
@compute @workgroup_size(256)
fn shade_global(@builtin(local_invocation_index) li: u32, @builtin(workgroup_id) wg: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let v = (wg.y * nwg.x + wg.x) * 256u + li;
    if (v >= chunk.vertices) {
        return;
    }
    let r = row_range(v);
    var acc = vec4<f32>(0.0);
    for (var j = 0u; j < r.y; j += 1u) {
        let w = words[r.x + j * BLOCK];
        let q = unpack_q(w);
        if (q != 0.0) {
            acc += q * light_value(HEADER + 4u * (w & 0xFFFFu));
        }
    }
    out[v] = vec4<f32>(acc.xyz * steps[v], 0.0);
}
