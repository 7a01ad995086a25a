//! Cost per step against the horizon of the run: the step at t = 0.1, 1, 3, 10, 30, 100 s
//! (n = 500 … 500 000 samples at T = 0.2 ms) of the split `D^−½` Oustaloup cascade (S = 5, the
//! FOPID's integral), of the core's short-memory GL (L = 500) and its mirrored/vectorized
//! variant, and of the peers' full-memory GL (f32 vectorized, f64 serial). Writes
//! `core/benches/results/horizon.csv` and `horizon.svg` from criterion's medians.
//!
//! How the late steps are timed without the O(n²) run: the constant-cost operators are stepped
//! n times first (a few ms), then timed. The full-memory operators are *preloaded* with n − 1
//! input samples (O(n), the same state a run would have, since GL's state is just its input
//! history); each timed iteration then performs step n (push one sample, sum n products) and
//! removes that sample again, so every iteration costs exactly step n. The average step of a
//! whole n-sample run is the step at n/2 (the cost is linear in n).
//!
//! Run: `cargo bench -p foaic --bench horizon`.
// A bench whose setup fails must stop loudly; the configurations are fixed here.
#![allow(clippy::expect_used)]

mod support;

use criterion::measurement::Measurement;
use criterion::{BenchmarkId, Criterion};
use foaic::{FractionalIntegral, FractionalIntegralConfig, GrunwaldLetnikov, GrunwaldState};
use plotters::prelude::*;
use std::hint::black_box;
use support::estimates::median;
use support::full_memory::{FullMemoryGl, MirroredGl};
use support::signal::{waveform, Cycle, T};

/// Horizons, s.
const HORIZONS: [f64; 6] = [0.1, 1.0, 3.0, 10.0, 30.0, 100.0];
/// criterion group of this bench.
const GROUP: &str = "horizon";
/// Series: criterion function id and plot label.
const SERIES: [(&str, &str); 5] = [
    ("split_integral_s5", "Oustaloup split D^-0.5, S = 5 (core)"),
    ("gl_l500", "GL short memory L = 500 (core)"),
    (
        "gl_l500_mirrored_lanes",
        "GL L = 500, mirrored buffer + 8 lanes",
    ),
    ("gl_full_f32_lanes", "GL full memory, f32, 8 lanes"),
    ("gl_full_f64_serial", "GL full memory, f64, serial"),
];

fn samples(horizon: f64) -> usize {
    (horizon / T).round() as usize
}

fn horizon<M: Measurement>(c: &mut Criterion<M>) {
    let mut u = Cycle::new(waveform(4096));
    let mut g = c.benchmark_group(GROUP);
    for h in HORIZONS {
        let n = samples(h);
        let id = |name: &str| BenchmarkId::new(name, n);

        let split = FractionalIntegral::<5>::new(&FractionalIntegralConfig::new(0.5, T as f32))
            .expect("split D^-0.5");
        let mut st = Default::default();
        for _ in 1..n {
            split.step(&mut st, u.next_sample());
        }
        g.bench_function(id(SERIES[0].0), |b| {
            b.iter(|| split.step(&mut st, black_box(u.next_sample())))
        });

        let gl = GrunwaldLetnikov::<500>::new(-0.5, T as f32).expect("GL");
        let mut st = GrunwaldState::<500>::default();
        for _ in 1..n {
            gl.step(&mut st, u.next_sample());
        }
        g.bench_function(id(SERIES[1].0), |b| {
            b.iter(|| gl.step(&mut st, black_box(u.next_sample())))
        });

        let mut mirrored = MirroredGl::<500>::from_core(&gl);
        for _ in 1..n {
            mirrored.step(u.next_sample());
        }
        g.bench_function(id(SERIES[2].0), |b| {
            b.iter(|| mirrored.step(black_box(u.next_sample())))
        });

        let mut full32 = FullMemoryGl::<f32>::new(-0.5, T, n);
        full32.preload((1..n).map(|_| u.next_sample()));
        g.bench_function(id(SERIES[3].0), |b| {
            b.iter(|| {
                let y = full32.step_lanes(black_box(u.next_sample()));
                full32.undo();
                y
            })
        });
        drop(full32);

        let mut full64 = FullMemoryGl::<f64>::new(-0.5, T, n);
        full64.preload((1..n).map(|_| f64::from(u.next_sample())));
        g.bench_function(id(SERIES[4].0), |b| {
            b.iter(|| {
                let y = full64.step_serial(black_box(f64::from(u.next_sample())));
                full64.undo();
                y
            })
        });
    }
    g.finish();
}

/// One row of the CSV: series, horizon (s), samples, median and its 95 % interval (ns).
struct Point {
    series: usize,
    horizon: f64,
    n: usize,
    median: support::estimates::Median,
}

fn collect() -> Vec<Point> {
    let mut points = Vec::new();
    for (series, (name, _)) in SERIES.iter().enumerate() {
        for h in HORIZONS {
            let n = samples(h);
            if let Some(m) = median(GROUP, name, &n.to_string()) {
                points.push(Point {
                    series,
                    horizon: h,
                    n,
                    median: m,
                });
            }
        }
    }
    points
}

fn write_csv(points: &[Point], path: &std::path::Path) -> std::io::Result<()> {
    let mut text = String::from("series,horizon_s,samples,median_ns,median_lo_ns,median_hi_ns\n");
    for p in points {
        let name = SERIES.get(p.series).map_or("?", |s| s.0);
        text.push_str(&format!(
            "{name},{},{},{:.3},{:.3},{:.3}\n",
            p.horizon, p.n, p.median.ns, p.median.lo, p.median.hi
        ));
    }
    std::fs::write(path, text)
}

fn plot(points: &[Point], path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let (lo, hi) = points.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
        (lo.min(p.median.ns), hi.max(p.median.ns))
    });
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Cost per step against the run's horizon (T = 0.2 ms, criterion medians)",
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (0.07f64..150.0).log_scale(),
            ((lo / 2.0).max(0.1)..hi * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("horizon of the run, s (step n = horizon / T)")
        .y_desc("ns per step")
        .draw()?;
    let colors = [BLUE, GREEN, CYAN, RED, MAGENTA];
    for (series, (_, label)) in SERIES.iter().enumerate() {
        let color = colors.get(series).copied().unwrap_or(BLACK);
        let line: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.series == series)
            .map(|p| (p.horizon, p.median.ns))
            .collect();
        chart
            .draw_series(LineSeries::new(line.clone(), color.stroke_width(2)))?
            .label(*label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        chart.draw_series(line.into_iter().map(|p| Circle::new(p, 4, color.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

fn main() {
    run_benches!(horizon);
    // Only a full timing run rewrites the published CSV and plot: `cargo bench` passes
    // `--bench`; `cargo test --benches` (criterion's test mode), `--list` and filtered runs
    // measure nothing or only a part, and would republish stale estimates.
    let args: Vec<String> = std::env::args().collect();
    let timing_run = args.iter().any(|a| a == "--bench")
        && !args.iter().any(|a| a == "--test" || a == "--list")
        && !args.iter().skip(1).any(|a| !a.starts_with('-'));
    let points = collect();
    if !timing_run || points.len() < SERIES.len() * HORIZONS.len() {
        eprintln!(
            "horizon: {} of {} estimates found and/or not a full timing run: results/ left as is",
            points.len(),
            SERIES.len() * HORIZONS.len()
        );
        return;
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/results");
    let written = std::fs::create_dir_all(&dir)
        .map_err(|e| e.to_string())
        .and_then(|()| write_csv(&points, &dir.join("horizon.csv")).map_err(|e| e.to_string()))
        .and_then(|()| plot(&points, &dir.join("horizon.svg")).map_err(|e| e.to_string()));
    match written {
        Ok(()) => eprintln!(
            "horizon: wrote {}/horizon.csv and horizon.svg",
            dir.display()
        ),
        Err(e) => eprintln!("horizon: could not write {}: {e}", dir.display()),
    }
}
