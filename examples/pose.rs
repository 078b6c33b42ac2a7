// SPDX-License-Identifier: MIT OR Apache-2.0
//! Prints the shoulder pose for one arm posture: the three joint quaternions
//! and their angles in the table's own Euler sequences.
//!
//! Usage: cargo run --release --example pose -- [ELEVATION_DEG [PLANE_DEG [squad|slerp|c1] [right|left]]]
//! Defaults: elevation 90, plane 40 (the scapular plane), the seed's squad, right side.

use shoulder_ik::{humerothoracic_deg, mirror_sagittal_f64};
use shoulder_ik::{Interpolation, Joint, Options, Side, Solver};
use std::process::ExitCode;

fn main() -> ExitCode {
    match run(std::env::args().skip(1).collect()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            eprintln!("usage: pose [ELEVATION_DEG [PLANE_DEG [squad|slerp|c1] [right|left]]]");
            ExitCode::FAILURE
        }
    }
}

fn run(args: Vec<String>) -> Result<(), String> {
    let number = |index: usize, default: f64| -> Result<f64, String> {
        args.get(index).map_or(Ok(default), |text| {
            text.parse()
                .map_err(|_| format!("`{text}` is not a number"))
        })
    };
    let elevation_deg = number(0, 90.0)?;
    let plane_deg = number(1, 40.0)?;
    let interpolation = match args.get(2).map(String::as_str) {
        None | Some("squad") => Interpolation::SeedSquad,
        Some("slerp") => Interpolation::Slerp,
        Some("c1") => Interpolation::C1Squad,
        Some(other) => return Err(format!("unknown interpolation `{other}`")),
    };
    let side = match args.get(3).map(String::as_str) {
        None | Some("right") => Side::Right,
        Some("left") => Side::Left,
        Some(other) => return Err(format!("unknown side `{other}`")),
    };
    let solver = Solver::new(Options {
        interpolation,
        side,
        ..Options::default()
    })
    .map_err(|e| e.to_string())?;
    let pose = solver
        .evaluate(elevation_deg, plane_deg)
        .map_err(|e| e.to_string())?;
    let angles = solver.joint_angles_deg(&pose);
    println!(
        "shoulder-ik {}: elevation {elevation_deg} deg, plane {plane_deg} deg, {interpolation:?}, {side:?} side",
        env!("CARGO_PKG_VERSION")
    );
    println!("joint  quaternion (x, y, z, w)                      angles (deg, sequence)");
    for joint in Joint::ALL {
        let q = pose.joint(joint);
        let [a, b, c] = angles[joint.index()];
        println!(
            "{:<5}  ({:>8.5}, {:>8.5}, {:>8.5}, {:>8.5})   {:>7.2} {:>7.2} {:>7.2}  {}",
            joint.name(),
            q.x,
            q.y,
            q.z,
            q.w,
            a,
            b,
            c,
            solver.table().sequence(joint)
        );
    }
    // The arm the chain really produces (it drifts from the nominal plane).
    let humerus = (pose.sc * pose.ac * pose.gh).as_dquat();
    let right_humerus = match side {
        Side::Right => humerus,
        Side::Left => mirror_sagittal_f64(humerus),
    };
    let [plane, elevation, axial] = humerothoracic_deg(right_humerus);
    println!(
        "humerus in thorax (SC*AC*GH), ISB Y-X'-Y'': plane of elevation {plane:.2}, elevation {elevation:.2}, axial rotation {axial:.2} deg"
    );
    Ok(())
}
