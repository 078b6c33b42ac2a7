// SPDX-License-Identifier: MIT OR Apache-2.0
//! Arm mode: exact arm, data-driven girdle, whole-sphere continuity, inputs, left side.

mod common;

use common::{other_tables, variant_table};
use glam::{DQuat, DVec3, Quat, Vec3};
use shoulder_ik::{
    angle_between, direction_angles_deg, direction_from_angles_deg, mirror_sagittal, EulerSequence,
    HUMERUS_AXIS,
};
use shoulder_ik::{Error, Interpolation, Joint, MotionTable, Options, OutOfRange, Side, Solver};

fn solver(interpolation: Interpolation) -> Solver {
    Solver::new(Options {
        interpolation,
        ..Options::default()
    })
    .unwrap()
}

/// Evenly spread unit directions (a Fibonacci sphere), both poles included.
fn sphere(count: usize) -> Vec<DVec3> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let mut directions: Vec<DVec3> = (0..count)
        .map(|i| {
            let y = 1.0 - 2.0 * (i as f64 + 0.5) / count as f64;
            let radius = (1.0 - y * y).sqrt();
            let angle = golden * i as f64;
            DVec3::new(radius * angle.cos(), y, radius * angle.sin())
        })
        .collect();
    directions.extend([
        DVec3::Y,
        DVec3::NEG_Y,
        DVec3::X,
        DVec3::NEG_X,
        DVec3::Z,
        DVec3::NEG_Z,
    ]);
    directions
}

/// Humerus orientations with every direction and a spread of axial rotations.
fn orientations(count: usize) -> Vec<DQuat> {
    sphere(count)
        .into_iter()
        .enumerate()
        .map(|(i, d)| {
            let swing = DQuat::from_rotation_arc(HUMERUS_AXIS, d);
            swing * DQuat::from_rotation_y((i as f64 * 2.399).sin() * 3.0)
        })
        .collect()
}

#[test]
fn the_arm_ends_exactly_where_asked() {
    let mut worst_arm: f64 = 0.0;
    let mut worst_direction: f64 = 0.0;
    let mut cases = 0;
    for method in Interpolation::ALL {
        let solver = solver(method);
        for humerus in orientations(1500) {
            let pose = solver.evaluate_arm(humerus.as_quat()).unwrap();
            let chain = (pose.sc * pose.ac * pose.gh).as_dquat();
            let error = angle_between(chain, humerus.as_quat().as_dquat());
            assert!(error <= 1e-6, "{method:?} {humerus:?}: {error}");
            worst_arm = worst_arm.max(error);

            let direction = humerus * HUMERUS_AXIS;
            let pose = solver.evaluate_direction(direction.as_vec3()).unwrap();
            let chain = (pose.sc * pose.ac * pose.gh).as_dquat();
            let axis = chain * HUMERUS_AXIS;
            let error = axis.angle_between(direction.as_vec3().as_dvec3().normalize());
            assert!(error <= 1e-6, "{method:?} {direction:?}: {error}");
            worst_direction = worst_direction.max(error);
            cases += 1;
        }
    }
    println!(
        "{cases} arms: chain vs requested orientation <= {worst_arm:.1e} rad, axis vs requested direction <= {worst_direction:.1e} rad"
    );
}

#[test]
fn each_node_chain_returns_the_node_girdle() {
    let table = MotionTable::embedded().unwrap();
    let mut worst: f64 = 0.0;
    for method in Interpolation::ALL {
        let solver = solver(method);
        for (plane_index, &plane) in table.planes_deg().iter().enumerate() {
            for (elevation_index, &elevation) in table.elevations_deg().iter().enumerate() {
                let node = Joint::ALL.map(|j| table.rotation(plane_index, elevation_index, j));
                let humerus = node[0] * node[1] * node[2];
                let pose = solver.evaluate_arm_f64(humerus).unwrap();
                for (joint, expected) in [(Joint::Sc, node[0]), (Joint::Ac, node[1])] {
                    let error = angle_between(pose.joint(joint), expected).to_degrees();
                    assert!(
                        error <= 0.05,
                        "{method:?} node ({elevation}, {plane}) {joint:?}: {error} deg"
                    );
                    worst = worst.max(error);
                }
                let posture = solver.arm_posture(humerus * HUMERUS_AXIS).unwrap();
                assert!(
                    posture.inside_table,
                    "{method:?} ({elevation}, {plane}): {posture:?}"
                );
                // The solver stores nodes in f32: a few 1e-6 deg of posture.
                assert!((posture.elevation_deg - elevation).abs() < 1e-4);
                assert!(
                    (posture.plane_deg - plane).abs() < 1e-4,
                    "{method:?} ({elevation}, {plane}): {posture:?}"
                );
            }
        }
    }
    println!("57 nodes x 3 methods: girdle within {worst:.1e} deg of the node's");
}

#[test]
fn inside_the_data_the_girdle_is_the_data_at_the_inverted_posture() {
    let mut tried = 0;
    let mut worst_residual: f64 = 0.0;
    for method in Interpolation::ALL {
        let solver = solver(method);
        for step in 0..300 {
            let elevation = 30.0 + (step as f64 * 0.618_034).fract() * 90.0;
            let plane = (step as f64 * 0.754_878).fract() * 90.0;
            let paper = solver.evaluate_f64(elevation, plane).unwrap();
            let humerus = paper.humerus_in_thorax();
            // A different axial rotation changes GH only, never the girdle.
            let humerus = humerus * DQuat::from_rotation_y(0.7);
            let pose = solver.evaluate_arm_f64(humerus).unwrap();
            // Arm mode inverts the fast path's surface, which is within the
            // fit tolerance of the exact method.
            assert!(angle_between(pose.sc, paper.sc) < Solver::FAST_PATH_TOLERANCE_RAD);
            assert!(angle_between(pose.ac, paper.ac) < Solver::FAST_PATH_TOLERANCE_RAD);
            // The nominal angles are not the humerus's own angles.
            let (chain_elevation, chain_plane) = direction_angles_deg(humerus * HUMERUS_AXIS);
            let posture = solver.arm_posture(humerus * HUMERUS_AXIS).unwrap();
            worst_residual = worst_residual.max(posture.residual_deg);
            assert!((posture.elevation_deg - elevation).abs() < 1e-4);
            assert!(
                (posture.plane_deg - plane).abs() < 1e-4,
                "{method:?} ({elevation}, {plane}): {posture:?}"
            );
            if step == 0 {
                println!(
                    "{method:?}: nominal ({elevation:.2}, {plane:.2}) has its humerus at ({chain_elevation:.2}, {chain_plane:.2})"
                );
            }
            tried += 1;
        }
    }
    assert_eq!(tried, 900);
    // The reference's Newton stops below 1e-10 deg of direction error (on
    // the exact f64 surface; the posture's 1e-4 above is the f32 nodes').
    println!("{tried} postures: direction residual <= {worst_residual:.1e} deg");
    assert!(worst_residual < 1e-9, "{worst_residual}");
}

#[test]
fn the_girdle_is_continuous_over_the_whole_sphere() {
    let step = 0.1f64.to_radians();
    for method in Interpolation::ALL {
        let solver = solver(method);
        let mut worst: f64 = 0.0;
        let mut worst_at = DVec3::ZERO;
        let mut pairs = 0;
        for (i, d) in sphere(12000).into_iter().enumerate() {
            // A neighbour 0.1 deg away in a direction that turns with i.
            let helper = if d.x.abs() < 0.9 { DVec3::X } else { DVec3::Z };
            let u = d.cross(helper).normalize();
            let v = d.cross(u);
            let angle = i as f64 * 2.399;
            let tangent = u * angle.cos() + v * angle.sin();
            let neighbour = (d * step.cos() + tangent * step.sin()).normalize();
            let a = solver.evaluate_direction_f64(d).unwrap();
            let b = solver.evaluate_direction_f64(neighbour).unwrap();
            for (qa, qb) in [(a.sc, b.sc), (a.ac, b.ac), (a.sc * a.ac, b.sc * b.ac)] {
                assert!(qa.is_finite() && qb.is_finite());
                let gap = angle_between(qa, qb).to_degrees();
                if gap > worst {
                    worst = gap;
                    worst_at = d;
                }
            }
            pairs += 1;
        }
        let (e, p) = direction_angles_deg(worst_at);
        println!(
            "{method:?}: {pairs} pairs 0.1 deg apart, largest girdle change {worst:.4} deg (at elevation {e:.1}, plane {p:.1})"
        );
        assert!(worst <= 0.3, "{method:?}: {worst} deg at {worst_at:?}");
    }
}

#[test]
fn hanging_and_overhead_arms_share_one_girdle_across_planes() {
    let solver = solver(Interpolation::SeedSquad);
    let model = &solver;
    for (elevation, expected) in [(0.0, model.rest_girdle()), (180.0, model.overhead_girdle())] {
        for plane in [-150.0, -30.0, 0.0, 40.0, 90.0, 135.0] {
            let d = direction_from_angles_deg(elevation, plane);
            let pose = solver.evaluate_direction_f64(d).unwrap();
            assert!(
                angle_between(pose.sc, expected[0]) < 1e-6,
                "{elevation} {plane}"
            );
            assert!(
                angle_between(pose.ac, expected[1]) < 1e-6,
                "{elevation} {plane}"
            );
        }
    }
    // The model's rest and overhead poses, as scapula-in-thorax angles (Y-X'-Z'').
    for (name, [sc, ac]) in [
        ("rest", model.rest_girdle()),
        ("overhead", model.overhead_girdle()),
    ] {
        let st = EulerSequence::YXZ.from_quat(sc * ac).map(f64::to_degrees);
        println!(
            "{name}: ST protraction {:.1}, upward rotation {:.1}, tilt {:.1} deg",
            st[0], -st[1], st[2]
        );
    }
    // Upward rotation of the scapula grows from rest through the data to overhead.
    let upward = |q: DQuat| -EulerSequence::YXZ.from_quat(q).map(f64::to_degrees)[1];
    let [sc, ac] = model.rest_girdle();
    let rest = upward(sc * ac);
    let data = solver.evaluate_f64(90.0, 40.0).unwrap();
    let middle = upward(data.sc * data.ac);
    let [sc, ac] = model.overhead_girdle();
    let overhead = upward(sc * ac);
    assert!(
        rest < middle && middle < overhead,
        "{rest} {middle} {overhead}"
    );
}

#[test]
fn reject_refuses_directions_outside_the_data() {
    let reject = Solver::new(Options {
        out_of_range: OutOfRange::Reject,
        ..Options::default()
    })
    .unwrap();
    let inside = reject.evaluate_f64(75.0, 40.0).unwrap().humerus_in_thorax();
    assert!(reject.evaluate_arm_f64(inside).is_ok());
    // The data's own humeri on the table's edges and corners are inside,
    // in f32 and f64, whichever side of the edge the answer's piece lies.
    for (elevation, plane) in [
        (30.0, 45.0),
        (120.0, 45.0),
        (60.0, 0.0),
        (60.0, 90.0),
        (30.0, 0.0),
        (120.0, 90.0),
        (30.0, 90.0),
        (120.0, 0.0),
    ] {
        let humerus = reject
            .evaluate_f64(elevation, plane)
            .unwrap()
            .humerus_in_thorax();
        assert!(
            reject.evaluate_arm_f64(humerus).is_ok(),
            "{elevation} {plane}"
        );
        assert!(
            reject.evaluate_arm(humerus.as_quat()).is_ok(),
            "{elevation} {plane}"
        );
        let batch = [humerus.as_quat(); 5];
        let mut out = [reject.evaluate_arm(humerus.as_quat()).unwrap(); 5];
        assert!(reject.evaluate_arm_batch(&batch, &mut out).is_ok());
    }
    for (elevation, plane) in [(5.0, 40.0), (170.0, 40.0), (90.0, 180.0), (90.0, -60.0)] {
        let d = direction_from_angles_deg(elevation, plane);
        assert!(matches!(
            reject.evaluate_direction_f64(d),
            Err(Error::OutsideData { .. })
        ));
    }
}

#[test]
fn inputs_are_normalised_or_rejected() {
    let solver = solver(Interpolation::SeedSquad);
    let humerus = solver.evaluate(80.0, 30.0).unwrap();
    let h = humerus.sc * humerus.ac * humerus.gh;
    let reference = solver.evaluate_arm(h).unwrap();
    for scale in [1e-30f32, 1e-3, 7.0, 1e30] {
        let pose = solver.evaluate_arm(h * scale).unwrap();
        for joint in Joint::ALL {
            assert!(
                angle_between(
                    pose.joint(joint).as_dquat(),
                    reference.joint(joint).as_dquat()
                ) < 1e-6
            );
        }
    }
    // Subnormal but not zero: still a direction.
    let tiny = Quat::from_xyzw(0.0, 0.0, 0.0, 1e-40);
    assert!(solver.evaluate_arm(tiny).is_ok());
    let d = Vec3::new(0.3, -0.2, 0.9);
    let reference = solver.evaluate_direction(d).unwrap();
    let large = solver.evaluate_direction(d * 1000.0).unwrap();
    assert!(angle_between(large.gh.as_dquat(), reference.gh.as_dquat()) < 1e-6);
    assert!(
        angle_between(
            solver.evaluate_direction(d * 1e-20).unwrap().ac.as_dquat(),
            reference.ac.as_dquat()
        ) < 1e-6
    );
    for bad in [
        Quat::from_xyzw(0.0, 0.0, 0.0, 0.0),
        Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0),
        Quat::from_xyzw(0.0, f32::INFINITY, 0.0, 1.0),
        Quat::from_xyzw(0.0, 0.0, f32::NEG_INFINITY, 1.0),
    ] {
        let error = solver.evaluate_arm(bad).unwrap_err();
        assert!(
            matches!(
                error,
                Error::ZeroLength { .. } | Error::NotFiniteInput { .. }
            ),
            "{error}"
        );
    }
    assert!(matches!(
        solver.evaluate_direction(Vec3::ZERO),
        Err(Error::ZeroLength { .. })
    ));
    assert!(matches!(
        solver.evaluate_direction(Vec3::new(f32::NAN, 1.0, 0.0)),
        Err(Error::NotFiniteInput { .. })
    ));
}

#[test]
fn left_side_mirrors_arm_mode() {
    for method in Interpolation::ALL {
        let right = solver(method);
        let left = Solver::new(Options {
            interpolation: method,
            side: Side::Left,
            ..Options::default()
        })
        .unwrap();
        for humerus in orientations(300) {
            let h = humerus.as_quat();
            let r = right.evaluate_arm(h).unwrap();
            let l = left.evaluate_arm(mirror_sagittal(h)).unwrap();
            for joint in Joint::ALL {
                let expected = mirror_sagittal(r.joint(joint)).as_dquat();
                assert!(angle_between(l.joint(joint).as_dquat(), expected) < 1e-6);
            }
            let d = (humerus * HUMERUS_AXIS).as_vec3();
            let r = right.evaluate_direction(d).unwrap();
            let l = left.evaluate_direction(Vec3::new(d.x, d.y, -d.z)).unwrap();
            for joint in Joint::ALL {
                let expected = mirror_sagittal(r.joint(joint)).as_dquat();
                assert!(angle_between(l.joint(joint).as_dquat(), expected) < 1e-6);
            }
        }
    }
}

/// The largest jump of the girdle's angular velocity along a path of directions
/// that crosses the data's knot lines, per degree of direction.
fn largest_velocity_jump(solver: &Solver) -> f64 {
    let h = 0.01;
    let mut worst: f64 = 0.0;
    // Sweep the chain plane at a fixed chain elevation, across the scapular knot line.
    for chain_elevation in [50.0, 77.0, 101.0] {
        let mut previous_velocity: Option<DVec3> = None;
        for step in 0..=400 {
            let plane = 15.0 + step as f64 * 0.125;
            let at = |p: f64| {
                let pose = solver
                    .evaluate_direction_f64(direction_from_angles_deg(chain_elevation, p))
                    .unwrap();
                pose.sc * pose.ac
            };
            let (a, b) = (at(plane - h), at(plane + h));
            let relative = a.conjugate() * b;
            let relative = if relative.w < 0.0 {
                -relative
            } else {
                relative
            };
            let velocity = relative.to_scaled_axis() / (2.0 * h);
            if let Some(previous) = previous_velocity {
                worst = worst.max((velocity - previous).length().to_degrees() / 0.125);
            }
            previous_velocity = Some(velocity);
        }
    }
    worst
}

#[test]
fn with_the_c1_squad_the_girdle_is_c1_inside_the_data() {
    let c1 = largest_velocity_jump(&solver(Interpolation::C1Squad));
    let slerp = largest_velocity_jump(&solver(Interpolation::Slerp));
    println!("largest change of girdle angular velocity between samples 0.125 deg apart: C1 squad {c1:.4}, slerp {slerp:.4} (deg/deg per deg)");
    assert!(c1 * 10.0 < slerp, "C1 {c1} vs slerp {slerp}");
}

/// Arm mode's girdle against the same inversion done exactly: the exact f64
/// paper method as the surface and full Newton steps to 1e-10 deg (an
/// `ArmModel` without seeds), over data-chain humeri and the whole sphere.
#[test]
fn arm_mode_is_within_1e5_rad_of_the_exact_inversion() {
    for method in Interpolation::ALL {
        let solver = solver(method);
        // Inside the table, and on its four edges (the edge nodes' own
        // answers lie on the edge, where the inversion must not leave it).
        let mut directions: Vec<DVec3> = (0..2000)
            .map(|step| {
                let mut elevation = 30.0 + (step as f64 * 0.618_034).fract() * 90.0;
                let mut plane = (step as f64 * 0.754_878).fract() * 90.0;
                match step % 10 {
                    0 => elevation = 30.0,
                    1 => elevation = 120.0,
                    2 => plane = 0.0,
                    3 => plane = 90.0,
                    _ => {}
                }
                solver
                    .evaluate_f64(elevation, plane)
                    .unwrap()
                    .humerus_in_thorax()
                    * HUMERUS_AXIS
            })
            .collect();
        let data_chains = directions.len();
        directions.extend(sphere(2000));
        let mut worst = [0.0f64; 2];
        let mut worst_f32: f64 = 0.0;
        for (index, d) in directions.iter().enumerate() {
            let reference = solver.evaluate_direction_exact(*d).unwrap();
            let pose = solver.evaluate_direction_f64(*d).unwrap();
            let error =
                angle_between(pose.sc, reference.sc).max(angle_between(pose.ac, reference.ac));
            let group = usize::from(index >= data_chains);
            worst[group] = worst[group].max(error);
            // The f32 calls (their own fast path, f32 from input to output).
            let pose = solver.evaluate_direction(d.as_vec3()).unwrap();
            let humerus = reference.sc * reference.ac * reference.gh;
            let arm = solver.evaluate_arm(humerus.as_quat()).unwrap();
            for (sc, ac) in [(pose.sc, pose.ac), (arm.sc, arm.ac)] {
                let error = angle_between(sc.as_dquat(), reference.sc)
                    .max(angle_between(ac.as_dquat(), reference.ac));
                worst_f32 = worst_f32.max(error);
            }
        }
        println!(
            "{method:?}: girdle vs exact inversion <= {:.1e} rad ({data_chains} data-chain directions), <= {:.1e} rad (2006 over the sphere); f32 calls <= {worst_f32:.1e} rad",
            worst[0], worst[1]
        );
        assert!(worst_f32 <= 1e-5, "{method:?}: f32 calls {worst_f32}");
        // Inside the data the fit tolerance bounds it; the limit everywhere.
        assert!(
            worst[0] <= Solver::FAST_PATH_TOLERANCE_RAD,
            "{method:?}: {}",
            worst[0]
        );
        assert!(worst[1] <= 1e-5, "{method:?}: {}", worst[1]);
    }
}

/// Arm mode on tables of other shapes than the shipped one (uneven knots,
/// two planes 90° apart, planes beyond the frontal and sagittal ones): the
/// chain is the input and the girdle is the exact inversion's.
#[test]
fn arm_mode_works_on_other_tables() {
    let tables = other_tables();
    for (name, text) in &tables {
        let table = MotionTable::parse(text).unwrap();
        for method in Interpolation::ALL {
            let solver = Solver::from_table_text(
                text,
                Options {
                    interpolation: method,
                    ..Options::default()
                },
            )
            .unwrap();
            let [low, high] = [
                table.elevations_deg()[0],
                table.elevations_deg()[table.elevations_deg().len() - 1],
            ];
            let [lowest, highest] = [
                table.planes_deg()[0],
                table.planes_deg()[table.planes_deg().len() - 1],
            ];
            let mut directions: Vec<DVec3> = (0..400)
                .map(|step| {
                    let elevation = low + (step as f64 * 0.618_034).fract() * (high - low);
                    let plane = lowest + (step as f64 * 0.754_878).fract() * (highest - lowest);
                    solver
                        .evaluate_f64(elevation, plane)
                        .unwrap()
                        .humerus_in_thorax()
                        * HUMERUS_AXIS
                })
                .collect();
            directions.extend(sphere(400));
            let (mut worst_girdle, mut worst_chain) = (0.0f64, 0.0f64);
            for d in &directions {
                let humerus = DQuat::from_rotation_arc(HUMERUS_AXIS, *d);
                let pose = solver.evaluate_arm_f64(humerus).unwrap();
                worst_chain = worst_chain.max(angle_between(pose.sc * pose.ac * pose.gh, humerus));
                let reference = solver.evaluate_direction_exact(*d).unwrap();
                worst_girdle = worst_girdle
                    .max(angle_between(pose.sc, reference.sc))
                    .max(angle_between(pose.ac, reference.ac));
            }
            println!(
                "{name}, {method:?}: {} directions, girdle vs exact inversion <= {worst_girdle:.1e} rad, chain vs input <= {worst_chain:.1e} rad",
                directions.len()
            );
            assert!(worst_girdle <= 1e-5, "{name} {method:?}: {worst_girdle}");
            assert!(worst_chain <= 1e-12, "{name} {method:?}: {worst_chain}");
        }
    }
}

/// The fit report's pieces tile the sphere's nominal angles (every
/// elevation, one turn of planes) without overlap, the table's own pieces
/// tile the table, and the report's counts and worst error are the
/// summary's; every fitted piece is within the fast path's tolerance. On
/// the shipped table and on one of another shape, for every interpolation.
#[test]
fn the_fit_report_tiles_the_sphere_and_agrees_with_the_summary() {
    let shifted = variant_table(|_, _| true, |p, e| (if p == 90.0 { 110.0 } else { p }, e));
    for text in [shoulder_ik::EMBEDDED_TABLE, shifted.as_str()] {
        let table = MotionTable::parse(text).unwrap();
        let (elevations, planes) = (table.elevations_deg(), table.planes_deg());
        let table_bounds = [
            [elevations[0], elevations[elevations.len() - 1]],
            [planes[0], planes[planes.len() - 1]],
        ];
        for method in Interpolation::ALL {
            let options = Options {
                interpolation: method,
                ..Options::default()
            };
            let solver = Solver::from_table_text(text, options).unwrap();
            let summary = solver.fast_path_report();
            let pieces = solver.arm_piece_reports();
            assert_eq!(pieces.len(), summary.arm_pieces);
            let unfitted = pieces.iter().filter(|p| p.fit.is_none()).count();
            assert_eq!(unfitted, summary.arm_exact_pieces);
            let worst = pieces
                .iter()
                .filter_map(|p| p.fit)
                .map(|f| f.girdle_error_rad)
                .fold(0.0, f64::max);
            assert_eq!(worst, summary.arm_worst_error_rad, "{method:?}");
            for fit in pieces.iter().filter_map(|p| p.fit) {
                assert!(fit.girdle_error_rad <= Solver::FAST_PATH_TOLERANCE_RAD);
                assert!(fit.twist_error_rad <= Solver::FAST_PATH_TOLERANCE_RAD);
                assert!(fit.coefficient_groups > 0);
            }
            let groups: usize = pieces
                .iter()
                .filter_map(|p| p.fit)
                .map(|f| f.coefficient_groups)
                .sum();
            assert!(16 * groups < solver.heap_bytes());
            // Areas: the pieces' sum to the sphere's rectangle of nominal
            // angles, the table's pieces' to the table.
            let area = |p: &&shoulder_ik::ArmPieceReport| {
                (p.elevation_deg[1] - p.elevation_deg[0]) * (p.plane_deg[1] - p.plane_deg[0])
            };
            let total: f64 = pieces.iter().map(|p| area(&p)).sum();
            assert!((total - 180.0 * 360.0).abs() < 1e-6, "{total}");
            let inside: Vec<_> = pieces.iter().filter(|p| p.inside_table).collect();
            let table_area = (table_bounds[0][1] - table_bounds[0][0])
                * (table_bounds[1][1] - table_bounds[1][0]);
            let inside_area: f64 = inside.iter().map(area).sum();
            assert!((inside_area - table_area).abs() < 1e-6, "{inside_area}");
            for piece in &pieces {
                assert_eq!(
                    piece.inside_table,
                    piece.band == "table" && piece.sector == "table"
                );
                if piece.inside_table {
                    for k in 0..2 {
                        assert!(piece.elevation_deg[k] >= table_bounds[0][0] - 1e-9);
                        assert!(piece.elevation_deg[k] <= table_bounds[0][1] + 1e-9);
                        assert!(piece.plane_deg[k] >= table_bounds[1][0] - 1e-9);
                        assert!(piece.plane_deg[k] <= table_bounds[1][1] + 1e-9);
                    }
                }
            }
            // No overlap: points off every boundary lie in exactly one piece.
            let start = pieces
                .iter()
                .map(|p| p.plane_deg[0])
                .fold(f64::INFINITY, f64::min);
            for a in 0..90 {
                for b in 0..120 {
                    let elevation = (a as f64 + 0.37) * 2.0;
                    let plane = start + (b as f64 + 0.41) * 3.0;
                    let holding = pieces
                        .iter()
                        .filter(|p| {
                            (p.elevation_deg[0]..p.elevation_deg[1]).contains(&elevation)
                                && (p.plane_deg[0]..p.plane_deg[1]).contains(&plane)
                        })
                        .count();
                    assert_eq!(holding, 1, "{method:?} at ({elevation}, {plane})");
                }
            }
        }
    }
}

/// The f64 calls take any finite non-zero quaternion, also where squaring
/// its components would overflow or underflow f64 (lengths 1e-250 and
/// 1e250, and a single subnormal component): the same pose as at unit
/// length, to f64's rounding of the normalisation (SC and AC are the f32
/// fast path's, unit to f32's rounding).
#[test]
fn f64_arm_calls_take_quaternions_beyond_squaring_range() {
    let solver = solver(Interpolation::SeedSquad);
    for (elevation, plane) in [(10.0, 0.0), (60.0, 40.0), (150.0, -30.0)] {
        let humerus = solver
            .evaluate_f64(elevation, plane)
            .unwrap()
            .humerus_in_thorax()
            * DQuat::from_rotation_y(0.4);
        let unit_pose = solver.evaluate_arm_f64(humerus).unwrap();
        for scale in [1e-250, 1e-160, 1e160, 1e250] {
            let pose = solver.evaluate_arm_f64(humerus * scale).unwrap();
            for (got, want) in [
                (pose.sc, unit_pose.sc),
                (pose.ac, unit_pose.ac),
                (pose.gh, unit_pose.gh),
            ] {
                assert!((got.length() - 1.0).abs() < 1e-6, "{scale}: {got:?}");
                assert!(angle_between(got, want) < 1e-9, "{scale}: {got:?} {want:?}");
            }
        }
    }
    // Only one component, subnormal: the humerus is a half turn about x.
    let half_turn = DQuat::from_xyzw(f64::from_bits(1), 0.0, 0.0, 0.0);
    let pose = solver.evaluate_arm_f64(half_turn).unwrap();
    let want = solver
        .evaluate_arm_f64(DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0))
        .unwrap();
    assert_eq!([pose.sc, pose.ac, pose.gh], [want.sc, want.ac, want.gh]);
    assert!(matches!(
        solver.evaluate_arm_f64(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)),
        Err(Error::ZeroLength { .. })
    ));
}

/// Directions of any length f32 normalises, next to straight up or down as
/// well as elsewhere: the pose is unit, its humerus points along the
/// direction, and it is the pose of the same direction at unit length
/// (within f32's rounding); a batch mixing lengths gives its single calls
/// bit for bit. (A fuzzed direction of length 5e-13 next to straight up once
/// gave a GH far from unit, when the swing took every direction as given.)
#[test]
fn direction_calls_are_the_same_at_every_length() {
    // (−3.66e-23, 5.16e-13, 2.86e-43, a subnormal), as the fuzzer gave it.
    let fuzzed = Vec3::new(
        f32::from_bits(0x9a31_0000),
        f32::from_bits(0x2b11_3e31),
        f32::from_bits(0x0000_00cc),
    );
    for side in [Side::Right, Side::Left] {
        let solver = Solver::new(Options {
            side,
            ..Options::default()
        })
        .unwrap();
        let mut directions = vec![fuzzed];
        for unit in [
            Vec3::new(1e-13, 1.0, 0.0),
            Vec3::new(-3e-7, 1.0, 2e-7),
            Vec3::new(1e-4, 1.0, -1e-4),
            Vec3::new(0.0, -1.0, 1e-9),
            Vec3::new(0.3, -0.5, 0.8),
            Vec3::new(-0.6, 0.1, -0.2),
        ] {
            for exponent in -15..=15 {
                directions.push(unit * 10f32.powi(exponent));
            }
        }
        for &direction in &directions {
            let pose = solver.evaluate_direction(direction).unwrap();
            for joint in Joint::ALL {
                let q = pose.joint(joint);
                assert!(
                    q.is_finite() && (q.length() - 1.0).abs() <= 1e-6,
                    "{direction:?} {q:?}"
                );
            }
            let axis = (pose.sc * pose.ac * pose.gh).as_dquat() * HUMERUS_AXIS;
            let wanted = direction.as_dvec3().normalize();
            assert!((axis - wanted).length() <= 1e-5, "{direction:?}");
            let at_unit_length = solver.evaluate_direction(direction.normalize()).unwrap();
            for joint in Joint::ALL {
                let error = angle_between(
                    pose.joint(joint).as_dquat(),
                    at_unit_length.joint(joint).as_dquat(),
                );
                assert!(error <= 1e-5, "{direction:?} {joint:?}: {error}");
            }
        }
        let identity = shoulder_ik::ShoulderPose {
            sc: Quat::IDENTITY,
            ac: Quat::IDENTITY,
            gh: Quat::IDENTITY,
        };
        let mut batch = vec![identity; directions.len()];
        solver
            .evaluate_direction_batch(&directions, &mut batch)
            .unwrap();
        for (direction, pose) in directions.iter().zip(&batch) {
            assert_eq!(
                *pose,
                solver.evaluate_direction(*direction).unwrap(),
                "{direction:?}"
            );
        }
    }
}
