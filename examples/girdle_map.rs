// SPDX-License-Identifier: MIT OR Apache-2.0
//! Draws the arm-mode girdle over the whole sphere of humerus directions as an
//! SVG map (docs/girdle_map.svg): the scapula's rotation from its resting
//! pose, its upward rotation and its internal rotation, with the region the
//! data covers outlined.
//!
//! Usage: cargo run --release --example girdle_map -- [OUTPUT.svg]

use glam::DQuat;
use shoulder_ik::{
    angle_between, direction_angles_deg, direction_from_angles_deg, EulerSequence, Options, Solver,
    HUMERUS_AXIS,
};
use std::fmt::Write as _;

/// Map resolution in degrees of direction.
const CELL_DEG: f64 = 2.0;
const LEVELS: usize = 40;
const PANEL_WIDTH: f64 = 720.0;
const PANEL_HEIGHT: f64 = 360.0;
const MARGIN_LEFT: f64 = 60.0;
const MARGIN_TOP: f64 = 40.0;
const PANEL_GAP: f64 = 90.0;

/// A perceptually ordered colour map (dark blue, teal, green, yellow).
fn colour(value: f64) -> String {
    let anchors = [
        (0.00, [68.0, 1.0, 84.0]),
        (0.25, [59.0, 82.0, 139.0]),
        (0.50, [33.0, 145.0, 140.0]),
        (0.75, [94.0, 201.0, 98.0]),
        (1.00, [253.0, 231.0, 37.0]),
    ];
    let value = value.clamp(0.0, 1.0);
    let upper = anchors
        .iter()
        .position(|(at, _)| *at >= value)
        .unwrap_or(4)
        .max(1);
    let (a, ca) = anchors[upper - 1];
    let (b, cb) = anchors[upper];
    let t = (value - a) / (b - a);
    let c: Vec<u8> = (0..3)
        .map(|i| (ca[i] + (cb[i] - ca[i]) * t).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

fn x_of(plane_deg: f64) -> f64 {
    MARGIN_LEFT + (plane_deg + 180.0) / 360.0 * PANEL_WIDTH
}

fn y_of(top: f64, elevation_deg: f64) -> f64 {
    top + (180.0 - elevation_deg) / 180.0 * PANEL_HEIGHT
}

struct Panel {
    title: &'static str,
    values: Vec<Vec<f64>>,
}

fn draw_panel(svg: &mut String, panel: &Panel, top: f64, outline: &[(f64, f64)]) {
    let (low, high) = panel
        .values
        .iter()
        .flatten()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let level_of = |v: f64| (((v - low) / (high - low)) * (LEVELS - 1) as f64).round() as usize;
    let mut paths = vec![String::new(); LEVELS];
    let cell_w = CELL_DEG / 360.0 * PANEL_WIDTH;
    let cell_h = CELL_DEG / 180.0 * PANEL_HEIGHT;
    for (row, values) in panel.values.iter().enumerate() {
        let elevation_top = 180.0 - row as f64 * CELL_DEG;
        let mut column = 0;
        while column < values.len() {
            let level = level_of(values[column]);
            let mut run = 1;
            while column + run < values.len() && level_of(values[column + run]) == level {
                run += 1;
            }
            let x = x_of(-180.0 + column as f64 * CELL_DEG);
            let y = y_of(top, elevation_top);
            let _ = write!(
                paths[level],
                "M{x:.1} {y:.1}h{:.1}v{cell_h:.1}h-{:.1}z",
                cell_w * run as f64 + 0.3,
                cell_w * run as f64 + 0.3
            );
            column += run;
        }
    }
    for (level, path) in paths.iter().enumerate() {
        if !path.is_empty() {
            let _ = writeln!(
                svg,
                r#"<path fill="{}" d="{path}"/>"#,
                colour(level as f64 / (LEVELS - 1) as f64)
            );
        }
    }
    // The directions the data covers.
    let points: String = outline
        .iter()
        .map(|&(e, p)| format!("{:.1},{:.1} ", x_of(p), y_of(top, e)))
        .collect();
    let _ = writeln!(
        svg,
        r#"<polygon points="{points}" fill="none" stroke="white" stroke-width="2"/>"#
    );
    // Axes and labels.
    let _ = writeln!(
        svg,
        r#"<rect x="{MARGIN_LEFT}" y="{top}" width="{PANEL_WIDTH}" height="{PANEL_HEIGHT}" fill="none" stroke="black"/>"#
    );
    let _ = writeln!(
        svg,
        r#"<text x="{MARGIN_LEFT}" y="{}" font-size="15">{}</text>"#,
        top - 10.0,
        panel.title
    );
    for plane in (-180..=180).step_by(45) {
        let x = x_of(plane as f64);
        let _ = writeln!(
            svg,
            r#"<text x="{x}" y="{}" font-size="11" text-anchor="middle">{plane}</text>"#,
            top + PANEL_HEIGHT + 14.0
        );
    }
    for elevation in (0..=180).step_by(30) {
        let y = y_of(top, elevation as f64);
        let _ = writeln!(
            svg,
            r#"<text x="{}" y="{}" font-size="11" text-anchor="end">{elevation}</text>"#,
            MARGIN_LEFT - 6.0,
            y + 4.0
        );
    }
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="{}" font-size="12" text-anchor="middle">plane of elevation of the humerus (deg): 0 = lateral (abduction), 90 = forward (flexion), ±180 = medial/behind</text>"#,
        MARGIN_LEFT + PANEL_WIDTH / 2.0,
        top + PANEL_HEIGHT + 30.0
    );
    let _ = writeln!(
        svg,
        r#"<text transform="translate(18 {}) rotate(-90)" font-size="12" text-anchor="middle">humerus elevation (deg)</text>"#,
        top + PANEL_HEIGHT / 2.0
    );
    // Colour bar.
    let bar_x = MARGIN_LEFT + PANEL_WIDTH + 20.0;
    for i in 0..LEVELS {
        let y = top + PANEL_HEIGHT - (i + 1) as f64 * PANEL_HEIGHT / LEVELS as f64;
        let _ = writeln!(
            svg,
            r#"<rect x="{bar_x}" y="{y:.1}" width="16" height="{:.1}" fill="{}"/>"#,
            PANEL_HEIGHT / LEVELS as f64 + 0.5,
            colour(i as f64 / (LEVELS - 1) as f64)
        );
    }
    for (value, y) in [(low, top + PANEL_HEIGHT), (high, top)] {
        let _ = writeln!(
            svg,
            r#"<text x="{}" y="{}" font-size="11">{value:.0} deg</text>"#,
            bar_x + 20.0,
            y + 4.0
        );
    }
}

fn main() {
    let output = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/girdle_map.svg".into());
    let solver = Solver::new(Options::default()).expect("embedded table");
    let [rest_sc, rest_ac] = solver.rest_girdle();
    let rest = rest_sc * rest_ac;
    let rows = (180.0 / CELL_DEG) as usize;
    let columns = (360.0 / CELL_DEG) as usize;
    let mut from_rest = vec![vec![0.0; columns]; rows];
    let mut upward = vec![vec![0.0; columns]; rows];
    let mut internal = vec![vec![0.0; columns]; rows];
    for row in 0..rows {
        for column in 0..columns {
            let elevation = 180.0 - (row as f64 + 0.5) * CELL_DEG;
            let plane = -180.0 + (column as f64 + 0.5) * CELL_DEG;
            let pose = solver
                .evaluate_direction_f64(direction_from_angles_deg(elevation, plane))
                .expect("every direction has a pose");
            let scapula: DQuat = pose.sc * pose.ac;
            from_rest[row][column] = angle_between(rest, scapula).to_degrees();
            let angles = EulerSequence::YXZ.from_quat(scapula);
            internal[row][column] = angles[0].to_degrees();
            upward[row][column] = -angles[1].to_degrees();
        }
    }
    // Outline: the chain directions of the table's edge, walked around.
    let table = solver.table();
    let (elevations, planes) = (table.elevations_deg(), table.planes_deg());
    let (e0, e1) = (elevations[0], elevations[elevations.len() - 1]);
    let (p0, p1) = (planes[0], planes[planes.len() - 1]);
    let mut edge = Vec::new();
    let steps = 60;
    for i in 0..steps {
        edge.push((e0, p0 + (p1 - p0) * i as f64 / steps as f64));
    }
    for i in 0..steps {
        edge.push((e0 + (e1 - e0) * i as f64 / steps as f64, p1));
    }
    for i in 0..steps {
        edge.push((e1, p1 - (p1 - p0) * i as f64 / steps as f64));
    }
    for i in 0..steps {
        edge.push((e1 - (e1 - e0) * i as f64 / steps as f64, p0));
    }
    let outline: Vec<(f64, f64)> = edge
        .into_iter()
        .map(|(e, p)| {
            let humerus = solver.evaluate_f64(e, p).unwrap().humerus_in_thorax();
            direction_angles_deg(humerus * HUMERUS_AXIS)
        })
        .collect();

    let height = MARGIN_TOP + 3.0 * PANEL_HEIGHT + 2.0 * PANEL_GAP + 60.0;
    let width = MARGIN_LEFT + PANEL_WIDTH + 90.0;
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif">"#
    );
    let _ = writeln!(
        svg,
        r#"<rect width="{width}" height="{height}" fill="white"/>"#
    );
    let panels = [
        Panel {
            title: "Scapula rotation from its resting pose (arm mode, right side); white: directions the data covers",
            values: from_rest,
        },
        Panel {
            title: "Scapular upward rotation (ST, Y-X'-Z'' second angle, sign flipped)",
            values: upward,
        },
        Panel {
            title: "Scapular internal rotation (ST, Y-X'-Z'' first angle): the plane dependence and its extension",
            values: internal,
        },
    ];
    for (index, panel) in panels.iter().enumerate() {
        let top = MARGIN_TOP + index as f64 * (PANEL_HEIGHT + PANEL_GAP);
        draw_panel(&mut svg, panel, top, &outline);
    }
    svg.push_str("</svg>\n");
    std::fs::create_dir_all(
        std::path::Path::new(&output)
            .parent()
            .unwrap_or(std::path::Path::new(".")),
    )
    .expect("output folder");
    std::fs::write(&output, svg).expect("write the map");
    println!("wrote {output}");
}
