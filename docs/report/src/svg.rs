// SPDX-License-Identifier: MIT OR Apache-2.0
//! A small SVG line-chart writer: enough for the report's figures, no dependencies.

use std::fmt::Write as _;

/// One curve: points in data units, drawn as a line or as markers.
pub struct Series {
    pub label: String,
    pub colour: &'static str,
    pub points: Vec<(f64, f64)>,
    pub markers: bool,
    pub dashed: bool,
}

/// One chart panel.
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Equal units on both axes (for trajectories).
    pub equal_aspect: bool,
}

pub const COLOURS: [&str; 4] = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd"];

fn nice_step(span: f64) -> f64 {
    let raw = span / 5.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    let fraction = raw / magnitude;
    let nice = if fraction < 1.5 {
        1.0
    } else if fraction < 3.5 {
        2.0
    } else if fraction < 7.5 {
        5.0
    } else {
        10.0
    };
    nice * magnitude
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Chart {
    /// Draws the chart into a box at (x, y) of size (w, h) in SVG units.
    pub fn draw(&self, svg: &mut String, x: f64, y: f64, w: f64, h: f64) {
        let (left, right, top, bottom) = (x + 58.0, x + w - 12.0, y + 26.0, y + h - 40.0);
        let all = self.series.iter().flat_map(|s| s.points.iter());
        let (mut x0, mut x1, mut y0, mut y1) = all.fold(
            (
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ),
            |(a, b, c, d), &(px, py)| (a.min(px), b.max(px), c.min(py), d.max(py)),
        );
        if x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) {
            x1 = x0 + 1.0;
        }
        if y1.partial_cmp(&y0) != Some(std::cmp::Ordering::Greater) {
            y1 = y0 + 1.0;
        }
        let pad = 0.05 * (y1 - y0);
        y0 -= pad;
        y1 += pad;
        if self.equal_aspect {
            // Same scale in x and y: widen the narrower range.
            let scale = ((x1 - x0) / (right - left)).max((y1 - y0) / (bottom - top));
            let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
            x0 = cx - scale * (right - left) / 2.0;
            x1 = cx + scale * (right - left) / 2.0;
            y0 = cy - scale * (bottom - top) / 2.0;
            y1 = cy + scale * (bottom - top) / 2.0;
        }
        let sx = |v: f64| left + (v - x0) / (x1 - x0) * (right - left);
        let sy = |v: f64| bottom - (v - y0) / (y1 - y0) * (bottom - top);
        let _ = writeln!(
            svg,
            r##"<rect x="{left:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" fill="white" stroke="#444"/>"##,
            right - left,
            bottom - top
        );
        let _ = writeln!(
            svg,
            r#"<text x="{:.1}" y="{:.1}" font-size="13" font-weight="bold">{}</text>"#,
            left,
            y + 16.0,
            escape(&self.title)
        );
        for (step, from, to, vertical) in [
            (nice_step(x1 - x0), x0, x1, true),
            (nice_step(y1 - y0), y0, y1, false),
        ] {
            let mut tick = (from / step).ceil() * step;
            while tick <= to + 1e-9 {
                let label = if step >= 1.0 {
                    format!("{tick:.0}")
                } else {
                    format!("{tick:.2}")
                };
                if vertical {
                    let px = sx(tick);
                    let _ = writeln!(
                        svg,
                        r##"<line x1="{px:.1}" y1="{top:.1}" x2="{px:.1}" y2="{bottom:.1}" stroke="#eee"/><text x="{px:.1}" y="{:.1}" font-size="10" text-anchor="middle">{label}</text>"##,
                        bottom + 13.0
                    );
                } else {
                    let py = sy(tick);
                    let _ = writeln!(
                        svg,
                        r##"<line x1="{left:.1}" y1="{py:.1}" x2="{right:.1}" y2="{py:.1}" stroke="#eee"/><text x="{:.1}" y="{:.1}" font-size="10" text-anchor="end">{label}</text>"##,
                        left - 4.0,
                        py + 3.5
                    );
                }
                tick += step;
            }
        }
        let _ = writeln!(
            svg,
            r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle">{}</text>"#,
            (left + right) / 2.0,
            bottom + 28.0,
            escape(&self.x_label)
        );
        let _ = writeln!(
            svg,
            r#"<text transform="translate({:.1} {:.1}) rotate(-90)" font-size="11" text-anchor="middle">{}</text>"#,
            x + 14.0,
            (top + bottom) / 2.0,
            escape(&self.y_label)
        );
        for (index, series) in self.series.iter().enumerate() {
            if series.markers {
                for &(px, py) in &series.points {
                    let _ = write!(
                        svg,
                        r#"<circle cx="{:.1}" cy="{:.1}" r="2.4" fill="none" stroke="{}"/>"#,
                        sx(px),
                        sy(py),
                        series.colour
                    );
                }
                svg.push('\n');
            } else {
                let points: String = series
                    .points
                    .iter()
                    .map(|&(px, py)| format!("{:.1},{:.1} ", sx(px), sy(py)))
                    .collect();
                let dash = if series.dashed {
                    r#" stroke-dasharray="5 3""#
                } else {
                    ""
                };
                let _ = writeln!(
                    svg,
                    r#"<polyline points="{points}" fill="none" stroke="{}" stroke-width="1.6"{dash}/>"#,
                    series.colour
                );
            }
            if !series.label.is_empty() {
                let ly = top + 12.0 + 13.0 * index as f64;
                let _ = writeln!(
                    svg,
                    r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{}" stroke-width="2"/><text x="{:.1}" y="{:.1}" font-size="10">{}</text>"#,
                    right - 150.0,
                    ly - 3.5,
                    right - 132.0,
                    ly - 3.5,
                    series.colour,
                    right - 128.0,
                    ly,
                    escape(&series.label)
                );
            }
        }
    }
}

/// A grid of charts as one SVG document.
pub fn document(charts: &[Chart], columns: usize, cell_width: f64, cell_height: f64) -> String {
    let rows = charts.len().div_ceil(columns);
    let (width, height) = (cell_width * columns as f64, cell_height * rows as f64);
    let mut svg = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif">
<rect width="{width}" height="{height}" fill="white"/>
"#
    );
    for (index, chart) in charts.iter().enumerate() {
        let (row, column) = (index / columns, index % columns);
        chart.draw(
            &mut svg,
            column as f64 * cell_width,
            row as f64 * cell_height,
            cell_width,
            cell_height,
        );
    }
    svg.push_str("</svg>\n");
    svg
}
