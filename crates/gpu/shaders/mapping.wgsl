// Probe mappings: direction <-> pixel, in f32.
//
// The GPU copy of probelight_probe::mapping (crates/probe/src/mapping/): the
// formulas are those documented on Equirect, MirrorBall, Angular and CubeMap;
// all data (world_from_probe, circle, cube face layout) comes from the CPU
// definitions through MappingParams (Rust mirror: probelight_gpu::MappingUniform).
// World: right-handed, +Y up, -Z forward. Image coordinates in pixels, pixel
// (i, j) centred at (i + 0.5, j + 0.5), row 0 on top.
//
// This file declares no bindings: include it and pass a MappingParams value.

const MAPPING_EQUIRECT: u32 = 0u;
const MAPPING_MIRROR_BALL: u32 = 1u;
const MAPPING_ANGULAR: u32 = 2u;
const MAPPING_CUBE: u32 = 3u;

const MAPPING_PI: f32 = 3.14159265358979;

struct MappingParams {
    // rows of world_from_probe (.w unused): world = M * probe
    world_from_probe: array<vec4<f32>, 3>,
    kind: u32,
    width: u32,
    height: u32,
    // cube face size N in pixels
    face_size: u32,
    // (cx, cy, R, 1/R), pixels
    circle: vec4<f32>,
    // cube grid (columns, rows, -, -) in faces
    grid: vec4<u32>,
    // cells[row][col]: face index (order +X, -X, +Y, -Y, +Z, -Z) or -1
    cells: array<vec4<i32>, 6>,
    face_axis: array<vec4<f32>, 6>,
    // S, .w = grid column of the face
    face_s: array<vec4<f32>, 6>,
    // T, .w = grid row of the face
    face_t: array<vec4<f32>, 6>,
}

fn mapping_world_from_probe(m: MappingParams, p: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(dot(m.world_from_probe[0].xyz, p), dot(m.world_from_probe[1].xyz, p), dot(m.world_from_probe[2].xyz, p));
}

// M^T d (the inverse of the orthonormal M)
fn mapping_probe_from_world(m: MappingParams, d: vec3<f32>) -> vec3<f32> {
    return m.world_from_probe[0].xyz * d.x + m.world_from_probe[1].xyz * d.y + m.world_from_probe[2].xyz * d.z;
}

// Normalised disc coordinates (x right, y up) of image point uv.
fn mapping_disc(m: MappingParams, uv: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(uv.x - m.circle.x, m.circle.y - uv.y) * m.circle.w;
}

// Image point of normalised disc coordinates.
fn mapping_undisc(m: MappingParams, xy: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(m.circle.x + m.circle.z * xy.x, m.circle.y - m.circle.z * xy.y);
}

// Probe-frame direction of a lat-long at uv (Equirect::probe_direction).
fn mapping_equirect_probe(m: MappingParams, uv: vec2<f32>) -> vec3<f32> {
    let theta = MAPPING_PI * (2.0 * uv.x / f32(m.width) - 1.0);
    let phi = MAPPING_PI * uv.y / f32(m.height);
    let sp = sin(phi);
    return vec3<f32>(sp * sin(theta), cos(phi), -sp * cos(theta));
}

// World direction at image point uv in .xyz; .w = 1 inside the mapped
// region, 0 outside (Mapping::direction returning None).
fn mapping_direction(m: MappingParams, uv: vec2<f32>) -> vec4<f32> {
    var p = vec3<f32>(0.0, 0.0, 1.0);
    var ok = false;
    switch m.kind {
        case MAPPING_EQUIRECT: {
            ok = uv.y >= 0.0 && uv.y <= f32(m.height);
            p = mapping_equirect_probe(m, uv);
        }
        case MAPPING_MIRROR_BALL: { // d = (2x s, 2y s, 1 - 2 r^2), s = sqrt(1 - r^2)
            let xy = mapping_disc(m, uv);
            let r2 = dot(xy, xy);
            ok = r2 <= 1.0;
            let s = sqrt(max(1.0 - r2, 0.0));
            p = vec3<f32>(2.0 * xy * s, 1.0 - 2.0 * r2);
        }
        case MAPPING_ANGULAR: { // theta = pi r from -Z
            let xy = mapping_disc(m, uv);
            let r = length(xy);
            ok = r <= 1.0;
            let theta = MAPPING_PI * r;
            var k = MAPPING_PI;
            if r > 1e-7 {
                k = sin(theta) / r;
            }
            p = vec3<f32>(k * xy, -cos(theta));
        }
        default: { // MAPPING_CUBE
            let w = f32(m.face_size * m.grid.x);
            let h = f32(m.face_size * m.grid.y);
            let n = f32(m.face_size);
            ok = uv.x >= 0.0 && uv.x <= w && uv.y >= 0.0 && uv.y <= h;
            let col = min(u32(max(uv.x / n, 0.0)), m.grid.x - 1u);
            let row = min(u32(max(uv.y / n, 0.0)), m.grid.y - 1u);
            var cells = m.cells;
            let f = cells[min(row, 5u)][min(col, 3u)];
            if f < 0 {
                ok = false;
            } else {
                var axes = m.face_axis;
                var ss = m.face_s;
                var ts = m.face_t;
                let sc = 2.0 * (uv.x / n - f32(col)) - 1.0;
                let tc = 2.0 * (uv.y / n - f32(row)) - 1.0;
                p = axes[f].xyz + sc * ss[f].xyz + tc * ts[f].xyz;
            }
        }
    }
    let d = mapping_world_from_probe(m, normalize(p));
    return vec4<f32>(d, select(0.0, 1.0, ok));
}

// Continuous image coordinates of a unit world direction (Mapping::coords).
fn mapping_coords(m: MappingParams, dir: vec3<f32>) -> vec2<f32> {
    let p = mapping_probe_from_world(m, dir);
    switch m.kind {
        case MAPPING_EQUIRECT: {
            let w = f32(m.width);
            let theta = atan2(p.x, -p.z);
            var u = w * 0.5 * (1.0 + theta / MAPPING_PI);
            if u >= w {
                u -= w;
            }
            // polar angle from +Y: atan2(|p_xz|, p_y), well conditioned at the poles
            let v = f32(m.height) * atan2(length(p.xz), p.y) / MAPPING_PI;
            return vec2<f32>(u, v);
        }
        case MAPPING_MIRROR_BALL: { // r = sin(theta/2), theta from +Z
            let q = length(p.xy);
            var xy = vec2<f32>(1.0, 0.0);
            if p.z > -0.5 {
                // sin(theta/2)/sin(theta) = 1/sqrt(2 (1 + cos theta))
                xy = p.xy / sqrt(2.0 * (1.0 + p.z));
            } else if q > 0.0 {
                xy = sqrt(0.5 * (1.0 - p.z)) * p.xy / q;
            }
            return mapping_undisc(m, xy);
        }
        case MAPPING_ANGULAR: { // r = theta / pi, theta from -Z
            let q = length(p.xy);
            let r = atan2(q, -p.z) / MAPPING_PI;
            var xy = vec2<f32>(r, 0.0);
            if q > 0.0 {
                xy = r * p.xy / q;
            }
            return mapping_undisc(m, xy);
        }
        default: { // MAPPING_CUBE: face of the largest |component|, ties to x, then y, then z
            let a = abs(p);
            var f = 4u;
            var c = p.z;
            if a.x >= a.y && a.x >= a.z {
                f = 0u;
                c = p.x;
            } else if a.y >= a.z {
                f = 2u;
                c = p.y;
            }
            if c < 0.0 {
                f += 1u;
            }
            var axes = m.face_axis;
            var ss = m.face_s;
            var ts = m.face_t;
            let major = max(dot(p, axes[f].xyz), 1.17549435e-38);
            let n = f32(m.face_size);
            // keep the point inside the face's block (CubeMap::coords)
            let hi = n * 0.99999988;
            let s = clamp(0.5 * (dot(p, ss[f].xyz) / major + 1.0) * n, 0.0, hi);
            let t = clamp(0.5 * (dot(p, ts[f].xyz) / major + 1.0) * n, 0.0, hi);
            return vec2<f32>(ss[f].w * n + s, ts[f].w * n + t);
        }
    }
}

// ---- bilinear filter taps: Mapping::bilinear_taps (crates/probe/src/mapping/mod.rs) ----

// Four pixels and their weights (sum 1).
struct MappingTaps {
    ij: array<vec2<u32>, 4>,
    w: vec4<f32>,
}

// a mod n in [0, n) (Euclidean) with only non-negative operands of `%`:
// WGSL's `%` truncates, but naga's GLSL output is GLSL's `%`, undefined for
// negative operands (llvmpipe computes it on the unsigned bit pattern:
// -1 % 96 = 63, since 2^32 - 1 = 63 mod 96).
fn mapping_wrap(a: i32, n: i32) -> i32 {
    if a >= 0 {
        return a % n;
    }
    return n - 1 - (-(a + 1)) % n;
}

// (first index, second index, fraction) of one axis: bilinear_grid's axis.
fn mapping_axis_taps(x: f32, n: u32, wrap: bool) -> vec3<f32> {
    let y = x - 0.5;
    let y0 = floor(y);
    let ni = i32(n);
    var a = i32(y0);
    var b = a + 1;
    if wrap {
        a = mapping_wrap(a, ni);
        b = mapping_wrap(b, ni);
    } else {
        a = clamp(a, 0, ni - 1);
        b = clamp(b, 0, ni - 1);
    }
    return vec3<f32>(f32(a), f32(b), y - y0);
}

// bilinear_grid: taps on a size.x x size.y grid, clamped (or wrapped in u).
fn mapping_grid_taps(uv: vec2<f32>, size: vec2<u32>, wrap_u: bool) -> MappingTaps {
    let x = mapping_axis_taps(uv.x, size.x, wrap_u);
    let y = mapping_axis_taps(uv.y, size.y, false);
    var t: MappingTaps;
    t.ij[0] = vec2<u32>(u32(x.x), u32(y.x));
    t.ij[1] = vec2<u32>(u32(x.y), u32(y.x));
    t.ij[2] = vec2<u32>(u32(x.x), u32(y.y));
    t.ij[3] = vec2<u32>(u32(x.y), u32(y.y));
    t.w = vec4<f32>((1.0 - x.z) * (1.0 - y.z), x.z * (1.0 - y.z), (1.0 - x.z) * y.z, x.z * y.z);
    return t;
}

// The taps of the probe's bilinear filter at image coordinates uv, with the
// mapping's edge rule: lat-long wraps in u; disc mappings keep the taps
// whose pixel touches the disc and renormalise (none: the nearest pixel);
// cube maps clamp within the face block of uv.
fn mapping_bilinear_taps(m: MappingParams, uv: vec2<f32>) -> MappingTaps {
    let size = vec2<u32>(m.width, m.height);
    switch m.kind {
        case MAPPING_EQUIRECT: {
            return mapping_grid_taps(uv, size, true);
        }
        case MAPPING_MIRROR_BALL, MAPPING_ANGULAR: {
            var t = mapping_grid_taps(uv, size, false);
            let c = m.circle.xy;
            var sum = 0.0;
            for (var k = 0u; k < 4u; k++) {
                let p = vec2<f32>(t.ij[k]);
                let q = clamp(c, p, p + vec2<f32>(1.0)) - c;
                if dot(q, q) >= m.circle.z * m.circle.z {
                    t.w[k] = 0.0;
                }
                sum += t.w[k];
            }
            if sum > 0.0 {
                t.w = t.w / sum;
            } else {
                let ij = vec2<u32>(clamp(floor(uv), vec2<f32>(0.0), vec2<f32>(size - vec2<u32>(1u))));
                t.ij[0] = ij;
                t.w = vec4<f32>(1.0, 0.0, 0.0, 0.0);
            }
            return t;
        }
        default: { // MAPPING_CUBE
            let n = m.face_size;
            let b = min(vec2<u32>(max(uv, vec2<f32>(0.0))) / n, size / n - vec2<u32>(1u));
            var t = mapping_grid_taps(uv - vec2<f32>(b * n), vec2<u32>(n, n), false);
            for (var k = 0u; k < 4u; k++) {
                t.ij[k] += b * n;
            }
            return t;
        }
    }
}
