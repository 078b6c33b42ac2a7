// SPDX-License-Identifier: MIT OR Apache-2.0
//! Writes the conformance vectors (`conformance/vectors.csv`, format in
//! `conformance/README.md`): inputs, the expected status and the expected
//! outputs of the C API's calls, the outputs from the library's exact f64
//! methods (paper mode's exact method, arm mode's reference inversion), not
//! from its fast paths. Shared by `examples/conformance_vectors.rs` (writes
//! the file) and `tests/conformance_file.rs` (fails when the committed file
//! differs).

use glam::{DQuat, Quat, Vec3};
use shoulder_ik::axes::{convert_quat, convert_vec3, Axes};
use shoulder_ik::rig::{Bone, Rig, RigDescription, RigInput};
use shoulder_ik::{
    direction_from_angles_deg, Error, Interpolation, Options, OutOfRange, ShoulderPose,
    ShoulderPoseF64, Side, Solver,
};
use std::fmt::Write as _;

/// Tolerances (see the README): rotations, radians; joint angles, degrees;
/// vector components, absolute.
pub const ROTATION_TOLERANCE_RAD: f64 = 1e-5;
pub const ANGLE_TOLERANCE_DEG: f64 = 1e-3;
pub const COMPONENT_TOLERANCE: f64 = 1e-6;

/// The C status of an error (the values of `SikStatus`).
fn status(error: &Error) -> i32 {
    match error {
        Error::NotFinite { .. } | Error::NotFiniteInput { .. } => 2,
        Error::OutOfRange { .. } | Error::OutsideData { .. } | Error::InvalidWeight { .. } => 3,
        Error::ZeroLength { .. } => 7,
        Error::InvalidRig { .. } => 8,
        other => panic!("no conformance case expects {other:?}"),
    }
}

/// A small deterministic generator (splitmix64): the same file on every machine.
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn between(&mut self, low: f64, high: f64) -> f32 {
        (low + (high - low) * self.next()) as f32
    }
    fn unit_quat(&mut self) -> Quat {
        // Normalised Gaussian-ish 4-vector (sum of uniforms), then f32.
        let mut c = [0.0f64; 4];
        for v in c.iter_mut() {
            *v = (0..6).map(|_| self.next()).sum::<f64>() - 3.0;
        }
        let q = DQuat::from_xyzw(c[0], c[1], c[2], c[3]).normalize();
        q.as_quat()
    }
}

/// One line of the file.
struct Case {
    call: &'static str,
    options: Options,
    inputs: Vec<f32>,
    expected: Result<Vec<f64>, i32>,
    tolerance: f64,
}

fn number(out: &mut String, value: f64) {
    if value.is_nan() {
        out.push_str("nan");
    } else if value.is_infinite() {
        out.push_str(if value > 0.0 { "inf" } else { "-inf" });
    } else {
        let _ = write!(out, "{}", value as f32);
    }
}

impl Case {
    fn line(&self, out: &mut String) {
        let _ = write!(
            out,
            "{},{},{},{},{}",
            self.call,
            self.options.interpolation as u32,
            self.options.side as u32,
            self.options.out_of_range as u32,
            self.inputs.len()
        );
        for &v in &self.inputs {
            out.push(',');
            number(out, f64::from(v));
        }
        match &self.expected {
            Ok(outputs) => {
                let _ = write!(out, ",0,{}", outputs.len());
                for &v in outputs {
                    out.push(',');
                    number(out, v);
                }
            }
            Err(status) => {
                let _ = write!(out, ",{status},0");
            }
        }
        let _ = writeln!(out, ",{:e}", self.tolerance);
    }
}

fn pose_outputs(pose: &ShoulderPoseF64) -> Vec<f64> {
    [pose.sc, pose.ac, pose.gh]
        .iter()
        .flat_map(|q| q.to_array())
        .collect()
}

fn quat_inputs(q: Quat) -> Vec<f32> {
    q.to_array().to_vec()
}

/// Every solver configuration: each interpolation, side and range policy.
fn configurations() -> Vec<Options> {
    let mut all = Vec::new();
    for interpolation in Interpolation::ALL {
        for side in Side::ALL {
            for out_of_range in OutOfRange::ALL {
                all.push(Options {
                    interpolation,
                    side,
                    out_of_range,
                });
            }
        }
    }
    all
}

fn evaluate_case(solver: &Solver, elevation: f32, plane: f32) -> Case {
    Case {
        call: "evaluate",
        options: solver.options(),
        inputs: vec![elevation, plane],
        expected: solver
            .evaluate_f64(f64::from(elevation), f64::from(plane))
            .map(|p| pose_outputs(&p))
            .map_err(|e| status(&e)),
        tolerance: ROTATION_TOLERANCE_RAD,
    }
}

fn arm_case(solver: &Solver, humerus: Quat) -> Case {
    Case {
        call: "evaluate_arm",
        options: solver.options(),
        inputs: quat_inputs(humerus),
        expected: solver
            .evaluate_arm_exact(humerus.as_dquat())
            .map(|p| pose_outputs(&p))
            .map_err(|e| status(&e)),
        tolerance: ROTATION_TOLERANCE_RAD,
    }
}

fn direction_case(solver: &Solver, direction: Vec3) -> Case {
    Case {
        call: "evaluate_direction",
        options: solver.options(),
        inputs: direction.to_array().to_vec(),
        expected: solver
            .evaluate_direction_exact(direction.as_dvec3())
            .map(|p| pose_outputs(&p))
            .map_err(|e| status(&e)),
        tolerance: ROTATION_TOLERANCE_RAD,
    }
}

/// A rig's description in the file's order: axes, flags, up, forward,
/// thorax, clavicle, scapula, upper arm (rotation xyzw, position xyz), elbow.
fn rig_inputs(description: &RigDescription) -> Vec<f32> {
    let mut v = vec![
        description.axes as u32 as f32,
        if description.scapula.is_some() {
            1.0
        } else {
            0.0
        },
    ];
    v.extend(description.up.unwrap_or(Vec3::ZERO).to_array());
    v.extend(description.forward.unwrap_or(Vec3::ZERO).to_array());
    let identity = Bone {
        rotation: Quat::IDENTITY,
        position: Vec3::ZERO,
    };
    for bone in [
        description.thorax,
        description.clavicle,
        description.scapula.unwrap_or(identity),
        description.upper_arm,
    ] {
        v.extend(bone.rotation.to_array());
        v.extend(bone.position.to_array());
    }
    v.extend(description.elbow.to_array());
    v
}

/// Synthetic bind poses: ISB arms down, a Unity T-pose, an Unreal A-pose
/// facing +y with a scapula bone, a glTF T-pose; bones with their own axes.
fn rigs(side: Side) -> Vec<RigDescription> {
    let x = if side == Side::Right { 1.0f32 } else { -1.0 };
    let turn =
        |axis: Vec3, degrees: f32| Quat::from_axis_angle(axis.normalize(), degrees.to_radians());
    let bone = |rotation: Quat, position: Vec3| Bone { rotation, position };
    vec![
        // ISB (x forward, y up, z right): arms down.
        RigDescription {
            axes: Axes::Isb,
            up: None,
            forward: None,
            thorax: bone(turn(Vec3::Y, 10.0), Vec3::new(0.0, 1.3, 0.0)),
            clavicle: bone(
                turn(Vec3::new(0.2, 1.0, 0.1), 30.0 * x),
                Vec3::new(0.02, 1.45, 0.02 * x),
            ),
            scapula: None,
            upper_arm: bone(turn(Vec3::X, -20.0 * x), Vec3::new(-0.01, 1.44, 0.18 * x)),
            elbow: Vec3::new(-0.01, 1.14, 0.19 * x),
        },
        // Unity (x right, y up, z forward): T-pose; the character's right is +x.
        RigDescription {
            axes: Axes::Unity,
            up: None,
            forward: None,
            thorax: bone(turn(Vec3::Z, -85.0), Vec3::new(0.0, 1.4, 0.02)),
            clavicle: bone(
                turn(Vec3::new(0.2, 1.0, 0.5), 40.0 * x),
                Vec3::new(0.03 * x, 1.48, 0.03),
            ),
            scapula: None,
            upper_arm: bone(
                turn(Vec3::new(1.0, 0.3, 0.0), -70.0 * x),
                Vec3::new(0.18 * x, 1.47, 0.0),
            ),
            elbow: Vec3::new(0.46 * x, 1.47, -0.01),
        },
        // Unreal (x forward, y right, z up), a mannequin facing +y (its right
        // at -x), A-pose, centimetres, with a scapula bone.
        RigDescription {
            axes: Axes::Unreal,
            up: Some(Vec3::Z),
            forward: Some(Vec3::Y),
            thorax: bone(
                turn(Vec3::new(1.0, 0.0, 0.3), -95.0),
                Vec3::new(0.0, 2.0, 130.0),
            ),
            clavicle: bone(
                turn(Vec3::new(0.3, 1.0, 0.2), 100.0 * x),
                Vec3::new(-3.0 * x, 4.0, 148.0),
            ),
            scapula: Some(bone(
                turn(Vec3::new(0.0, 0.2, 1.0), 60.0 * x),
                Vec3::new(-15.0 * x, 0.0, 149.0),
            )),
            upper_arm: bone(
                turn(Vec3::new(0.1, 0.2, 1.0), 175.0 * x),
                Vec3::new(-18.0 * x, 0.0, 147.0),
            ),
            elbow: Vec3::new(-40.0 * x, -1.0, 130.0),
        },
        // glTF (x left, y up, z forward): T-pose; the character's right is -x.
        RigDescription {
            axes: Axes::Gltf,
            up: None,
            forward: None,
            thorax: bone(Quat::IDENTITY, Vec3::new(0.0, 1.4, 0.0)),
            clavicle: bone(turn(Vec3::Z, -90.0 * x), Vec3::new(-0.02 * x, 1.47, 0.02)),
            scapula: None,
            upper_arm: bone(turn(Vec3::Z, -90.0 * x), Vec3::new(-0.17 * x, 1.46, 0.0)),
            elbow: Vec3::new(-0.44 * x, 1.46, 0.0),
        },
    ]
}

/// Every case, in a fixed order.
fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    let mut random = Random(20261215);
    for options in configurations() {
        let solver = Solver::new(options).expect("the shipped table");
        let table = solver.table();
        let elevations = table.elevations_deg().to_vec();
        let planes = table.planes_deg().to_vec();
        let (low, high) = (elevations[0], elevations[elevations.len() - 1]);
        let (lowest, highest) = (planes[0], planes[planes.len() - 1]);
        let clamping = options.out_of_range == OutOfRange::Clamp;
        // Paper mode: every node (clamping solvers only: the nodes do not
        // depend on the range policy), random points inside, the edges and
        // corners, points outside (clamped or rejected), bad numbers.
        if clamping {
            for &e in &elevations {
                for &p in &planes {
                    out.push(evaluate_case(&solver, e as f32, p as f32));
                }
            }
            for _ in 0..40 {
                let (e, p) = (random.between(low, high), random.between(lowest, highest));
                out.push(evaluate_case(&solver, e, p));
            }
        }
        for k in 0..=8 {
            let t = k as f64 / 8.0;
            let e = (low + (high - low) * t) as f32;
            let p = (lowest + (highest - lowest) * t) as f32;
            for (elevation, plane) in [
                (low as f32, p),
                (high as f32, p),
                (e, lowest as f32),
                (e, highest as f32),
            ] {
                out.push(evaluate_case(&solver, elevation, plane));
            }
        }
        for (e, p) in [
            (10.0, 45.0),
            (170.0, 45.0),
            (60.0, -30.0),
            (60.0, 150.0),
            (0.0, 0.0),
            (180.0, 90.0),
            (29.99, 0.0),
            (120.01, 90.0),
        ] {
            out.push(evaluate_case(&solver, e, p));
        }
        for (e, p) in [
            (f32::NAN, 40.0),
            (60.0, f32::NAN),
            (f32::INFINITY, 40.0),
            (60.0, f32::NEG_INFINITY),
        ] {
            out.push(evaluate_case(&solver, e, p));
        }
        // Arm mode: the data's own chain, uniformly random humeri, the poles,
        // hanging and overhead arms, non-unit and bad inputs.
        let chain = |e: f64, p: f64| {
            solver
                .evaluate_f64(e, p)
                .unwrap()
                .humerus_in_thorax()
                .as_quat()
        };
        for _ in 0..12 {
            let (e, p) = (
                f64::from(random.between(low, high)),
                f64::from(random.between(lowest, highest)),
            );
            out.push(arm_case(&solver, chain(e, p)));
        }
        for _ in 0..12 {
            out.push(arm_case(&solver, random.unit_quat()));
        }
        let q = random.unit_quat();
        for scale in [1e-20f32, 3.5, 1e15] {
            out.push(arm_case(&solver, q * scale));
        }
        // Both poles, any twist.
        for twist in [0.0f32, 1.0, -2.5] {
            let about_y = Quat::from_rotation_y(twist);
            out.push(arm_case(&solver, about_y));
            out.push(arm_case(
                &solver,
                Quat::from_rotation_z(std::f32::consts::PI) * about_y,
            ));
        }
        for bad in [
            Quat::from_xyzw(0.0, 0.0, 0.0, 0.0),
            Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0),
            Quat::from_xyzw(0.0, f32::INFINITY, 0.0, 1.0),
        ] {
            out.push(arm_case(&solver, bad));
        }
        // Directions: the sphere (a golden spiral), both poles, each zone of
        // the extension, non-unit and bad vectors.
        let count = 24;
        for i in 0..count {
            let y = 1.0 - 2.0 * (i as f64 + 0.5) / count as f64;
            let r = (1.0 - y * y).sqrt();
            let a = i as f64 * 2.399_963_229_728_653;
            out.push(direction_case(
                &solver,
                Vec3::new((r * a.sin()) as f32, y as f32, (r * a.cos()) as f32),
            ));
        }
        // Exactly straight up the axial rotation has no value (README, "Arm
        // mode"): the pole is tested by evaluate_arm, directions stop 0.1° short.
        for (e, p) in [
            (0.0, 0.0),
            (179.9, 0.0),
            (179.9, -135.0),
            (5.0, 45.0),
            (20.0, -60.0),
            (135.0, 30.0),
            (165.0, 120.0),
            (75.0, -100.0),
            (60.0, 200.0),
            (90.0, 135.0),
        ] {
            out.push(direction_case(
                &solver,
                direction_from_angles_deg(e, p).as_vec3(),
            ));
        }
        out.push(direction_case(&solver, Vec3::new(0.3, -2.0, 0.4)));
        for bad in [
            Vec3::ZERO,
            Vec3::new(f32::NAN, -1.0, 0.0),
            Vec3::new(0.0, f32::NEG_INFINITY, 0.0),
        ] {
            out.push(direction_case(&solver, bad));
        }
        // Joint angles of poses (clamping solvers: they do not depend on it).
        if clamping {
            for _ in 0..6 {
                let (e, p) = (
                    f64::from(random.between(low, high)),
                    f64::from(random.between(lowest, highest)),
                );
                let pose = ShoulderPose::from(solver.evaluate_f64(e, p).unwrap());
                let inputs: Vec<f32> = [pose.sc, pose.ac, pose.gh]
                    .iter()
                    .flat_map(|q| q.to_array())
                    .collect();
                out.push(Case {
                    call: "joint_angles",
                    options,
                    inputs,
                    expected: solver
                        .joint_angles_deg_checked(&pose)
                        .map(|a| a.iter().flatten().copied().collect())
                        .map_err(|e| status(&e)),
                    tolerance: ANGLE_TOLERANCE_DEG,
                });
            }
        }
        // Rig mode: four binds, frames of arms and chest sway (clamping and
        // rejecting solvers alike; one seed squad configuration per side
        // keeps the file small).
        if options.interpolation == Interpolation::SeedSquad {
            for description in rigs(options.side) {
                // A rejecting solver refuses a bind whose arm lies outside the
                // data: sik_rig_new's status is then the case's.
                let rig = Rig::new(&solver, &description);
                for frame in 0..6 {
                    let input = RigInput {
                        thorax: description.thorax.rotation
                            * random.unit_quat().slerp(Quat::IDENTITY, 0.93),
                        upper_arm: random.unit_quat(),
                        clavicle_local: description.thorax.rotation.inverse()
                            * description.clavicle.rotation,
                        weight: [1.0, 1.0, 0.5, 0.0, 1.0, 0.25][frame],
                    };
                    let mut inputs = rig_inputs(&description);
                    inputs.extend(input.thorax.to_array());
                    inputs.extend(input.upper_arm.to_array());
                    inputs.extend(input.clavicle_local.to_array());
                    inputs.push(input.weight);
                    out.push(Case {
                        call: "rig_evaluate",
                        options,
                        inputs,
                        expected: rig
                            .as_ref()
                            .map_err(Clone::clone)
                            .and_then(|rig| rig.evaluate_exact(&input))
                            .map(|o| {
                                [o.clavicle_local, o.scapula_local, o.upper_arm_local]
                                    .iter()
                                    .flat_map(|q| q.to_array().map(f64::from))
                                    .collect()
                            })
                            .map_err(|e| status(&e)),
                        tolerance: ROTATION_TOLERANCE_RAD,
                    });
                }
            }
        }
    }
    // Engine axes: every pair, rotations and vectors.
    let none = Options::default();
    for from in Axes::ALL {
        for to in Axes::ALL {
            for _ in 0..2 {
                let q = random.unit_quat();
                let mut inputs = vec![from as u32 as f32, to as u32 as f32];
                inputs.extend(q.to_array());
                out.push(Case {
                    call: "axes_convert_quat",
                    options: none,
                    inputs,
                    expected: Ok(convert_quat(q, from, to).to_array().map(f64::from).to_vec()),
                    tolerance: ROTATION_TOLERANCE_RAD,
                });
                let v = Vec3::new(
                    random.between(-2.0, 2.0),
                    random.between(-2.0, 2.0),
                    random.between(-2.0, 2.0),
                );
                let mut inputs = vec![from as u32 as f32, to as u32 as f32];
                inputs.extend(v.to_array());
                out.push(Case {
                    call: "axes_convert_vec3",
                    options: none,
                    inputs,
                    expected: Ok(convert_vec3(v, from, to).to_array().map(f64::from).to_vec()),
                    tolerance: COMPONENT_TOLERANCE,
                });
            }
        }
    }
    out
}

/// The whole file.
pub fn vectors() -> String {
    let cases = cases();
    let mut out = String::from(
        "shoulder-ik-conformance,1\n\
         # Conformance vectors of the shoulder-ik C API: format in conformance/README.md.\n\
         # Generated by `cargo run --release --example conformance_vectors`; do not edit.\n\
         # Expected outputs: the exact f64 methods on the shipped table (data/ludewig2009.csv).\n\
         # call,interpolation,side,out_of_range,n_inputs,inputs...,status,n_outputs,outputs...,tolerance\n",
    );
    let _ = writeln!(out, "# {} cases", cases.len());
    for case in &cases {
        case.line(&mut out);
    }
    out
}
