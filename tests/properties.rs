// SPDX-License-Identifier: MIT OR Apache-2.0
//! Property tests: for any finite input every output quaternion is finite and
//! unit length within 1e-5, and clamp mode is continuous at the table's edges.

use glam::{Quat, Vec3};
use proptest::prelude::*;
use shoulder_ik::angle_between;
use shoulder_ik::{Interpolation, Joint, Options, OutOfRange, ShoulderPose, Side, Solver};
use std::sync::OnceLock;

fn solvers() -> &'static Vec<Solver> {
    static SOLVERS: OnceLock<Vec<Solver>> = OnceLock::new();
    SOLVERS.get_or_init(|| {
        let mut all = Vec::new();
        for interpolation in Interpolation::ALL {
            for side in [Side::Right, Side::Left] {
                all.push(
                    Solver::new(Options {
                        interpolation,
                        side,
                        out_of_range: OutOfRange::Clamp,
                    })
                    .unwrap(),
                );
            }
        }
        all
    })
}

fn assert_unit(pose: &ShoulderPose) {
    for joint in Joint::ALL {
        let q = pose.joint(joint);
        assert!(q.is_finite(), "{q:?}");
        assert!((q.length() - 1.0).abs() <= 1e-5, "{q:?}");
    }
}

/// Any finite f32, weighted toward the interesting magnitudes.
fn any_finite() -> impl Strategy<Value = f32> {
    prop_oneof![
        -200.0f32..200.0,
        proptest::num::f32::NORMAL | proptest::num::f32::SUBNORMAL | proptest::num::f32::ZERO,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn paper_mode_outputs_are_unit(which in 0usize..6, elevation in any_finite(), plane in any_finite()) {
        let solver = &solvers()[which];
        let pose = solver.evaluate(elevation as f64, plane as f64).unwrap();
        assert_unit(&pose);
        assert_unit(&solver.evaluate_f64(elevation as f64, plane as f64).unwrap().into());
    }

    #[test]
    fn arm_mode_outputs_are_unit_and_exact(
        which in 0usize..6,
        x in any_finite(), y in any_finite(), z in any_finite(), w in any_finite(),
    ) {
        let solver = &solvers()[which];
        let q = Quat::from_xyzw(x, y, z, w);
        prop_assume!(x != 0.0 || y != 0.0 || z != 0.0 || w != 0.0);
        let pose = solver.evaluate_arm(q).unwrap();
        assert_unit(&pose);
        let chain = (pose.sc * pose.ac * pose.gh).as_dquat();
        prop_assert!(angle_between(chain, q.as_dquat().normalize()) <= 2e-5);
        let pose = solver.evaluate_direction(Vec3::new(x, y, z));
        if x != 0.0 || y != 0.0 || z != 0.0 {
            assert_unit(&pose.unwrap());
        }
    }

    #[test]
    fn clamp_mode_is_continuous_at_the_edges(
        which in 0usize..6,
        along in 0.0f64..1.0,
        beyond in 0.0f64..1e-3,
        edge in 0usize..4,
    ) {
        let solver = &solvers()[which];
        // A point on one of the four edges of the table, and points just inside and outside.
        let (elevation, plane, inward) = match edge {
            0 => (30.0, 90.0 * along, (1.0, 0.0)),
            1 => (120.0, 90.0 * along, (-1.0, 0.0)),
            2 => (30.0 + 90.0 * along, 0.0, (0.0, 1.0)),
            _ => (30.0 + 90.0 * along, 90.0, (0.0, -1.0)),
        };
        let at = |step: f64| solver.evaluate_f64(elevation + inward.0 * step, plane + inward.1 * step).unwrap();
        let (on, inside, outside) = (at(0.0), at(beyond), at(-beyond));
        for joint in Joint::ALL {
            // Outside clamps to the edge itself; inside moves by at most a few times the step.
            prop_assert!(angle_between(outside.joint(joint), on.joint(joint)) <= 1e-12);
            prop_assert!(angle_between(inside.joint(joint), on.joint(joint)) <= 1e-5 + 0.05 * beyond);
        }
    }
}

/// A small valid table of arbitrary shape: 2–4 planes, 2–5 elevations,
/// random knots, random intrinsic sequences, and angles that are often
/// multiples of 90° so that neighbouring knots differ by half turns.
fn arbitrary_table() -> impl Strategy<Value = String> {
    let sequences = [
        "X-Y'-Z''", "X-Z'-Y''", "Y-X'-Z''", "Y-Z'-X''", "Z-X'-Y''", "Z-Y'-X''", "X-Y'-X''",
        "X-Z'-X''", "Y-X'-Y''", "Y-Z'-Y''", "Z-X'-Z''", "Z-Y'-Z''",
    ];
    let angle = prop_oneof![
        (-2i32..=2).prop_map(|k| f64::from(k) * 90.0),
        -180.0f64..180.0,
    ];
    (2usize..=4, 2usize..=5)
        .prop_flat_map(move |(planes, elevations)| {
            (
                proptest::collection::vec(1.0f64..120.0, planes),
                -90.0f64..90.0,
                proptest::collection::vec(0.5f64..60.0, elevations),
                0.0f64..60.0,
                proptest::collection::vec(0usize..12, 3),
                proptest::collection::vec(angle.clone(), planes * elevations * 9),
            )
        })
        .prop_map(move |(plane_steps, first_plane, elevation_steps, first_elevation, seq, angles)| {
            let mut planes = vec![first_plane];
            for step in &plane_steps[1..] {
                planes.push(planes[planes.len() - 1] + step);
            }
            let mut elevations = vec![first_elevation];
            for step in &elevation_steps[1..] {
                elevations.push(elevations[elevations.len() - 1] + step);
            }
            let span = planes[planes.len() - 1] - planes[0];
            let planes: Vec<f64> = planes.iter().map(|p| planes[0] + (p - planes[0]) * 300.0 / span.max(300.0)).collect();
            let top = elevations[elevations.len() - 1];
            // Scaled into 0..=180 (the rescaling can round the top a hair above 180).
            let elevations: Vec<f64> = elevations
                .iter()
                .map(|e| (e * 180.0 / top.max(180.0)).min(180.0))
                .collect();
            let mut text = format!(
                "shoulder-ik-table,1\nunit,deg\njoint,SC,{},a,b,c\njoint,AC,{},d,e,f\njoint,GH,{},g,h,i\n\
                 columns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i\n",
                sequences[seq[0]], sequences[seq[1]], sequences[seq[2]]
            );
            let mut values = angles.iter();
            for plane in &planes {
                for elevation in &elevations {
                    text.push_str(&format!("{plane},{elevation}"));
                    for _ in 0..9 {
                        text.push_str(&format!(",{}", values.next().unwrap()));
                    }
                    text.push('\n');
                }
            }
            text
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Solvers on arbitrary small tables give finite unit quaternions in
    /// every mode, and arm mode's chain is the requested humerus.
    #[test]
    fn every_mode_is_finite_on_arbitrary_tables(
        table in arbitrary_table(),
        interpolation in 0usize..3,
        left in any::<bool>(),
        inputs in proptest::collection::vec((-30.0f64..210.0, -200.0f64..200.0, -1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0), 12),
    ) {
        let solver = Solver::from_table_text(&table, Options {
            interpolation: Interpolation::ALL[interpolation],
            side: if left { Side::Left } else { Side::Right },
            out_of_range: OutOfRange::Clamp,
        });
        let solver = match solver {
            Ok(solver) => solver,
            Err(error) => panic!("{error}\n{table}"),
        };
        for (elevation, plane, x, y, z, w) in inputs {
            assert_unit(&solver.evaluate(elevation, plane).unwrap());
            assert_unit(&solver.evaluate_f64(elevation, plane).unwrap().into());
            if x != 0.0 || y != 0.0 || z != 0.0 {
                assert_unit(&solver.evaluate_direction(Vec3::new(x, y, z)).unwrap());
            }
            let q = Quat::from_xyzw(x, y, z, w);
            if q.length() > 1e-3 {
                let pose = solver.evaluate_arm(q).unwrap();
                assert_unit(&pose);
                let chain = (pose.sc * pose.ac * pose.gh).as_dquat();
                prop_assert!(angle_between(chain, q.as_dquat().normalize()) <= 2e-5);
            }
        }
    }
}
