//! Test helper: a WGSL uniform struct's layout (as naga reflects it) must
//! match its `#[repr(C)]` Rust mirror, member by member (re_renderer's habit).

/// Parses and validates the WGSL `src` with naga (panicking with naga's
/// report on failure), then asserts that struct `name` spans `size` bytes and
/// that each `(member, offset)` of `expected` sits at that byte offset.
/// Returns the module for further checks.
pub fn assert_struct_layout(src: &str, name: &str, size: usize, expected: &[(&str, usize)]) -> naga::Module {
    let module = naga::front::wgsl::parse_str(src).unwrap_or_else(|e| panic!("{}", e.emit_to_string(src)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(src)));
    let (_, ty) =
        module.types.iter().find(|(_, t)| t.name.as_deref() == Some(name)).unwrap_or_else(|| panic!("no struct {name} in the shader"));
    let naga::TypeInner::Struct { members, span } = &ty.inner else { panic!("{name} is not a struct") };
    assert_eq!(*span as usize, size, "size of {name}");
    for &(member, off) in expected {
        let m = members.iter().find(|m| m.name.as_deref() == Some(member)).unwrap_or_else(|| panic!("member {member}"));
        assert_eq!(m.offset as usize, off, "offset of {member}");
    }
    module
}
