// SPDX-License-Identifier: MIT OR Apache-2.0
//! Rig mode with hand IK after it, as games run it: the clavicle is the
//! data's for the arm the rig was given, and an IK that then turns the arm
//! to reach a target leaves the clavicle of the animation's arm. Running
//! rig mode and the IK once more (rig, IK, rig, IK) brings the clavicle
//! close to the reaching arm's: each round leaves less than the one before,
//! since the data's clavicle turns by a fraction of the arm's turn and
//! moves the shoulder joint by a fraction of the reach; slowest where the
//! IK's arm turns most for a small move of the shoulder (reaches overhead
//! in front of the face). docs/rigging.md ("With hand IK") states the
//! measured numbers.

use glam::{Quat, Vec3};
use shoulder_ik::axes::Axes;
use shoulder_ik::rig::{Bone, Rig, RigDescription, RigInput};
use shoulder_ik::{angle_between, direction_from_angles_deg, Options, Side, Solver};

/// A right arm in Unity axes (x right, y up, z forward), bones along their
/// local +y, in T-pose: the sternoclavicular joint, the shoulder and the
/// elbow, and the two bones' lengths (metres).
const STERNUM: Vec3 = Vec3::new(0.02, 1.45, 0.04);
const SHOULDER: Vec3 = Vec3::new(0.18, 1.44, 0.0);
const ELBOW: Vec3 = Vec3::new(0.48, 1.44, 0.0);
const UPPER_ARM: f32 = 0.30;
const FOREARM: f32 = 0.26;

/// A bone's model rotation: its local +y along `direction`.
fn along(direction: Vec3) -> Quat {
    Quat::from_rotation_arc(Vec3::Y, direction.normalize())
}

fn rig() -> Rig {
    let solver = Solver::new(Options {
        side: Side::Right,
        ..Options::default()
    })
    .unwrap();
    let description = RigDescription {
        axes: Axes::Unity,
        up: None,
        forward: None,
        thorax: Bone {
            rotation: Quat::IDENTITY,
            position: Vec3::new(0.0, 1.35, 0.0),
        },
        clavicle: Bone {
            rotation: along(SHOULDER - STERNUM),
            position: STERNUM,
        },
        scapula: None,
        upper_arm: Bone {
            rotation: along(ELBOW - SHOULDER),
            position: SHOULDER,
        },
        elbow: ELBOW,
    };
    Rig::new(&solver, &description).unwrap()
}

/// Two-bone IK: the upper arm's model rotation that puts the wrist on
/// `target` from `shoulder`, the elbow bent towards `pole` (reach clamped to
/// the arm's length).
fn two_bone_ik(shoulder: Vec3, target: Vec3, pole: Vec3) -> Quat {
    let to_target = target - shoulder;
    let reach = to_target
        .length()
        .clamp(UPPER_ARM - FOREARM + 1e-3, UPPER_ARM + FOREARM - 1e-3);
    let axis = to_target / to_target.length();
    let cosine =
        (UPPER_ARM * UPPER_ARM + reach * reach - FOREARM * FOREARM) / (2.0 * UPPER_ARM * reach);
    let bend = (pole - axis * axis.dot(pole)).normalize();
    along(axis * cosine + bend * (1.0 - cosine * cosine).max(0.0).sqrt())
}

/// What one frame of rig mode writes: the clavicle's model rotation, and
/// the shoulder joint where that clavicle carries it.
fn shoulders(rig: &Rig, upper_arm: Quat) -> (Quat, Vec3) {
    let input = RigInput {
        thorax: Quat::IDENTITY,
        upper_arm,
        clavicle_local: along(SHOULDER - STERNUM),
        weight: 1.0,
    };
    let clavicle = rig.evaluate(&input).unwrap().clavicle_local;
    let bind_clavicle = along(SHOULDER - STERNUM);
    (
        clavicle,
        STERNUM + clavicle * (bind_clavicle.inverse() * (SHOULDER - STERNUM)),
    )
}

/// Degrees between the clavicle written and the one the data gives for the
/// arm as the IK left it, after each of `rounds` rounds of rig mode then IK.
fn rounds(rig: &Rig, animated_arm: Quat, target: Vec3, rounds: usize) -> Vec<f32> {
    let pole = Vec3::new(0.0, -1.0, -0.6);
    let mut upper_arm = animated_arm;
    (0..rounds)
        .map(|_| {
            let (clavicle, shoulder) = shoulders(rig, upper_arm);
            upper_arm = two_bone_ik(shoulder, target, pole);
            angle_between(clavicle.as_dquat(), shoulders(rig, upper_arm).0.as_dquat()).to_degrees()
                as f32
        })
        .collect()
}

/// Quantiles of each round's misses over every reach: (median, 90th percentile, worst).
fn quantiles(misses: &[Vec<f32>], round: usize) -> (f32, f32, f32) {
    let mut sorted: Vec<f32> = misses.iter().map(|m| m[round]).collect();
    sorted.sort_by(f32::total_cmp);
    (
        sorted[sorted.len() / 2],
        sorted[sorted.len() * 9 / 10],
        sorted[sorted.len() - 1],
    )
}

#[test]
fn a_second_round_of_rig_mode_and_hand_ik_gives_the_clavicle_of_the_reaching_arm() {
    let rig = rig();
    // Animated arms hanging at the side, or raised in front.
    let animated: Vec<Quat> = [(10.0, 20.0), (60.0, 90.0)]
        .iter()
        .map(|&(e, p)| along(unity(e, p)))
        .collect();
    let mut misses = Vec::new();
    for elevation in (10..=170).step_by(20) {
        for plane in (-30..=120).step_by(25) {
            for reach in [0.35f32, 0.45, 0.53] {
                let target = SHOULDER + unity(elevation as f64, plane as f64) * reach;
                for &arm in &animated {
                    let rounds = rounds(&rig, arm, target, 3);
                    // Each round leaves less than the one before.
                    assert!(
                        rounds[1] < 0.9 * rounds[0] + 1e-3 && rounds[2] < 0.9 * rounds[1] + 1e-3,
                        "target at elevation {elevation}, plane {plane}, reach {reach}: {rounds:?} deg"
                    );
                    misses.push(rounds);
                }
            }
        }
    }
    let [one, two, three] = [0, 1, 2].map(|round| quantiles(&misses, round));
    println!(
        "{} reaches, the clavicle written against the data's for the arm the IK left (median, 90%, worst, degrees): \
         one round {one:.3?}, two {two:.3?}, three {three:.3?}",
        misses.len()
    );
    // One round leaves the clavicle of the animation's arm, degrees off;
    // a second gives most reaches' within a degree.
    assert!(one.0 > 5.0, "one round: {one:?}");
    assert!(two.0 < 0.5 && two.1 < 2.5, "two rounds: {two:?}");
    assert!(three.0 < 0.05 && three.1 < 0.5, "three rounds: {three:?}");
}

/// The right arm's direction at an elevation and plane (degrees) in Unity
/// model axes (x right, y up, z forward; plane 0 lateral, 90 forward).
fn unity(elevation_deg: f64, plane_deg: f64) -> Vec3 {
    // ISB: x forward, y up, z right.
    let isb = direction_from_angles_deg(elevation_deg, plane_deg);
    Vec3::new(isb.z as f32, isb.y as f32, isb.x as f32)
}
