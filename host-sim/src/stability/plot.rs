//! The picture of a [`StabilityMap`]: one cell per grid point, green where Matignon's criterion
//! holds at every stiffness sample (darker with more margin), red where it fails, grey where the
//! check could not be made; gains on log10 axes, orders on linear ones; labelled markers at the
//! paper's four FOAIC gain sets (their values on the two axes). PNG or SVG by extension, text in
//! the simulator's embedded DejaVu font ([`crate::plot`]).

use crate::plot::{check_extension, register_font, Format};
use crate::stability::map::{MapAxis, StabilityMap};
use anyhow::{anyhow, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Figure size, px (PNG) or user units (SVG).
const SIZE: (u32, u32) = (1200, 850);

/// A labelled point drawn over the map (e.g. a paper gain set), in parameter values.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// Label next to the point.
    pub label: String,
    /// Value on the map's x axis.
    pub x: f64,
    /// Value on the map's y axis.
    pub y: f64,
}

/// Plot coordinate of a parameter value: log10 for gains, the value for orders.
fn coord(axis: MapAxis, v: f64) -> f64 {
    if axis.is_order() {
        v
    } else {
        v.log10()
    }
}

fn axis_label(axis: MapAxis) -> String {
    if axis.is_order() {
        axis.name().to_owned()
    } else {
        format!("log10 {}", axis.name())
    }
}

/// Cell edges around grid values (midpoints, extended by half a step at the ends), in plot
/// coordinates.
fn edges(axis: MapAxis, values: &[f64]) -> Vec<f64> {
    let c: Vec<f64> = values.iter().map(|v| coord(axis, *v)).collect();
    let mut e = Vec::with_capacity(c.len() + 1);
    let step = |i: usize| match (c.get(i), c.get(i + 1)) {
        (Some(a), Some(b)) => b - a,
        _ => 1.0,
    };
    if let Some(first) = c.first() {
        e.push(first - 0.5 * step(0));
    }
    for w in c.windows(2) {
        if let [a, b] = w {
            e.push(0.5 * (a + b));
        }
    }
    if let Some(last) = c.last() {
        e.push(last + 0.5 * step(c.len().saturating_sub(2)));
    }
    e
}

fn color_of(margin: f64) -> RGBColor {
    if margin.is_nan() {
        return RGBColor(170, 170, 170);
    }
    if margin > 0.0 {
        // Green, darker with more margin (saturating at 0.5 rad).
        let s = (margin / 0.5).clamp(0.0, 1.0);
        let mix = |a: f64, b: f64| (a + (b - a) * s) as u8;
        RGBColor(mix(200.0, 0.0), mix(240.0, 120.0), mix(200.0, 60.0))
    } else {
        RGBColor(220, 70, 60)
    }
}

/// Draws `map` with `markers` into `path` (PNG or SVG by extension) under `title`.
pub fn draw_map(map: &StabilityMap, markers: &[Marker], title: &str, path: &Path) -> Result<()> {
    let format = check_extension(path)?;
    register_font();
    let xe = edges(map.x_axis, &map.xs);
    let ye = edges(map.y_axis, &map.ys);
    let (Some(&x0), Some(&x1), Some(&y0), Some(&y1)) =
        (xe.first(), xe.last(), ye.first(), ye.last())
    else {
        return Err(anyhow!("stability map `{}`: empty grid", path.display()));
    };
    fn body<DB: DrawingBackend>(
        root: DrawingArea<DB, Shift>,
        map: &StabilityMap,
        markers: &[Marker],
        title: &str,
        (xe, ye): (&[f64], &[f64]),
        (x0, x1, y0, y1): (f64, f64, f64, f64),
    ) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("drawing `{title}`: {e:?}");
        root.fill(&WHITE).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 17))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(axis_label(map.x_axis))
            .y_desc(axis_label(map.y_axis))
            .label_style(("sans-serif", 15))
            .draw()
            .map_err(err)?;
        let mut cells = Vec::new();
        for (j, row) in map.margin.iter().enumerate() {
            for (i, m) in row.iter().enumerate() {
                if let (Some(a), Some(b), Some(c), Some(d)) =
                    (xe.get(i), xe.get(i + 1), ye.get(j), ye.get(j + 1))
                {
                    cells.push(Rectangle::new([(*a, *c), (*b, *d)], color_of(*m).filled()));
                }
            }
        }
        chart.draw_series(cells).map_err(err)?;
        let pts: Vec<(f64, f64, &str)> = markers
            .iter()
            .map(|m| {
                (
                    coord(map.x_axis, m.x),
                    coord(map.y_axis, m.y),
                    m.label.as_str(),
                )
            })
            .filter(|(x, y, _)| x.is_finite() && y.is_finite())
            .collect();
        chart
            .draw_series(pts.iter().map(|(x, y, label)| {
                EmptyElement::at((*x, *y))
                    + Circle::new((0, 0), 5, BLACK.filled())
                    + Text::new((*label).to_owned(), (8, -8), ("sans-serif", 15))
            }))
            .map_err(err)?;
        root.present().map_err(err)?;
        Ok(())
    }
    let bounds = (x0, x1, y0, y1);
    match format {
        Format::Png => body(
            BitMapBackend::new(path, SIZE).into_drawing_area(),
            map,
            markers,
            title,
            (&xe, &ye),
            bounds,
        ),
        Format::Svg => body(
            SVGBackend::new(path, SIZE).into_drawing_area(),
            map,
            markers,
            title,
            (&xe, &ye),
            bounds,
        ),
    }
    .map_err(|e| anyhow!("figure `{}`: {e:#}", path.display()))
}
