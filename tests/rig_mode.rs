// SPDX-License-Identifier: MIT OR Apache-2.0
//! Rig mode on synthetic skeletons: one skeleton in T-pose, A-pose (45°) and
//! arms-down binds; in Unity, Unreal (bones along their local x, facing +y)
//! and glTF model axes; with and without a scapula bone; right and left;
//! driven by clips of arm motion with a swaying thorax.

mod common;

use glam::{DMat3, DQuat, DVec3, Quat, Vec3};
use shoulder_ik::axes::Axes;
use shoulder_ik::rig::{Bone, Rig, RigDescription, RigInput, RigOutput};
use shoulder_ik::{
    angle_between, direction_angles_deg, direction_from_angles_deg, Error, Options, Side, Solver,
};

/// The model axes of a synthetic rig and its bone conventions.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Engine {
    /// Unity: x right, y up, z forward (left-handed); bones along local +y.
    Unity,
    /// Unreal: x forward, y right, z up (left-handed), the mesh facing +y;
    /// bones along local +x.
    Unreal,
    /// glTF: x left, y up, z forward (right-handed); bones along local +y.
    Gltf,
}

impl Engine {
    const ALL: [Engine; 3] = [Engine::Unity, Engine::Unreal, Engine::Gltf];

    fn axes(self) -> Axes {
        match self {
            Engine::Unity => Axes::Unity,
            Engine::Unreal => Axes::Unreal,
            Engine::Gltf => Axes::Gltf,
        }
    }

    /// The character's forward and up in model coordinates.
    fn forward_up(self) -> (DVec3, DVec3) {
        match self {
            Engine::Unity | Engine::Gltf => (DVec3::Z, DVec3::Y),
            Engine::Unreal => (DVec3::Y, DVec3::Z),
        }
    }

    /// `W`: anatomical coordinates (x forward, y up, z right) to model
    /// coordinates. In left-handed model axes the right is up × forward.
    fn anatomy_to_model(self) -> DMat3 {
        let (forward, up) = self.forward_up();
        let right = if self.axes() == Axes::Unity || self.axes() == Axes::Unreal {
            up.cross(forward)
        } else {
            forward.cross(up)
        };
        DMat3::from_cols(forward, up, right)
    }

    /// A bone's model rotation for a bone running along `along` (model
    /// coordinates), with a second axis as close to `toward` as it can be.
    fn bone_rotation(self, along: DVec3, toward: DVec3) -> DQuat {
        let a = along.normalize();
        let b = (toward - a * a.dot(toward)).normalize();
        let c = a.cross(b);
        let columns = match self {
            // local y along the bone
            Engine::Unity | Engine::Gltf => DMat3::from_cols(c, a, b),
            // local x along the bone
            Engine::Unreal => DMat3::from_cols(a, b, c),
        };
        DQuat::from_mat3(&columns)
    }
}

/// Rotation matrices conjugated into model coordinates: `W R W⁻¹`.
fn to_model(w: DMat3, r: DQuat) -> DQuat {
    DQuat::from_mat3(&(w * DMat3::from_quat(r) * w.inverse())).normalize()
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Bind {
    TPose,
    APose,
    ArmsDown,
}

impl Bind {
    const ALL: [Bind; 3] = [Bind::TPose, Bind::APose, Bind::ArmsDown];

    /// The bind arm direction (right side, anatomical).
    fn arm(self) -> DVec3 {
        match self {
            Bind::TPose => DVec3::Z,
            Bind::APose => direction_from_angles_deg(45.0, 0.0),
            Bind::ArmsDown => DVec3::NEG_Y,
        }
    }
}

/// One synthetic skeleton's bind pose, in model space, and what the test
/// needs to drive and measure it.
struct Synthetic {
    side: Side,
    w: DMat3,
    description: RigDescription,
    thorax_bind: DQuat,
    upper_arm_bind: DQuat,
    /// The clavicle bone's direction (to its child) in its own frame.
    clavicle_in_bone: DVec3,
    clavicle_bind: DQuat,
    scapula_bind: Option<DQuat>,
}

/// z → −z for the left side, in anatomical coordinates.
fn side_vector(side: Side, v: DVec3) -> DVec3 {
    match side {
        Side::Right => v,
        Side::Left => DVec3::new(v.x, v.y, -v.z),
    }
}

fn synthetic(engine: Engine, bind: Bind, side: Side, scapula: bool) -> Synthetic {
    let w = engine.anatomy_to_model();
    // Anatomical positions (metres) of a typical adult, right side.
    let thorax_at = DVec3::new(-0.06, 1.30, 0.0);
    let sc = DVec3::new(0.02, 1.42, 0.025);
    let scapula_at = DVec3::new(-0.04, 1.45, 0.14);
    let shoulder = DVec3::new(-0.02, 1.43, 0.19);
    let elbow = shoulder + bind.arm() * 0.29;
    let model = |p: DVec3| w * side_vector(side, p);
    let model_dir = |v: DVec3| w * side_vector(side, v);
    let (_, up) = engine.forward_up();
    // The thorax bone points up the spine, its second axis forward; a small
    // artist's tilt on top.
    let thorax = engine.bone_rotation(model_dir(DVec3::new(0.1, 1.0, 0.0)), model_dir(DVec3::X));
    let clavicle_end = if scapula { scapula_at } else { shoulder };
    let clavicle = engine.bone_rotation(model(clavicle_end) - model(sc), up);
    let upper_arm = engine.bone_rotation(model(elbow) - model(shoulder), model_dir(DVec3::X));
    let scapula_rotation = engine.bone_rotation(
        model(shoulder) - model(scapula_at),
        model_dir(DVec3::new(0.3, -1.0, 0.0)),
    );
    let bone = |rotation: DQuat, at: DVec3| Bone {
        rotation: rotation.as_quat(),
        position: model(at).as_vec3(),
    };
    let (forward, up) = engine.forward_up();
    let description = RigDescription {
        axes: engine.axes(),
        // Unreal's mesh faces +y: given explicitly; the others use the defaults.
        up: (engine == Engine::Unreal).then(|| up.as_vec3()),
        forward: (engine == Engine::Unreal).then(|| forward.as_vec3()),
        thorax: bone(thorax, thorax_at),
        clavicle: bone(clavicle, sc),
        scapula: scapula.then(|| bone(scapula_rotation, scapula_at)),
        upper_arm: bone(upper_arm, shoulder),
        elbow: model(elbow).as_vec3(),
    };
    let clavicle_in_bone = clavicle.conjugate() * (model(clavicle_end) - model(sc)).normalize();
    Synthetic {
        side,
        w,
        description,
        thorax_bind: thorax,
        upper_arm_bind: upper_arm,
        clavicle_in_bone,
        clavicle_bind: clavicle,
        scapula_bind: scapula.then_some(scapula_rotation),
    }
}

fn solver(side: Side) -> Solver {
    Solver::new(Options {
        side,
        ..Options::default()
    })
    .unwrap()
}

/// One frame of a clip: the right arm's direction (anatomical), its twist
/// about itself, and the thorax's sway.
#[derive(Clone, Copy, Debug)]
struct Pose {
    arm: DVec3,
    twist: f64,
    sway: DQuat,
}

/// The clips: frontal raise 0→180°, forward raise, an arm circle, a
/// walk-like swing and a reach across the body, 240 frames each, with the
/// thorax swaying by up to 8°.
fn clips() -> Vec<(&'static str, Vec<Pose>)> {
    let frames = 240;
    let sway = |i: usize| {
        let t = i as f64 / frames as f64 * std::f64::consts::TAU;
        DQuat::from_rotation_x(0.14 * t.sin()) * DQuat::from_rotation_y(0.1 * (2.0 * t).cos())
    };
    let make = |f: &dyn Fn(f64) -> (f64, f64, f64)| -> Vec<Pose> {
        (0..=frames)
            .map(|i| {
                let t = i as f64 / frames as f64;
                let (elevation, plane, twist) = f(t);
                Pose {
                    arm: direction_from_angles_deg(elevation, plane),
                    twist,
                    sway: sway(i),
                }
            })
            .collect()
    };
    vec![
        ("frontal raise", make(&|t| (180.0 * t, 0.0, 0.3 * t))),
        ("forward raise", make(&|t| (175.0 * t, 90.0, -0.4 * t))),
        (
            "arm circle",
            make(&|t| {
                (
                    90.0 + 60.0 * (t * std::f64::consts::TAU).sin(),
                    45.0 + 60.0 * (t * std::f64::consts::TAU).cos(),
                    0.0,
                )
            }),
        ),
        (
            "walk swing",
            make(&|t| {
                (
                    5.0 + 25.0 * (t * std::f64::consts::TAU * 2.0).sin().abs(),
                    if (t * 4.0).fract() < 0.5 { 90.0 } else { -90.0 },
                    0.2,
                )
            }),
        ),
        (
            "reach across",
            make(&|t| (40.0 + 60.0 * t, 60.0 + 70.0 * t, 0.5 * t)),
        ),
    ]
}

/// The walk swing passes through the hanging arm between planes ±90; the
/// generator above jumps planes at elevation 5: replace it by a smooth
/// forward-back swing through the vertical.
fn walk_swing(frames: usize) -> Vec<Pose> {
    (0..=frames)
        .map(|i| {
            let t = i as f64 / frames as f64 * std::f64::consts::TAU * 2.0;
            let swing = 0.45 * t.sin();
            let arm = DQuat::from_rotation_z(swing) * DQuat::from_rotation_x(-0.06) * DVec3::NEG_Y;
            Pose {
                arm,
                twist: 0.1 * t.cos(),
                sway: DQuat::from_rotation_y(0.08 * t.sin()),
            }
        })
        .collect()
}

fn all_clips() -> Vec<(&'static str, Vec<Pose>)> {
    let mut clips = clips();
    for clip in clips.iter_mut() {
        if clip.0 == "walk swing" {
            clip.1 = walk_swing(240);
        }
    }
    clips
}

/// An animated clavicle away from its bind: the bind's local rotation
/// turned 0.2 rad about its z axis.
fn animated_clavicle(rig: &Synthetic) -> Quat {
    (q64(rig.description.thorax.rotation).conjugate()
        * q64(rig.description.clavicle.rotation)
        * DQuat::from_rotation_z(0.2))
    .as_quat()
}

/// The rig input for a pose: the thorax swayed, the upper arm turned from its
/// bind direction to the pose's (shortest arc) and twisted about itself.
fn input(rig: &Synthetic, bind: Bind, pose: &Pose, weight: f32, clavicle_local: Quat) -> RigInput {
    let w = rig.w;
    let side = rig.side;
    let mirror_q = |q: DQuat| match side {
        Side::Right => q,
        Side::Left => DQuat::from_xyzw(-q.x, -q.y, q.z, q.w),
    };
    let sway = to_model(w, mirror_q(pose.sway));
    let thorax = sway * rig.thorax_bind;
    let arc = DQuat::from_rotation_arc(bind.arm(), pose.arm);
    let relative = DQuat::from_axis_angle(pose.arm, pose.twist) * arc;
    let relative = to_model(w, mirror_q(relative));
    // U(t) = Th(t) · Th_b⁻¹ · (W Rel W⁻¹) · U_b
    let upper_arm = thorax * rig.thorax_bind.conjugate() * relative * rig.upper_arm_bind;
    RigInput {
        thorax: thorax.as_quat(),
        upper_arm: upper_arm.as_quat(),
        clavicle_local,
        weight,
    }
}

/// What a batch's outputs hold before the call: no rotation any output
/// could be, so that an output written before an error shows.
const UNWRITTEN: RigOutput = RigOutput {
    clavicle_local: Quat::from_xyzw(9.0, 9.0, 9.0, 9.0),
    scapula_local: Quat::from_xyzw(9.0, 9.0, 9.0, 9.0),
    upper_arm_local: Quat::from_xyzw(9.0, 9.0, 9.0, 9.0),
};

fn q64(q: Quat) -> DQuat {
    q.as_dquat().normalize()
}

/// The clavicle bone's direction in the anatomical thorax frame (right-side
/// axes: mirrored for a left rig), from an output.
fn clavicle_direction(rig: &Synthetic, output: &RigOutput) -> DVec3 {
    let in_thorax_bind = rig.thorax_bind * q64(output.clavicle_local) * rig.clavicle_in_bone;
    side_vector(rig.side, rig.w.inverse() * in_thorax_bind)
}

/// (elevation, protraction) in degrees of a right-side anatomical direction.
fn aim_deg(v: DVec3) -> (f64, f64) {
    (
        v.y.atan2(v.x.hypot(v.z)).to_degrees(),
        v.x.atan2(v.z).to_degrees(),
    )
}

fn model_upper_arm(rig: &Synthetic, input: &RigInput, output: &RigOutput) -> DQuat {
    let _ = rig;
    q64(input.thorax)
        * q64(output.clavicle_local)
        * q64(output.scapula_local)
        * q64(output.upper_arm_local)
}

fn every_rig() -> Vec<(Engine, Bind, Side, bool)> {
    let mut all = Vec::new();
    for engine in Engine::ALL {
        for bind in Bind::ALL {
            for side in Side::ALL {
                for scapula in [false, true] {
                    all.push((engine, bind, side, scapula));
                }
            }
        }
    }
    all
}

#[test]
fn the_bind_pose_replays() {
    let solvers = [solver(Side::Right), solver(Side::Left)];
    let mut worst: f64 = 0.0;
    for (engine, bind, side, scapula) in every_rig() {
        let synthetic = synthetic(engine, bind, side, scapula);
        let rig = Rig::new(&solvers[side as usize], &synthetic.description).unwrap();
        assert_eq!(
            (rig.side(), rig.axes(), rig.has_scapula()),
            (side, engine.axes(), scapula),
            "the rig says what it was made as"
        );
        let bind_local = q64(synthetic.description.thorax.rotation).conjugate()
            * q64(synthetic.description.clavicle.rotation);
        let input = RigInput {
            thorax: synthetic.description.thorax.rotation,
            upper_arm: synthetic.description.upper_arm.rotation,
            clavicle_local: bind_local.as_quat(),
            weight: 1.0,
        };
        let output = rig.evaluate(&input).unwrap();
        let parent = match synthetic.scapula_bind {
            Some(scapula) => scapula,
            None => synthetic.clavicle_bind,
        };
        let expected = RigOutput {
            clavicle_local: bind_local.as_quat(),
            scapula_local: synthetic.scapula_bind.map_or(Quat::IDENTITY, |s| {
                (synthetic.clavicle_bind.conjugate() * s).as_quat()
            }),
            upper_arm_local: (parent.conjugate() * synthetic.upper_arm_bind).as_quat(),
        };
        for (got, want) in [
            (output.clavicle_local, expected.clavicle_local),
            (output.scapula_local, expected.scapula_local),
            (output.upper_arm_local, expected.upper_arm_local),
        ] {
            let error = angle_between(q64(got), q64(want));
            worst = worst.max(error);
            assert!(
                error < 1e-5,
                "{engine:?} {bind:?} {side:?} scapula {scapula}: {error}"
            );
        }
        let locals = rig.bind_locals();
        assert!(angle_between(q64(locals.upper_arm_local), q64(expected.upper_arm_local)) < 1e-5);
    }
    println!("36 rigs: the bind pose replays within {worst:.1e} rad");
}

/// The upper arm lands where the animation put it, and the clavicle moves
/// with it without jumps: per frame, no more than 0.7 times the arm's step
/// plus 0.05°, on every clip, the measured directions and the extension
/// alike (reported apart: where both frames lie in the data, the data alone
/// decides).
#[test]
fn the_arm_goes_where_it_was_asked_and_nothing_jumps() {
    let solvers = [solver(Side::Right), solver(Side::Left)];
    let (mut worst_arm, mut frames): (f64, usize) = (0.0, 0);
    let (mut worst_in_data, mut worst_anywhere): (f64, f64) = (0.0, 0.0);
    let in_data = |arm: DVec3| {
        let (elevation, plane) = direction_angles_deg(arm);
        (30.0..=120.0).contains(&elevation) && (0.0..=90.0).contains(&plane)
    };
    for (engine, bind, side, scapula) in every_rig() {
        let synthetic = synthetic(engine, bind, side, scapula);
        let rig = Rig::new(&solvers[side as usize], &synthetic.description).unwrap();
        for (name, clip) in all_clips() {
            let mut previous: Option<(DVec3, DVec3)> = None;
            for pose in &clip {
                let input = input(&synthetic, bind, pose, 1.0, Quat::IDENTITY);
                let output = rig.evaluate(&input).unwrap();
                let arm = angle_between(
                    model_upper_arm(&synthetic, &input, &output),
                    q64(input.upper_arm),
                );
                worst_arm = worst_arm.max(arm);
                assert!(
                    arm < 1e-5,
                    "{engine:?} {bind:?} {side:?} {name}: arm off by {arm}"
                );
                let clavicle = clavicle_direction(&synthetic, &output);
                if let Some((last_arm, last_clavicle)) = previous {
                    let arm_step = last_arm.angle_between(pose.arm).to_degrees();
                    let clavicle_step = last_clavicle.angle_between(clavicle).to_degrees();
                    let data_only = in_data(last_arm) && in_data(pose.arm);
                    assert!(
                        clavicle_step <= 0.7 * arm_step + 0.05,
                        "{engine:?} {bind:?} {side:?} {name}: clavicle {clavicle_step} deg for arm {arm_step} deg"
                    );
                    if arm_step > 0.1 {
                        let ratio = clavicle_step / arm_step;
                        worst_anywhere = worst_anywhere.max(ratio);
                        if data_only {
                            worst_in_data = worst_in_data.max(ratio);
                        }
                    }
                }
                previous = Some((pose.arm, clavicle));
                frames += 1;
            }
        }
    }
    println!(
        "{frames} frames: upper arm within {worst_arm:.1e} rad of the input; clavicle step <= {worst_in_data:.3} x the arm's in the data, {worst_anywhere:.3} x anywhere"
    );
}

#[test]
fn the_clavicle_follows_the_data_line_whatever_the_bind() {
    let right = solver(Side::Right);
    let left = solver(Side::Left);
    for engine in Engine::ALL {
        for side in Side::ALL {
            for scapula in [false, true] {
                let solver = if side == Side::Right { &right } else { &left };
                // Per bind, the clavicle's (elevation, protraction) over every clip.
                let mut tracks: Vec<Vec<Vec<(f64, f64)>>> = Vec::new();
                for bind in Bind::ALL {
                    let synthetic = synthetic(engine, bind, side, scapula);
                    let rig = Rig::new(solver, &synthetic.description).unwrap();
                    let mut per_clip = Vec::new();
                    for (_, clip) in all_clips() {
                        let track: Vec<(f64, f64)> = clip
                            .iter()
                            .map(|pose| {
                                let output = rig
                                    .evaluate(&input(&synthetic, bind, pose, 1.0, Quat::IDENTITY))
                                    .unwrap();
                                aim_deg(clavicle_direction(&synthetic, &output))
                            })
                            .collect();
                        per_clip.push(track);
                    }
                    // The data line's own change from arm down to overhead.
                    let line = |d: DVec3| {
                        let v = rig
                            .data_clavicle_line(side_vector(side, d).as_vec3())
                            .unwrap()
                            .as_dvec3();
                        aim_deg(side_vector(side, v))
                    };
                    let (down, up) = (line(DVec3::NEG_Y), line(DVec3::Y));
                    let frontal = &per_clip[0];
                    let (first, last) = (frontal[0], frontal[frontal.len() - 1]);
                    let (rise, protraction) = (last.0 - first.0, last.1 - first.1);
                    assert!(
                        (rise - (up.0 - down.0)).abs() < 1e-3,
                        "{rise} vs {up:?} {down:?}"
                    );
                    assert!((protraction - (up.1 - down.1)).abs() < 1e-3);
                    if engine == Engine::Unity && bind == Bind::TPose && side == Side::Right {
                        println!(
                            "scapula bone {scapula}: from arm down to overhead (frontal raise) the clavicle rises {rise:.2} deg and protracts {protraction:.2} deg (the data line: {:.2}, {:.2})",
                            up.0 - down.0,
                            up.1 - down.1
                        );
                    }
                    tracks.push(per_clip);
                }
                // Changes between any two frames agree across the binds.
                let mut worst: f64 = 0.0;
                for clip in 0..tracks[0].len() {
                    let n = tracks[0][clip].len();
                    for i in (0..n).step_by(7) {
                        for j in (0..n).step_by(11) {
                            let change = |b: usize| {
                                let (a, c) = (tracks[b][clip][i], tracks[b][clip][j]);
                                (c.0 - a.0, c.1 - a.1)
                            };
                            let reference = change(0);
                            for b in 1..tracks.len() {
                                let other = change(b);
                                worst = worst
                                    .max((other.0 - reference.0).abs())
                                    .max((other.1 - reference.1).abs());
                            }
                        }
                    }
                }
                assert!(
                    worst <= 1.5,
                    "{engine:?} {side:?} scapula {scapula}: {worst} deg"
                );
                println!("{engine:?} {side:?} scapula {scapula}: clavicle motion differs by <= {worst:.2e} deg across T, A and arms-down binds");
            }
        }
    }
}

#[test]
fn a_scapula_bone_follows_the_data_scapula() {
    let solver = solver(Side::Right);
    for engine in Engine::ALL {
        let synthetic = synthetic(engine, Bind::TPose, Side::Right, true);
        let rig = Rig::new(&solver, &synthetic.description).unwrap();
        let w = synthetic.w;
        let bind_arm = Bind::TPose.arm();
        let data = |d: DVec3| {
            let pose = solver.evaluate_direction_f64(d).unwrap();
            pose.sc * pose.ac
        };
        let mut worst: f64 = 0.0;
        for (_, clip) in all_clips() {
            for pose in clip.iter().step_by(10) {
                let input = input(&synthetic, Bind::TPose, pose, 1.0, Quat::IDENTITY);
                let output = rig.evaluate(&input).unwrap();
                // The scapula bone's model rotation, and its change in the
                // anatomical thorax frame since the bind.
                let scapula =
                    q64(input.thorax) * q64(output.clavicle_local) * q64(output.scapula_local);
                let thorax_frame = q64(input.thorax) * synthetic.thorax_bind.conjugate();
                let relative_model = thorax_frame.conjugate()
                    * scapula
                    * synthetic.scapula_bind.unwrap().conjugate();
                let expected = data(pose.arm) * data(bind_arm).conjugate();
                let expected_model = to_model(w, expected);
                let error = angle_between(relative_model, expected_model);
                worst = worst.max(error);
            }
        }
        assert!(worst < 1e-5, "{engine:?}: {worst}");
        println!("{engine:?}: the scapula bone turns by the data's ST within {worst:.1e} rad");
    }
}

#[test]
fn weight_blends_from_the_animation_to_the_data() {
    let solver = solver(Side::Right);
    let synthetic = synthetic(Engine::Unity, Bind::TPose, Side::Right, false);
    let rig = Rig::new(&solver, &synthetic.description).unwrap();
    let animation = Quat::from_xyzw(0.05, 0.1, -0.02, 0.99).normalize();
    for (_, clip) in all_clips() {
        for pose in clip.iter().step_by(20) {
            let at = |weight: f32| {
                let input = input(&synthetic, Bind::TPose, pose, weight, animation);
                (input, rig.evaluate(&input).unwrap())
            };
            let (input0, zero) = at(0.0);
            assert_eq!(
                zero.clavicle_local, animation,
                "weight 0 is the animation's clavicle"
            );
            let (_, one) = at(1.0);
            let mut previous = q64(zero.clavicle_local);
            let whole = angle_between(q64(zero.clavicle_local), q64(one.clavicle_local));
            for step in 1..=10 {
                let weight = step as f32 / 10.0;
                let (input, blended) = at(weight);
                // The arm is where it was asked at every weight.
                assert!(
                    angle_between(
                        model_upper_arm(&synthetic, &input, &blended),
                        q64(input.upper_arm)
                    ) < 1e-5
                );
                // Smooth: equal steps of weight, equal steps of rotation.
                let step_angle = angle_between(previous, q64(blended.clavicle_local));
                assert!(
                    (step_angle - whole / 10.0).abs() < 1e-4,
                    "{step_angle} {whole}"
                );
                previous = q64(blended.clavicle_local);
            }
            assert!(
                angle_between(
                    model_upper_arm(&synthetic, &input0, &zero),
                    q64(input0.upper_arm)
                ) < 1e-5
            );
        }
    }
}

/// The reflection across the character's sagittal plane, in model coordinates.
fn mirror_matrix(engine: Engine) -> DMat3 {
    let w = engine.anatomy_to_model();
    w * DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0)) * w.inverse()
}

fn mirror_rotation(m: DMat3, q: DQuat) -> DQuat {
    DQuat::from_mat3(&(m * DMat3::from_quat(q) * m)).normalize()
}

#[test]
fn the_left_side_is_the_mirror_image() {
    let right_solver = solver(Side::Right);
    let left_solver = solver(Side::Left);
    let mut worst: f64 = 0.0;
    for engine in Engine::ALL {
        for scapula in [false, true] {
            let right = synthetic(engine, Bind::APose, Side::Right, scapula);
            let m = mirror_matrix(engine);
            // The left rig: the right one's bones mirrored in model space.
            let mirror_bone = |bone: Bone| Bone {
                rotation: mirror_rotation(m, q64(bone.rotation)).as_quat(),
                position: (m * bone.position.as_dvec3()).as_vec3(),
            };
            let d = right.description;
            let left_description = RigDescription {
                thorax: mirror_bone(d.thorax),
                clavicle: mirror_bone(d.clavicle),
                scapula: d.scapula.map(mirror_bone),
                upper_arm: mirror_bone(d.upper_arm),
                elbow: (m * d.elbow.as_dvec3()).as_vec3(),
                ..d
            };
            let right_rig = Rig::new(&right_solver, &d).unwrap();
            let left_rig = Rig::new(&left_solver, &left_description).unwrap();
            for (_, clip) in all_clips() {
                for pose in clip.iter().step_by(6) {
                    let input = input(&right, Bind::APose, pose, 0.7, Quat::from_rotation_y(0.1));
                    let mirrored = RigInput {
                        thorax: mirror_rotation(m, q64(input.thorax)).as_quat(),
                        upper_arm: mirror_rotation(m, q64(input.upper_arm)).as_quat(),
                        clavicle_local: mirror_rotation(m, q64(input.clavicle_local)).as_quat(),
                        weight: input.weight,
                    };
                    let a = right_rig.evaluate(&input).unwrap();
                    let b = left_rig.evaluate(&mirrored).unwrap();
                    for (x, y) in [
                        (a.clavicle_local, b.clavicle_local),
                        (a.scapula_local, b.scapula_local),
                        (a.upper_arm_local, b.upper_arm_local),
                    ] {
                        let error = angle_between(mirror_rotation(m, q64(x)), q64(y));
                        worst = worst.max(error);
                        assert!(error < 1e-5, "{engine:?} scapula {scapula}: {error}");
                    }
                }
            }
        }
    }
    println!("left rigs give the mirrored outputs within {worst:.1e} rad");
}

#[test]
fn bad_descriptions_and_inputs_are_errors() {
    let right = solver(Side::Right);
    let good = synthetic(Engine::Unity, Bind::TPose, Side::Right, false).description;
    let field = |result: Result<Rig, Error>| match result {
        Err(Error::InvalidRig { field, .. }) => field,
        Err(other) => panic!("expected InvalidRig, got {other}"),
        Ok(_) => panic!("expected InvalidRig, got a rig"),
    };
    let mut d = good;
    d.up = Some(Vec3::new(0.0, 0.2, 1.0));
    assert_eq!(field(Rig::new(&right, &d)), "forward");
    let mut d = good;
    d.upper_arm.position = d.clavicle.position;
    assert_eq!(field(Rig::new(&right, &d)), "upper_arm.position");
    let mut d = good;
    d.elbow = d.upper_arm.position;
    assert_eq!(field(Rig::new(&right, &d)), "elbow");
    // A right solver on a left clavicle.
    let left_rig = synthetic(Engine::Unity, Bind::TPose, Side::Left, false).description;
    assert_eq!(field(Rig::new(&right, &left_rig)), "upper_arm.position");
    let message = Rig::new(&right, &left_rig).unwrap_err().to_string();
    assert!(message.contains("left side"), "{message}");
    // NaN and zero rotations.
    let mut d = good;
    d.clavicle.rotation = Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0);
    assert_eq!(
        Rig::new(&right, &d).unwrap_err(),
        Error::NotFiniteInput {
            input: "clavicle.rotation"
        }
    );
    let mut d = good;
    d.thorax.rotation = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
    assert_eq!(
        Rig::new(&right, &d).unwrap_err(),
        Error::ZeroLength {
            input: "thorax.rotation"
        }
    );

    let rig = Rig::new(&right, &good).unwrap();
    let ok = RigInput {
        thorax: good.thorax.rotation,
        upper_arm: good.upper_arm.rotation,
        clavicle_local: Quat::IDENTITY,
        weight: 1.0,
    };
    assert!(rig.evaluate(&ok).is_ok());
    for (bad, expected) in [
        (
            RigInput {
                thorax: Quat::from_xyzw(0.0, f32::INFINITY, 0.0, 1.0),
                ..ok
            },
            Error::NotFiniteInput {
                input: "input.thorax",
            },
        ),
        (
            RigInput {
                upper_arm: Quat::from_xyzw(0.0, 0.0, 0.0, 0.0),
                ..ok
            },
            Error::ZeroLength {
                input: "input.upper_arm",
            },
        ),
        (
            RigInput {
                clavicle_local: Quat::from_xyzw(f32::NAN, 0.0, 0.0, 0.0),
                ..ok
            },
            Error::NotFiniteInput {
                input: "input.clavicle_local",
            },
        ),
        (
            RigInput {
                weight: f32::NAN,
                ..ok
            },
            Error::NotFiniteInput {
                input: "input.weight",
            },
        ),
        (
            RigInput { weight: 1.5, ..ok },
            Error::InvalidWeight { weight: 1.5 },
        ),
        (
            RigInput {
                weight: -0.01,
                ..ok
            },
            Error::InvalidWeight {
                weight: f64::from(-0.01f32),
            },
        ),
    ] {
        assert_eq!(rig.evaluate(&bad).unwrap_err(), expected);
        // Batches are all or nothing: one bad element, nothing written.
        let inputs = [ok, ok, bad, ok];
        let mut out = [UNWRITTEN; 4];
        let error = rig.evaluate_batch(&inputs, &mut out).unwrap_err();
        assert!(matches!(error, Error::Batch { index: 2, .. }), "{error}");
        assert!(out.iter().all(|o| *o == UNWRITTEN));
    }
    // A batch equals the single calls.
    let inputs = [ok; 3];
    let mut out = [rig.bind_locals(); 3];
    rig.evaluate_batch(&inputs, &mut out).unwrap();
    assert!(out.iter().all(|o| *o == rig.evaluate(&ok).unwrap()));
}

/// Several faults at once: the error names the first in field order
/// (thorax, upper arm, the animation's clavicle, weight), whichever path
/// would have answered, single calls and batches alike, on rigs with and
/// without a scapula bone and for both sides; and a faulty input never
/// gives an output.
#[test]
fn the_first_fault_in_field_order_is_the_error() {
    let zero = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
    let inf = Quat::from_xyzw(0.0, f32::INFINITY, 0.0, 1.0);
    let nan = Quat::from_xyzw(0.3, f32::NAN, 0.0, 1.0);
    // Huge and tiny but finite: valid, and far from f32's working range.
    let huge = Quat::from_xyzw(0.0, 0.0, 3e18, 4e18);
    let tiny = Quat::from_xyzw(3e-19, 0.0, 0.0, 4e-19);
    let fault = |q: Quat, field: &'static str| -> Option<Error> {
        if !q.is_finite() {
            Some(Error::NotFiniteInput { input: field })
        } else if q == zero {
            Some(Error::ZeroLength { input: field })
        } else {
            None
        }
    };
    let mut cases = [0usize; 2];
    for (engine, bind, side, scapula) in [
        (Engine::Unity, Bind::TPose, Side::Right, false),
        (Engine::Unreal, Bind::APose, Side::Left, true),
    ] {
        let rig = synthetic(engine, bind, side, scapula);
        let solver = solver(side);
        let built = Rig::new(&solver, &rig.description).unwrap();
        let ok = input(&rig, bind, &clips()[0].1[3], 1.0, animated_clavicle(&rig));
        for thorax in [ok.thorax, huge, inf, nan, zero] {
            for upper_arm in [ok.upper_arm, tiny, nan, zero, inf] {
                for clavicle_local in [ok.clavicle_local, nan, zero] {
                    for weight in [1.0, 0.5, 0.0, f32::NAN, 1.5] {
                        let case = RigInput {
                            thorax,
                            upper_arm,
                            clavicle_local,
                            weight,
                        };
                        let expected = fault(thorax, "input.thorax")
                            .or_else(|| fault(upper_arm, "input.upper_arm"))
                            .or_else(|| fault(clavicle_local, "input.clavicle_local"))
                            .or_else(|| {
                                weight.is_nan().then_some(Error::NotFiniteInput {
                                    input: "input.weight",
                                })
                            })
                            .or_else(|| {
                                (!(0.0..=1.0).contains(&weight)).then_some(Error::InvalidWeight {
                                    weight: f64::from(weight),
                                })
                            });
                        let got = built.evaluate(&case);
                        let batch =
                            built.evaluate_batch(&[ok, case], &mut [built.bind_locals(); 2]);
                        match expected {
                            Some(error) => {
                                assert_eq!(got.unwrap_err(), error, "{case:?}");
                                let Err(Error::Batch {
                                    index: 1,
                                    error: source,
                                }) = batch
                                else {
                                    panic!("{case:?}: {batch:?}");
                                };
                                assert_eq!(*source, error, "{case:?}");
                                cases[0] += 1;
                            }
                            None => {
                                let output = got.unwrap_or_else(|e| panic!("{case:?}: {e}"));
                                assert!(output.upper_arm_local.is_finite(), "{case:?}");
                                assert!(batch.is_ok(), "{case:?}");
                                cases[1] += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    assert_eq!(cases, [726, 24], "faulty and valid cases");
}

/// The fast path's outputs against the reference's: each within 1e-5 rad
/// and of the same sign (the same quaternion, not only the same rotation:
/// an engine blending outputs of the two paths must not meet a sign flip);
/// the largest angle and the largest departure from unit length.
fn against_reference(fast: &RigOutput, exact: &RigOutput, case: &str) -> (f64, f64) {
    let (mut worst, mut worst_length) = (0.0f64, 0.0f64);
    for (got, want) in [
        (fast.clavicle_local, exact.clavicle_local),
        (fast.scapula_local, exact.scapula_local),
        (fast.upper_arm_local, exact.upper_arm_local),
    ] {
        let error = angle_between(got.as_dquat(), q64(want));
        assert!(error < 1e-5, "{case}: {error}");
        assert!(
            got.as_dquat().dot(q64(want)) > 0.0,
            "{case}: {got:?} {want:?}"
        );
        worst = worst.max(error);
        worst_length = worst_length.max((got.as_dquat().length() - 1.0).abs());
    }
    (worst, worst_length)
}

/// The per-frame fast path (f32, in the rig's own axes, the baked girdle)
/// gives the reference's outputs (f64 in ISB axes, the exact inversion):
/// every rig, every clip every 8th frame, weights 1, 0.6 and 0 with an
/// animated clavicle away from its bind; each output unit and within
/// 1e-5 rad of the reference's, of the same sign.
#[test]
fn the_fast_path_gives_the_reference_outputs() {
    let solvers = [solver(Side::Right), solver(Side::Left)];
    let (mut worst, mut worst_length, mut cases): (f64, f64, usize) = (0.0, 0.0, 0);
    for (engine, bind, side, scapula) in every_rig() {
        let synthetic = synthetic(engine, bind, side, scapula);
        let rig = Rig::new(&solvers[side as usize], &synthetic.description).unwrap();
        let animated = animated_clavicle(&synthetic);
        for (name, clip) in all_clips() {
            for pose in clip.iter().step_by(8) {
                for weight in [1.0, 0.6, 0.0] {
                    let input = input(&synthetic, bind, pose, weight, animated);
                    let fast = rig.evaluate(&input).unwrap();
                    let exact = rig.evaluate_exact(&input).unwrap();
                    let case =
                        format!("{engine:?} {bind:?} {side:?} scapula {scapula} {name} w {weight}");
                    let (error, length) = against_reference(&fast, &exact, &case);
                    worst = worst.max(error);
                    worst_length = worst_length.max(length);
                    cases += 1;
                }
            }
        }
    }
    assert!(worst_length < 1e-6, "{worst_length}");
    println!("{cases} frames: fast within {worst:.1e} rad of the reference, unit within {worst_length:.1e}");
}

/// The fast path gives the reference's outputs on tables of other shapes
/// too (two planes 90° apart; planes beyond the frontal and sagittal ones;
/// uneven elevations), whose baked maps have their own pieces and clavicle
/// line aims: every engine and bind without a scapula bone (the rigs that
/// read the baked aim) and one with, both sides, every clip every 16th
/// frame at weights 1 and 0.6; each output within 1e-5 rad of the
/// reference's and of its sign, and batches the single calls exactly.
#[test]
fn the_fast_path_gives_the_reference_outputs_on_other_tables() {
    let tables = common::other_tables();
    let (mut worst, mut cases) = (0.0f64, 0usize);
    for (_, text) in &tables {
        let solvers = Side::ALL.map(|side| {
            Solver::from_table_text(
                text,
                Options {
                    side,
                    ..Options::default()
                },
            )
            .unwrap()
        });
        for (engine, bind, side, scapula) in every_rig() {
            if scapula && !(engine == Engine::Unity && bind == Bind::ALL[0]) {
                continue;
            }
            let synthetic = synthetic(engine, bind, side, scapula);
            let rig = Rig::new(&solvers[side as usize], &synthetic.description).unwrap();
            let animated = animated_clavicle(&synthetic);
            let mut inputs = Vec::new();
            for (_, clip) in all_clips() {
                for pose in clip.iter().step_by(16) {
                    for weight in [1.0, 0.6] {
                        inputs.push(input(&synthetic, bind, pose, weight, animated));
                    }
                }
            }
            let mut batch = vec![rig.bind_locals(); inputs.len()];
            rig.evaluate_batch(&inputs, &mut batch).unwrap();
            for (input, batched) in inputs.iter().zip(&batch) {
                let fast = rig.evaluate(input).unwrap();
                assert_eq!(*batched, fast, "{engine:?} {bind:?} {side:?} {scapula}");
                let exact = rig.evaluate_exact(input).unwrap();
                let case = format!("{engine:?} {bind:?} {side:?} scapula {scapula}");
                worst = worst.max(against_reference(&fast, &exact, &case).0);
                cases += 1;
            }
        }
    }
    assert!(cases > 3 * 20 * 100, "{cases}");
    println!("{cases} frames on 3 other tables: fast within {worst:.1e} rad of the reference");
}

/// A batch gives exactly the single calls, element by element: every rig,
/// a clip's frames at weights 1, 0.6 and 0 in turn and then all at weight 1
/// (whose groups of four a rig without a scapula bone answers component by
/// component), a count that leaves three over the batch's groups of four,
/// one frame with a thorax so small that f32 cannot scale the arm (its
/// group of four takes the single calls' f64 path).
#[test]
fn a_batch_is_its_single_calls() {
    let solvers = [solver(Side::Right), solver(Side::Left)];
    let mut compared = 0;
    for (engine, bind, side, scapula) in every_rig() {
        let synthetic = synthetic(engine, bind, side, scapula);
        let rig = Rig::new(&solvers[side as usize], &synthetic.description).unwrap();
        let animated = animated_clavicle(&synthetic);
        let (_, clip) = &all_clips()[0];
        // Weights mixed within each group of four, and all at 1 (the
        // groups that a rig without a scapula bone answers four at once).
        for weights in [[1.0, 0.6, 0.0], [1.0; 3]] {
            let mut inputs: Vec<RigInput> = clip
                .iter()
                .step_by(3)
                .enumerate()
                .map(|(k, pose)| input(&synthetic, bind, pose, weights[k % 3], animated))
                .collect();
            inputs.truncate(4 * (inputs.len() / 4 - 1) + 3);
            inputs[5].thorax *= 1e-21;
            let mut out = vec![rig.bind_locals(); inputs.len()];
            rig.evaluate_batch(&inputs, &mut out).unwrap();
            for (input, output) in inputs.iter().zip(&out) {
                assert_eq!(
                    *output,
                    rig.evaluate(input).unwrap(),
                    "{engine:?} {bind:?} {side:?} {weights:?}"
                );
                compared += 1;
            }
        }
    }
    assert!(compared > 100 * every_rig().len(), "{compared}");
}

/// A rig on a solver that rejects the extension answers a batch all or
/// nothing, as arm mode's batches do: one arm outside the measured
/// directions fails the whole batch, naming its index, before any output is
/// written, wherever it stands among the groups of four the batch takes at
/// once; without it the same batch is its single calls. (Such a rig needs a
/// reference arm inside the data: a T-pose's, in the frontal plane, inverts
/// to a nominal plane below the table's and is refused, tested too.)
#[test]
fn a_rejecting_rigs_batch_is_all_or_nothing() {
    let rejecting = Solver::new(Options {
        out_of_range: shoulder_ik::OutOfRange::Reject,
        ..Options::default()
    })
    .unwrap();
    let mut synthetic = synthetic(Engine::Unity, Bind::TPose, Side::Right, false);
    assert!(matches!(
        Rig::new(&rejecting, &synthetic.description),
        Err(Error::OutsideData { .. })
    ));
    // The reference arm moved into the data (60 deg of elevation in the
    // scapular plane); only the elbow's position tells rig mode where it is.
    let w = synthetic.w;
    let model = |arm: DVec3| w * arm;
    let reference_arm = model(direction_from_angles_deg(60.0, 40.0));
    let shoulder = synthetic.description.upper_arm.position.as_dvec3();
    synthetic.description.elbow = (shoulder + reference_arm * 0.29).as_vec3();
    let rig = Rig::new(&rejecting, &synthetic.description).unwrap();
    // A frame whose upper arm is turned from the reference so that the
    // elbow points along `arm` (anatomical), the thorax as in the reference.
    let frame = |arm: DVec3| {
        let turn = DQuat::from_rotation_arc(reference_arm, model(arm).normalize());
        RigInput {
            thorax: synthetic.description.thorax.rotation,
            upper_arm: (turn * synthetic.upper_arm_bind).as_quat(),
            clavicle_local: Quat::IDENTITY,
            weight: 1.0,
        }
    };
    // Inside the table: 55-95 deg of elevation in the scapular plane; and
    // one arm hanging at 10 deg (the extension).
    let inside: Vec<RigInput> = (0..9)
        .map(|k| frame(direction_from_angles_deg(55.0 + 5.0 * k as f64, 40.0)))
        .collect();
    let hanging = frame(direction_from_angles_deg(10.0, 40.0));
    assert!(matches!(
        rig.evaluate(&hanging),
        Err(Error::OutsideData { .. })
    ));
    for at in [0, 3, 4, 8] {
        let mut batch = inside.clone();
        batch[at] = hanging;
        let mut out = vec![UNWRITTEN; batch.len()];
        let error = rig.evaluate_batch(&batch, &mut out).unwrap_err();
        assert!(
            matches!(error, Error::Batch { index, .. } if index == at),
            "{error:?}"
        );
        assert!(
            out.iter().all(|output| *output == UNWRITTEN),
            "the hanging arm at {at}: outputs written before the error"
        );
    }
    let mut out = vec![UNWRITTEN; inside.len()];
    rig.evaluate_batch(&inside, &mut out).unwrap();
    for (input, output) in inside.iter().zip(&out) {
        assert_eq!(*output, rig.evaluate(input).unwrap());
    }
}
