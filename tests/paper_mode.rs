// SPDX-License-Identifier: MIT OR Apache-2.0
//! Paper mode against the table and the golden values of docs/conventions.md.

use glam::{DQuat, Quat};
use shoulder_ik::{
    angle_between, Error, EulerSequence, Interpolation, Joint, MotionTable, Options, OutOfRange,
    Side, Solver,
};

fn solver(interpolation: Interpolation) -> Solver {
    Solver::new(Options {
        interpolation,
        ..Options::default()
    })
    .expect("embedded table")
}

#[test]
fn embedded_table_is_the_ludewig_grid() {
    let table = MotionTable::embedded().unwrap();
    assert_eq!(table.planes_deg(), &[0.0, 40.0, 90.0]);
    let elevations: Vec<f64> = (0..19).map(|i| 30.0 + 5.0 * i as f64).collect();
    assert_eq!(table.elevations_deg(), elevations.as_slice());
    assert_eq!(table.sequence(Joint::Sc), EulerSequence::YXZ);
    assert_eq!(table.sequence(Joint::Ac), EulerSequence::YXZ);
    assert_eq!(table.sequence(Joint::Gh), EulerSequence::XZY);
}

#[test]
fn every_node_is_reproduced_by_every_interpolation() {
    let table = MotionTable::embedded().unwrap();
    let mut worst: f64 = 0.0;
    let mut nodes = 0;
    for method in Interpolation::ALL {
        let solver = solver(method);
        for (plane_index, &plane) in table.planes_deg().iter().enumerate() {
            for (elevation_index, &elevation) in table.elevations_deg().iter().enumerate() {
                let pose = solver.evaluate(elevation, plane).unwrap();
                for joint in Joint::ALL {
                    let expected = table.rotation(plane_index, elevation_index, joint);
                    let error = angle_between(pose.joint(joint).as_dquat(), expected);
                    assert!(
                        error <= 1e-5,
                        "{method:?} {joint:?} at ({elevation}, {plane}): {error} rad"
                    );
                    worst = worst.max(error);
                }
                nodes += 1;
            }
        }
    }
    assert_eq!(nodes, 3 * 57);
    println!("worst node error over 57 nodes x 3 joints x 3 methods: {worst:.2e} rad");
}

#[test]
fn golden_values_at_scapular_90() {
    let golden = [
        (Joint::Sc, [-0.1646, -0.2536, 0.0891, 0.9490]),
        (Joint::Ac, [-0.0816, 0.5227, 0.1148, 0.8408]),
        (Joint::Gh, [-0.3938, -0.3938, 0.2582, 0.7894]),
    ];
    let pose = solver(Interpolation::SeedSquad)
        .evaluate(90.0, 40.0)
        .unwrap();
    for (joint, expected) in golden {
        let q = pose.joint(joint);
        let q = if q.w < 0.0 { -q } else { q };
        for (got, want) in q.to_array().iter().zip(expected) {
            assert!(
                (*got as f64 - want).abs() <= 1e-4,
                "{joint:?}: {q:?} vs {expected:?}"
            );
        }
    }
}

#[test]
fn figure_10_example_selects_the_right_cells() {
    let solver = solver(Interpolation::SeedSquad);
    let (elevation, plane) = solver.locate(33.0, 50.0).unwrap();
    let elevations = solver.table().elevations_deg();
    let planes = solver.table().planes_deg();
    assert_eq!(
        (elevations[elevation.index], elevations[elevation.index + 1]),
        (30.0, 35.0)
    );
    assert_eq!((planes[plane.index], planes[plane.index + 1]), (40.0, 90.0));
    assert!((elevation.t - 3.0 / 5.0).abs() < 1e-12);
    assert!((plane.t - 10.0 / 50.0).abs() < 1e-12);
}

/// The seed method's pieces written out literally from docs/conventions.md
/// ("Paper mode: the seed method"), independently of the library's own.
mod literal {
    use glam::{DQuat, DVec3};

    /// The cell of `value` among ascending knots and the weight in it.
    pub fn locate(knots: &[f64], value: f64) -> (usize, f64) {
        let value = value.clamp(knots[0], knots[knots.len() - 1]);
        let index = (0..knots.len() - 1)
            .rfind(|&i| knots[i] <= value)
            .unwrap_or(0)
            .min(knots.len() - 2);
        (
            index,
            (value - knots[index]) / (knots[index + 1] - knots[index]),
        )
    }

    pub fn slerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
        let cos = a.dot(b).clamp(-1.0, 1.0);
        let angle = cos.acos();
        if angle < 1e-9 {
            return a;
        }
        (a * (((1.0 - t) * angle).sin() / angle.sin()) + b * ((t * angle).sin() / angle.sin()))
            .normalize()
    }

    pub fn log(q: DQuat) -> DVec3 {
        let v = DVec3::new(q.x, q.y, q.z);
        let s = v.length();
        if s < 1e-12 {
            v
        } else {
            v * (s.atan2(q.w) / s)
        }
    }

    pub fn exp(v: DVec3) -> DQuat {
        let a = v.length();
        if a < 1e-12 {
            return DQuat::from_xyzw(v.x, v.y, v.z, 1.0).normalize();
        }
        let s = a.sin() / a;
        DQuat::from_xyzw(v.x * s, v.y * s, v.z * s, a.cos())
    }

    /// Shoemake's control `s_i = q_i exp(-(log(q_i⁻¹ q_i+1) + log(q_i⁻¹ q_i−1))/4)`.
    pub fn control(previous: DQuat, q: DQuat, next: DQuat) -> DQuat {
        let inverse = q.conjugate();
        q * exp(-(log(inverse * next) + log(inverse * previous)) / 4.0)
    }

    pub fn squad(q0: DQuat, q1: DQuat, s0: DQuat, s1: DQuat, t: f64) -> DQuat {
        slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2.0 * t * (1.0 - t))
    }
}

/// The seed method written out literally from docs/conventions.md for one
/// input: the solver must agree with it.
fn reference_seed_squad(table: &MotionTable, elevation: f64, plane: f64) -> [DQuat; 3] {
    use literal::{control, locate, squad};
    let elevation_cell = locate(table.elevations_deg(), elevation);
    let plane_cell = locate(table.planes_deg(), plane);
    let align = |reference: DQuat, q: DQuat| if reference.dot(q) < 0.0 { -q } else { q };
    let controls = |sequence: &[DQuat], k: usize| {
        if k == 0 || k + 1 == sequence.len() {
            return sequence[k];
        }
        control(sequence[k - 1], sequence[k], sequence[k + 1])
    };
    let squad_in = |sequence: &[DQuat], index: usize, t: f64| {
        squad(
            sequence[index],
            sequence[index + 1],
            controls(sequence, index),
            controls(sequence, index + 1),
            t,
        )
    };
    Joint::ALL.map(|joint| {
        let columns: Vec<DQuat> = (0..table.planes_deg().len())
            .map(|plane_index| {
                let mut column: Vec<DQuat> = (0..table.elevations_deg().len())
                    .map(|e| table.rotation(plane_index, e, joint))
                    .collect();
                for e in 1..column.len() {
                    column[e] = align(column[e - 1], column[e]);
                }
                squad_in(&column, elevation_cell.0, elevation_cell.1)
            })
            .collect();
        let mut aligned = columns.clone();
        for p in 1..aligned.len() {
            aligned[p] = align(aligned[p - 1], aligned[p]);
        }
        squad_in(&aligned, plane_cell.0, plane_cell.1)
    })
}

#[test]
fn solver_matches_a_literal_implementation_of_the_seed_method() {
    let table = MotionTable::embedded().unwrap();
    let solver = solver(Interpolation::SeedSquad);
    let mut tried = 0;
    let mut worst: f64 = 0.0;
    for step in 0..400 {
        let elevation = 30.0 + (step as f64 * 0.6180339887).fract() * 90.0;
        let plane = (step as f64 * 0.7548776662).fract() * 90.0;
        let pose = solver.evaluate_f64(elevation, plane).unwrap();
        let expected = reference_seed_squad(&table, elevation, plane);
        for joint in Joint::ALL {
            let error = angle_between(pose.joint(joint), expected[joint.index()]);
            worst = worst.max(error);
            assert!(error < 1e-6, "({elevation}, {plane}) {joint:?}: {error}");
        }
        tried += 1;
    }
    // The Figure 10 point itself.
    let pose = solver.evaluate_f64(33.0, 50.0).unwrap();
    let expected = reference_seed_squad(&table, 33.0, 50.0);
    for joint in Joint::ALL {
        assert!(angle_between(pose.joint(joint), expected[joint.index()]) < 1e-6);
    }
    println!("{tried} random inputs, worst difference {worst:.2e} rad");
}

#[test]
fn slerp_mode_is_slerp_of_slerps() {
    use literal::slerp;
    let table = MotionTable::embedded().unwrap();
    let solver = solver(Interpolation::Slerp);
    let pose = solver.evaluate_f64(33.0, 50.0).unwrap();
    for joint in Joint::ALL {
        let column = |p| {
            let a = table.rotation(p, 0, joint);
            let b = table.rotation(p, 1, joint);
            slerp(a, if a.dot(b) < 0.0 { -b } else { b }, 0.6)
        };
        let (start, end) = (column(1), column(2));
        let end = if start.dot(end) < 0.0 { -end } else { end };
        let expected = slerp(start, end, 0.2);
        assert!(angle_between(pose.joint(joint), expected) < 1e-6);
    }
}

#[test]
fn continuity_at_every_knot() {
    let table = MotionTable::embedded().unwrap();
    let step = 1e-4;
    let mut checked = 0;
    for method in Interpolation::ALL {
        let solver = solver(method);
        let mut worst: f64 = 0.0;
        let mut check = |a: (f64, f64), b: (f64, f64)| {
            let pa = solver.evaluate_f64(a.0, a.1).unwrap();
            let pb = solver.evaluate_f64(b.0, b.1).unwrap();
            for joint in Joint::ALL {
                let gap = angle_between(pa.joint(joint), pb.joint(joint));
                assert!(gap <= 1e-5, "{method:?} {joint:?} {a:?} vs {b:?}: {gap}");
                worst = worst.max(gap);
            }
            checked += 1;
        };
        let elevations = table.elevations_deg();
        let planes = table.planes_deg();
        for &elevation in &elevations[1..elevations.len() - 1] {
            for plane in [0.0, 17.0, 40.0, 63.0, 90.0] {
                check((elevation - step, plane), (elevation + step, plane));
            }
        }
        for &plane in &planes[1..planes.len() - 1] {
            for elevation in [30.0, 33.0, 57.5, 90.0, 118.0, 120.0] {
                check((elevation, plane - step), (elevation, plane + step));
            }
        }
        println!("{method:?}: largest gap across a knot {worst:.2e} rad");
    }
    assert_eq!(checked, 3 * (17 * 5 + 6));
}

#[test]
fn the_chain_elevates_the_humerus_as_labelled() {
    let table = MotionTable::embedded().unwrap();
    let solver = solver(Interpolation::SeedSquad);
    let mut worst: f64 = 0.0;
    for &plane in table.planes_deg() {
        for &elevation in table.elevations_deg() {
            let humerus = solver
                .evaluate_f64(elevation, plane)
                .unwrap()
                .humerus_in_thorax();
            let [_, middle, _] = EulerSequence::YXY.from_quat(humerus);
            let chain_elevation = middle.to_degrees().abs();
            let error = chain_elevation - elevation;
            assert!(
                error.abs() <= 1.5,
                "({elevation}, {plane}): chain elevation {chain_elevation}"
            );
            worst = worst.max(error.abs());
        }
    }
    println!("chain elevation vs nominal, worst over 57 nodes: {worst:.2} deg");
}

#[test]
fn left_side_mirrors_every_quaternion() {
    let right = Solver::new(Options::default()).unwrap();
    let left = Solver::new(Options {
        side: Side::Left,
        ..Options::default()
    })
    .unwrap();
    for (elevation, plane) in [(33.0, 50.0), (90.0, 40.0), (120.0, 0.0), (47.3, 88.0)] {
        let r = right.evaluate(elevation, plane).unwrap();
        let l = left.evaluate(elevation, plane).unwrap();
        for joint in Joint::ALL {
            let (r, l) = (r.joint(joint), l.joint(joint));
            assert_eq!(l, Quat::from_xyzw(-r.x, -r.y, r.z, r.w));
        }
    }
}

#[test]
fn outside_the_table_clamps_or_rejects() {
    let clamp = Solver::new(Options::default()).unwrap();
    let reject = Solver::new(Options {
        out_of_range: OutOfRange::Reject,
        ..Options::default()
    })
    .unwrap();
    let cases = [
        ((10.0, 40.0), (30.0, 40.0)),
        ((150.0, 40.0), (120.0, 40.0)),
        ((60.0, -30.0), (60.0, 0.0)),
        ((60.0, 200.0), (60.0, 90.0)),
        ((-1e30, 1e30), (30.0, 90.0)),
    ];
    for (outside, edge) in cases {
        assert_eq!(
            clamp.evaluate(outside.0, outside.1).unwrap(),
            clamp.evaluate(edge.0, edge.1).unwrap()
        );
        assert!(matches!(
            reject.evaluate(outside.0, outside.1),
            Err(Error::OutOfRange { .. })
        ));
        assert!(reject.evaluate(edge.0, edge.1).is_ok());
    }
    for solver in [&clamp, &reject] {
        for (elevation, plane) in [
            (f64::NAN, 40.0),
            (60.0, f64::NAN),
            (f64::INFINITY, 40.0),
            (60.0, f64::NEG_INFINITY),
        ] {
            assert!(matches!(
                solver.evaluate(elevation, plane),
                Err(Error::NotFinite { .. })
            ));
        }
    }
}

#[test]
fn solver_is_send_and_sync() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Solver>();
}

/// The shipped table holds exactly the published figures of the raw CSVs
/// (data/README.md), when `SIK_LUDEWIG_RAW_DIR` names a folder of them.
#[test]
fn shipped_table_equals_the_raw_measurements() {
    let Some(folder) = std::env::var_os("SIK_LUDEWIG_RAW_DIR").map(std::path::PathBuf::from) else {
        println!("skipped: SIK_LUDEWIG_RAW_DIR is not set");
        return;
    };
    let table = MotionTable::embedded().unwrap();
    let columns = [
        (Joint::Sc, ["SC_protraction", "SC_elevation", "SC_rotation"]),
        (
            Joint::Ac,
            ["AC_protraction", "AC_medRotation", "AC_antRotation"],
        ),
        (Joint::Gh, ["GH_abduction", "GH_flexion", "GH_rotation"]),
    ];
    let mut compared = 0;
    for (plane_index, plane_name) in ["Frontal", "Scapular", "Sagittal"].iter().enumerate() {
        for (joint, names) in columns {
            for (angle, name) in names.iter().enumerate() {
                let path = folder.join(format!("{name}_elevation{plane_name}.csv"));
                let text = std::fs::read_to_string(&path).unwrap();
                let rows: Vec<(f64, f64)> = text
                    .trim_start_matches('\u{feff}')
                    .lines()
                    .filter(|l| !l.trim().is_empty())
                    .map(|l| {
                        let (e, v) = l.trim().split_once(',').unwrap();
                        (e.parse().unwrap(), v.parse().unwrap())
                    })
                    .collect();
                assert_eq!(rows.len(), 19, "{}", path.display());
                for (elevation_index, (elevation, value)) in rows.into_iter().enumerate() {
                    assert_eq!(table.elevations_deg()[elevation_index], elevation);
                    let stored = table.angles_rad(plane_index, elevation_index, joint)[angle];
                    assert!((stored - value.to_radians()).abs() < 1e-15);
                    compared += 1;
                }
            }
        }
    }
    assert_eq!(compared, 57 * 9);
}
