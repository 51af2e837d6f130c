// Area-exact downsampling by an integer factor K (probelight_probe::downsample):
// the output is (W', H') = (ceil(W/K), ceil(H/K)); output pixel (o, p) covers
// the input region [o sx, (o+1) sx) x [p sy, (p+1) sy), sx = W/W', sy = H/H',
// and is the area mean of the input over it (input pixels straddling the
// border count with the fraction of their area inside). Input pixels whose
// mask bit is 0 (outside a disc mapping's region) are left out: the mean is
// over the inside pixels only (sum of weighted radiance / sum of the
// weights of inside pixels), as probelight_project::stage masks, downsamples
// and divides the rim by the downsampled mask ("Rim normalisation"). For an
// output pixel wholly inside (or any pixel of a non-disc mapping) the weight
// sum is W H exactly (integers below 2^24), so that is the plain area mean.

struct DownsampleParams {
    width: u32,
    height: u32,
    out_width: u32,
    out_height: u32,
}

@group(0) @binding(0) var<uniform> dparams: DownsampleParams;
@group(0) @binding(1) var src: texture_2d<f32>;
@group(0) @binding(2) var dst: texture_storage_2d<rgba32float, write>;
// bit (j W + i) set: input pixel (i, j) carries solid angle
@group(0) @binding(3) var<storage, read> mask: array<u32>;

// Output sample o of a reduction n -> m covers [o n/m, (o+1) n/m). In units of
// 1/m pixel every bound is an integer, so the overlap of input pixel x with it,
// ov(x) = min((o+1) n, (x+1) m) - max(o n, x m), is exact; the area mean is
// sum ov_x ov_y L / (n_x n_y) (output area (n_x/m_x)(n_y/m_y) px^2).
// Returns (first input index, one past the last).
fn span(o: u32, n: u32, m: u32) -> vec2<u32> {
    let first = (o * n) / m;
    let last = min(((o + 1u) * n + m - 1u) / m, n);
    return vec2<u32>(first, max(last, first + 1u));
}

fn overlap(o: u32, x: u32, n: u32, m: u32) -> f32 {
    let hi = min((o + 1u) * n, (x + 1u) * m);
    let lo = max(o * n, x * m);
    return f32(select(0u, hi - lo, hi > lo));
}

@compute @workgroup_size(16, 16)
fn downsample(@builtin(global_invocation_id) gid: vec3<u32>) {
    let w = dparams.width;
    let h = dparams.height;
    let ow = dparams.out_width;
    let oh = dparams.out_height;
    if gid.x >= ow || gid.y >= oh {
        return;
    }
    let xs = span(gid.x, w, ow);
    let ys = span(gid.y, h, oh);
    var sum = vec3<f32>(0.0);
    var weight = 0.0;
    for (var y = ys.x; y < ys.y; y++) {
        let wy = overlap(gid.y, y, h, oh);
        var row = vec3<f32>(0.0);
        var row_weight = 0.0;
        for (var x = xs.x; x < xs.y; x++) {
            let bit = y * w + x;
            let inside = f32((mask[bit >> 5u] >> (bit & 31u)) & 1u);
            let wx = overlap(gid.x, x, w, ow) * inside;
            row += wx * textureLoad(src, vec2<u32>(x, y), 0).rgb;
            row_weight += wx;
        }
        sum += wy * row;
        weight += wy * row_weight;
    }
    textureStore(dst, gid.xy, vec4<f32>(select(vec3<f32>(0.0), sum / weight, weight > 0.0), 1.0));
}
