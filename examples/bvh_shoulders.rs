// SPDX-License-Identifier: MIT OR Apache-2.0
//! Natural shoulders on a motion clip: reads a BVH file, runs rig mode on both
//! arms of every frame, writes a BVH with the new clavicle and upper-arm
//! rotations, and prints a summary per side.
//!
//! ```text
//! cargo run --release --example bvh_shoulders -- IN.bvh OUT.bvh [--forward x|z|-x|-z] [--weight W]
//! cargo run --release --example bvh_shoulders -- --generate examples/data/arm_raises.bvh
//! ```
//!
//! The skeleton needs a chest joint (`Chest`, `Chest2`, `Spine2`, `Spine1`,
//! `UpperChest` or `spine_03`), and per side a clavicle (`LeftShoulder`,
//! `LeftCollar`, `clavicle_l`), an upper arm (`LeftArm`, `LeftUpArm`,
//! `upperarm_l`) and a forearm (`LeftForeArm`, `LeftLowArm`, `lowerarm_l`).
//! BVH is right-handed with y up; the character faces `--forward` (default
//! +z). The bind pose is the skeleton with every rotation zero (its offsets).
//! `--generate` writes a synthetic clip (both arms raised sideways and
//! forward, a walk-like swing, the chest swaying) that needs no licence.

use glam::{DQuat, DVec3, Vec3};
use shoulder_ik::axes::Axes;
use shoulder_ik::rig::{Bone, Rig, RigDescription, RigInput};
use shoulder_ik::{Axis, EulerSequence, Options, Side, Solver};
use std::fmt::Write as _;
use std::process::ExitCode;

/// One joint of the hierarchy.
#[derive(Clone, Debug)]
struct Joint {
    name: String,
    parent: Option<usize>,
    offset: DVec3,
    channels: Vec<String>,
    /// Index of this joint's first channel in a frame's values.
    first_channel: usize,
    /// The end site's offset, for joints that have one.
    end_site: Option<DVec3>,
}

#[derive(Clone, Debug)]
struct Clip {
    joints: Vec<Joint>,
    frame_time: f64,
    frames: Vec<Vec<f64>>,
}

fn parse(text: &str) -> Result<Clip, String> {
    let mut tokens = text.split_whitespace().peekable();
    let mut next = |what: &str| {
        tokens
            .next()
            .ok_or_else(|| format!("unexpected end: expected {what}"))
    };
    if next("HIERARCHY")? != "HIERARCHY" {
        return Err("not a BVH file (no HIERARCHY)".into());
    }
    let mut joints: Vec<Joint> = Vec::new();
    let mut stack: Vec<usize> = Vec::new();
    let mut channel_count = 0;
    let mut in_end_site = false;
    loop {
        let token = next("a joint")?;
        match token {
            "ROOT" | "JOINT" => {
                let name = next("a name")?.to_string();
                joints.push(Joint {
                    name,
                    parent: stack.last().copied(),
                    offset: DVec3::ZERO,
                    channels: Vec::new(),
                    first_channel: channel_count,
                    end_site: None,
                });
            }
            "End" => {
                next("Site")?;
                in_end_site = true;
            }
            "{" => {
                if !in_end_site {
                    stack.push(joints.len() - 1);
                }
            }
            "}" => {
                if in_end_site {
                    in_end_site = false;
                } else {
                    stack.pop();
                    if stack.is_empty() {
                        break;
                    }
                }
            }
            "OFFSET" => {
                let mut v = [0.0; 3];
                for value in &mut v {
                    *value = next("a number")?
                        .parse()
                        .map_err(|e| format!("OFFSET: {e}"))?;
                }
                let joint = joints.last_mut().ok_or("OFFSET before a joint")?;
                if in_end_site {
                    joint.end_site = Some(DVec3::from_array(v));
                } else {
                    joint.offset = DVec3::from_array(v);
                }
            }
            "CHANNELS" => {
                let count: usize = next("a count")?
                    .parse()
                    .map_err(|e| format!("CHANNELS: {e}"))?;
                let joint = joints.last_mut().ok_or("CHANNELS before a joint")?;
                joint.first_channel = channel_count;
                for _ in 0..count {
                    joint.channels.push(next("a channel")?.to_string());
                }
                channel_count += count;
            }
            other => return Err(format!("unexpected `{other}` in the hierarchy")),
        }
    }
    if next("MOTION")? != "MOTION" {
        return Err("expected MOTION".into());
    }
    next("Frames:")?;
    let frame_count: usize = next("a count")?
        .parse()
        .map_err(|e| format!("Frames: {e}"))?;
    next("Frame")?;
    next("Time:")?;
    let frame_time: f64 = next("a time")?
        .parse()
        .map_err(|e| format!("Frame Time: {e}"))?;
    let mut frames = Vec::with_capacity(frame_count);
    for frame in 0..frame_count {
        let mut values = Vec::with_capacity(channel_count);
        for _ in 0..channel_count {
            values.push(
                next("a value")?
                    .parse()
                    .map_err(|e| format!("frame {frame}: {e}"))?,
            );
        }
        frames.push(values);
    }
    Ok(Clip {
        joints,
        frame_time,
        frames,
    })
}

fn write(clip: &Clip) -> String {
    let mut out = String::from("HIERARCHY\n");
    fn joint_text(clip: &Clip, index: usize, depth: usize, out: &mut String) {
        let joint = &clip.joints[index];
        let pad = "  ".repeat(depth);
        let kind = if joint.parent.is_none() {
            "ROOT"
        } else {
            "JOINT"
        };
        let _ = writeln!(out, "{pad}{kind} {}\n{pad}{{", joint.name);
        let o = joint.offset;
        let _ = writeln!(out, "{pad}  OFFSET {:.6} {:.6} {:.6}", o.x, o.y, o.z);
        let _ = writeln!(
            out,
            "{pad}  CHANNELS {} {}",
            joint.channels.len(),
            joint.channels.join(" ")
        );
        for (child, _) in clip
            .joints
            .iter()
            .enumerate()
            .filter(|(_, j)| j.parent == Some(index))
        {
            joint_text(clip, child, depth + 1, out);
        }
        if let Some(e) = joint.end_site {
            let _ = writeln!(
                out,
                "{pad}  End Site\n{pad}  {{\n{pad}    OFFSET {:.6} {:.6} {:.6}\n{pad}  }}",
                e.x, e.y, e.z
            );
        }
        let _ = writeln!(out, "{pad}}}");
    }
    joint_text(clip, 0, 0, &mut out);
    let _ = writeln!(
        out,
        "MOTION\nFrames: {}\nFrame Time: {:.6}",
        clip.frames.len(),
        clip.frame_time
    );
    for frame in &clip.frames {
        let line: Vec<String> = frame.iter().map(|v| format!("{v:.5}")).collect();
        out.push_str(&line.join(" "));
        out.push('\n');
    }
    out
}

/// The joint's rotation channels as an intrinsic sequence and their indices in the frame.
fn rotation_channels(joint: &Joint) -> Option<(EulerSequence, [usize; 3])> {
    let mut axes = Vec::new();
    let mut indices = Vec::new();
    for (k, channel) in joint.channels.iter().enumerate() {
        let axis = match channel.as_str() {
            "Xrotation" => Axis::X,
            "Yrotation" => Axis::Y,
            "Zrotation" => Axis::Z,
            _ => continue,
        };
        axes.push(axis);
        indices.push(joint.first_channel + k);
    }
    let sequence = EulerSequence::new([*axes.first()?, *axes.get(1)?, *axes.get(2)?])?;
    Some((sequence, [indices[0], indices[1], indices[2]]))
}

fn local_rotation(joint: &Joint, frame: &[f64]) -> DQuat {
    match rotation_channels(joint) {
        Some((sequence, [a, b, c])) => {
            sequence.to_quat([frame[a], frame[b], frame[c]].map(f64::to_radians))
        }
        None => DQuat::IDENTITY,
    }
}

fn set_local_rotation(joint: &Joint, frame: &mut [f64], rotation: DQuat) {
    if let Some((sequence, [a, b, c])) = rotation_channels(joint) {
        let angles = sequence.from_quat(rotation).map(f64::to_degrees);
        frame[a] = angles[0];
        frame[b] = angles[1];
        frame[c] = angles[2];
    }
}

/// Bind positions: offsets accumulated with every rotation zero.
fn bind_positions(clip: &Clip) -> Vec<DVec3> {
    let mut positions: Vec<DVec3> = Vec::with_capacity(clip.joints.len());
    for joint in &clip.joints {
        positions.push(match joint.parent {
            Some(parent) => positions[parent] + joint.offset,
            None => joint.offset,
        });
    }
    positions
}

fn find(clip: &Clip, names: &[&str]) -> Option<usize> {
    names.iter().find_map(|name| {
        clip.joints
            .iter()
            .position(|j| j.name.eq_ignore_ascii_case(name))
    })
}

/// The joints of one side: clavicle, upper arm, forearm.
fn side_joints(clip: &Clip, side: Side) -> Option<[usize; 3]> {
    let (clavicle, arm, forearm) = match side {
        Side::Left => (
            &["LeftShoulder", "LeftCollar", "clavicle_l"][..],
            &["LeftArm", "LeftUpArm", "upperarm_l"][..],
            &["LeftForeArm", "LeftLowArm", "lowerarm_l"][..],
        ),
        Side::Right => (
            &["RightShoulder", "RightCollar", "clavicle_r"][..],
            &["RightArm", "RightUpArm", "upperarm_r"][..],
            &["RightForeArm", "RightLowArm", "lowerarm_r"][..],
        ),
    };
    Some([
        find(clip, clavicle)?,
        find(clip, arm)?,
        find(clip, forearm)?,
    ])
}

/// Per side: the largest clavicle step per frame and the range of its aim.
#[derive(Default)]
struct Summary {
    largest_step_deg: f64,
    largest_arm_step_deg: f64,
    elevation_range: [f64; 2],
    protraction_range: [f64; 2],
    worst_arm_error_rad: f64,
}

fn process(clip: &mut Clip, forward: Vec3, weight: f32) -> Result<Vec<(Side, Summary)>, String> {
    let chest = find(
        clip,
        &[
            "Chest2",
            "Chest",
            "UpperChest",
            "Spine2",
            "Spine1",
            "spine_03",
        ],
    )
    .ok_or("no chest joint found")?;
    let positions = bind_positions(clip);
    let bind_rotations = model_rotations_of(&clip.joints, &vec![0.0; clip.frames[0].len()]);
    let mut summaries = Vec::new();
    for side in Side::ALL {
        let Some([clavicle, arm, forearm]) = side_joints(clip, side) else {
            continue;
        };
        if clip.joints[clavicle].parent != Some(chest) || clip.joints[arm].parent != Some(clavicle)
        {
            return Err(format!(
                "{side:?}: the clavicle must be a child of the chest and the upper arm of the clavicle"
            ));
        }
        let solver = Solver::new(Options {
            side,
            ..Options::default()
        })
        .map_err(|e| e.to_string())?;
        let bone = |index: usize| Bone {
            rotation: bind_rotations[index].as_quat(),
            position: positions[index].as_vec3(),
        };
        let rig = Rig::new(
            &solver,
            &RigDescription {
                axes: Axes::Isb,
                up: Some(Vec3::Y),
                forward: Some(forward),
                thorax: bone(chest),
                clavicle: bone(clavicle),
                scapula: None,
                upper_arm: bone(arm),
                elbow: positions[forearm].as_vec3(),
            },
        )
        .map_err(|e| format!("{side:?}: {e}"))?;
        let mut summary = Summary {
            elevation_range: [f64::MAX, f64::MIN],
            protraction_range: [f64::MAX, f64::MIN],
            ..Summary::default()
        };
        let bone_vector = positions[arm] - positions[clavicle];
        let mut previous: Option<(DVec3, DVec3)> = None;
        for frame in clip.frames.iter_mut() {
            let model = model_rotations_of(&clip.joints, frame);
            let input = RigInput {
                thorax: model[chest].as_quat(),
                upper_arm: model[arm].as_quat(),
                clavicle_local: local_rotation(&clip.joints[clavicle], frame).as_quat(),
                weight,
            };
            let output = rig.evaluate(&input).map_err(|e| e.to_string())?;
            let clavicle_local = output.clavicle_local.as_dquat().normalize();
            let arm_local = output.upper_arm_local.as_dquat().normalize();
            set_local_rotation(&clip.joints[clavicle], frame, clavicle_local);
            set_local_rotation(&clip.joints[arm], frame, arm_local);
            // Measured on the written frame.
            let written = model_rotations_of(&clip.joints, frame);
            summary.worst_arm_error_rad = summary
                .worst_arm_error_rad
                .max(shoulder_ik::angle_between(written[arm], model[arm]));
            let to_body = bind_rotations[chest] * model[chest].conjugate();
            let direction = (to_body * written[clavicle] * bone_vector).normalize();
            let arm_direction = (to_body
                * model[arm]
                * bind_rotations[arm].conjugate()
                * (positions[forearm] - positions[arm]))
                .normalize();
            let f = forward.as_dvec3().normalize();
            let right = f.cross(DVec3::Y);
            let lateral = if side == Side::Right { right } else { -right };
            let elevation = direction.y.asin().to_degrees();
            let protraction = direction.dot(f).atan2(direction.dot(lateral)).to_degrees();
            summary.elevation_range = [
                summary.elevation_range[0].min(elevation),
                summary.elevation_range[1].max(elevation),
            ];
            summary.protraction_range = [
                summary.protraction_range[0].min(protraction),
                summary.protraction_range[1].max(protraction),
            ];
            if let Some((last, last_arm)) = previous {
                summary.largest_step_deg = summary
                    .largest_step_deg
                    .max(last.angle_between(direction).to_degrees());
                summary.largest_arm_step_deg = summary
                    .largest_arm_step_deg
                    .max(last_arm.angle_between(arm_direction).to_degrees());
            }
            previous = Some((direction, arm_direction));
        }
        summaries.push((side, summary));
    }
    if summaries.is_empty() {
        return Err("no clavicle, upper arm and forearm joints found".into());
    }
    Ok(summaries)
}

/// Model rotations of every joint in one frame (root translation ignored).
fn model_rotations_of(joints: &[Joint], frame: &[f64]) -> Vec<DQuat> {
    let mut rotations: Vec<DQuat> = Vec::with_capacity(joints.len());
    for joint in joints {
        let local = local_rotation(joint, frame);
        rotations.push(match joint.parent {
            Some(parent) => rotations[parent] * local,
            None => local,
        });
    }
    rotations
}

/// A synthetic clip: a skeleton facing +z in centimetres, both arms raised
/// sideways and forward, a walk-like swing and a reach, the chest swaying.
fn generate() -> String {
    let joints: [(&str, Option<&str>, [f64; 3]); 10] = [
        ("Hips", None, [0.0, 95.0, 0.0]),
        ("Spine", Some("Hips"), [0.0, 10.0, 0.0]),
        ("Chest", Some("Spine"), [0.0, 25.0, -1.0]),
        ("LeftShoulder", Some("Chest"), [2.5, 12.0, 2.0]),
        ("LeftArm", Some("LeftShoulder"), [16.5, 1.0, -4.0]),
        ("LeftForeArm", Some("LeftArm"), [0.0, -29.0, 0.0]),
        ("RightShoulder", Some("Chest"), [-2.5, 12.0, 2.0]),
        ("RightArm", Some("RightShoulder"), [-16.5, 1.0, -4.0]),
        ("RightForeArm", Some("RightArm"), [0.0, -29.0, 0.0]),
        ("Neck", Some("Chest"), [0.0, 15.0, 0.0]),
    ];
    let mut clip = Clip {
        joints: Vec::new(),
        frame_time: 1.0 / 30.0,
        frames: Vec::new(),
    };
    let mut channel = 0;
    for (name, parent, offset) in joints {
        let channels: Vec<String> = if parent.is_none() {
            [
                "Xposition",
                "Yposition",
                "Zposition",
                "Zrotation",
                "Xrotation",
                "Yrotation",
            ]
            .map(String::from)
            .to_vec()
        } else {
            ["Zrotation", "Xrotation", "Yrotation"]
                .map(String::from)
                .to_vec()
        };
        let count = channels.len();
        clip.joints.push(Joint {
            name: name.into(),
            parent: parent.and_then(|p| clip.joints.iter().position(|j| j.name == p)),
            offset: DVec3::from_array(offset),
            channels,
            first_channel: channel,
            end_site: (name.ends_with("ForeArm") || name == "Neck")
                .then_some(DVec3::new(0.0, -25.0, 0.0)),
        });
        channel += count;
    }
    let frames = 360;
    for i in 0..frames {
        let t = i as f64 / frames as f64;
        let mut frame = vec![0.0; channel];
        frame[1] = 95.0;
        // Chest sway.
        let chest = &clip.joints[2];
        set_local_rotation(
            chest,
            &mut frame,
            DQuat::from_rotation_y(0.12 * (t * 12.0).sin())
                * DQuat::from_rotation_x(0.05 * (t * 7.0).sin()),
        );
        // Arm directions (model, the character facing +z): a raise sideways,
        // a raise forward, a walk swing, a reach across.
        let phase = (t * 4.0).floor() as usize;
        let u = (t * 4.0).fract();
        let s = (u * std::f64::consts::PI).sin();
        for (arm, lateral) in [(4usize, 1.0), (7, -1.0)] {
            let hang = DVec3::NEG_Y;
            let target = match phase {
                0 => DQuat::from_rotation_z(lateral * 2.8 * s) * hang,
                1 => DQuat::from_rotation_x(-2.7 * s) * hang,
                2 => {
                    DQuat::from_rotation_x(0.6 * (u * std::f64::consts::TAU * 2.0).sin() * lateral)
                        * DQuat::from_rotation_z(lateral * 0.12)
                        * hang
                }
                _ => {
                    (DQuat::from_rotation_y(-lateral * 1.2 * s) * DQuat::from_rotation_x(-1.4 * s))
                        * hang
                }
            };
            // The upper arm's model rotation: the shortest arc from its bind
            // direction (−y, straight down) to the target, in the chest's frame.
            let chest_rotation = local_rotation(&clip.joints[2], &frame);
            let local_target = chest_rotation.conjugate() * target;
            let model_arm = DQuat::from_rotation_arc(hang, local_target.normalize());
            // Local to the clavicle, which holds its bind (zero) rotation.
            set_local_rotation(&clip.joints[arm], &mut frame, model_arm);
        }
        clip.frames.push(frame);
    }
    write(&clip)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--generate") {
        let Some(path) = args.get(1) else {
            eprintln!("usage: bvh_shoulders --generate OUT.bvh");
            return ExitCode::FAILURE;
        };
        if let Err(e) = std::fs::write(path, generate()) {
            eprintln!("{path}: {e}");
            return ExitCode::FAILURE;
        }
        println!("wrote {path}");
        return ExitCode::SUCCESS;
    }
    let (Some(input), Some(output)) = (args.first(), args.get(1)) else {
        eprintln!("usage: bvh_shoulders IN.bvh OUT.bvh [--forward x|z|-x|-z] [--weight W]");
        return ExitCode::FAILURE;
    };
    let mut forward = Vec3::Z;
    let mut weight = 1.0f32;
    let mut rest = args[2..].iter();
    while let Some(flag) = rest.next() {
        match (flag.as_str(), rest.next().map(String::as_str)) {
            ("--forward", Some("x")) => forward = Vec3::X,
            ("--forward", Some("-x")) => forward = Vec3::NEG_X,
            ("--forward", Some("z")) => forward = Vec3::Z,
            ("--forward", Some("-z")) => forward = Vec3::NEG_Z,
            ("--weight", Some(w)) => match w.parse() {
                Ok(w) => weight = w,
                Err(_) => {
                    eprintln!("--weight {w}: not a number");
                    return ExitCode::FAILURE;
                }
            },
            _ => {
                eprintln!("unknown option {flag}");
                return ExitCode::FAILURE;
            }
        }
    }
    let text = match std::fs::read_to_string(input) {
        Ok(text) => text,
        Err(e) => {
            eprintln!("{input}: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut clip = match parse(&text) {
        Ok(clip) if !clip.frames.is_empty() => clip,
        Ok(_) => {
            eprintln!("{input}: no frames");
            return ExitCode::FAILURE;
        }
        Err(e) => {
            eprintln!("{input}: {e}");
            return ExitCode::FAILURE;
        }
    };
    match process(&mut clip, forward, weight) {
        Ok(summaries) => {
            println!(
                "{input}: {} frames at {:.1} fps, weight {weight}",
                clip.frames.len(),
                1.0 / clip.frame_time
            );
            let worst = summaries
                .iter()
                .fold(0.0f64, |m, (_, s)| m.max(s.worst_arm_error_rad));
            for (side, s) in summaries {
                println!(
                    "{side:?}: clavicle elevation {:.1}..{:.1} deg, protraction {:.1}..{:.1} deg; largest step {:.2} deg/frame (arm: {:.2}); upper arm kept within {:.1e} rad",
                    s.elevation_range[0], s.elevation_range[1], s.protraction_range[0], s.protraction_range[1],
                    s.largest_step_deg, s.largest_arm_step_deg, s.worst_arm_error_rad
                );
            }
            // The upper arms must end where the clip put them.
            if worst > 1e-4 {
                eprintln!("the written upper arms differ from the clip's by {worst:.1e} rad");
                return ExitCode::FAILURE;
            }
        }
        Err(e) => {
            eprintln!("{input}: {e}");
            return ExitCode::FAILURE;
        }
    }
    if let Err(e) = std::fs::write(output, write(&clip)) {
        eprintln!("{output}: {e}");
        return ExitCode::FAILURE;
    }
    println!("wrote {output}");
    ExitCode::SUCCESS
}
