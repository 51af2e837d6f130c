//! GPU-side durations of passes from timestamp queries: [`PassTimer`].
//!
//! Wall-clock stage times need a wait after every stage, which serialises
//! the pipeline and adds the submit/poll latency (tens of µs) to each one.
//! Timestamps are written by the GPU itself at the beginning and end of a
//! pass (`timestamp_writes` of the pass descriptor), so they measure the
//! pass while frames overlap. A timer records its passes of one submission
//! into a query set, resolves them into a buffer in the same submission and
//! maps that asynchronously; [`PassTimer::poll`] collects the durations
//! later without blocking. Where the adapter lacks `TIMESTAMP_QUERY`
//! (requested by [`GpuContext`] when available) [`PassTimer::new`] gives
//! `None` and nothing is timed.
//!
//! Duration of pass `k` = `(t_end − t_begin) · period`, with `period`
//! [`wgpu::Queue::get_timestamp_period`] in ns per tick.

use std::sync::mpsc;

use crate::{GpuContext, GpuError};

/// Timestamps of named passes in one submission (module docs).
#[derive(Debug)]
pub struct PassTimer {
    names: Vec<&'static str>,
    query_set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
    period_ns: f64,
    pending: Option<mpsc::Receiver<Result<(), wgpu::BufferAsyncError>>>,
    /// Which passes were written in the recorded submission.
    written: Vec<bool>,
    last: Vec<Option<f64>>,
}

impl PassTimer {
    /// A timer for the passes `names` (two queries each); `None` when the
    /// device has no timestamp queries.
    pub fn new(ctx: &GpuContext, names: &[&'static str]) -> Option<Self> {
        if !ctx.has_timestamps() || names.is_empty() {
            return None;
        }
        let count = 2 * names.len() as u32;
        let query_set = ctx.device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("probelight pass timer"),
            ty: wgpu::QueryType::Timestamp,
            count,
        });
        let size = (count as u64 * 8).max(wgpu::QUERY_RESOLVE_BUFFER_ALIGNMENT);
        let resolve = ctx.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("timestamp resolve"),
            size,
            usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = ctx.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("timestamp readback"),
            size,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Some(Self {
            names: names.to_vec(),
            query_set,
            resolve,
            readback,
            period_ns: ctx.queue.get_timestamp_period() as f64,
            pending: None,
            written: vec![false; names.len()],
            last: vec![None; names.len()],
        })
    }

    /// The pass names.
    pub fn names(&self) -> &[&'static str] {
        &self.names
    }

    /// The timestamp writes of a compute pass timed as pass `k` (`None`
    /// while the previous read-back is still being collected: that
    /// submission's passes go untimed).
    pub fn compute_writes(&mut self, k: usize) -> Option<wgpu::ComputePassTimestampWrites<'_>> {
        let (b, e) = self.mark(k)?;
        Some(wgpu::ComputePassTimestampWrites {
            query_set: &self.query_set,
            beginning_of_pass_write_index: Some(b),
            end_of_pass_write_index: Some(e),
        })
    }

    /// The timestamp writes of a render pass timed as pass `k`.
    pub fn render_writes(&mut self, k: usize) -> Option<wgpu::RenderPassTimestampWrites<'_>> {
        let (b, e) = self.mark(k)?;
        Some(wgpu::RenderPassTimestampWrites {
            query_set: &self.query_set,
            beginning_of_pass_write_index: Some(b),
            end_of_pass_write_index: Some(e),
        })
    }

    fn mark(&mut self, k: usize) -> Option<(u32, u32)> {
        if self.pending.is_some() || k >= self.names.len() {
            return None;
        }
        self.written[k] = true;
        Some((2 * k as u32, 2 * k as u32 + 1))
    }

    /// Records the resolve of the passes written since the last read-back
    /// and its copy into the mapped buffer; call before finishing the
    /// encoder, then [`submitted`](Self::submitted) after the submit.
    pub fn encode_resolve(&self, encoder: &mut wgpu::CommandEncoder) {
        if self.pending.is_some() || !self.written.iter().any(|w| *w) {
            return;
        }
        let count = 2 * self.names.len() as u32;
        // unwritten queries of this submission resolve to 0 and are ignored
        encoder.resolve_query_set(&self.query_set, 0..count, &self.resolve, 0);
        encoder.copy_buffer_to_buffer(&self.resolve, 0, &self.readback, 0, count as u64 * 8);
    }

    /// Starts mapping the read-back of the submission just made (if it
    /// timed anything).
    pub fn submitted(&mut self) {
        if self.pending.is_some() || !self.written.iter().any(|w| *w) {
            return;
        }
        let (tx, rx) = mpsc::channel();
        self.readback.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        self.pending = Some(rx);
    }

    /// Collects a finished read-back without waiting (polls the device
    /// once) and returns the latest duration of each pass in ms (`None`
    /// for a pass never timed).
    pub fn poll(&mut self, ctx: &GpuContext) -> Result<&[Option<f64>], GpuError> {
        if let Some(rx) = &self.pending {
            ctx.device.poll(wgpu::PollType::Poll).map_err(|e| GpuError::Device(e.to_string()))?;
            match rx.try_recv() {
                Ok(r) => {
                    r.map_err(|e| GpuError::Device(format!("timestamp map failed: {e}")))?;
                    {
                        let bytes = self
                            .readback
                            .slice(..)
                            .get_mapped_range()
                            .map_err(|e| GpuError::Device(format!("timestamp mapped range: {e}")))?;
                        let ticks: &[u64] = bytemuck::cast_slice(&bytes[..16 * self.names.len()]);
                        for (k, written) in self.written.iter_mut().enumerate() {
                            if *written {
                                let (b, e) = (ticks[2 * k], ticks[2 * k + 1]);
                                self.last[k] = Some(e.saturating_sub(b) as f64 * self.period_ns * 1e-6);
                                *written = false;
                            }
                        }
                    }
                    self.readback.unmap();
                    self.pending = None;
                }
                Err(mpsc::TryRecvError::Empty) => {}
                Err(mpsc::TryRecvError::Disconnected) => return Err(GpuError::Device("timestamp map callback dropped".into())),
            }
        }
        Ok(&self.last)
    }
}
