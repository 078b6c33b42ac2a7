// SPDX-License-Identifier: MIT OR Apache-2.0
//! Arbitrary quaternions and directions in arm mode (non-unit, zero, NaN,
//! subnormal, huge), on every interpolation, side and out-of-range rule:
//! errors or finite unit results whose chain is the input.
#![no_main]

mod common;

use glam::{Quat, Vec3};
use libfuzzer_sys::fuzz_target;

fn float(bytes: &[u8]) -> f32 {
    f32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]])
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 17 {
        return;
    }
    let solver = common::solver(data[0]);
    let q = Quat::from_xyzw(float(&data[1..]), float(&data[5..]), float(&data[9..]), float(&data[13..]));
    if let Ok(pose) = solver.evaluate_arm(q) {
        for p in [pose.sc, pose.ac, pose.gh] {
            assert!(p.is_finite() && (p.length() - 1.0).abs() < 1e-5);
        }
        let requested = q.as_dquat().normalize();
        let chain = (pose.sc * pose.ac * pose.gh).as_dquat();
        assert!(shoulder_ik::angle_between(chain, requested) < 1e-4);
    }
    let d = Vec3::new(float(&data[1..]), float(&data[5..]), float(&data[9..]));
    if let Ok(pose) = solver.evaluate_direction(d) {
        for p in [pose.sc, pose.ac, pose.gh] {
            assert!(p.is_finite() && (p.length() - 1.0).abs() < 1e-5);
        }
    }
});
