// SPDX-License-Identifier: MIT OR Apache-2.0
//! Arbitrary floats and options in paper mode: every call returns an error or
//! finite unit quaternions, and never panics.
#![no_main]

mod common;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if data.len() < 9 {
        return;
    }
    let solver = common::solver(data[0]);
    let elevation = f32::from_le_bytes([data[1], data[2], data[3], data[4]]);
    let plane = f32::from_le_bytes([data[5], data[6], data[7], data[8]]);
    for result in [
        solver.evaluate(elevation as f64, plane as f64),
        solver.evaluate_f64(elevation as f64, plane as f64).map(Into::into),
    ] {
        if let Ok(pose) = result {
            for q in [pose.sc, pose.ac, pose.gh] {
                assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-5);
            }
        }
    }
    let elevations: Vec<f32> = data[1..].chunks_exact(8).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    let planes: Vec<f32> = data[1..].chunks_exact(8).map(|c| f32::from_le_bytes([c[4], c[5], c[6], c[7]])).collect();
    let mut out = vec![solver.evaluate(60.0, 30.0).unwrap(); elevations.len()];
    let before = out.clone();
    if solver.evaluate_batch(&elevations, &planes, &mut out).is_err() {
        assert_eq!(out, before, "a failed batch wrote");
    }
});
