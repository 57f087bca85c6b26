//! SVG line plots (no system fonts needed): the legend in a column beside the data, tick labels inside
//! the canvas, the Okabe–Ito colour-blind-safe palette, sample points and dashed reference lines.
use plotters::prelude::*;
use railfmu::error::{Error, Result};
use railfmu::input::scenario::Scenario;
use std::path::Path;

/// Okabe & Ito (2008) colours, without their yellow (too faint on white): blue, vermillion, bluish
/// green, reddish purple, sky blue, orange, black.
const OKABE_ITO: [RGBColor; 7] = [
    RGBColor(0x00, 0x72, 0xB2),
    RGBColor(0xD5, 0x5E, 0x00),
    RGBColor(0x00, 0x9E, 0x73),
    RGBColor(0xCC, 0x79, 0xA7),
    RGBColor(0x56, 0xB4, 0xE9),
    RGBColor(0xE6, 0x9F, 0x00),
    RGBColor(0x00, 0x00, 0x00),
];

/// The `i`-th palette colour (repeats after seven).
pub fn colour(i: usize) -> RGBColor {
    OKABE_ITO[i % OKABE_ITO.len()]
}

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    Line,
    Dashed,
    /// Markers only (measured or sampled points).
    Points,
    /// A line through markers at the computed points.
    LinePoints,
}

/// One curve of a plot; `label: None` leaves it out of the legend.
#[derive(Debug, Clone)]
pub struct Curve {
    pub label: Option<String>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub style: Style,
    /// Palette index ([`colour`]).
    pub colour: usize,
}

impl Curve {
    pub fn line(label: &str, x: &[f64], y: Vec<f64>, colour: usize) -> Self {
        Self {
            label: Some(label.into()),
            x: x.to_vec(),
            y,
            style: Style::Line,
            colour,
        }
    }
}

/// A scenario as a figure title names it: speed, load and flats.
pub fn scenario_title(s: &Scenario) -> String {
    let flat = |f: &railfmu::input::scenario::FlatSpec| {
        let depth = f.depth_mm.map_or(String::new(), |d| format!(" × {d} mm"));
        let phase = if f.phase_deg != 0.0 {
            format!(" at {}°", f.phase_deg)
        } else {
            String::new()
        };
        format!("{} mm{depth} flat on {}{phase}", f.length_mm, f.wheel)
    };
    let flats = match s.flats.as_slice() {
        [] => "no flat".to_string(),
        fs => fs.iter().map(flat).collect::<Vec<_>>().join(", "),
    };
    format!(
        "{} km/h, {} kN, {flats}",
        s.speed_kmh, s.static_wheel_load_kn
    )
}

/// Plots `ys` (label, values) against `x` into an SVG file.
pub fn lines(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    x: &[f64],
    ys: &[(&str, Vec<f64>)],
) -> Result<()> {
    let curves: Vec<Curve> = ys
        .iter()
        .enumerate()
        .map(|(i, (l, y))| Curve::line(l, x, y.clone(), i))
        .collect();
    plot(path, title, x_label, y_label, &curves)
}

/// A tick label without trailing zeros: 140 not 140.0, 0.25 not 0.250.
fn tick(v: f64) -> String {
    let s = format!("{:.6}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// Words of `text` in lines of at most `width` characters.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(l) if l.chars().count() + 1 + word.chars().count() <= width => {
                l.push(' ');
                l.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// Legend column width (px), characters of a legend line, and canvas size.
const LEGEND_PX: u32 = 200;
const LEGEND_CHARS: usize = 19;
const SIZE: (u32, u32) = (1000, 520);

/// Plots `curves` into an SVG file, the legend (labelled curves) in a column right of the data.
pub fn plot(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    curves: &[Curve],
) -> Result<()> {
    // The SVG backend's errors are failures to write the file.
    let err = |e: &dyn std::fmt::Display| Error::Io {
        context: format!("plotting {}", path.display()),
        source: std::io::Error::other(e.to_string()),
    };
    let finite = |v: &f64| v.is_finite();
    let range = |vals: &mut dyn Iterator<Item = f64>| {
        vals.filter(finite)
            .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)))
    };
    let (mut x0, mut x1) = range(&mut curves.iter().flat_map(|c| c.x.iter().copied()));
    let (mut y0, mut y1) = range(&mut curves.iter().flat_map(|c| c.y.iter().copied()));
    if x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) {
        x0 -= 1.0;
        x1 += 1.0;
    }
    if y1.partial_cmp(&y0) != Some(std::cmp::Ordering::Greater) {
        y0 -= 1.0;
        y1 += 1.0;
    }
    let pad = 0.05 * (y1 - y0);
    // Markers at the ends of the x range are drawn whole.
    let marked = curves
        .iter()
        .any(|c| matches!(c.style, Style::Points | Style::LinePoints));
    let x_pad = if marked { 0.03 * (x1 - x0) } else { 0.0 };
    let (x0, x1) = (x0 - x_pad, x1 + x_pad);
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let root = root
        .titled(title, ("sans-serif", 18))
        .map_err(|e| err(&e))?;
    let (area, legend) = root.split_horizontally(SIZE.0 - LEGEND_PX);
    let mut chart = ChartBuilder::on(&area)
        .margin(10)
        .margin_right(30)
        .x_label_area_size(45)
        .y_label_area_size(75)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.12))
        .draw()
        .map_err(|e| err(&e))?;
    for c in curves {
        let col = colour(c.colour);
        let pts =
            c.x.iter()
                .copied()
                .zip(c.y.iter().copied())
                .filter(|(x, y)| x.is_finite() && y.is_finite());
        match c.style {
            Style::Line => chart
                .draw_series(LineSeries::new(pts, col.stroke_width(2)))
                .map(|_| ()),
            Style::Dashed => chart
                .draw_series(DashedLineSeries::new(pts, 8, 5, col.stroke_width(2)))
                .map(|_| ()),
            Style::Points => chart
                .draw_series(pts.map(|p| Circle::new(p, 3, col.filled())))
                .map(|_| ()),
            Style::LinePoints => {
                let line = chart
                    .draw_series(LineSeries::new(pts.clone(), col.stroke_width(2)))
                    .map(|_| ());
                line.and_then(|()| {
                    chart
                        .draw_series(pts.map(|p| Circle::new(p, 4, col.filled())))
                        .map(|_| ())
                })
            }
        }
        .map_err(|e| err(&e))?;
    }
    let text = ("sans-serif", 14).into_font();
    let mut y = 40;
    for c in curves.iter().filter(|c| c.label.is_some()) {
        let col = colour(c.colour);
        let (a, b) = (8, 38);
        match c.style {
            Style::Points => legend.draw(&Circle::new(((a + b) / 2, y), 4, col.filled())),
            Style::Dashed => legend
                .draw(&PathElement::new(
                    vec![(a, y), (a + 11, y)],
                    col.stroke_width(2),
                ))
                .and_then(|_| {
                    legend.draw(&PathElement::new(
                        vec![(a + 19, y), (b, y)],
                        col.stroke_width(2),
                    ))
                }),
            Style::Line => {
                legend.draw(&PathElement::new(vec![(a, y), (b, y)], col.stroke_width(2)))
            }
            Style::LinePoints => legend
                .draw(&PathElement::new(vec![(a, y), (b, y)], col.stroke_width(2)))
                .and_then(|_| legend.draw(&Circle::new(((a + b) / 2, y), 4, col.filled()))),
        }
        .map_err(|e| err(&e))?;
        for line in wrap(c.label.as_deref().unwrap_or(""), LEGEND_CHARS) {
            legend
                .draw(&Text::new(line, (b + 8, y - 7), text.clone()))
                .map_err(|e| err(&e))?;
            y += 17;
        }
        y += 6;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
