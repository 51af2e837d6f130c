//! Which processor renders and projects: the GPU when an adapter opens,
//! else the CPU, said once on stderr with the reason.

use std::sync::Arc;

use probelight_gpu::GpuContext;

/// Opens a headless GPU context for `what` (e.g. "rendering"), or `None`
/// (after saying so and why) when no adapter or device could be opened;
/// the caller then renders and projects on the CPU.
pub fn headless_gpu(what: &str, quiet: bool) -> Option<Arc<GpuContext>> {
    match GpuContext::new_headless() {
        Ok(ctx) => {
            if !quiet {
                let soft = if probelight_lighting::is_software(&ctx) {
                    " — a software adapter: `--projection auto` projects on the CPU"
                } else {
                    ""
                };
                eprintln!("{what} on the GPU: {}{soft}", ctx.describe());
            }
            Some(Arc::new(ctx))
        }
        Err(e) => {
            if !quiet {
                eprintln!("{what} on the CPU: no usable GPU adapter ({e})");
            }
            None
        }
    }
}
