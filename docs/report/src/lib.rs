// SPDX-License-Identifier: MIT OR Apache-2.0
//! The validation report of shoulder-ik: the analyses behind docs/REPORT.md
//! and its figures. `cargo run --release --manifest-path docs/report/Cargo.toml`
//! writes them; `cargo test --manifest-path docs/report/Cargo.toml` checks
//! that the numbers the report states still hold.

pub mod outside;
pub mod svg;

use glam::{DQuat, DVec3};
use shoulder_ik::{
    angle_between, EulerSequence, Interpolation, Joint, MotionTable, Options, ShoulderPoseF64,
    Solver,
};

/// Default segment geometry for the elbow paths (metres, ISB frames), the
/// same rounded adult dimensions as the C++ viewer (cpp_example/skeleton.hpp):
/// clavicle 15 cm, GH 4 cm below the AC joint, humerus 30 cm.
pub const SC_IN_THORAX: DVec3 = DVec3::new(0.0, 0.005, 0.025);
pub const AC_IN_CLAVICLE: DVec3 = DVec3::new(0.0, 0.0, 0.15);
pub const GH_IN_SCAPULA: DVec3 = DVec3::new(-0.005, -0.04, 0.005);
pub const ELBOW_IN_HUMERUS: DVec3 = DVec3::new(0.0, -0.30, 0.0);

pub const METHODS: [(Interpolation, &str); 3] = [
    (Interpolation::Slerp, "slerp"),
    (Interpolation::SeedSquad, "seed squad"),
    (Interpolation::C1Squad, "C1 squad"),
];

fn solver(interpolation: Interpolation) -> Solver {
    Solver::new(Options {
        interpolation,
        ..Options::default()
    })
    .expect("embedded table")
}

/// The elbow in thorax coordinates for a pose.
pub fn elbow(pose: &ShoulderPoseF64) -> DVec3 {
    let ac = SC_IN_THORAX + pose.sc * AC_IN_CLAVICLE;
    let gh = ac + (pose.sc * pose.ac) * GH_IN_SCAPULA;
    gh + (pose.sc * pose.ac * pose.gh) * ELBOW_IN_HUMERUS
}

/// The seed's Figure 13 for one interpolation: the elbow during protraction.
pub struct Protraction {
    pub name: &'static str,
    /// (plane deg, elbow position) every `STEP_DEG`.
    pub path: Vec<(f64, DVec3)>,
    /// Angle (deg) between the path's directions just before and after the scapular plane.
    pub kink_deg: f64,
    /// Speed just after the scapular plane over speed just before.
    pub speed_ratio: f64,
    /// Sum of |second difference / step²|² × step over the sweep (m² per rad³).
    pub squared_acceleration: f64,
}

/// Sampling step of the protraction sweep (degrees of plane).
pub const STEP_DEG: f64 = 0.25;

pub fn protraction() -> Vec<Protraction> {
    METHODS
        .iter()
        .map(|&(method, name)| {
            let solver = solver(method);
            let at = |plane: f64| elbow(&solver.evaluate_f64(90.0, plane).unwrap());
            let steps = (90.0 / STEP_DEG) as usize;
            let path: Vec<(f64, DVec3)> = (0..=steps)
                .map(|k| {
                    let plane = k as f64 * STEP_DEG;
                    (plane, at(plane))
                })
                .collect();
            // One-sided second-order derivatives at the knot, step 0.01 deg.
            let h = 0.01;
            let after = (at(40.0 + h) * 4.0 - at(40.0 + 2.0 * h) - at(40.0) * 3.0) / (2.0 * h);
            let before = (at(40.0) * 3.0 - at(40.0 - h) * 4.0 + at(40.0 - 2.0 * h)) / (2.0 * h);
            let step_rad = STEP_DEG.to_radians();
            let squared_acceleration = path
                .windows(3)
                .map(|w| {
                    let a = (w[2].1 - w[1].1 * 2.0 + w[0].1) / (step_rad * step_rad);
                    a.length_squared() * step_rad
                })
                .sum();
            Protraction {
                name,
                path,
                kink_deg: before.angle_between(after).to_degrees(),
                speed_ratio: after.length() / before.length(),
                squared_acceleration,
            }
        })
        .collect()
}

/// A cross-validation result: angular errors (deg) of the held-out nodes, per joint.
pub struct Prediction {
    pub name: &'static str,
    /// Mean and largest error per joint (SC, AC, GH), degrees.
    pub mean_deg: [f64; 3],
    pub max_deg: [f64; 3],
}

/// The table's text with only the given plane and elevation indices.
fn subset_table(table: &MotionTable, planes: &[usize], elevations: &[usize]) -> String {
    let mut text = String::from("shoulder-ik-table,1\nunit,rad\n");
    for joint in Joint::ALL {
        let name = joint.name();
        text.push_str(&format!(
            "joint,{name},{},{name}1,{name}2,{name}3\n",
            table.sequence(joint)
        ));
    }
    text.push_str("columns,plane_deg,elevation_deg,SC1,SC2,SC3,AC1,AC2,AC3,GH1,GH2,GH3\n");
    for &p in planes {
        for &e in elevations {
            let mut row = format!("{},{}", table.planes_deg()[p], table.elevations_deg()[e]);
            for joint in Joint::ALL {
                for angle in table.angles_rad(p, e, joint) {
                    row.push_str(&format!(",{angle:.17e}"));
                }
            }
            text.push_str(&row);
            text.push('\n');
        }
    }
    text
}

/// Linear interpolation of the Euler angles themselves (the naive baseline).
fn linear_euler(table: &MotionTable, elevation: f64, plane: f64, joint: Joint) -> DQuat {
    let cell = |knots: &[f64], v: f64| shoulder_ik::Cell::locate(knots, v);
    let (e, p) = (
        cell(table.elevations_deg(), elevation),
        cell(table.planes_deg(), plane),
    );
    let angle = |pi: usize, ei: usize| table.angles_rad(pi, ei, joint);
    let mut angles = [0.0; 3];
    for (k, value) in angles.iter_mut().enumerate() {
        let a00 = angle(p.index, e.index)[k];
        let a01 = angle(p.index, e.index + 1)[k];
        let a10 = angle(p.index + 1, e.index)[k];
        let a11 = angle(p.index + 1, e.index + 1)[k];
        *value =
            (a00 * (1.0 - e.t) + a01 * e.t) * (1.0 - p.t) + (a10 * (1.0 - e.t) + a11 * e.t) * p.t;
    }
    table.sequence(joint).to_quat(angles)
}

fn predict(table: &MotionTable, reduced: &str, held_out: &[(usize, usize)]) -> Vec<Prediction> {
    let reduced_table = MotionTable::parse(reduced).expect("a valid reduced table");
    let mut results = Vec::new();
    let mut record = |name: &'static str, predict: &dyn Fn(f64, f64, Joint) -> DQuat| {
        let mut sum = [0.0; 3];
        let mut max: [f64; 3] = [0.0; 3];
        for &(p, e) in held_out {
            let (plane, elevation) = (table.planes_deg()[p], table.elevations_deg()[e]);
            for joint in Joint::ALL {
                let error = angle_between(
                    predict(elevation, plane, joint),
                    table.rotation(p, e, joint),
                )
                .to_degrees();
                sum[joint.index()] += error;
                max[joint.index()] = max[joint.index()].max(error);
            }
        }
        results.push(Prediction {
            name,
            mean_deg: sum.map(|s| s / held_out.len() as f64),
            max_deg: max,
        });
    };
    for &(method, name) in &[METHODS[1], METHODS[2], METHODS[0]] {
        let solver = Solver::from_table_text(
            reduced,
            Options {
                interpolation: method,
                ..Options::default()
            },
        )
        .unwrap();
        record(name, &|e, p, joint| {
            solver.evaluate_f64(e, p).unwrap().joint(joint)
        });
    }
    record("linear Euler angles", &|e, p, joint| {
        linear_euler(&reduced_table, e, p, joint)
    });
    results
}

/// Every other elevation dropped (keep 30, 40, …, 120; predict 35, 45, …, 115).
pub fn cross_validation_elevations() -> Vec<Prediction> {
    let table = MotionTable::embedded().unwrap();
    let planes: Vec<usize> = (0..table.planes_deg().len()).collect();
    let kept: Vec<usize> = (0..table.elevations_deg().len()).step_by(2).collect();
    let held_out: Vec<(usize, usize)> = planes
        .iter()
        .flat_map(|&p| {
            (1..table.elevations_deg().len())
                .step_by(2)
                .map(move |e| (p, e))
        })
        .collect();
    predict(&table, &subset_table(&table, &planes, &kept), &held_out)
}

/// The scapular plane dropped and predicted from the frontal and sagittal ones.
pub fn cross_validation_scapular_plane() -> Vec<Prediction> {
    let table = MotionTable::embedded().unwrap();
    let elevations: Vec<usize> = (0..table.elevations_deg().len()).collect();
    let held_out: Vec<(usize, usize)> = elevations.iter().map(|&e| (1, e)).collect();
    predict(
        &table,
        &subset_table(&table, &[0, 2], &elevations),
        &held_out,
    )
}

/// The scapulohumeral rhythm in one plane, from the solver's output.
pub struct Rhythm {
    pub plane_deg: f64,
    /// (humerothoracic elevation, GH elevation, ST upward rotation), degrees.
    pub curve: Vec<(f64, f64, f64)>,
    /// GH elevation gained per degree of ST upward rotation from 30 to 120.
    pub ratio: f64,
}

pub fn rhythm() -> Vec<Rhythm> {
    let solver = solver(Interpolation::SeedSquad);
    solver
        .table()
        .planes_deg()
        .iter()
        .map(|&plane| {
            let curve: Vec<(f64, f64, f64)> = (0..=180)
                .map(|k| {
                    let elevation = 30.0 + k as f64 * 0.5;
                    let pose = solver.evaluate_f64(elevation, plane).unwrap();
                    // GH elevation: the X' angle of the humerus in the scapula (ISB Y-X'-Y'').
                    let gh = EulerSequence::YXY.from_quat(pose.gh)[1].to_degrees().abs();
                    // ST upward rotation: minus the X' angle of the scapula in the thorax (Y-X'-Z'').
                    let st = -EulerSequence::YXZ.from_quat(pose.sc * pose.ac)[1].to_degrees();
                    (elevation, gh, st)
                })
                .collect();
            let (first, last) = (curve[0], curve[curve.len() - 1]);
            Rhythm {
                plane_deg: plane,
                ratio: (last.1 - first.1) / (last.2 - first.2),
                curve,
            }
        })
        .collect()
}

/// One plane's curve of one angle: (plane, interpolated points, measured points).
pub type PlaneCurve = (f64, Vec<(f64, f64)>, Vec<(f64, f64)>);

/// Each joint angle over elevation in each plane: interpolated curves (seed
/// squad) and the measured points, in the table's sequences.
pub struct AngleCurves {
    pub joint: Joint,
    pub angle: usize,
    /// Per plane.
    pub planes: Vec<PlaneCurve>,
    /// Largest difference (deg) between the curve and the measured points at the knots.
    pub node_error_deg: f64,
}

pub fn angle_curves() -> Vec<AngleCurves> {
    let solver = solver(Interpolation::SeedSquad);
    let table = solver.table();
    let mut result = Vec::new();
    for joint in Joint::ALL {
        for angle in 0..3 {
            let mut planes = Vec::new();
            let mut node_error_deg: f64 = 0.0;
            for (p, &plane) in table.planes_deg().iter().enumerate() {
                let curve: Vec<(f64, f64)> = (0..=180)
                    .map(|k| {
                        let elevation = 30.0 + k as f64 * 0.5;
                        let pose = solver.evaluate(elevation, plane).unwrap();
                        (
                            elevation,
                            solver.joint_angles_deg(&pose)[joint.index()][angle],
                        )
                    })
                    .collect();
                let measured: Vec<(f64, f64)> = table
                    .elevations_deg()
                    .iter()
                    .enumerate()
                    .map(|(e, &elevation)| {
                        (elevation, table.angles_rad(p, e, joint)[angle].to_degrees())
                    })
                    .collect();
                for &(elevation, value) in &measured {
                    let on_curve = curve
                        .iter()
                        .find(|(x, _)| (*x - elevation).abs() < 1e-9)
                        .map(|(_, y)| *y)
                        .unwrap();
                    node_error_deg = node_error_deg.max((on_curve - value).abs());
                }
                planes.push((plane, curve, measured));
            }
            result.push(AngleCurves {
                joint,
                angle,
                planes,
                node_error_deg,
            });
        }
    }
    result
}

pub mod write;
