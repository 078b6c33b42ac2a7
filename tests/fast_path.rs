// SPDX-License-Identifier: MIT OR Apache-2.0
//! The fast path (per-cell polynomials) against the exact f64 method, the
//! batch calls against the single ones, and the solver's memory.

use glam::{DQuat, DVec3, Quat, Vec3};
use shoulder_ik::{
    angle_between, Error, Interpolation, Joint, Options, OutOfRange, ShoulderPose, Side, Solver,
    HUMERUS_AXIS,
};

fn solver(interpolation: Interpolation, side: Side) -> Solver {
    Solver::new(Options {
        interpolation,
        side,
        ..Options::default()
    })
    .unwrap()
}

#[test]
fn fast_path_is_within_1e5_rad_of_the_exact_method() {
    for method in Interpolation::ALL {
        for side in [Side::Right, Side::Left] {
            let solver = solver(method, side);
            assert_eq!(solver.fast_path_report().paper_exact_cells, 0, "{method:?}");
            let mut worst: f64 = 0.0;
            let mut count = 0;
            for a in 0..=180 {
                for b in 0..=90 {
                    // A grid a little finer than the knots, with offsets inside cells.
                    let elevation = 30.0 + a as f64 * 0.5 + 0.123 * ((a * 7 + b) % 3) as f64;
                    let plane = b as f64 + 0.377 * ((a + b * 5) % 3) as f64;
                    let fast = solver.evaluate(elevation, plane).unwrap();
                    let exact = solver.evaluate_f64(elevation, plane).unwrap();
                    for joint in Joint::ALL {
                        let error = angle_between(fast.joint(joint).as_dquat(), exact.joint(joint));
                        worst = worst.max(error);
                    }
                    count += 1;
                }
            }
            assert!(worst <= 1e-5, "{method:?} {side:?}: {worst}");
            println!("{method:?} {side:?}: {count} inputs, fast vs f64 <= {worst:.2e} rad");
        }
    }
}

#[test]
fn a_solver_fits_in_256_kib() {
    let solver = solver(Interpolation::SeedSquad, Side::Right);
    let bytes = std::mem::size_of::<Solver>() + solver.heap_bytes();
    println!("solver: {bytes} bytes");
    assert!(bytes <= 256 * 1024, "{bytes}");
}

fn inputs(count: usize) -> (Vec<f32>, Vec<f32>) {
    let elevations = (0..count)
        .map(|i| 20.0 + (i as f32 * 0.618).fract() * 110.0)
        .collect();
    let planes = (0..count)
        .map(|i| -10.0 + (i as f32 * 0.755).fract() * 110.0)
        .collect();
    (elevations, planes)
}

#[test]
fn batch_equals_single_calls() {
    for method in Interpolation::ALL {
        let solver = solver(method, Side::Right);
        let (elevations, planes) = inputs(1000);
        let mut out = vec![
            ShoulderPose {
                sc: Quat::IDENTITY,
                ac: Quat::IDENTITY,
                gh: Quat::IDENTITY
            };
            1000
        ];
        solver
            .evaluate_batch(&elevations, &planes, &mut out)
            .unwrap();
        for i in 0..1000 {
            let single = solver
                .evaluate(elevations[i] as f64, planes[i] as f64)
                .unwrap();
            for joint in Joint::ALL {
                let error = angle_between(
                    out[i].joint(joint).as_dquat(),
                    single.joint(joint).as_dquat(),
                );
                assert!(error <= 1e-6);
            }
            assert_eq!(out[i], single);
        }
        // A count that leaves one over (batches go four at a time), scaled
        // humeri, and one whose scale f32 cannot square (the f64 path, in a
        // group of four).
        let humeri: Vec<Quat> = (0..301)
            .map(|i| {
                let d = DVec3::new(
                    (i as f64 * 0.7).sin(),
                    (i as f64 * 0.3).cos(),
                    (i as f64 * 1.1).sin(),
                );
                let q = (DQuat::from_rotation_arc(HUMERUS_AXIS, d.normalize())
                    * DQuat::from_rotation_y(i as f64))
                .as_quat();
                match i {
                    100 => q * 1e-21,
                    _ if i % 7 == 0 => q * 3.0,
                    _ => q,
                }
            })
            .collect();
        for side in Side::ALL {
            let solver = self::solver(method, side);
            let mut arm_out = out[..301].to_vec();
            solver.evaluate_arm_batch(&humeri, &mut arm_out).unwrap();
            for (h, pose) in humeri.iter().zip(&arm_out) {
                assert_eq!(*pose, solver.evaluate_arm(*h).unwrap());
            }
            // Their directions, the scales as they are (the 1e-21 one
            // squares to zero in f32: the f64 path within a group of four).
            let directions: Vec<Vec3> = humeri.iter().map(|h| *h * Vec3::NEG_Y).collect();
            let mut direction_out = out[..301].to_vec();
            solver
                .evaluate_direction_batch(&directions, &mut direction_out)
                .unwrap();
            for (d, pose) in directions.iter().zip(&direction_out) {
                assert_eq!(*pose, solver.evaluate_direction(*d).unwrap());
            }
        }
    }
}

#[test]
fn a_bad_element_fails_the_whole_batch_and_writes_nothing() {
    let solver = solver(Interpolation::SeedSquad, Side::Right);
    let (mut elevations, planes) = inputs(50);
    elevations[37] = f32::NAN;
    let sentinel = ShoulderPose {
        sc: Quat::from_xyzw(9.0, 9.0, 9.0, 9.0),
        ac: Quat::IDENTITY,
        gh: Quat::IDENTITY,
    };
    let mut out = vec![sentinel; 50];
    match solver.evaluate_batch(&elevations, &planes, &mut out) {
        Err(Error::Batch { index, error }) => {
            assert_eq!(index, 37);
            assert!(matches!(*error, Error::NotFinite { .. }));
        }
        other => panic!("{other:?}"),
    }
    assert!(out.iter().all(|pose| *pose == sentinel));
    assert!(matches!(
        solver.evaluate_batch(&elevations[..3], &planes, &mut out),
        Err(Error::BatchLengths { .. })
    ));

    let reject = Solver::new(Options {
        out_of_range: OutOfRange::Reject,
        ..Options::default()
    })
    .unwrap();
    let (elevations, mut planes) = inputs(20);
    let elevations: Vec<f32> = elevations.iter().map(|e| e.clamp(30.0, 120.0)).collect();
    planes.iter_mut().for_each(|p| *p = p.clamp(0.0, 90.0));
    planes[5] = 95.0;
    let mut out = vec![sentinel; 20];
    assert!(matches!(
        reject.evaluate_batch(&elevations, &planes, &mut out),
        Err(Error::Batch { index: 5, .. })
    ));
    assert!(out.iter().all(|pose| *pose == sentinel));

    let mut humeri = vec![Quat::IDENTITY; 10];
    humeri[4] = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
    let mut out = vec![sentinel; 10];
    assert!(matches!(
        solver.evaluate_arm_batch(&humeri, &mut out),
        Err(Error::Batch { index: 4, .. })
    ));
    assert!(out.iter().all(|pose| *pose == sentinel));
    // Hanging arms lie outside the data: a rejecting solver refuses the batch.
    let mut out = vec![sentinel; 10];
    humeri[4] = Quat::IDENTITY;
    assert!(matches!(
        reject.evaluate_arm_batch(&humeri, &mut out),
        Err(Error::Batch { index: 0, .. })
    ));
    assert!(out.iter().all(|pose| *pose == sentinel));

    // The same for directions: a zero one, a NaN one, and hanging arms for
    // a rejecting solver; and mismatched lengths.
    let mut directions = vec![Vec3::new(0.3, -0.9, 0.2); 10];
    for (bad, expected_index) in [(Vec3::ZERO, 6), (Vec3::new(0.1, f32::NAN, 0.0), 6)] {
        directions[6] = bad;
        let mut out = vec![sentinel; 10];
        match solver.evaluate_direction_batch(&directions, &mut out) {
            Err(Error::Batch { index, .. }) => assert_eq!(index, expected_index),
            other => panic!("{other:?}"),
        }
        assert!(out.iter().all(|pose| *pose == sentinel));
    }
    directions[6] = Vec3::NEG_Y;
    let mut out = vec![sentinel; 10];
    assert!(matches!(
        reject.evaluate_direction_batch(&directions, &mut out),
        Err(Error::Batch { index: 0, .. })
    ));
    assert!(out.iter().all(|pose| *pose == sentinel));
    assert!(matches!(
        solver.evaluate_direction_batch(&directions[..3], &mut out),
        Err(Error::BatchLengths { .. })
    ));
}

/// check_arm (what a batch checks first) accepts exactly the humeri that
/// evaluate_arm accepts, and names the same fault: NaN and infinities in
/// each component, zero, and lengths f32 cannot square (tiny, huge,
/// subnormal), which are valid.
#[test]
fn the_batch_check_agrees_with_the_single_call() {
    let solver = solver(Interpolation::SeedSquad, Side::Right);
    let base = Quat::from_xyzw(0.1, -0.7, 0.2, 0.67);
    let mut cases = vec![
        base,
        base * 1e-21,
        base * 1e20,
        Quat::from_xyzw(f32::MAX, 0.0, f32::MAX, 0.0),
        Quat::from_xyzw(1e-40, 0.0, 0.0, 3e-41),
        Quat::from_xyzw(0.0, 0.0, 0.0, 0.0),
        Quat::from_xyzw(-0.0, 0.0, -0.0, 0.0),
    ];
    for k in 0..4 {
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            let mut components = base.to_array();
            components[k] = bad;
            cases.push(Quat::from_array(components));
        }
    }
    let mut failures = 0;
    for &q in &cases {
        let (checked, evaluated) = (solver.check_arm(q), solver.evaluate_arm(q));
        assert_eq!(checked.is_ok(), evaluated.is_ok(), "{q:?}");
        if let (Err(a), Err(b)) = (checked, evaluated) {
            assert_eq!(a, b, "{q:?}");
            failures += 1;
        }
    }
    assert_eq!(failures, 14);
    // check_direction and evaluate_direction alike, on the quaternions'
    // first three components as directions (zero, tiny, huge, subnormal,
    // NaN and infinities; the w-only faults give valid directions).
    let mut failures = 0;
    for q in cases {
        let d = Vec3::new(q.x, q.y, q.z);
        let (checked, evaluated) = (solver.check_direction(d), solver.evaluate_direction(d));
        assert_eq!(checked.is_ok(), evaluated.is_ok(), "{d:?}");
        if let (Err(a), Err(b)) = (checked, evaluated) {
            assert_eq!(a, b, "{d:?}");
            failures += 1;
        }
    }
    assert_eq!(failures, 11);
}

/// A table with huge rotations inside each cell: the polynomials cannot fit
/// them to the tolerance, so those cells are evaluated exactly, and the fast
/// path still agrees with the exact method everywhere.
#[test]
fn cells_the_polynomials_cannot_fit_are_evaluated_exactly() {
    let mut text = String::from(
        "shoulder-ik-table,1\nunit,deg\njoint,SC,Y-X'-Z'',a,b,c\njoint,AC,Y-X'-Z'',d,e,f\n\
         joint,GH,X-Z'-Y'',g,h,i\ncolumns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i\n",
    );
    for (plane, sign) in [(0, 1.0), (170, -1.0)] {
        for (k, elevation) in [10, 100, 170].into_iter().enumerate() {
            let a = sign * 80.0 * k as f64;
            text.push_str(&format!(
                "{plane},{elevation},{a},{},{},{},{},{a},{},{a},{}\n",
                -a / 2.0,
                a / 3.0,
                -a,
                a / 4.0,
                a * 0.9,
                -a / 5.0
            ));
        }
    }
    let solver = Solver::from_table_text(&text, Options::default()).unwrap();
    let fast = solver.fast_path_report();
    assert!(
        fast.paper_exact_cells > 0,
        "worst fit {}",
        fast.paper_worst_error_rad
    );
    let mut worst: f64 = 0.0;
    for a in 0..=40 {
        for b in 0..=40 {
            let (elevation, plane) = (10.0 + 4.0 * a as f64, 170.0 * b as f64 / 40.0);
            let quick = solver.evaluate(elevation, plane).unwrap();
            let exact = solver.evaluate_f64(elevation, plane).unwrap();
            for joint in Joint::ALL {
                worst = worst.max(angle_between(
                    quick.joint(joint).as_dquat(),
                    exact.joint(joint),
                ));
            }
        }
    }
    assert!(worst <= 1e-5, "{worst}");
    println!(
        "{} of 4 cells exact (worst fit {:.1e} rad); fast vs f64 <= {worst:.1e} rad",
        fast.paper_exact_cells, fast.paper_worst_error_rad
    );
}
