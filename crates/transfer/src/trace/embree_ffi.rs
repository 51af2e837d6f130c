//! The part of the Embree 3 C API that [`super::EmbreeCaster`] uses, loaded
//! at run time with `libloading` rather than linked.
//!
//! Why load at run time? A build that links `libembree3` cannot even start
//! (let alone skip a test or fall back to obvhs) on a machine without it;
//! loading it lazily makes Embree an optional, installed-or-not component of
//! one binary that builds everywhere.
//!
//! Where the library comes from: `PROBELIGHT_EMBREE_LIB` (a path; when set,
//! the only candidate — an operations and test knob, e.g.
//! `PROBELIGHT_EMBREE_LIB=/nonexistent` hides an installed Embree), else the
//! platform's name for Embree 3 on the loader's search path:
//! `libembree3.so.3` then `libembree3.so` (Linux; Debian/Ubuntu package
//! `libembree3-3`), `libembree3.dylib` (macOS), `embree3.dll` (Windows). It
//! is opened once per process ([`api`]); the loaded library must report
//! major version 3 (Embree 4 exports the same symbol names with other
//! signatures).
//!
//! Types mirror `embree3/rtcore_*.h` of Embree 3.13 (Intel, Apache-2.0):
//! opaque handles are pointers, C enums are `int`-sized constants (a Rust
//! `enum` must never receive a value it does not list), structs are
//! `#[repr(C)]` with the header's `RTC_ALIGN(64)`. The layouts assume the
//! library was built with the default `RTC_MAX_INSTANCE_LEVEL_COUNT = 1` and
//! `EMBREE_MIN_WIDTH` off (`rtcore_config.h`), as the Debian, Homebrew and
//! Intel release builds are; the tests check sizes and offsets against the
//! header's values (and against the installed header itself, compiled with
//! `cc`, when present).

use std::ffi::{c_char, c_int, c_uint, c_void, OsString};
use std::sync::OnceLock;

/// `RTCDevice` (`struct RTCDeviceTy*`).
pub type RTCDevice = *mut c_void;
/// `RTCScene` (`struct RTCSceneTy*`).
pub type RTCScene = *mut c_void;
/// `RTCGeometry` (`struct RTCGeometryTy*`).
pub type RTCGeometry = *mut c_void;

/// `enum RTCError`.
pub type RTCError = c_int;
/// `RTC_ERROR_NONE`.
pub const RTC_ERROR_NONE: RTCError = 0;

/// `enum RTCDeviceProperty`; `RTC_DEVICE_PROPERTY_VERSION_MAJOR`.
pub const RTC_DEVICE_PROPERTY_VERSION_MAJOR: c_int = 1;
/// `RTC_DEVICE_PROPERTY_VERSION` (`10000·major + 100·minor + patch`).
pub const RTC_DEVICE_PROPERTY_VERSION: c_int = 0;

/// `enum RTCBuildQuality`; `RTC_BUILD_QUALITY_HIGH`.
pub const RTC_BUILD_QUALITY_HIGH: c_int = 2;
/// `enum RTCGeometryType`; `RTC_GEOMETRY_TYPE_TRIANGLE`.
pub const RTC_GEOMETRY_TYPE_TRIANGLE: c_int = 0;
/// `enum RTCBufferType`; `RTC_BUFFER_TYPE_INDEX`.
pub const RTC_BUFFER_TYPE_INDEX: c_int = 0;
/// `RTC_BUFFER_TYPE_VERTEX`.
pub const RTC_BUFFER_TYPE_VERTEX: c_int = 1;
/// `enum RTCFormat`; `RTC_FORMAT_UINT3` (`RTC_FORMAT_UINT = 0x5001`, then +2).
pub const RTC_FORMAT_UINT3: c_int = 0x5003;
/// `RTC_FORMAT_FLOAT3` (`RTC_FORMAT_FLOAT = 0x9001`, then +2).
pub const RTC_FORMAT_FLOAT3: c_int = 0x9003;
/// `enum RTCIntersectContextFlags`; `RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT`.
pub const RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT: c_int = 0;
/// `RTC_INTERSECT_CONTEXT_FLAG_COHERENT`.
pub const RTC_INTERSECT_CONTEXT_FLAG_COHERENT: c_int = 1;
/// `RTC_INVALID_GEOMETRY_ID` (`(unsigned int)-1`).
pub const RTC_INVALID_GEOMETRY_ID: c_uint = u32::MAX;
/// `RTC_MAX_INSTANCE_LEVEL_COUNT` of the default build.
pub const RTC_MAX_INSTANCE_LEVEL_COUNT: usize = 1;

/// `RTCFilterFunctionN`: `void (*)(const struct RTCFilterFunctionNArguments*)`.
pub type RTCFilterFunctionN = Option<unsafe extern "C" fn(args: *const c_void)>;

/// `struct RTCIntersectContext` (`rtcore_common.h`).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct RTCIntersectContext {
    /// `enum RTCIntersectContextFlags`.
    pub flags: c_int,
    /// Filter function for all geometries (none here).
    pub filter: RTCFilterFunctionN,
    /// Stack of instance ids.
    pub inst_id: [c_uint; RTC_MAX_INSTANCE_LEVEL_COUNT],
}

impl Default for RTCIntersectContext {
    /// `rtcInitIntersectContext` (an inline function of `rtcore_common.h`,
    /// hence not in the library): incoherent, no filter, every instance id
    /// `RTC_INVALID_GEOMETRY_ID`.
    fn default() -> Self {
        RTCIntersectContext {
            flags: RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT,
            filter: None,
            inst_id: [RTC_INVALID_GEOMETRY_ID; RTC_MAX_INSTANCE_LEVEL_COUNT],
        }
    }
}

/// `struct RTC_ALIGN(64) RTCRay16` (`rtcore_ray.h`): 16 rays, structure of arrays.
#[repr(C, align(64))]
#[derive(Clone, Copy, Debug)]
pub struct RTCRay16 {
    /// Origin x.
    pub org_x: [f32; 16],
    /// Origin y.
    pub org_y: [f32; 16],
    /// Origin z.
    pub org_z: [f32; 16],
    /// Start of the ray segment.
    pub tnear: [f32; 16],
    /// Direction x.
    pub dir_x: [f32; 16],
    /// Direction y.
    pub dir_y: [f32; 16],
    /// Direction z.
    pub dir_z: [f32; 16],
    /// Motion-blur time in `[0, 1]`.
    pub time: [f32; 16],
    /// End of the segment; set to the hit distance (`-inf` when occluded).
    pub tfar: [f32; 16],
    /// Geometry mask.
    pub mask: [c_uint; 16],
    /// Ray id.
    pub id: [c_uint; 16],
    /// Ray flags.
    pub flags: [c_uint; 16],
}

/// `struct RTC_ALIGN(64) RTCHit16` (`rtcore_ray.h`).
#[repr(C, align(64))]
#[derive(Clone, Copy, Debug)]
pub struct RTCHit16 {
    /// Unnormalised geometry normal x.
    pub ng_x: [f32; 16],
    /// Normal y.
    pub ng_y: [f32; 16],
    /// Normal z.
    pub ng_z: [f32; 16],
    /// Barycentric weight of the second vertex.
    pub u: [f32; 16],
    /// Barycentric weight of the third vertex.
    pub v: [f32; 16],
    /// Primitive (triangle) id.
    pub prim_id: [c_uint; 16],
    /// Geometry id (`RTC_INVALID_GEOMETRY_ID`: no hit).
    pub geom_id: [c_uint; 16],
    /// Instance ids.
    pub inst_id: [[c_uint; 16]; RTC_MAX_INSTANCE_LEVEL_COUNT],
}

/// `struct RTCRayHit16` (`rtcore_ray.h`).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct RTCRayHit16 {
    /// The rays.
    pub ray: RTCRay16,
    /// Their hits.
    pub hit: RTCHit16,
}

/// The loaded library: the functions the caster calls, resolved once.
pub struct Api {
    /// `RTCDevice rtcNewDevice(const char* config)`.
    pub new_device: unsafe extern "C" fn(config: *const c_char) -> RTCDevice,
    /// `enum RTCError rtcGetDeviceError(RTCDevice)`.
    pub get_device_error: unsafe extern "C" fn(device: RTCDevice) -> RTCError,
    /// `ssize_t rtcGetDeviceProperty(RTCDevice, enum RTCDeviceProperty)`.
    pub get_device_property: unsafe extern "C" fn(device: RTCDevice, prop: c_int) -> isize,
    /// `void rtcReleaseDevice(RTCDevice)`.
    pub release_device: unsafe extern "C" fn(device: RTCDevice),
    /// `RTCScene rtcNewScene(RTCDevice)`.
    pub new_scene: unsafe extern "C" fn(device: RTCDevice) -> RTCScene,
    /// `void rtcSetSceneBuildQuality(RTCScene, enum RTCBuildQuality)`.
    pub set_scene_build_quality: unsafe extern "C" fn(scene: RTCScene, quality: c_int),
    /// `RTCGeometry rtcNewGeometry(RTCDevice, enum RTCGeometryType)`.
    pub new_geometry: unsafe extern "C" fn(device: RTCDevice, ty: c_int) -> RTCGeometry,
    /// `void* rtcSetNewGeometryBuffer(RTCGeometry, enum RTCBufferType, unsigned slot,
    /// enum RTCFormat, size_t byteStride, size_t itemCount)`.
    pub set_new_geometry_buffer: unsafe extern "C" fn(
        geometry: RTCGeometry,
        ty: c_int,
        slot: c_uint,
        format: c_int,
        byte_stride: usize,
        item_count: usize,
    ) -> *mut c_void,
    /// `void rtcCommitGeometry(RTCGeometry)`.
    pub commit_geometry: unsafe extern "C" fn(geometry: RTCGeometry),
    /// `unsigned rtcAttachGeometry(RTCScene, RTCGeometry)`.
    pub attach_geometry: unsafe extern "C" fn(scene: RTCScene, geometry: RTCGeometry) -> c_uint,
    /// `void rtcReleaseGeometry(RTCGeometry)`.
    pub release_geometry: unsafe extern "C" fn(geometry: RTCGeometry),
    /// `void rtcCommitScene(RTCScene)`.
    pub commit_scene: unsafe extern "C" fn(scene: RTCScene),
    /// `void rtcReleaseScene(RTCScene)`.
    pub release_scene: unsafe extern "C" fn(scene: RTCScene),
    /// `void rtcOccluded16(const int* valid, RTCScene, struct RTCIntersectContext*, struct RTCRay16*)`.
    pub occluded16: unsafe extern "C" fn(valid: *const c_int, scene: RTCScene, ctx: *mut RTCIntersectContext, ray: *mut RTCRay16),
    /// `void rtcIntersect16(const int* valid, RTCScene, struct RTCIntersectContext*, struct RTCRayHit16*)`.
    pub intersect16: unsafe extern "C" fn(valid: *const c_int, scene: RTCScene, ctx: *mut RTCIntersectContext, rayhit: *mut RTCRayHit16),
    /// `RTC_DEVICE_PROPERTY_VERSION` of the loaded library (e.g. 31305).
    pub version: isize,
    /// Keeps the function pointers valid (never unloaded: lives in a static).
    _lib: libloading::Library,
}

/// The environment variable that, when set, names the only Embree library
/// file to try (see the [module docs](self)).
pub const LIB_ENV: &str = "PROBELIGHT_EMBREE_LIB";

/// The platform's file names of Embree 3, tried in order on the loader's
/// search path.
pub const DEFAULT_NAMES: &[&str] = if cfg!(target_os = "windows") {
    &["embree3.dll"]
} else if cfg!(target_os = "macos") {
    &["libembree3.dylib", "libembree3.3.dylib"]
} else {
    &["libembree3.so.3", "libembree3.so"]
};

/// The library candidates: `PROBELIGHT_EMBREE_LIB` alone when set, else
/// [`DEFAULT_NAMES`].
pub fn candidates() -> Vec<OsString> {
    match std::env::var_os(LIB_ENV) {
        Some(p) => vec![p],
        None => DEFAULT_NAMES.iter().map(OsString::from).collect(),
    }
}

/// The process-wide Embree, loaded on first use from [`candidates`]; the
/// same answer (library or one-line reason) every later call.
pub fn api() -> Result<&'static Api, &'static str> {
    static API: OnceLock<Result<Api, String>> = OnceLock::new();
    API.get_or_init(|| load(&candidates())).as_ref().map_err(String::as_str)
}

/// Opens the first of `names` that loads and resolves the API. The error
/// is one line: what is missing, what the loader said, what to install.
pub fn load(names: &[OsString]) -> Result<Api, String> {
    let mut first_err = None;
    for name in names {
        // SAFETY: loading Embree runs its (and TBB's) initialisers, which
        // have no preconditions.
        match unsafe { libloading::Library::new(name) } {
            Ok(lib) => return resolve(lib, name),
            Err(e) => {
                first_err.get_or_insert_with(|| e.to_string());
            }
        }
    }
    let shown = names.first().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    Err(format!(
        "Embree 3 is not installed ({shown} not found: Debian/Ubuntu `apt install libembree3-3` or libembree-dev; \
         elsewhere Embree 3.x, or set {LIB_ENV} to the library's path) — loader: {}",
        first_err.unwrap_or_else(|| "no candidate".into())
    ))
}

fn resolve(lib: libloading::Library, name: &OsString) -> Result<Api, String> {
    let file = name.to_string_lossy();
    macro_rules! sym {
        ($n:literal) => {
            // SAFETY: the symbol's type is the prototype of `rtcore_*.h`
            // copied into the field it is stored in (Embree 3 only: checked
            // by the version test below before any other call).
            *unsafe { lib.get(concat!($n, "\0").as_bytes()) }
                .map_err(|e| format!("{file} is not a usable Embree 3 library: {} missing ({e})", $n))?
        };
    }
    let api = Api {
        new_device: sym!("rtcNewDevice"),
        get_device_error: sym!("rtcGetDeviceError"),
        get_device_property: sym!("rtcGetDeviceProperty"),
        release_device: sym!("rtcReleaseDevice"),
        new_scene: sym!("rtcNewScene"),
        set_scene_build_quality: sym!("rtcSetSceneBuildQuality"),
        new_geometry: sym!("rtcNewGeometry"),
        set_new_geometry_buffer: sym!("rtcSetNewGeometryBuffer"),
        commit_geometry: sym!("rtcCommitGeometry"),
        attach_geometry: sym!("rtcAttachGeometry"),
        release_geometry: sym!("rtcReleaseGeometry"),
        commit_scene: sym!("rtcCommitScene"),
        release_scene: sym!("rtcReleaseScene"),
        occluded16: sym!("rtcOccluded16"),
        intersect16: sym!("rtcIntersect16"),
        version: 0,
        _lib: lib,
    };
    // SAFETY: rtcNewDevice/rtcGetDeviceProperty/rtcReleaseDevice have the
    // same signatures in Embree 3 and 4; a null device is checked.
    let (major, version) = unsafe {
        let dev = (api.new_device)(std::ptr::null());
        if dev.is_null() {
            return Err(format!("{file}: rtcNewDevice failed (unsupported CPU?)"));
        }
        let r = (
            (api.get_device_property)(dev, RTC_DEVICE_PROPERTY_VERSION_MAJOR),
            (api.get_device_property)(dev, RTC_DEVICE_PROPERTY_VERSION),
        );
        (api.release_device)(dev);
        r
    };
    if major != 3 {
        return Err(format!("{file} is Embree {major} (version {version}); the Embree backend needs Embree 3.x"));
    }
    Ok(Api { version, ..api })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::mem::{align_of, offset_of, size_of};

    /// Sizes, alignments and offsets as `rtcore_common.h` / `rtcore_ray.h`
    /// of Embree 3.13 define them on an LP64 / LLP64 target (the same for
    /// these structs: `int`/`unsigned` are 4 bytes, pointers 8): 12 arrays
    /// of 16 four-byte lanes = 768 bytes per ray packet, 8 = 512 per hit
    /// packet, each 64-byte aligned; the context is `int` (padded to 8),
    /// pointer, `unsigned[1]`, padded to 24.
    #[test]
    fn layouts_match_the_embree_3_13_header() {
        assert_eq!((size_of::<RTCRay16>(), align_of::<RTCRay16>()), (768, 64));
        let ray = [
            offset_of!(RTCRay16, org_x),
            offset_of!(RTCRay16, org_y),
            offset_of!(RTCRay16, org_z),
            offset_of!(RTCRay16, tnear),
            offset_of!(RTCRay16, dir_x),
            offset_of!(RTCRay16, dir_y),
            offset_of!(RTCRay16, dir_z),
            offset_of!(RTCRay16, time),
            offset_of!(RTCRay16, tfar),
            offset_of!(RTCRay16, mask),
            offset_of!(RTCRay16, id),
            offset_of!(RTCRay16, flags),
        ];
        assert_eq!(ray, std::array::from_fn(|k| 64 * k));
        assert_eq!((size_of::<RTCHit16>(), align_of::<RTCHit16>()), (512, 64));
        let hit = [
            offset_of!(RTCHit16, ng_x),
            offset_of!(RTCHit16, ng_y),
            offset_of!(RTCHit16, ng_z),
            offset_of!(RTCHit16, u),
            offset_of!(RTCHit16, v),
            offset_of!(RTCHit16, prim_id),
            offset_of!(RTCHit16, geom_id),
            offset_of!(RTCHit16, inst_id),
        ];
        assert_eq!(hit, std::array::from_fn(|k| 64 * k));
        assert_eq!((size_of::<RTCRayHit16>(), align_of::<RTCRayHit16>()), (1280, 64));
        assert_eq!((offset_of!(RTCRayHit16, ray), offset_of!(RTCRayHit16, hit)), (0, 768));
        if size_of::<usize>() == 8 {
            assert_eq!((size_of::<RTCIntersectContext>(), align_of::<RTCIntersectContext>()), (24, 8));
            let ctx =
                [offset_of!(RTCIntersectContext, flags), offset_of!(RTCIntersectContext, filter), offset_of!(RTCIntersectContext, inst_id)];
            assert_eq!(ctx, [0, 8, 16]);
        }
    }

    /// The same layouts and enum values, asked of the installed header
    /// itself: a C program compiled with `cc` prints `sizeof`/`offsetof`.
    /// An independent check of the hand-copied definitions; skips when no
    /// header (`libembree-dev`) or no C compiler is present.
    #[test]
    fn layouts_match_the_installed_header() {
        let inc = ["/usr/include", "/usr/local/include", "/opt/homebrew/include"]
            .iter()
            .map(std::path::Path::new)
            .find(|d| d.join("embree3/rtcore.h").is_file());
        let Some(inc) = inc else {
            probelight_testkit::skip("Embree 3 headers", "embree3/rtcore.h not found: `apt install libembree-dev`");
            return;
        };
        let dir = tempfile::tempdir().unwrap();
        let src = dir.path().join("layout.c");
        std::fs::write(
            &src,
            r#"#include <stdio.h>
#include <stddef.h>
#include <embree3/rtcore.h>
#define S(t) printf("%zu %zu\n", sizeof(struct t), _Alignof(struct t))
#define O(t, f) printf("%zu\n", offsetof(struct t, f))
int main(void) {
  S(RTCRay16); O(RTCRay16, org_x); O(RTCRay16, tnear); O(RTCRay16, dir_x); O(RTCRay16, time);
  O(RTCRay16, tfar); O(RTCRay16, mask); O(RTCRay16, id); O(RTCRay16, flags);
  S(RTCHit16); O(RTCHit16, u); O(RTCHit16, v); O(RTCHit16, primID); O(RTCHit16, geomID); O(RTCHit16, instID);
  S(RTCRayHit16); O(RTCRayHit16, hit);
  S(RTCIntersectContext); O(RTCIntersectContext, filter); O(RTCIntersectContext, instID);
  printf("%d %d %d %d %d %d %d %d %d\n", RTC_MAX_INSTANCE_LEVEL_COUNT, RTC_BUILD_QUALITY_HIGH,
         RTC_GEOMETRY_TYPE_TRIANGLE, RTC_BUFFER_TYPE_INDEX, RTC_BUFFER_TYPE_VERTEX, RTC_FORMAT_UINT3,
         RTC_FORMAT_FLOAT3, RTC_INTERSECT_CONTEXT_FLAG_COHERENT, RTC_DEVICE_PROPERTY_VERSION_MAJOR);
  return 0;
}
"#,
        )
        .unwrap();
        let exe = dir.path().join("layout");
        let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
        let built = std::process::Command::new(&cc).arg("-std=c11").arg("-I").arg(inc).arg(&src).arg("-o").arg(&exe).output();
        let built = match built {
            Ok(o) if o.status.success() => o,
            Ok(o) => panic!("compiling the layout probe failed: {}", String::from_utf8_lossy(&o.stderr)),
            Err(e) => {
                probelight_testkit::skip("a C compiler", &format!("`{cc}` did not run ({e})"));
                return;
            }
        };
        drop(built);
        let out = std::process::Command::new(&exe).output().unwrap();
        let got: Vec<i64> = String::from_utf8(out.stdout).unwrap().split_whitespace().map(|w| w.parse().unwrap()).collect();
        let r = |f: usize| f as i64;
        #[rustfmt::skip]
        let want: Vec<i64> = vec![
            r(size_of::<RTCRay16>()), r(align_of::<RTCRay16>()), r(offset_of!(RTCRay16, org_x)), r(offset_of!(RTCRay16, tnear)),
            r(offset_of!(RTCRay16, dir_x)), r(offset_of!(RTCRay16, time)), r(offset_of!(RTCRay16, tfar)),
            r(offset_of!(RTCRay16, mask)), r(offset_of!(RTCRay16, id)), r(offset_of!(RTCRay16, flags)),
            r(size_of::<RTCHit16>()), r(align_of::<RTCHit16>()), r(offset_of!(RTCHit16, u)), r(offset_of!(RTCHit16, v)),
            r(offset_of!(RTCHit16, prim_id)), r(offset_of!(RTCHit16, geom_id)), r(offset_of!(RTCHit16, inst_id)),
            r(size_of::<RTCRayHit16>()), r(align_of::<RTCRayHit16>()), r(offset_of!(RTCRayHit16, hit)),
            r(size_of::<RTCIntersectContext>()), r(align_of::<RTCIntersectContext>()),
            r(offset_of!(RTCIntersectContext, filter)), r(offset_of!(RTCIntersectContext, inst_id)),
            r(RTC_MAX_INSTANCE_LEVEL_COUNT), RTC_BUILD_QUALITY_HIGH.into(), RTC_GEOMETRY_TYPE_TRIANGLE.into(),
            RTC_BUFFER_TYPE_INDEX.into(), RTC_BUFFER_TYPE_VERTEX.into(), RTC_FORMAT_UINT3.into(), RTC_FORMAT_FLOAT3.into(),
            RTC_INTERSECT_CONTEXT_FLAG_COHERENT.into(), RTC_DEVICE_PROPERTY_VERSION_MAJOR.into(),
        ];
        assert_eq!(got, want, "Rust mirror vs {}/embree3", inc.display());
    }

    /// A missing library is a one-line error naming the file and what to install.
    #[test]
    fn missing_library_says_what_to_install() {
        let e = load(&[OsString::from("/nonexistent/libembree3.so.3")]).err().unwrap();
        assert!(e.starts_with("Embree 3 is not installed (/nonexistent/libembree3.so.3 not found"), "{e}");
        assert!(e.contains("apt install libembree3-3") && !e.contains('\n'), "{e}");
    }

    /// A library that is not Embree is refused, not called.
    #[test]
    fn a_library_without_the_api_is_refused() {
        let libc = if cfg!(target_os = "linux") { "libc.so.6" } else { return };
        let e = load(&[OsString::from(libc)]).err().unwrap();
        assert!(e.contains("is not a usable Embree 3 library: rtcNewDevice missing"), "{e}");
    }
}
