//! Criterion benches of the fast projector (see `benches/README.md`).
//!
//! Names: `project/{mapping}/o{order}/{W}x{H}/{1t,all}`; throughput in
//! pixels (of the whole image) per second.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

use probelight_probe::mapping::{CubeLayout, CubeMap, Equirect, Mapping, MirrorBall, IDENTITY};
use probelight_probe::HdrImage;
use probelight_project::{Projector, Threads};
use probelight_sh::RadianceSh;

fn image(w: usize, h: usize) -> HdrImage {
    let mut img = HdrImage::new(w, h);
    let mut s = 1u64;
    for p in img.pixels.iter_mut() {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        let v = ((s >> 40) as f32) / (1u64 << 24) as f32;
        *p = [v, 0.5 * v, 2.0 * v];
    }
    img
}

fn bench_one(c: &mut Criterion, name: &str, make: &dyn Fn(usize) -> Projector, size: (usize, usize)) {
    let img = image(size.0, size.1);
    let mut g = c.benchmark_group(format!("project/{name}"));
    g.throughput(Throughput::Elements((size.0 * size.1) as u64));
    g.sample_size(20);
    for order in [3, 4, 5] {
        let mut p = make(order);
        let mut out = RadianceSh::zeros(order);
        for (label, threads) in [("1t", Threads::Single), ("all", Threads::Global)] {
            p.set_threads(threads);
            g.bench_function(BenchmarkId::from_parameter(format!("o{order}/{}x{}/{label}", size.0, size.1)), |b| {
                b.iter(|| p.project_into(&img, &mut out).unwrap())
            });
        }
    }
    g.finish();
}

fn benches(c: &mut Criterion) {
    let eq = Equirect::new(2400, 1200, IDENTITY).unwrap();
    bench_one(c, "equirect", &|o| Projector::equirect(&eq, o).unwrap(), eq.size());
    let eqg = &eq as &dyn Mapping;
    bench_one(c, "equirect-general", &|o| Projector::new(eqg, o).unwrap(), eq.size());
    let ball = MirrorBall::new(1700, 1700, IDENTITY).unwrap();
    bench_one(c, "mirror-ball", &|o| Projector::new(&ball, o).unwrap(), ball.size());
    let cube = CubeMap::new(CubeLayout::HorizontalCross, 2048, 1536, IDENTITY).unwrap();
    bench_one(c, "cube-cross", &|o| Projector::new(&cube, o).unwrap(), cube.size());
}

criterion_group!(project, benches);
criterion_main!(project);
