// SPDX-License-Identifier: MIT OR Apache-2.0
//! Tables whose joints turn by exactly half a turn between neighbouring
//! knots: every mode stays finite (the hardening issue's reproducer).
use glam::{DVec3, Quat};
use shoulder_ik::{Interpolation, Options, Solver};

const HALF_TURNS: &str = "shoulder-ik-table,1\nunit,deg\n\
joint,SC,Y-X'-Z'',a,b,c\njoint,AC,X-Z'-Y'',d,e,f\njoint,GH,X-Z'-Y'',g,h,i\n\
columns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i\n\
0,30,0,0,0,0,0,0,0,0,0\n0,40,0,0,0,180,0,0,0,0,0\n0,50,0,0,0,0,0,0,0,0,0\n0,60,0,0,0,180,0,0,0,0,0\n\
90,30,0,0,0,0,0,0,0,0,0\n90,40,0,0,0,180,0,0,0,0,0\n90,50,0,0,0,0,0,0,0,0,0\n90,60,0,0,0,180,0,0,0,0,0\n";

fn finite(q: Quat) -> bool {
    q.is_finite() && (q.length() - 1.0).abs() < 1e-4
}

#[test]
fn half_turns_between_knots_stay_finite() {
    for interpolation in Interpolation::ALL {
        let solver = Solver::from_table_text(
            HALF_TURNS,
            Options {
                interpolation,
                ..Options::default()
            },
        )
        .unwrap();
        let pose = solver.evaluate(41.75, 45.0).unwrap();
        assert!(finite(pose.ac), "{interpolation:?}: {pose:?}");
        let mut tried = 0;
        for a in 0..=40 {
            for b in 0..=40 {
                let (elevation, plane) = (30.0 + 0.75 * a as f64, 2.25 * b as f64);
                let fast = solver.evaluate(elevation, plane).unwrap();
                let exact = solver.evaluate_f64(elevation, plane).unwrap();
                for q in [fast.sc, fast.ac, fast.gh] {
                    assert!(
                        finite(q),
                        "{interpolation:?} ({elevation}, {plane}): {fast:?}"
                    );
                }
                for q in [exact.sc, exact.ac, exact.gh] {
                    assert!(
                        finite(q.as_quat()),
                        "{interpolation:?} f64 ({elevation}, {plane})"
                    );
                }
                tried += 1;
            }
        }
        for i in 0..2000 {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / 2000.0;
            let r = (1.0 - z * z).sqrt();
            let phi = i as f64 * 2.399_963;
            let d = DVec3::new(r * phi.cos(), z, r * phi.sin());
            let pose = solver.evaluate_direction(d.as_vec3()).unwrap();
            for q in [pose.sc, pose.ac, pose.gh] {
                assert!(finite(q), "{interpolation:?} direction {d:?}: {pose:?}");
            }
            tried += 1;
        }
        println!("{interpolation:?}: {tried} evaluations, all finite unit quaternions");
    }
}
