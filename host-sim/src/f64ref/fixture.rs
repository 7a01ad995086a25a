//! Reference-trace fixtures: their file layout, the gzip-compressed CSV format, writing
//! (deterministic, same bytes for the same trace) and reading.

use anyhow::{bail, ensure, Context, Result};
use flate2::read::GzDecoder;
use flate2::{Compression, GzBuilder};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};

use super::solve::Trace;

/// The CSV header of a fixture.
pub const HEADER: &str = "t,f_r,f_e,x_d";

/// One row of a fixture (SI units: s, N, m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Row {
    /// Time, s.
    pub t: f64,
    /// Desired force, N.
    pub f_r: f64,
    /// Contact force, N.
    pub f_e: f64,
    /// Commanded position (= position on the ideal plant), m.
    pub x_d: f64,
}

/// The fixtures folder of the workspace (`<workspace>/fixtures`).
pub fn fixtures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("fixtures")
}

/// Path of the ideal-plant fixture of `scenario` × `strategy` under `dir`.
pub fn ideal_path(dir: &Path, scenario: &str, strategy: &str) -> PathBuf {
    plant_path(dir, "ideal", scenario, strategy)
}

/// Path of the fixture of `plant` (`ideal`, `two-link`) × `scenario` × `strategy` under `dir`.
pub fn plant_path(dir: &Path, plant: &str, scenario: &str, strategy: &str) -> PathBuf {
    dir.join(plant)
        .join(format!("{scenario}.{strategy}.csv.gz"))
}

/// Formats one row. Resolution: 1 ms, 0.1 mN, 10 µN, 1 nm (= 5 µN at k_e = 5000 N/m);
/// far below every tolerance of `tolerances.toml` (the tightest, 0.5 % of 12 N = 60 mN rms,
/// is 6000 force quanta).
fn format_row(r: &Row) -> String {
    // `+ 0.0` turns -0.0 into 0.0 so a zero prints the same whichever side it came from.
    format!(
        "{:.3},{:.4},{:.5},{:.9}\n",
        r.t + 0.0,
        r.f_r + 0.0,
        r.f_e + 0.0,
        r.x_d + 0.0
    )
}

/// The rows of a reference trace.
pub fn rows(trace: &Trace) -> Vec<Row> {
    trace
        .t
        .iter()
        .zip(&trace.samples)
        .map(|(t, s)| Row {
            t: *t,
            f_r: s.f_r,
            f_e: s.f_e,
            x_d: s.x_d,
        })
        .collect()
}

/// Writes `rows` to `path` as gzip-compressed CSV (no time stamp or file name in the gzip
/// header, fixed compression level: the same rows give the same bytes).
///
/// # Errors
/// Any I/O failure, naming the file.
pub fn write(path: &Path, rows: &[Row]) -> Result<()> {
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("creating {}", parent.display()))?;
    }
    let mut text = String::with_capacity(rows.len() * 80);
    text.push_str(HEADER);
    text.push('\n');
    for r in rows {
        text.push_str(&format_row(r));
    }
    let file =
        std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?;
    let mut gz = GzBuilder::new().mtime(0).write(file, Compression::new(9));
    gz.write_all(text.as_bytes())
        .and_then(|()| gz.finish().map(drop))
        .with_context(|| format!("writing {}", path.display()))
}

/// Reads a fixture written by [`write()`].
///
/// # Errors
/// A missing or unreadable file, a wrong header, or a row that does not hold four numbers;
/// the message names the file and the line.
pub fn read(path: &Path) -> Result<Vec<Row>> {
    let file = std::fs::File::open(path).with_context(|| {
        format!(
            "opening {} (regenerate with `cargo run --release -p foaic-sim --example bless`)",
            path.display()
        )
    })?;
    let mut lines = BufReader::new(GzDecoder::new(file)).lines();
    let header = lines
        .next()
        .transpose()
        .with_context(|| format!("reading {}", path.display()))?
        .unwrap_or_default();
    ensure!(
        header == HEADER,
        "{}: header `{header}`, expected `{HEADER}`",
        path.display()
    );
    let mut out = Vec::new();
    for (i, line) in lines.enumerate() {
        let line = line.with_context(|| format!("reading {} line {}", path.display(), i + 2))?;
        let v: Vec<f64> = line
            .split(',')
            .map(str::parse::<f64>)
            .collect::<Result<_, _>>()
            .with_context(|| format!("{} line {}: `{line}`", path.display(), i + 2))?;
        let [t, f_r, f_e, x_d] = v[..] else {
            bail!(
                "{} line {}: expected 4 columns, found {}",
                path.display(),
                i + 2,
                v.len()
            );
        };
        out.push(Row { t, f_r, f_e, x_d });
    }
    Ok(out)
}
