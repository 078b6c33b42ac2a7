// SPDX-License-Identifier: MIT OR Apache-2.0
//! Writes the report's figures (SVG) and REPORT.md into a folder.

use crate::outside::{compare, Segment, Zone};
use crate::svg::{document, Chart, Series, COLOURS};
use crate::{
    angle_curves, cross_validation_elevations, cross_validation_scapular_plane, protraction,
    rhythm, Prediction, STEP_DEG,
};
use shoulder_ik::{Options, Solver};
use std::fmt::Write as _;
use std::path::Path;

const ANGLE_NAMES: [[&str; 3]; 3] = [
    ["SC protraction", "SC elevation", "SC rotation"],
    ["AC internal rotation", "AC upward rotation", "AC tilt"],
    ["GH abduction", "GH flexion", "GH axial rotation"],
];

fn prediction_table(out: &mut String, predictions: &[Prediction]) {
    let _ = writeln!(
        out,
        "| method | SC mean / max (deg) | AC mean / max (deg) | GH mean / max (deg) |\n|---|---|---|---|"
    );
    for p in predictions {
        let _ = writeln!(
            out,
            "| {} | {:.3} / {:.3} | {:.3} / {:.3} | {:.3} / {:.3} |",
            p.name,
            p.mean_deg[0],
            p.max_deg[0],
            p.mean_deg[1],
            p.max_deg[1],
            p.mean_deg[2],
            p.max_deg[2]
        );
    }
}

/// The angle names of a reference curve's segment (Y-X'-Z'' of the clavicle
/// or the scapula in the thorax).
fn segment_angles(segment: Segment) -> [&'static str; 3] {
    match segment {
        Segment::Clavicle => ["protraction Y", "elevation X'", "axial rotation Z''"],
        Segment::Scapula => ["internal rotation Y", "upward rotation X'", "tilt Z''"],
    }
}

/// "Outside the data": outside.svg and its section of the report.
fn outside_the_data(folder: &Path, md: &mut String) -> std::io::Result<()> {
    let solver = Solver::new(Options::default()).expect("the shipped table");
    let comparisons = compare(&solver);
    let mut charts = Vec::new();
    for c in &comparisons {
        let curves = c.zone_curves(&solver);
        let names = segment_angles(c.curve.segment);
        let mut series = Vec::new();
        for k in 0..3 {
            let pick =
                |points: &[(f64, [f64; 3])]| points.iter().map(|(e, a)| (*e, a[k])).collect();
            series.push(Series {
                label: names[k].into(),
                colour: COLOURS[k],
                points: pick(&curves.library),
                markers: false,
                dashed: false,
            });
            series.push(Series {
                label: String::new(),
                colour: COLOURS[k],
                points: pick(&curves.held),
                markers: false,
                dashed: true,
            });
            series.push(Series {
                label: String::new(),
                colour: COLOURS[k],
                points: pick(&curves.study),
                markers: true,
                dashed: false,
            });
        }
        charts.push(Chart {
            title: format!(
                "{} {:?}, plane {}: {}",
                c.curve.study,
                c.curve.segment,
                c.curve.plane_deg,
                match c.zone {
                    Zone::Rest => "arm hanging",
                    Zone::Overhead => "arm overhead",
                }
            ),
            x_label: "humerothoracic elevation (deg)".into(),
            y_label: "angle (deg), anchored".into(),
            equal_aspect: false,
            series,
        });
    }
    std::fs::write(
        folder.join("outside.svg"),
        document(&charts, 2, 460.0, 320.0),
    )?;
    let _ = writeln!(
        md,
        "\n## Outside the data\n\n\
         ![Outside the data](outside.svg)\n\n\
         Where the table has no data (below {low} deg and above {high} deg of elevation) arm\n\
         mode's girdle is the extension's model (README, \"Arm mode\"). Here it meets two\n\
         independent studies' mean shoulders (`docs/report/reference_curves/`, validation data\n\
         only, not in the library): the scapula of Henninger et al. 2020 (biplane fluoroscopy) in\n\
         three planes and the clavicle of Sahara et al. 2006 (open MRI) in the frontal plane.\n\
         Their absolute orientations differ from the table's by 8-23 deg (landmarks, subjects),\n\
         so motion is compared: the library's curve is turned by the constant rotation that best\n\
         matches the study on its knots from the edge 10 deg into the table (`library * offset`),\n\
         and the RMS angle to the study is taken over every knot beyond the edge (the \"anchored\n\
         RMS\"). In the figure: the library (solid), the girdle held at its edge value (dashed),\n\
         the study (circles), each as Y-X'-Z'' angles after the same offset. Rates are the\n\
         least-squares slopes over the knots beyond the edge, degrees per degree of elevation\n\
         (Y, X', Z''):\n\n\
         | study | segment | plane | zone | knots | anchored RMS (deg) | held (deg) | rates, study | rates, library |\n\
         |---|---|---|---|---|---|---|---|---|",
        low = solver.table().elevations_deg()[0],
        high = solver.table().elevations_deg()[solver.table().elevations_deg().len() - 1],
    );
    let rates = |r: [f64; 3]| format!("{:+.3} / {:+.3} / {:+.3}", r[0], r[1], r[2]);
    for c in &comparisons {
        let _ = writeln!(
            md,
            "| {} | {:?} | {} | {:?} | {} | {:.2} | {:.2} | {} | {} |",
            c.curve.study,
            c.curve.segment,
            c.curve.plane_deg,
            c.zone,
            c.knots,
            c.library_rms_deg,
            c.held_rms_deg,
            rates(c.study_rates),
            rates(c.library_rates)
        );
    }
    let _ = writeln!(
        md,
        "\nThe model follows both studies more closely than holding the girdle still in every\n\
         row. What it does not follow is the scapula's internal rotation and tilt overhead:\n\
         in the frontal plane Henninger's scapula turns internally at {:+.2} deg/deg, where the\n\
         bone-pin table's last degrees and the model barely turn it, and it tilts anteriorly\n\
         where the table tilts it posteriorly. Fluoroscopy and bone-pin studies disagree in\n\
         sign there; the model continues the bone pins. Other studies (bone pins, CT, MRI) differ from these two by\n\
         as much as these differ from the model, so read a row's RMS as agreement within the\n\
         spread of measured shoulders, not as an error bar.\n",
        comparisons
            .iter()
            .find(|c| c.curve.segment == Segment::Scapula
                && c.curve.plane_deg == 0.0
                && c.zone == Zone::Overhead)
            .map_or(f64::NAN, |c| c.study_rates[0])
    );
    Ok(())
}

/// Writes figure13_elbow.svg, joint_angles.svg, rhythm.svg and REPORT.md into
/// `folder`; returns the Markdown.
pub fn write_report(folder: &Path) -> std::io::Result<String> {
    std::fs::create_dir_all(folder)?;
    let mut md = String::from(
        "# shoulder-ik validation report\n\n\
         Generated by `cargo run --release --manifest-path docs/report/Cargo.toml`; every number\n\
         below is computed by that run, and `cargo test --manifest-path docs/report/Cargo.toml`\n\
         checks that the claims still hold. Table: Ludewig et al. 2009 (`data/`).\n\n",
    );

    // The seed's Figure 13.
    let sweeps = protraction();
    let chart = Chart {
        title: "Elbow during protraction (elevation 90, plane 0 to 90), top view".into(),
        x_label: "lateral z (m)".into(),
        y_label: "anterior x (m)".into(),
        equal_aspect: true,
        series: sweeps
            .iter()
            .enumerate()
            .map(|(i, sweep)| Series {
                label: sweep.name.into(),
                colour: COLOURS[i],
                points: sweep.path.iter().map(|(_, p)| (p.z, p.x)).collect(),
                markers: false,
                dashed: i == 2,
            })
            .collect(),
    };
    let speed = Chart {
        title: "Elbow speed along the sweep".into(),
        x_label: "plane of elevation (deg)".into(),
        y_label: "speed (mm per deg of plane)".into(),
        equal_aspect: false,
        series: sweeps
            .iter()
            .enumerate()
            .map(|(i, sweep)| Series {
                label: sweep.name.into(),
                colour: COLOURS[i],
                points: sweep
                    .path
                    .windows(2)
                    .map(|w| {
                        (
                            (w[0].0 + w[1].0) / 2.0,
                            (w[1].1 - w[0].1).length() * 1000.0 / STEP_DEG,
                        )
                    })
                    .collect(),
                markers: false,
                dashed: i == 2,
            })
            .collect(),
    };
    std::fs::write(
        folder.join("figure13_elbow.svg"),
        document(&[chart, speed], 2, 520.0, 400.0),
    )?;
    let _ = writeln!(
        md,
        "## Arm protraction: the seed's Figure 13\n\n\
         ![Elbow paths](figure13_elbow.svg)\n\n\
         The elbow with the default segments (clavicle 15 cm, GH 4 cm below the AC joint,\n\
         humerus 30 cm; `docs/report/src/lib.rs`) while the plane of elevation sweeps from 0\n\
         to 90 deg at elevation 90. At the scapular-plane knot (40 deg):\n\n\
         | interpolation | kink of the path (deg) | speed after / before | integrated squared acceleration (m^2/rad^3, {STEP_DEG} deg steps) |\n|---|---|---|---|"
    );
    for sweep in &sweeps {
        let _ = writeln!(
            md,
            "| {} | {:.3} | {:.3} | {:.4} |",
            sweep.name, sweep.kink_deg, sweep.speed_ratio, sweep.squared_acceleration
        );
    }
    let best_acceleration = sweeps
        .iter()
        .min_by(|a, b| a.squared_acceleration.total_cmp(&b.squared_acceleration))
        .unwrap();
    let _ = writeln!(
        md,
        "\nPlainly: slerp kinks the path at the knot (by {:.1} deg); both squads do not. The seed's\n\
         squad changes speed at the knot by the spacing ratio 40/50 ({:.3}); the C1 squad keeps\n\
         it ({:.3}). The smallest integrated squared acceleration is {}'s.\n",
        sweeps[0].kink_deg, sweeps[1].speed_ratio, sweeps[2].speed_ratio, best_acceleration.name
    );

    // Joint-angle curves.
    let curves = angle_curves();
    let charts: Vec<Chart> = curves
        .iter()
        .map(|c| Chart {
            title: ANGLE_NAMES[c.joint.index()][c.angle].into(),
            x_label: "humerothoracic elevation (deg)".into(),
            y_label: "angle (deg)".into(),
            equal_aspect: false,
            series: c
                .planes
                .iter()
                .enumerate()
                .flat_map(|(i, (plane, curve, measured))| {
                    [
                        Series {
                            label: format!("plane {plane}"),
                            colour: COLOURS[i],
                            points: curve.clone(),
                            markers: false,
                            dashed: false,
                        },
                        Series {
                            label: String::new(),
                            colour: COLOURS[i],
                            points: measured.clone(),
                            markers: true,
                            dashed: false,
                        },
                    ]
                })
                .collect(),
        })
        .collect();
    std::fs::write(
        folder.join("joint_angles.svg"),
        document(&charts, 3, 400.0, 300.0),
    )?;
    let worst_node = curves.iter().map(|c| c.node_error_deg).fold(0.0, f64::max);
    let _ = writeln!(
        md,
        "## Joint angles over elevation\n\n\
         ![Joint angles](joint_angles.svg)\n\n\
         Each angle in the table's own sequence (SC and AC Y-X'-Z'', GH X-Z'-Y''), the seed's\n\
         squad (lines) over the measured points (circles) in the frontal (0), scapular (40)\n\
         and sagittal (90) planes. The curves pass through the measured points within\n\
         {worst_node:.1e} deg.\n"
    );

    // Cross-validation.
    let _ = writeln!(
        md,
        "## Cross-validation\n\n\
         **Every other elevation dropped**: the table keeps 30, 40, ..., 120 deg and predicts\n\
         the 27 held-out nodes at 35, 45, ..., 115 deg in all three planes (angle between the\n\
         predicted and the measured joint rotation):\n"
    );
    let by_elevation = cross_validation_elevations();
    prediction_table(&mut md, &by_elevation);
    let _ = writeln!(
        md,
        "\n**Scapular plane dropped**: predicted from the frontal and sagittal planes alone (19\n\
         nodes). With two planes the squads' end controls make every method slerp across\n\
         planes, so the rows differ only through the interpolation along elevation:\n"
    );
    let by_plane = cross_validation_scapular_plane();
    prediction_table(&mut md, &by_plane);
    let _ = writeln!(
        md,
        "\nThe measured scapular plane is not halfway between the other two: its error is what\n\
         any interpolation across planes costs where the table has no data.\n"
    );

    // Rhythm.
    let rhythms = rhythm();
    let charts: Vec<Chart> = rhythms
        .iter()
        .map(|r| Chart {
            title: format!("Plane {} deg", r.plane_deg),
            x_label: "humerothoracic elevation (deg)".into(),
            y_label: "angle (deg)".into(),
            equal_aspect: false,
            series: vec![
                Series {
                    label: "GH elevation".into(),
                    colour: COLOURS[0],
                    points: r.curve.iter().map(|&(e, gh, _)| (e, gh)).collect(),
                    markers: false,
                    dashed: false,
                },
                Series {
                    label: "ST upward rotation".into(),
                    colour: COLOURS[1],
                    points: r.curve.iter().map(|&(e, _, st)| (e, st)).collect(),
                    markers: false,
                    dashed: false,
                },
            ],
        })
        .collect();
    std::fs::write(
        folder.join("rhythm.svg"),
        document(&charts, 3, 400.0, 300.0),
    )?;
    let _ = writeln!(
        md,
        "## Scapulohumeral rhythm\n\n\
         ![Rhythm](rhythm.svg)\n\n\
         From the solver's output: GH elevation (the X' angle of the humerus in the scapula,\n\
         ISB Y-X'-Y'') and scapulothoracic upward rotation (the X' angle of SC*AC, Y-X'-Z'',\n\
         sign flipped) over humerothoracic elevation. GH elevation gained per degree of upward\n\
         rotation from 30 to 120 deg (the classic figure is about 2:1):\n\n\
         | plane (deg) | GH : ST |\n|---|---|"
    );
    for r in &rhythms {
        let _ = writeln!(md, "| {} | {:.2} : 1 |", r.plane_deg, r.ratio);
    }

    outside_the_data(folder, &mut md)?;

    let _ = writeln!(
        md,
        "\n## Arm mode over the sphere\n\n\
         ![Girdle map](girdle_map.svg)\n\n\
         The girdle of arm mode over every humerus direction, with the directions the data\n\
         covers outlined (README, \"Arm mode\"; `cargo run --release --example girdle_map`).\n"
    );
    std::fs::write(folder.join("REPORT.md"), &md)?;
    Ok(md)
}
