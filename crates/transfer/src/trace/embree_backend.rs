//! Embree 3 backend: the system `libembree3` (Debian/Ubuntu `libembree3-3`),
//! loaded at run time through [`super::embree_ffi`]. Rays of one batch share their origin, so they
//! are sent as coherent 16-wide packets (`rtcOccluded16`/`rtcIntersect16`
//! with `RTC_INTERSECT_CONTEXT_FLAG_COHERENT`); the last packet of a batch
//! masks its unused lanes. Batches of rays with an origin each
//! ([`RaySegment`]) go as 16-wide packets too, with per-lane origins.
//!
//! Why the raw C API? The caster must own its scene (no borrowed
//! lifetimes) and use the widest packets; and our own minimal FFI, loaded
//! with `libloading`, lets one build run with or without Embree installed.

use super::embree_ffi::{self as sys, Api};

use super::{Hit, RayCaster, RaySegment};
use crate::BakeError;

/// The Embree 3 backend: 16-wide coherent packets (`rtcOccluded16`/`rtcIntersect16`) from one origin per batch; see [`crate::trace`].
pub struct EmbreeCaster {
    api: &'static Api,
    device: sys::RTCDevice,
    scene: sys::RTCScene,
}

// SAFETY: Embree devices and committed scenes are thread-safe for queries
// (Embree 3 API docs, "rtcIntersect*/rtcOccluded* may be called from
// multiple threads"); the caster never mutates them after `new`.
unsafe impl Send for EmbreeCaster {}
unsafe impl Sync for EmbreeCaster {}

impl Drop for EmbreeCaster {
    fn drop(&mut self) {
        // SAFETY: handles created in `new`, released once.
        unsafe {
            (self.api.release_scene)(self.scene);
            (self.api.release_device)(self.device);
        }
    }
}

impl EmbreeCaster {
    /// Whether Embree 3 loads here: `Err` carries the one-line reason
    /// (library missing and what to install, or not Embree 3).
    pub fn available() -> Result<(), BakeError> {
        sys::api().map(|_| ()).map_err(|e| BakeError::Backend(e.to_string()))
    }

    /// `RTC_DEVICE_PROPERTY_VERSION` of the loaded library (e.g. `31305`
    /// for 3.13.5), or the reason it does not load.
    pub fn version() -> Result<isize, BakeError> {
        sys::api().map(|a| a.version).map_err(|e| BakeError::Backend(e.to_string()))
    }

    /// Builds an Embree scene (one triangle geometry, high build quality).
    /// Fails with [`BakeError::Backend`] when Embree 3 does not load.
    pub fn new(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Result<Self, BakeError> {
        let a = sys::api().map_err(|e| BakeError::Backend(e.to_string()))?;
        // SAFETY: plain Embree 3 C API use; buffers are sized by Embree and
        // written within their bounds.
        unsafe {
            let device = (a.new_device)(std::ptr::null());
            if device.is_null() {
                return Err(BakeError::Backend("Embree 3: rtcNewDevice failed".into()));
            }
            let scene = (a.new_scene)(device);
            (a.set_scene_build_quality)(scene, sys::RTC_BUILD_QUALITY_HIGH);
            let geom = (a.new_geometry)(device, sys::RTC_GEOMETRY_TYPE_TRIANGLE);
            let vb = (a.set_new_geometry_buffer)(geom, sys::RTC_BUFFER_TYPE_VERTEX, 0, sys::RTC_FORMAT_FLOAT3, 12, positions.len())
                as *mut [f32; 3];
            let ib = (a.set_new_geometry_buffer)(geom, sys::RTC_BUFFER_TYPE_INDEX, 0, sys::RTC_FORMAT_UINT3, 12, triangles.len())
                as *mut [u32; 3];
            if vb.is_null() || ib.is_null() {
                (a.release_geometry)(geom);
                (a.release_scene)(scene);
                (a.release_device)(device);
                return Err(BakeError::Backend("Embree could not allocate the geometry buffers".into()));
            }
            std::ptr::copy_nonoverlapping(positions.as_ptr(), vb, positions.len());
            std::ptr::copy_nonoverlapping(triangles.as_ptr(), ib, triangles.len());
            (a.commit_geometry)(geom);
            (a.attach_geometry)(scene, geom);
            (a.release_geometry)(geom);
            (a.commit_scene)(scene);
            let err = (a.get_device_error)(device);
            if err != sys::RTC_ERROR_NONE {
                (a.release_scene)(scene);
                (a.release_device)(device);
                return Err(BakeError::Backend(format!("Embree scene build failed: RTCError {err}")));
            }
            Ok(EmbreeCaster { api: a, device, scene })
        }
    }

    fn context() -> sys::RTCIntersectContext {
        sys::RTCIntersectContext { flags: sys::RTC_INTERSECT_CONTEXT_FLAG_COHERENT, ..Default::default() }
    }
}

/// A 16-wide packet's valid mask, 64-byte aligned as Embree requires of it
/// (`rtcIntersect16` loads it as one AVX-512 vector: a mask on a plain
/// `[i32; 16]`, aligned to 4 bytes, crashes wherever the stack puts it off
/// a 64-byte boundary).
#[repr(C, align(64))]
struct Valid16([i32; 16]);

impl Valid16 {
    fn as_ptr(&self) -> *const i32 {
        self.0.as_ptr()
    }
}

/// Fills the ray part of a 16-wide packet; returns the valid mask.
fn fill(ray: &mut sys::RTCRay16, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32) -> Valid16 {
    let mut valid = Valid16([0i32; 16]);
    for (k, d) in dirs.iter().enumerate() {
        ray.org_x[k] = origin[0];
        ray.org_y[k] = origin[1];
        ray.org_z[k] = origin[2];
        ray.dir_x[k] = d[0];
        ray.dir_y[k] = d[1];
        ray.dir_z[k] = d[2];
        ray.tnear[k] = tnear;
        ray.tfar[k] = f32::INFINITY;
        ray.time[k] = 0.0;
        ray.mask[k] = u32::MAX;
        ray.id[k] = k as u32;
        ray.flags[k] = 0;
        valid.0[k] = -1;
    }
    valid
}

/// Fills the ray part of a 16-wide packet from up to 16 segments; returns
/// the valid mask.
fn fill_segments(ray: &mut sys::RTCRay16, rays: &[RaySegment]) -> Valid16 {
    let mut valid = Valid16([0i32; 16]);
    for (k, r) in rays.iter().enumerate() {
        ray.org_x[k] = r.origin[0];
        ray.org_y[k] = r.origin[1];
        ray.org_z[k] = r.origin[2];
        ray.dir_x[k] = r.dir[0];
        ray.dir_y[k] = r.dir[1];
        ray.dir_z[k] = r.dir[2];
        ray.tnear[k] = r.tnear;
        ray.tfar[k] = f32::INFINITY;
        ray.time[k] = 0.0;
        ray.mask[k] = u32::MAX;
        ray.id[k] = k as u32;
        ray.flags[k] = 0;
        valid.0[k] = -1;
    }
    valid
}

impl EmbreeCaster {
    /// Occlusion of one packet's worth of rays (`ray` filled, `valid` its lanes).
    fn occluded16(&self, ray: &mut sys::RTCRay16, valid: &Valid16, out: &mut [bool]) {
        let mut ctx = Self::context();
        // SAFETY: valid scene, 64-byte aligned packet and mask (the types' alignment).
        unsafe { (self.api.occluded16)(valid.as_ptr(), self.scene, &mut ctx, ray) };
        for (k, r) in out.iter_mut().enumerate() {
            // Embree sets tfar = -inf for occluded rays
            *r = ray.tfar[k] < 0.0;
        }
    }

    /// Closest hits of one packet's worth of rays (`rh.ray` filled, `valid` its lanes).
    fn intersect16(&self, rh: &mut sys::RTCRayHit16, valid: &Valid16, out: &mut [Option<Hit>]) {
        let mut ctx = Self::context();
        rh.hit.geom_id = [sys::RTC_INVALID_GEOMETRY_ID; 16];
        rh.hit.inst_id = [[sys::RTC_INVALID_GEOMETRY_ID; 16]; sys::RTC_MAX_INSTANCE_LEVEL_COUNT];
        // SAFETY: as in `occluded16`.
        unsafe { (self.api.intersect16)(valid.as_ptr(), self.scene, &mut ctx, rh) };
        for (k, r) in out.iter_mut().enumerate() {
            *r = (rh.hit.geom_id[k] != sys::RTC_INVALID_GEOMETRY_ID).then(|| Hit {
                triangle: rh.hit.prim_id[k],
                t: rh.ray.tfar[k],
                u: rh.hit.u[k],
                v: rh.hit.v[k],
            });
        }
    }
}

impl RayCaster for EmbreeCaster {
    fn name(&self) -> &'static str {
        "embree"
    }

    fn occluded(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [bool]) {
        // SAFETY: RTCRay16 is plain old data; zeroed is a valid bit pattern.
        let mut ray: sys::RTCRay16 = unsafe { std::mem::zeroed() };
        for (d, o) in dirs.chunks(16).zip(out.chunks_mut(16)) {
            let valid = fill(&mut ray, origin, d, tnear);
            self.occluded16(&mut ray, &valid, o);
        }
    }

    fn intersect(&self, origin: [f32; 3], dirs: &[[f32; 3]], tnear: f32, out: &mut [Option<Hit>]) {
        // SAFETY: plain old data.
        let mut rh: sys::RTCRayHit16 = unsafe { std::mem::zeroed() };
        for (d, o) in dirs.chunks(16).zip(out.chunks_mut(16)) {
            let valid = fill(&mut rh.ray, origin, d, tnear);
            self.intersect16(&mut rh, &valid, o);
        }
    }

    fn occluded_segments(&self, rays: &[RaySegment], out: &mut [bool]) {
        // SAFETY: plain old data.
        let mut ray: sys::RTCRay16 = unsafe { std::mem::zeroed() };
        for (r, o) in rays.chunks(16).zip(out.chunks_mut(16)) {
            let valid = fill_segments(&mut ray, r);
            self.occluded16(&mut ray, &valid, o);
        }
    }

    fn intersect_segments(&self, rays: &[RaySegment], out: &mut [Option<Hit>]) {
        // SAFETY: plain old data.
        let mut rh: sys::RTCRayHit16 = unsafe { std::mem::zeroed() };
        for (r, o) in rays.chunks(16).zip(out.chunks_mut(16)) {
            let valid = fill_segments(&mut rh.ray, r);
            self.intersect16(&mut rh, &valid, o);
        }
    }
}

#[cfg(test)]
mod tests {
    /// The valid mask meets `rtcIntersect16`'s alignment wherever it lives.
    #[test]
    fn the_valid_mask_is_64_byte_aligned() {
        assert_eq!(std::mem::align_of::<super::Valid16>(), 64);
        let masks: Vec<super::Valid16> = (0..3).map(|_| super::Valid16([0; 16])).collect();
        assert!(masks.iter().all(|m| (m.as_ptr() as usize).is_multiple_of(64)));
    }
}
