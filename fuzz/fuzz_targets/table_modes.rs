// SPDX-License-Identifier: MIT OR Apache-2.0
//! Solvers built on arbitrary small valid tables (2–3 planes, 2–4
//! elevations, any knots, sequences and angles, half turns included), then
//! every mode evaluated on them: finite unit quaternions, or an error.
#![no_main]

use glam::{Quat, Vec3};
use libfuzzer_sys::fuzz_target;
use shoulder_ik::{Interpolation, OutOfRange, Options, Side, Solver};

const SEQUENCES: [&str; 12] = [
    "X-Y'-Z''", "X-Z'-Y''", "Y-X'-Z''", "Y-Z'-X''", "Z-X'-Y''", "Z-Y'-X''", "X-Y'-X''", "X-Z'-X''",
    "Y-X'-Y''", "Y-Z'-Y''", "Z-X'-Z''", "Z-Y'-Z''",
];

/// Reads the input a byte at a time, 0 past its end.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        let (first, rest) = self.0.split_first().map_or((0, &[][..]), |(f, r)| (*f, r));
        self.0 = rest;
        first
    }
    /// An angle: often a multiple of 45°, otherwise any of 256 steps.
    fn angle(&mut self) -> f64 {
        let b = self.byte();
        if b < 128 {
            f64::from(b % 9) * 45.0 - 180.0
        } else {
            f64::from(b) * 1.41 - 180.0
        }
    }
    fn unit(&mut self) -> f32 {
        f32::from(self.byte()) / 127.5 - 1.0
    }
}

fn assert_unit(q: Quat) {
    assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-4, "{q:?}");
}

fuzz_target!(|data: &[u8]| {
    let mut input = Bytes(data);
    let planes = 2 + usize::from(input.byte() % 2);
    let elevations = 2 + usize::from(input.byte() % 3);
    let mut text = String::from("shoulder-ik-table,1\nunit,deg\n");
    for (joint, names) in [("SC", "a,b,c"), ("AC", "d,e,f"), ("GH", "g,h,i")] {
        let sequence = SEQUENCES[usize::from(input.byte()) % 12];
        text.push_str(&format!("joint,{joint},{sequence},{names}\n"));
    }
    text.push_str("columns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i\n");
    let plane_step = 1.0 + f64::from(input.byte());
    let elevation_step = 0.5 + f64::from(input.byte()) / 4.0;
    let first_elevation = f64::from(input.byte()) / 4.0;
    for p in 0..planes {
        for e in 0..elevations {
            let plane = -60.0 + p as f64 * plane_step;
            let elevation = (first_elevation + e as f64 * elevation_step).min(180.0 - (elevations - e) as f64 * 1e-3);
            text.push_str(&format!("{plane},{elevation}"));
            for _ in 0..9 {
                text.push_str(&format!(",{}", input.angle()));
            }
            text.push('\n');
        }
    }
    let options = Options {
        interpolation: Interpolation::ALL[usize::from(input.byte()) % 3],
        side: if input.byte() % 2 == 0 { Side::Right } else { Side::Left },
        out_of_range: if input.byte() % 2 == 0 { OutOfRange::Clamp } else { OutOfRange::Reject },
    };
    let Ok(solver) = Solver::from_table_text(&text, options) else {
        return;
    };
    for _ in 0..4 {
        let (elevation, plane) = (f64::from(input.byte()) - 40.0, f64::from(input.byte()) * 1.5 - 100.0);
        for pose in [solver.evaluate(elevation, plane).ok(), solver.evaluate_f64(elevation, plane).ok().map(Into::into)]
            .into_iter()
            .flatten()
        {
            [pose.sc, pose.ac, pose.gh].into_iter().for_each(assert_unit);
        }
        let q = Quat::from_xyzw(input.unit(), input.unit(), input.unit(), input.unit());
        if let Ok(pose) = solver.evaluate_arm(q) {
            [pose.sc, pose.ac, pose.gh].into_iter().for_each(assert_unit);
            let chain = (pose.sc * pose.ac * pose.gh).as_dquat();
            assert!(shoulder_ik::angle_between(chain, q.as_dquat().normalize()) < 1e-4);
        }
        if let Ok(pose) = solver.evaluate_direction(Vec3::new(q.x, q.y, q.z)) {
            [pose.sc, pose.ac, pose.gh].into_iter().for_each(assert_unit);
        }
    }
});
