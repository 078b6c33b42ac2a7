// SPDX-License-Identifier: MIT OR Apache-2.0
//! Arbitrary bind poses and frames in rig mode: every set of axes, with and
//! without a scapula bone, every interpolation, side and out-of-range rule,
//! and any floats (tame ones, which make valid rigs, or raw bit patterns:
//! NaN, infinite, subnormal, huge). `Rig::new` and every evaluation give an
//! error or finite unit rotations that put the upper arm exactly where the
//! frame asked; a batch gives its single calls bit for bit, or an error
//! when any of them is one.
#![no_main]

mod common;

use glam::{DQuat, Quat, Vec3};
use libfuzzer_sys::fuzz_target;
use shoulder_ik::axes::Axes;
use shoulder_ik::rig::{Bone, Rig, RigDescription, RigInput, RigOutput};
use shoulder_ik::angle_between;

/// The input's floats in order: tame ones (a 16-bit integer / 4096, within
/// ±8) or raw f32 bit patterns; zero past the end.
struct Floats<'a> {
    bytes: &'a [u8],
    raw: bool,
}

impl Floats<'_> {
    fn next(&mut self) -> f32 {
        let width = if self.raw { 4 } else { 2 };
        let Some((head, rest)) = self.bytes.split_at_checked(width) else {
            self.bytes = &[];
            return 0.0;
        };
        self.bytes = rest;
        if self.raw {
            f32::from_le_bytes([head[0], head[1], head[2], head[3]])
        } else {
            f32::from(i16::from_le_bytes([head[0], head[1]])) / 4096.0
        }
    }

    fn vec3(&mut self) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next())
    }

    fn quat(&mut self) -> Quat {
        Quat::from_xyzw(self.next(), self.next(), self.next(), self.next())
    }

    fn bone(&mut self) -> Bone {
        Bone {
            rotation: self.quat(),
            position: self.vec3(),
        }
    }
}

/// A rotation in f64, normalised: what the checks compare.
fn unit(q: Quat) -> DQuat {
    q.as_dquat().normalize()
}

/// Unit within f32's rounding of the outputs' products.
fn is_unit(q: Quat) -> bool {
    q.is_finite() && (q.length() - 1.0).abs() < 1e-5
}

/// What every successful evaluation must give.
fn check_output(rig: &Rig, input: &RigInput, output: &RigOutput) {
    if input.weight == 0.0 {
        // The animation's own clavicle, as given.
        assert_eq!(
            output.clavicle_local.to_array(),
            input.clavicle_local.to_array()
        );
    } else {
        assert!(is_unit(output.clavicle_local), "{input:?} {output:?}");
    }
    assert!(
        is_unit(output.scapula_local) && is_unit(output.upper_arm_local),
        "{input:?} {output:?}"
    );
    if !rig.has_scapula() {
        assert_eq!(output.scapula_local, Quat::IDENTITY);
    }
    // The upper arm's model rotation is the frame's, twist included.
    let chain: DQuat = unit(input.thorax)
        * unit(output.clavicle_local)
        * unit(output.scapula_local)
        * unit(output.upper_arm_local);
    let error = angle_between(chain, unit(input.upper_arm));
    assert!(error < 1e-4, "{error} {input:?} {output:?}");
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 2 {
        return;
    }
    let solver = common::solver(data[0]);
    let flags = data[1];
    let mut floats = Floats {
        bytes: &data[2..],
        raw: flags & 0x20 != 0,
    };
    let (up, forward) = (floats.vec3(), floats.vec3());
    let description = RigDescription {
        axes: Axes::ALL[usize::from(flags & 3)],
        up: (flags & 4 != 0).then_some(up),
        forward: (flags & 8 != 0).then_some(forward),
        thorax: floats.bone(),
        clavicle: floats.bone(),
        scapula: {
            let scapula = floats.bone();
            (flags & 0x10 != 0).then_some(scapula)
        },
        upper_arm: floats.bone(),
        elbow: floats.vec3(),
    };
    let Ok(rig) = Rig::new(solver, &description) else {
        return;
    };
    assert_eq!(rig.side(), solver.options().side);
    // The bind replays as its own locals.
    for local in [
        rig.bind_locals().clavicle_local,
        rig.bind_locals().upper_arm_local,
    ] {
        assert!(is_unit(local));
    }
    let inputs: Vec<RigInput> = (0..4)
        .map(|_| RigInput {
            thorax: floats.quat(),
            upper_arm: floats.quat(),
            clavicle_local: floats.quat(),
            weight: floats.next(),
        })
        .collect();
    let singles: Vec<_> = inputs.iter().map(|input| rig.evaluate(input)).collect();
    for (input, single) in inputs.iter().zip(&singles) {
        if let Ok(output) = single {
            check_output(&rig, input, output);
        }
    }
    // The reference path agrees where both answer (the fast path's girdle
    // is within 1e-5 rad of it), except in blends between an animated and a
    // data clavicle half a turn apart (quaternions perpendicular), where
    // the shorter way round is either way and f32 and f64 may choose apart.
    let blend_is_defined = |input: &RigInput| {
        input.weight == 0.0
            || input.weight == 1.0
            || rig
                .evaluate(&RigInput {
                    weight: 1.0,
                    ..*input
                })
                .is_ok_and(|data| {
                    unit(data.clavicle_local)
                        .dot(unit(input.clavicle_local))
                        .abs()
                        > 1e-3
                })
    };
    if let (Ok(fast), Ok(exact)) = (&singles[0], rig.evaluate_exact(&inputs[0])) {
        check_output(&rig, &inputs[0], &exact);
        if blend_is_defined(&inputs[0]) {
            for (f, e) in [
                (fast.clavicle_local, exact.clavicle_local),
                (fast.scapula_local, exact.scapula_local),
                (fast.upper_arm_local, exact.upper_arm_local),
            ] {
                assert!(angle_between(unit(f), unit(e)) < 1e-4, "{fast:?} {exact:?}");
            }
        }
    }
    let mut batch = vec![rig.bind_locals(); inputs.len()];
    match rig.evaluate_batch(&inputs, &mut batch) {
        Ok(()) => {
            for (single, batched) in singles.iter().zip(&batch) {
                assert_eq!(single.as_ref().ok(), Some(batched));
            }
        }
        Err(_) => assert!(singles.iter().any(Result::is_err)),
    }
});
