//! Every WGSL module parsed and validated by naga (no adapter needed), and
//! the `#[repr(C)]` uniform mirrors checked against naga's layout of the
//! WGSL structs.

use std::path::Path;

use probelight_gpu::mapping::{MappingUniform, KIND_ANGULAR, KIND_CUBE, KIND_EQUIRECT, KIND_MIRROR_BALL, MAPPING_WGSL};
use probelight_gpu::wgsl::{all_modules, compose};

fn validate(name: &str, src: &str) -> naga::Module {
    let module = naga::front::wgsl::parse_str(src).unwrap_or_else(|e| panic!("{name}: WGSL parse error:\n{}", e.emit_to_string(src)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: naga validation failed:\n{}", e.emit_to_string(src)));
    module
}

#[test]
fn every_module_validates() {
    for (name, src) in all_modules() {
        validate(name, &src);
    }
    // test kernels, composed after the mapping functions they call
    for entry in std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/wgsl")).unwrap() {
        let p = entry.unwrap().path();
        let src = std::fs::read_to_string(&p).unwrap();
        validate(&p.display().to_string(), &compose(&[MAPPING_WGSL, &src]));
    }
}

#[test]
fn every_shader_file_is_in_a_module() {
    let modules = all_modules();
    for entry in std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders")).unwrap() {
        let p = entry.unwrap().path();
        let src = std::fs::read_to_string(&p).unwrap();
        assert!(modules.iter().any(|(_, m)| m.contains(&src)), "{} is not part of any validated module", p.display());
    }
}

/// Byte offsets and size of the WGSL struct `name` as naga lays it out.
pub fn struct_layout(module: &naga::Module, name: &str) -> (Vec<(String, u32)>, u32) {
    let ty = module.types.iter().find(|(_, t)| t.name.as_deref() == Some(name)).unwrap_or_else(|| panic!("no struct {name}")).1;
    match &ty.inner {
        naga::TypeInner::Struct { members, span } => {
            (members.iter().map(|m| (m.name.clone().unwrap_or_default(), m.offset)).collect(), *span)
        }
        _ => panic!("{name} is not a struct"),
    }
}

#[test]
fn mapping_uniform_layout_matches_naga() {
    let module = validate("mapping.wgsl", MAPPING_WGSL);
    let (members, span) = struct_layout(&module, "MappingParams");
    assert_eq!(span as usize, std::mem::size_of::<MappingUniform>());
    let rust = [
        ("world_from_probe", std::mem::offset_of!(MappingUniform, world_from_probe)),
        ("kind", std::mem::offset_of!(MappingUniform, kind)),
        ("width", std::mem::offset_of!(MappingUniform, width)),
        ("height", std::mem::offset_of!(MappingUniform, height)),
        ("face_size", std::mem::offset_of!(MappingUniform, face_size)),
        ("circle", std::mem::offset_of!(MappingUniform, circle)),
        ("grid", std::mem::offset_of!(MappingUniform, grid)),
        ("cells", std::mem::offset_of!(MappingUniform, cells)),
        ("face_axis", std::mem::offset_of!(MappingUniform, face_axis)),
        ("face_s", std::mem::offset_of!(MappingUniform, face_s)),
        ("face_t", std::mem::offset_of!(MappingUniform, face_t)),
    ];
    let naga: Vec<(&str, usize)> = members.iter().map(|(n, o)| (n.as_str(), *o as usize)).collect();
    assert_eq!(naga, rust);
}

/// The value of a scalar `const` of a naga module.
fn const_u32(module: &naga::Module, name: &str) -> u32 {
    let c = module.constants.iter().find(|(_, c)| c.name.as_deref() == Some(name)).unwrap_or_else(|| panic!("no const {name}")).1;
    match module.global_expressions[c.init] {
        naga::Expression::Literal(naga::Literal::U32(v)) => v,
        ref e => panic!("{name} = {e:?} is not a u32 literal"),
    }
}

#[test]
fn mapping_kinds_match_naga() {
    let module = validate("mapping.wgsl", MAPPING_WGSL);
    assert_eq!(const_u32(&module, "MAPPING_EQUIRECT"), KIND_EQUIRECT);
    assert_eq!(const_u32(&module, "MAPPING_MIRROR_BALL"), KIND_MIRROR_BALL);
    assert_eq!(const_u32(&module, "MAPPING_ANGULAR"), KIND_ANGULAR);
    assert_eq!(const_u32(&module, "MAPPING_CUBE"), KIND_CUBE);
}

/// The GGX prefilter's `Params` and its Rust mirror
/// (`probelight_gpu::prefilter::PrefilterParams`), member by member.
#[test]
fn prefilter_params_layout_matches_naga() {
    use probelight_gpu::prefilter::{prefilter_module, PrefilterParams};
    let module = validate("prefilter.wgsl", &prefilter_module());
    let (members, span) = struct_layout(&module, "Params");
    assert_eq!(span as usize, std::mem::size_of::<PrefilterParams>());
    let rust = [
        ("n", std::mem::offset_of!(PrefilterParams, n)),
        ("src_offset", std::mem::offset_of!(PrefilterParams, src_offset)),
        ("dst_offset", std::mem::offset_of!(PrefilterParams, dst_offset)),
        ("extra", std::mem::offset_of!(PrefilterParams, extra)),
        ("pyramid_levels", std::mem::offset_of!(PrefilterParams, pyramid_levels)),
        ("base_face", std::mem::offset_of!(PrefilterParams, base_face)),
        ("count", std::mem::offset_of!(PrefilterParams, count)),
        ("_pad", std::mem::offset_of!(PrefilterParams, pad)),
    ];
    let naga: Vec<(&str, usize)> = members.iter().map(|(n, o)| (n.as_str(), *o as usize)).collect();
    assert_eq!(naga, rust);
}

#[test]
fn wavelet_chunk_layout_matches_naga() {
    use probelight_gpu::wavelet_shade::{wavelet_shade_module, ChunkParams, WORKGROUP_STORAGE};
    let module = validate("wavelet_shade.wgsl", &wavelet_shade_module(6 * 16 * 16, WORKGROUP_STORAGE));
    let (members, span) = struct_layout(&module, "Chunk");
    assert_eq!(span as usize, std::mem::size_of::<ChunkParams>());
    let naga: Vec<(&str, usize)> = members.iter().map(|(n, o)| (n.as_str(), *o as usize)).collect();
    let pad = std::mem::offset_of!(ChunkParams, pad);
    assert_eq!(naga, [("vertices", std::mem::offset_of!(ChunkParams, vertices)), ("pad0", pad), ("pad1", pad + 4), ("pad2", pad + 8)]);
}
