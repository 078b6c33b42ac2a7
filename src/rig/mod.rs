// SPDX-License-Identifier: MIT OR Apache-2.0
//! Rig mode: the data's shoulder on a game skeleton, from the bind pose to
//! the local rotations an engine stores.
//!
//! A game rig has a thorax bone (chest, upper chest, `spine_05`…), a
//! clavicle bone from the sternoclavicular joint to the shoulder, optionally
//! a scapula bone, and an upper arm from the shoulder to the elbow; its bones
//! carry whatever local axes the artist chose, in the engine's model axes.
//! A [`Rig`] is built once from the bind (reference) pose and then, every
//! frame, turns the animation's thorax and upper-arm rotations into the
//! clavicle (and scapula) rotations the data gives, plus an upper-arm local
//! rotation that puts the arm exactly where the animation asked:
//!
//! 1. **Anatomical frame.** The character's up and forward in model space
//!    give the thorax's anatomical (ISB) axes at bind; they stay fixed to the
//!    thorax bone, so a swaying chest carries them.
//! 2. **Arm direction.** The elbow's bind position, carried by the upper
//!    arm's rotation relative to its bind rotation, gives the humerus
//!    direction in the anatomical thorax frame: arm mode's input. Only the
//!    direction matters for the girdle, so the upper arm's twist and the
//!    bone's own axes play no part.
//! 3. **The data's clavicle line.** Arm mode gives SC and AC for that
//!    direction; with typical adult proportions ([`CLAVICLE_LENGTH`],
//!    [`GH_IN_SCAPULA`]) they place the glenohumeral joint, and the line
//!    from SC to GH is where a game clavicle (SC → shoulder) points. With a
//!    scapula bone the clavicle is the anatomical one (SC → AC).
//! 4. **Relative to the bind.** The clavicle bone turns so that its
//!    elevation and protraction (the spherical angles of its direction in
//!    the thorax frame) change by exactly what the data's line changes by
//!    since the bind arm direction. So the bind replays exactly, and a T-,
//!    A- or arms-down bind of one skeleton moves its clavicle alike. A
//!    scapula bone turns by the data's scapula (ST = SC·AC) relative to its
//!    bind.
//! 5. **The arm stays where asked.** The upper arm's local rotation closes
//!    the chain on the animation's upper arm: its model rotation, twist
//!    included, is the input's.
//!
//! The shoulder joint moves with the clavicle (as a real one does), and so
//! does the hand: run hand IK after rig mode where hand targets matter.
//! `docs/rigging.md` has worked examples.

mod aim;
mod exact;
mod fast;
mod four;
mod validate;

use crate::arm::{gh_line, AC_IN_CLAVICLE};
use crate::axes::{quat_to_isb, vec3_to_isb, Axes};
use crate::error::Error;
use crate::rotation::mirror_sagittal_f64;
use crate::solver::{in_batch, unit, Side, Solver};
use aim::Aim;
use exact::Girdle;
use fast::FastRig;
use glam::{DMat3, DQuat, DVec3, Quat, Vec3};
use validate::{finite_vec, invalid, unit_quat, validate};

pub use crate::arm::{CLAVICLE_LENGTH, GH_IN_SCAPULA};

/// The cosine above which up and forward count as too far from perpendicular (15°).
const PERPENDICULAR_COSINE: f64 = 0.26;

/// A clavicle whose direction is within this of the thorax's vertical (its
/// sine) has no protraction angle to keep.
const VERTICAL_SINE: f64 = 0.09;

/// One bone of the bind pose: its rotation and position in model space (the rig's axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bone {
    /// The bone's rotation in model space (maps bone coordinates to model coordinates).
    pub rotation: Quat,
    /// The bone's origin in model space (any length unit).
    pub position: Vec3,
}

/// A rig's bind (reference) pose: what [`Rig::new`] needs to know about the
/// skeleton. All in model space, in the rig's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigDescription {
    /// The rig's model-space axes.
    pub axes: Axes,
    /// The character's up in model space; `None` for the axes' default
    /// (Unity, glTF, ISB: +y; Unreal: +z).
    pub up: Option<Vec3>,
    /// The direction the character faces in model space; `None` for the
    /// axes' default (Unity, glTF: +z; Unreal, ISB: +x).
    pub forward: Option<Vec3>,
    /// The clavicle's parent bone (chest, upper chest, spine_05, ...).
    pub thorax: Bone,
    /// The clavicle; its origin is the sternoclavicular joint.
    pub clavicle: Bone,
    /// A scapula bone between clavicle and upper arm, if the rig has one.
    pub scapula: Option<Bone>,
    /// The upper arm; its origin is the glenohumeral joint (the shoulder).
    pub upper_arm: Bone,
    /// The elbow's position (the forearm bone's origin).
    pub elbow: Vec3,
}

/// One frame of the animation for one side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigInput {
    /// The thorax bone's current rotation, model (or world) space.
    pub thorax: Quat,
    /// The upper arm's wanted rotation in the same space (animation or IK result).
    pub upper_arm: Quat,
    /// The animation's own clavicle local rotation, used where `weight` < 1.
    pub clavicle_local: Quat,
    /// 0: the animation's clavicle; 1: the data's girdle; between: a blend,
    /// the shorter way between the two rotations. Where they are half a
    /// turn apart there is no shorter way, and the blend's way round may
    /// change with rounding (the f32 and f64 paths may differ there).
    pub weight: f32,
}

/// The local rotations to write into the skeleton (each relative to its
/// parent bone: `model(parent)⁻¹ · model(bone)`), in the rig's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigOutput {
    /// Relative to the thorax bone.
    pub clavicle_local: Quat,
    /// Relative to the clavicle bone; the identity when the rig has no scapula bone.
    pub scapula_local: Quat,
    /// Relative to its parent: the scapula bone if there is one, else the clavicle.
    pub upper_arm_local: Quat,
}

/// A rig built from a bind pose, for the side of its solver. Immutable and
/// `Send + Sync`: evaluate it from any number of threads.
///
/// The reference path works in f64 and in ISB axes (the rig's model axes
/// converted; the per-frame fast path in the rig's own axes), with `Th`
/// the thorax bone's model rotation, `A = Th · G` the
/// anatomical thorax frame (x forward, y up, z right), `C`, `S`, `U` the
/// clavicle, scapula and upper arm, and `_b` their bind values.
#[derive(Clone, Debug)]
pub struct Rig {
    solver: Solver,
    axes: Axes,
    /// The rig's axes to ISB and back, with the handedness sign of the
    /// conversion: quaternions convert as `(det · M v, w)`.
    axes_to_isb: DMat3,
    isb_to_axes: DMat3,
    handedness: f64,
    side: Side,
    has_scapula: bool,
    /// `G = Th_b⁻¹ · A_b`: the anatomical frame in the thorax bone's frame.
    anatomy_in_thorax: DQuat,
    /// `U_b⁻¹ · (elbow − shoulder)_b`, unit: the elbow's direction in the upper arm's frame.
    elbow_in_upper_arm: DVec3,
    /// `L_b = Th_b⁻¹ · C_b`: the clavicle's bind local rotation.
    clavicle_local_bind: DQuat,
    /// `C_b⁻¹ · S_b` and `A_b⁻¹ · S_b` (identity without a scapula bone).
    scapula_local_bind: DQuat,
    scapula_in_anatomy_bind: DQuat,
    /// The data's scapula (SC·AC, right side) at the bind arm direction, inverted.
    scapula_data_bind_inverse: DQuat,
    /// The clavicle bone's aim at bind minus the data line's aim at bind
    /// (right-side axes: the left side is mirrored).
    aim_offset: Aim,
    /// `M(R_b⁻¹) · G⁻¹ · L_b`, with `R_b` the rotation taking the lateral
    /// axis to the clavicle's bind aim and `M` the left side's mirror: the
    /// clavicle's local rotation is `G · M(R) · this` for the frame's aim `R`.
    clavicle_after_aim: DQuat,
    /// `Th_b⁻¹ · U_b`: the upper arm at bind relative to the thorax bone.
    upper_arm_in_thorax_bind: DQuat,
    /// The same constants in f32, for the per-frame fast path.
    fast: FastRig,
}

/// The model axes' default up and forward.
fn default_up_forward(axes: Axes) -> (Vec3, Vec3) {
    match axes {
        Axes::Unity | Axes::Gltf => (Vec3::Y, Vec3::Z),
        Axes::Unreal => (Vec3::Z, Vec3::X),
        Axes::Isb => (Vec3::Y, Vec3::X),
    }
}

impl Rig {
    /// Builds a rig for `solver`'s side from a bind pose. The rig keeps its
    /// own copy of the solver: the solver may be dropped afterwards.
    ///
    /// Errors: [`Error::NotFiniteInput`] and [`Error::ZeroLength`] for NaN,
    /// infinite or zero rotations and vectors; [`Error::InvalidRig`] for up
    /// not perpendicular enough to forward (more than 15° off), zero-length
    /// bones (the shoulder at the clavicle's origin, the elbow at the
    /// shoulder, a scapula at the clavicle's origin), a clavicle that points
    /// within 5° of straight up or down, or one on the other side of the
    /// thorax from the solver's side; and for a rejecting solver a bind arm
    /// outside the data ([`Error::OutsideData`]).
    pub fn new(solver: &Solver, description: &RigDescription) -> Result<Rig, Error> {
        let axes = description.axes;
        let side = solver.options().side;
        let rotation = |q: Quat, field| Ok::<_, Error>(quat_to_isb(unit_quat(q, field)?, axes));
        let point = |v: Vec3, field| Ok::<_, Error>(vec3_to_isb(finite_vec(v, field)?, axes));
        let (default_up, default_forward) = default_up_forward(axes);
        let direction = |v: Option<Vec3>, default: Vec3, field| -> Result<DVec3, Error> {
            let v = v.filter(|v| *v != Vec3::ZERO).unwrap_or(default);
            Ok(DVec3::from_array(unit(
                &point(v, field)?.to_array(),
                field,
            )?))
        };
        let up = direction(description.up, default_up, "up")?;
        let forward = direction(description.forward, default_forward, "forward")?;
        if up.dot(forward).abs() > PERPENDICULAR_COSINE {
            return Err(invalid(
                "forward",
                format!(
                    "up and forward are {:.1} deg apart; they must be within 15 deg of perpendicular",
                    up.angle_between(forward).to_degrees()
                ),
            ));
        }
        // The character's anatomical axes in ISB model space: x forward, y up, z right.
        let forward = (forward - up * up.dot(forward)).normalize();
        let anatomy_bind = DQuat::from_mat3(&DMat3::from_cols(forward, up, forward.cross(up)));

        let thorax = rotation(description.thorax.rotation, "thorax.rotation")?;
        let clavicle = rotation(description.clavicle.rotation, "clavicle.rotation")?;
        let upper_arm = rotation(description.upper_arm.rotation, "upper_arm.rotation")?;
        let clavicle_at = point(description.clavicle.position, "clavicle.position")?;
        let shoulder_at = point(description.upper_arm.position, "upper_arm.position")?;
        let elbow_at = point(description.elbow, "elbow")?;
        let scapula = match description.scapula {
            Some(scapula) => Some((
                rotation(scapula.rotation, "scapula.rotation")?,
                point(scapula.position, "scapula.position")?,
            )),
            None => None,
        };
        let scale = [clavicle_at, shoulder_at, elbow_at]
            .iter()
            .chain(scapula.as_ref().map(|(_, at)| at))
            .fold(f64::MIN_POSITIVE, |m, p| m.max(p.length()));
        let bone = |from: DVec3, to: DVec3, field, what: &str| {
            let v = to - from;
            if v.length() <= 1e-6 * scale {
                Err(invalid(field, format!("{what} has no length")))
            } else {
                Ok(v.normalize())
            }
        };
        bone(
            clavicle_at,
            shoulder_at,
            "upper_arm.position",
            "the clavicle (from clavicle.position to upper_arm.position)",
        )?;
        let elbow_direction = bone(
            shoulder_at,
            elbow_at,
            "elbow",
            "the upper arm (from upper_arm.position to elbow)",
        )?;
        let (clavicle_end, clavicle_field) = match scapula {
            Some((_, at)) => (at, "scapula.position"),
            None => (shoulder_at, "upper_arm.position"),
        };
        let clavicle_direction = bone(
            clavicle_at,
            clavicle_end,
            clavicle_field,
            "the clavicle (from clavicle.position to its child's position)",
        )?;
        // The clavicle in anatomical axes, mirrored for a left side.
        let clavicle_vector = side_mirror(side, anatomy_bind.conjugate() * clavicle_direction);
        if clavicle_vector.z <= 0.0 {
            let (wrong, right) = match side {
                Side::Right => ("left", "right"),
                Side::Left => ("right", "left"),
            };
            return Err(invalid(
                clavicle_field,
                format!(
                    "the clavicle runs to the body's {wrong} side, but the solver is a {right} one"
                ),
            ));
        }
        if clavicle_vector.y.abs() > (1.0 - VERTICAL_SINE * VERTICAL_SINE).sqrt() {
            return Err(invalid(
                clavicle_field,
                "the clavicle points within 5 deg of straight up or down",
            ));
        }
        let clavicle_aim = Aim::of(clavicle_vector)
            .ok_or_else(|| invalid(clavicle_field, "the clavicle has no direction"))?;

        let isb_to_axes = axes.isb_matrix_f64();
        let mut rig = Rig {
            solver: solver.clone(),
            axes,
            axes_to_isb: isb_to_axes.transpose(),
            isb_to_axes,
            handedness: isb_to_axes.determinant(),
            side,
            has_scapula: scapula.is_some(),
            anatomy_in_thorax: thorax.conjugate() * anatomy_bind,
            elbow_in_upper_arm: upper_arm.conjugate() * elbow_direction,
            clavicle_local_bind: thorax.conjugate() * clavicle,
            scapula_local_bind: DQuat::IDENTITY,
            scapula_in_anatomy_bind: DQuat::IDENTITY,
            scapula_data_bind_inverse: DQuat::IDENTITY,
            aim_offset: clavicle_aim,
            clavicle_after_aim: side_mirror_quat(side, clavicle_aim.rotation().conjugate())
                * (thorax.conjugate() * anatomy_bind).conjugate()
                * (thorax.conjugate() * clavicle),
            upper_arm_in_thorax_bind: thorax.conjugate() * upper_arm,
            fast: FastRig::UNSET,
        };
        // The data at the bind arm direction.
        let arm = side_mirror(side, anatomy_bind.conjugate() * elbow_direction);
        let [sc, ac] = rig.solver.girdle_right(arm)?;
        let line = Aim::of(rig.data_line(sc, ac))
            .ok_or_else(|| invalid("elbow", "the data's clavicle line has no direction"))?;
        rig.aim_offset = Aim {
            elevation: clavicle_aim.elevation.minus(line.elevation),
            protraction: clavicle_aim.protraction.minus(line.protraction),
        };
        if let Some((scapula_rotation, _)) = scapula {
            rig.scapula_local_bind = clavicle.conjugate() * scapula_rotation;
            rig.scapula_in_anatomy_bind = anatomy_bind.conjugate() * scapula_rotation;
            rig.scapula_data_bind_inverse = (sc * ac).conjugate();
        }
        rig.fast = rig.fast_constants();
        Ok(rig)
    }

    /// The side the rig poses (its solver's).
    pub fn side(&self) -> Side {
        self.side
    }

    /// The rig's model axes.
    pub fn axes(&self) -> Axes {
        self.axes
    }

    /// Whether the rig has a scapula bone.
    pub fn has_scapula(&self) -> bool {
        self.has_scapula
    }

    /// The data's clavicle line for a girdle (right-side anatomical axes):
    /// SC → GH, or SC → AC for a rig with a scapula bone (not unit).
    fn data_line(&self, sc: DQuat, ac: DQuat) -> DVec3 {
        if self.has_scapula {
            sc * AC_IN_CLAVICLE
        } else {
            gh_line(sc, ac)
        }
    }

    /// The data's clavicle line for a humerus direction given in thorax axes
    /// (x anterior, y up, z to the body's right, as every solver takes them):
    /// the unit direction SC → GH (SC → AC with a scapula bone) whose
    /// elevation and protraction changes the rig's clavicle follows. For
    /// reports and tests.
    pub fn data_clavicle_line(&self, humerus_axis_in_thorax: Vec3) -> Result<Vec3, Error> {
        let d = DVec3::from_array(unit(
            &humerus_axis_in_thorax.as_dvec3().to_array(),
            "humerus_axis_in_thorax",
        )?);
        let [sc, ac] = self.solver.girdle_right(side_mirror(self.side, d))?;
        Ok(side_mirror(self.side, self.data_line(sc, ac).normalize()).as_vec3())
    }

    /// The local rotations that hold the bind pose, in the rig's axes (what
    /// an input that holds the bind pose returns, up to rounding).
    pub fn bind_locals(&self) -> RigOutput {
        let parent = self.clavicle_local_bind * self.scapula_local_bind;
        self.output(
            self.clavicle_local_bind,
            self.scapula_local_bind,
            parent.conjugate() * self.upper_arm_in_thorax_bind,
        )
    }

    /// The three local rotations, converted back to the rig's axes.
    fn output(&self, clavicle: DQuat, scapula: DQuat, upper_arm: DQuat) -> RigOutput {
        let out = |q: DQuat| self.in_rig_axes(q).as_quat();
        RigOutput {
            clavicle_local: out(clavicle),
            scapula_local: out(scapula),
            upper_arm_local: out(upper_arm),
        }
    }

    /// One frame: the local rotations of the clavicle, the scapula (if the
    /// rig has one) and the upper arm. Allocates nothing.
    ///
    /// Errors: NaN or infinite components ([`Error::NotFiniteInput`]), zero
    /// quaternions ([`Error::ZeroLength`]), a NaN weight
    /// ([`Error::NotFiniteInput`]) or one outside 0..1
    /// ([`Error::InvalidWeight`]), and for a rejecting solver an arm outside
    /// the data ([`Error::OutsideData`]).
    pub fn evaluate(&self, input: &RigInput) -> Result<RigOutput, Error> {
        self.evaluate_inline(input)
    }

    /// [`Rig::evaluate`], always inlined: what the C boundary's export
    /// calls (see [`Solver::evaluate_arm_inline`]).
    #[inline(always)]
    pub(crate) fn evaluate_inline(&self, input: &RigInput) -> Result<RigOutput, Error> {
        validate(input)?;
        match self.evaluate_fast(input)? {
            Some(output) => Ok(output),
            None => self.evaluate_checked(input, &self.frame(input), Girdle::Fast),
        }
    }

    /// [`Rig::evaluate`] with arm mode's reference inversion instead of its
    /// fast path (microseconds, not nanoseconds): what conformance data and
    /// accuracy checks compare the fast path with.
    pub fn evaluate_exact(&self, input: &RigInput) -> Result<RigOutput, Error> {
        validate(input)?;
        self.evaluate_checked(input, &self.frame(input), Girdle::Exact)
    }

    /// Many frames (or characters): `out[i]` is [`Rig::evaluate`] of
    /// `inputs[i]`. All or nothing: every input is checked first, and on an
    /// error nothing is written; a rejecting solver also solves every element
    /// once before writing any. Allocates nothing.
    pub fn evaluate_batch(&self, inputs: &[RigInput], out: &mut [RigOutput]) -> Result<(), Error> {
        if inputs.len() != out.len() {
            return Err(Error::BatchLengths {
                inputs: vec![inputs.len()],
                outputs: out.len(),
            });
        }
        self.evaluate_batch_with(
            inputs.len(),
            |index| inputs[index],
            |index, output| out[index] = output,
        )
    }

    /// [`Rig::evaluate_batch`] over `count` inputs given by `input(index)`,
    /// handing each result to `write(index, output)` in order, only after
    /// every input passed its checks.
    pub(crate) fn evaluate_batch_with(
        &self,
        count: usize,
        input: impl Fn(usize) -> RigInput,
        mut write: impl FnMut(usize, RigOutput),
    ) -> Result<(), Error> {
        let reject = self.solver.options().out_of_range == crate::solver::OutOfRange::Reject;
        for index in 0..count {
            let input = input(index);
            validate(&input).map_err(in_batch(index))?;
            if reject {
                self.evaluate_validated(&input).map_err(in_batch(index))?;
            }
        }
        // Four at a time: their direction angles side by side.
        let mut index = 0;
        while index + 4 <= count {
            let inputs = std::array::from_fn(|k| input(index + k));
            self.evaluate_four(inputs, |k, output| write(index + k, output))?;
            index += 4;
        }
        for index in index..count {
            write(index, self.evaluate_validated(&input(index))?);
        }
        Ok(())
    }

    /// [`Rig::evaluate`] of an input that passed [`validate`](fn@validate).
    #[inline]
    fn evaluate_validated(&self, input: &RigInput) -> Result<RigOutput, Error> {
        match self.evaluate_fast(input)? {
            Some(output) => Ok(output),
            None => self.evaluate_checked(input, &self.frame(input), Girdle::Fast),
        }
    }
}

/// The mirror image of a rotation for a left side (`M · q · M`).
fn side_mirror_quat(side: Side, q: DQuat) -> DQuat {
    match side {
        Side::Right => q,
        Side::Left => mirror_sagittal_f64(q),
    }
}

/// The mirror image across the sagittal plane (z → −z) for a left side.
fn side_mirror(side: Side, v: DVec3) -> DVec3 {
    match side {
        Side::Right => v,
        Side::Left => DVec3::new(v.x, v.y, -v.z),
    }
}
