// probelight renderer: diffuse PRT + reflection-mapped specular, probe or
// plate backdrop, shadow-catcher ground plane. Linear radiance out, alpha =
// object coverage. The glossy path (materials under the GGX chain) is
// glossy.wgsl, appended to this file.
//
// The CPU specification of every formula here is crates/render/src/scene.rs
// (vertex stage) and crates/render/src/reference.rs (fragment stage); the
// probe lookup is probelight_gpu's mapping.wgsl (mapping_coords), which is
// prepended to this file at pipeline creation.

const BACKDROP_ENVIRONMENT: u32 = 0u;
const BACKDROP_PLATE: u32 = 1u;
const BACKDROP_TRANSPARENT: u32 = 2u;
const INV_PI: f32 = 0.318309886183791;
// scene.rs RATIO_EPSILON
const RATIO_EPSILON: f32 = 1e-6;

struct Globals {
    clip_from_world: mat4x4<f32>,
    // eye position (.w unused)
    eye: vec4<f32>,
    // camera ray basis: dir(px) = normalize(x * right + y * up + forward),
    // x, y in [-1, 1] across the viewport (right, up pre-scaled by tan(fov/2), aspect)
    cam_right: vec4<f32>,
    cam_up: vec4<f32>,
    cam_forward: vec4<f32>,
    // (viewport width, height, plate width, plate height) in pixels
    viewport: vec4<f32>,
    specular: f32,
    num_coeffs: u32,
    channels: u32,
    ground_start: u32,
    backdrop: u32,
    ground_shadows: u32,
    _pad0: u32,
    _pad1: u32,
}

@group(0) @binding(0) var<uniform> globals: Globals;
@group(0) @binding(1) var<uniform> probe_mapping: MappingParams;
// radiance SH, [j][c], num_coeffs * 3
@group(0) @binding(2) var<storage, read> lighting: array<f32>;
// transfer T[v][c][j]
@group(0) @binding(3) var<storage, read> transfer: array<f32>;
// unshadowed ground transfer U[v - ground_start][j]
@group(0) @binding(4) var<storage, read> ground_unshadowed: array<f32>;
@group(0) @binding(5) var probe_tex: texture_2d<f32>;
@group(0) @binding(6) var plate_tex: texture_2d<f32>;

// Σ_j L_j[c] T[v][c'][j] for c = 0..2 (scene.rs transfer_dot)
fn transfer_dot(v: u32) -> vec3<f32> {
    let n = globals.num_coeffs;
    var out = vec3<f32>(0.0);
    for (var c = 0u; c < 3u; c++) {
        let cc = select(0u, c, globals.channels == 3u);
        let base = (v * globals.channels + cc) * n;
        var s = 0.0;
        for (var j = 0u; j < n; j++) {
            s += lighting[j * 3u + c] * transfer[base + j];
        }
        out[c] = s;
    }
    return out;
}

// The probe bilinearly filtered in direction dir: probelight_probe's
// sample_bilinear (taps of mapping_bilinear_taps, zero-weight taps skipped).
fn probe_lookup(dir: vec3<f32>) -> vec3<f32> {
    let t = mapping_bilinear_taps(probe_mapping, mapping_coords(probe_mapping, dir));
    var c = vec3<f32>(0.0);
    for (var k = 0u; k < 4u; k++) {
        if t.w[k] > 0.0 {
            c += t.w[k] * textureLoad(probe_tex, vec2<i32>(t.ij[k]), 0).rgb;
        }
    }
    return c;
}

// World direction of the camera ray through framebuffer point frag (pixels).
fn camera_ray(frag: vec2<f32>) -> vec3<f32> {
    let x = 2.0 * frag.x / globals.viewport.x - 1.0;
    let y = 1.0 - 2.0 * frag.y / globals.viewport.y;
    return normalize(x * globals.cam_right.xyz + y * globals.cam_up.xyz + globals.cam_forward.xyz);
}

// What the camera sees behind the scene at framebuffer point frag.
fn backdrop(frag: vec2<f32>) -> vec3<f32> {
    switch globals.backdrop {
        case BACKDROP_ENVIRONMENT: {
            return probe_lookup(camera_ray(frag));
        }
        case BACKDROP_PLATE: {
            // nearest plate pixel, the plate stretched over the viewport
            let scale = globals.viewport.zw / globals.viewport.xy;
            let size = vec2<i32>(globals.viewport.zw);
            let ij = clamp(vec2<i32>(floor(frag * scale)), vec2<i32>(0), size - vec2<i32>(1));
            return textureLoad(plate_tex, ij, 0).rgb;
        }
        default: {
            return vec3<f32>(0.0);
        }
    }
}

// ---- backdrop: one full-screen triangle at the far plane (z = 1), drawn
// after the scene with depth test LessEqual: shaded only where no geometry is ----

@vertex
fn vs_backdrop(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    let p = vec2<f32>(f32((vi << 1u) & 2u), f32(vi & 2u));
    return vec4<f32>(p * 2.0 - 1.0, 1.0, 1.0);
}

@fragment
fn fs_backdrop(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(backdrop(frag.xy), 0.0);
}

// ---- scene pass ----

struct VsIn {
    @builtin(vertex_index) vi: u32,
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) albedo: vec3<f32>,
}

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // object: diffuse exit radiance; ground: shadowed irradiance E_s
    @location(2) shade: vec3<f32>,
    // ground: unshadowed irradiance E_u
    @location(3) unshadowed: vec3<f32>,
    @location(4) @interpolate(flat) ground: u32,
}

@vertex
fn vs_scene(in: VsIn) -> VsOut {
    return scene_vertex(in.vi, in.position, in.normal, in.albedo);
}

// vs_scene's outputs for vertex vi (shared with glossy.wgsl's vs_glossy)
fn scene_vertex(vi: u32, position: vec3<f32>, normal: vec3<f32>, albedo: vec3<f32>) -> VsOut {
    var out: VsOut;
    out.clip = globals.clip_from_world * vec4<f32>(position, 1.0);
    out.world = position;
    out.normal = normal;
    let e = transfer_dot(vi);
    if vi >= globals.ground_start {
        out.ground = 1u;
        let n = globals.num_coeffs;
        let base = (vi - globals.ground_start) * n;
        var eu = vec3<f32>(0.0);
        for (var j = 0u; j < n; j++) {
            let u = ground_unshadowed[base + j];
            eu += u * vec3<f32>(lighting[j * 3u], lighting[j * 3u + 1u], lighting[j * 3u + 2u]);
        }
        out.unshadowed = eu;
        out.shade = select(eu, e, globals.ground_shadows != 0u);
    } else {
        out.ground = 0u;
        out.shade = albedo * INV_PI * e;
        out.unshadowed = vec3<f32>(0.0);
    }
    return out;
}

// scene.rs shadow_ratio
fn shadow_ratio(es: vec3<f32>, eu: vec3<f32>) -> vec3<f32> {
    let l00 = abs(vec3<f32>(lighting[0], lighting[1], lighting[2]));
    let ok = (eu > RATIO_EPSILON * l00) & (eu > vec3<f32>(0.0));
    return select(vec3<f32>(1.0), max(es / eu, vec3<f32>(0.0)), ok);
}

// The ground (shadow catcher) at framebuffer point frag with interpolated
// E_s = shade and E_u = unshadowed (shared with glossy.wgsl's fs_glossy).
fn ground_fragment(shade: vec3<f32>, unshadowed: vec3<f32>, frag: vec2<f32>) -> vec4<f32> {
    let ratio = shadow_ratio(shade, unshadowed);
    if globals.backdrop == BACKDROP_TRANSPARENT {
        // black shadow matte: over(plate) = plate * (1 - A)
        let r = clamp((ratio.x + ratio.y + ratio.z) / 3.0, 0.0, 1.0);
        return vec4<f32>(0.0, 0.0, 0.0, 1.0 - r);
    }
    return vec4<f32>(backdrop(frag) * ratio, 0.0);
}

@fragment
fn fs_scene(in: VsOut) -> @location(0) vec4<f32> {
    if in.ground != 0u {
        return ground_fragment(in.shade, in.unshadowed, in.clip.xy);
    }
    // the thesis' eq. 3.1: C = C_diffuse + k_s C_reflection
    let n = normalize(in.normal);
    let v = normalize(globals.eye.xyz - in.world);
    let r = reflect(-v, n);
    var c = in.shade;
    if globals.specular != 0.0 {
        c += globals.specular * probe_lookup(r);
    }
    return vec4<f32>(c, 1.0);
}
