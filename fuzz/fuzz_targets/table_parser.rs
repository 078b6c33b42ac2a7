// SPDX-License-Identifier: MIT OR Apache-2.0
//! Arbitrary bytes as a table: the parser never panics, every rejection
//! names a line, and whatever it accepts is a complete, ascending grid.
//! (Building solvers from accepted tables is exercised by the mutation test
//! in tests/table_format.rs: it takes milliseconds each, too slow to fuzz.)
#![no_main]

use libfuzzer_sys::fuzz_target;
use shoulder_ik::{Joint, MotionTable};

fuzz_target!(|data: &[u8]| {
    match MotionTable::parse_bytes(data) {
        Ok(table) => {
            let (planes, elevations) = (table.planes_deg(), table.elevations_deg());
            assert!(planes.len() >= 2 && elevations.len() >= 2);
            assert!(planes.windows(2).all(|w| w[0] < w[1]));
            assert!(elevations.windows(2).all(|w| w[0] < w[1]));
            for p in 0..planes.len() {
                for e in 0..elevations.len() {
                    for joint in Joint::ALL {
                        let q = table.rotation(p, e, joint);
                        assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-9);
                    }
                }
            }
        }
        Err(error) => assert!(error.line >= 1 && !error.to_string().is_empty()),
    }
});
