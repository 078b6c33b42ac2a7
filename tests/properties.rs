//! Property tests: for any finite input every output quaternion is finite and
//! unit length within 1e-5, and clamp mode is continuous at the table's edges.

use glam::{Quat, Vec3};
use proptest::prelude::*;
use shoulder_ik::rotation::angle_between;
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
