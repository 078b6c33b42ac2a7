//! Arbitrary bytes as a table: the parser must never panic, and whatever it
//! accepts must make a solver whose evaluations are finite unit quaternions.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shoulder_ik::{MotionTable, Options, Solver};

fuzz_target!(|data: &[u8]| {
    match MotionTable::parse_bytes(data) {
        Ok(table) => {
            // Building a solver fits the fast path and tabulates arm-mode
            // seeds (milliseconds): only for small accepted tables, and only
            // for one input length in 16, so that the parser is what runs fast.
            if table.planes_deg().len() * table.elevations_deg().len() <= 9 && data.len() % 16 == 0 {
                let solver = Solver::from_table(table, Options::default());
                let pose = solver.evaluate(75.0, 45.0).expect("finite input in clamp mode");
                for q in [pose.sc, pose.ac, pose.gh] {
                    assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-4);
                }
            }
        }
        Err(error) => assert!(error.line >= 1),
    }
});
