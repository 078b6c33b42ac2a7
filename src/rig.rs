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

use crate::arm::{blend_slerp, blend_slerp_f32, scaled_rotation, scaled_z_axis, Baked};
use crate::axes::{quat_to_isb, vec3_to_isb, Axes};
use crate::error::Error;
use crate::rotation::mirror_sagittal_f64;
use crate::solver::{at_working_scale, unit, unit_f32, Side, Solver};
use glam::{DMat3, DMat4, DQuat, DVec3, DVec4, Mat3, Mat4, Quat, Vec3, Vec4};

/// The length of the clavicle from SC to AC (metres) in the landmark model
/// that places GH for the data's clavicle line: a rounded adult value, the
/// viewer's. Only the direction of SC → GH is used, so only proportions matter.
pub const CLAVICLE_LENGTH: f64 = 0.15;

/// The glenohumeral joint centre in the scapula frame (metres from AC; x
/// anterior, y superior, z lateral): below the acromion, as in the viewer.
pub const GH_IN_SCAPULA: [f64; 3] = [-0.005, -0.04, 0.005];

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
    /// 0: the animation's clavicle; 1: the data's girdle; between: a blend.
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

/// An angle as a unit complex number (cos, sin): sums are products, and the
/// half angle needs one square root, so the hot path calls no trigonometry.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Turn {
    cos: f64,
    sin: f64,
}

impl Turn {
    /// The angle of the vector (x, y) from the x axis; `None` for a zero vector.
    fn of(x: f64, y: f64) -> Option<Turn> {
        // Never overflows here: components of unit vectors and quaternions.
        let length = (x * x + y * y).sqrt();
        (length > 0.0).then(|| Turn {
            cos: x / length,
            sin: y / length,
        })
    }

    fn plus(self, other: Turn) -> Turn {
        Turn {
            cos: self.cos * other.cos - self.sin * other.sin,
            sin: self.sin * other.cos + self.cos * other.sin,
        }
    }

    /// This turn applied to the (not necessarily unit) vector (x, y).
    fn times(self, x: f64, y: f64) -> (f64, f64) {
        (self.cos * x - self.sin * y, self.sin * x + self.cos * y)
    }

    fn minus(self, other: Turn) -> Turn {
        self.plus(Turn {
            cos: other.cos,
            sin: -other.sin,
        })
    }

    /// (cos, sin) of half the angle, for angles in (−180°, 180°).
    fn half(self) -> Turn {
        Turn::of(1.0 + self.cos, self.sin).unwrap_or(Turn { cos: 0.0, sin: 1.0 })
    }
}

/// A direction's elevation (above the horizontal plane) and protraction
/// (about the vertical, from lateral towards anterior) in right-side
/// anatomical axes: x anterior, y up, z lateral.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Aim {
    elevation: Turn,
    protraction: Turn,
}

impl Aim {
    fn of(direction: DVec3) -> Option<Aim> {
        let horizontal = (direction.x * direction.x + direction.z * direction.z).sqrt();
        Some(Aim {
            elevation: Turn::of(horizontal, direction.y)?,
            protraction: Turn::of(direction.z, direction.x)?,
        })
    }

    /// The rotation that takes the lateral axis (+z) to this aim:
    /// `q_y(protraction) · q_x(−elevation)`.
    fn rotation(self) -> DQuat {
        let (p, e) = (self.protraction.half(), self.elevation.half());
        DQuat::from_xyzw(0.0, p.sin, 0.0, p.cos) * DQuat::from_xyzw(-e.sin, 0.0, 0.0, e.cos)
    }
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

/// A rig's per-frame constants in f32 (glam's SIMD types): what
/// [`Rig::evaluate`] computes with; the f64 path stays for inputs f32 cannot
/// normalise, directions the baked map has no fit for, and the reference.
///
/// The fast path stays in the rig's own axes: only the arm direction goes
/// into the data's (anatomical, right-side) frame and only the clavicle's
/// aim (and the data's scapula) comes back, each by one constant matrix that
/// folds the axes change, the anatomical frame and the side's mirror
/// together. So no input or output is converted between axes per frame.
#[derive(Clone, Copy, Debug)]
struct FastRig {
    /// `S · G⁻¹ · P`, with `P` the rig's axes to ISB and `S` the side's
    /// mirror (z → −z on the left): the arm direction in the data's frame
    /// from the elbow's direction in the rig's thorax frame.
    arm_from_thorax: Mat3,
    /// The elbow's direction in the upper arm's frame, rig axes.
    elbow_in_upper_arm: Vec3,
    /// `G` in rig axes.
    anatomy_in_thorax: Quat,
    /// A data-frame rotation's vector part in rig axes after the side's
    /// mirror: `det P · Pᵀ · S_q` (`S_q` = diag(−1, −1, 1) on the left);
    /// its scalar part is unchanged.
    data_to_rig: Mat3,
    /// In rig axes: `C_b⁻¹ · S_b`, `A_b⁻¹ · S_b` (identity without a scapula bone).
    scapula_local_bind: Quat,
    scapula_in_anatomy_bind: Quat,
    /// The data's scapula at bind, inverted (data frame).
    scapula_data_bind_inverse: Quat,
    /// The aim offset's elevation and protraction turns, (cos, sin).
    aim_elevation: [f32; 2],
    aim_protraction: [f32; 2],
    /// The data's clavicle from the aim, `G · D(aim) · C` with `D` the
    /// data's rotation in rig axes ([`FastRig::data_in_rig_axes`]) and `C`
    /// [`Rig::clavicle_after_aim`]: linear in the aim's components, so one
    /// 4 × 4 product (x, y, z, w order) instead of two quaternion products
    /// and an axes change.
    clavicle_from_aim: Mat4,
}

impl FastRig {
    /// A data-frame (right-side) rotation as a rotation in the rig's axes,
    /// mirrored for the side.
    #[inline(always)]
    fn data_in_rig_axes(&self, q: Quat) -> Quat {
        let v = self.data_to_rig * Vec3::new(q.x, q.y, q.z);
        Quat::from_xyzw(v.x, v.y, v.z, q.w)
    }
}

/// A quaternion input is finite and not zero, or the error naming it.
#[inline]
fn check_quat(q: Quat, field: &'static str) -> Result<(), Error> {
    if !q.is_finite() {
        return Err(Error::NotFiniteInput { input: field });
    }
    if q == Quat::from_xyzw(0.0, 0.0, 0.0, 0.0) {
        return Err(Error::ZeroLength { input: field });
    }
    Ok(())
}

/// An input's rotations are finite and not zero, its weight in 0..=1; or why not.
#[inline]
fn validate(input: &RigInput) -> Result<(), Error> {
    if valid_at_a_glance(input) {
        return Ok(());
    }
    explain_invalid(input)
}

/// [`validate`]'s answer for every valid input, by whole-register tests
/// without a branch per component: `0 · q` is zero in every lane exactly
/// when each component is finite (infinities and NaN give NaN).
#[inline(always)]
fn valid_at_a_glance(input: &RigInput) -> bool {
    let [thorax, upper_arm, clavicle] =
        [input.thorax, input.upper_arm, input.clavicle_local].map(Vec4::from);
    let finite = (thorax * 0.0 + upper_arm * 0.0 + clavicle * 0.0)
        .cmpeq(Vec4::ZERO)
        .all();
    let not_zero = |q: Vec4| q.cmpne(Vec4::ZERO).any();
    finite
        & not_zero(thorax)
        & not_zero(upper_arm)
        & not_zero(clavicle)
        & (0.0..=1.0).contains(&input.weight)
}

/// The first of an invalid input's faults, in field order.
#[cold]
#[inline(never)]
fn explain_invalid(input: &RigInput) -> Result<(), Error> {
    check_quat(input.thorax, "input.thorax")?;
    check_quat(input.upper_arm, "input.upper_arm")?;
    check_quat(input.clavicle_local, "input.clavicle_local")?;
    if input.weight.is_nan() {
        return Err(Error::NotFiniteInput {
            input: "input.weight",
        });
    }
    if !(0.0..=1.0).contains(&input.weight) {
        return Err(Error::InvalidWeight {
            weight: f64::from(input.weight),
        });
    }
    Ok(())
}

/// The unit quaternion of a rig field (f64), or the error naming it.
fn unit_quat(q: Quat, field: &'static str) -> Result<DQuat, Error> {
    Ok(DQuat::from_array(unit(&q.as_dquat().to_array(), field)?))
}

fn finite_vec(v: Vec3, field: &'static str) -> Result<DVec3, Error> {
    if v.is_finite() {
        Ok(v.as_dvec3())
    } else {
        Err(Error::NotFiniteInput { input: field })
    }
}

fn invalid(field: &'static str, problem: impl Into<String>) -> Error {
    Error::InvalidRig {
        field,
        problem: problem.into(),
    }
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
            fast: FastRig {
                arm_from_thorax: Mat3::IDENTITY,
                elbow_in_upper_arm: Vec3::ZERO,
                anatomy_in_thorax: Quat::IDENTITY,
                data_to_rig: Mat3::IDENTITY,
                scapula_local_bind: Quat::IDENTITY,
                scapula_in_anatomy_bind: Quat::IDENTITY,
                scapula_data_bind_inverse: Quat::IDENTITY,
                aim_elevation: [1.0, 0.0],
                aim_protraction: [1.0, 0.0],
                clavicle_from_aim: Mat4::IDENTITY,
            },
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

    /// The f64 constants in the form the fast path reads (see [`FastRig`]).
    fn fast_constants(&self) -> FastRig {
        let to_isb = self.axes_to_isb;
        let mirror = match self.side {
            Side::Right => DVec3::ONE,
            Side::Left => DVec3::new(1.0, 1.0, -1.0),
        };
        let quat_mirror = match self.side {
            Side::Right => DVec3::ONE,
            Side::Left => DVec3::new(-1.0, -1.0, 1.0),
        };
        let to_rig = |q: DQuat| self.in_rig_axes(q).as_quat();
        let data_to_rig = self.isb_to_axes * DMat3::from_diagonal(quat_mirror) * self.handedness;
        // Column k: the product for the aim's k-th basis component (the
        // vector part's through the axes change, the scalar's unchanged).
        let (anatomy, after_aim) = (
            self.in_rig_axes(self.anatomy_in_thorax),
            self.in_rig_axes(self.clavicle_after_aim),
        );
        let column =
            |aim_in_rig: DVec4| DVec4::from(anatomy * DQuat::from_vec4(aim_in_rig) * after_aim);
        let clavicle_from_aim = DMat4::from_cols(
            column(data_to_rig.x_axis.extend(0.0)),
            column(data_to_rig.y_axis.extend(0.0)),
            column(data_to_rig.z_axis.extend(0.0)),
            column(DVec4::W),
        );
        FastRig {
            arm_from_thorax: (DMat3::from_diagonal(mirror)
                * DMat3::from_quat(self.anatomy_in_thorax.conjugate())
                * to_isb)
                .as_mat3(),
            elbow_in_upper_arm: (to_isb.transpose() * self.elbow_in_upper_arm).as_vec3(),
            anatomy_in_thorax: to_rig(self.anatomy_in_thorax),
            data_to_rig: data_to_rig.as_mat3(),
            scapula_local_bind: to_rig(self.scapula_local_bind),
            scapula_in_anatomy_bind: to_rig(self.scapula_in_anatomy_bind),
            scapula_data_bind_inverse: self.scapula_data_bind_inverse.as_quat(),
            aim_elevation: [
                self.aim_offset.elevation.cos as f32,
                self.aim_offset.elevation.sin as f32,
            ],
            aim_protraction: [
                self.aim_offset.protraction.cos as f32,
                self.aim_offset.protraction.sin as f32,
            ],
            clavicle_from_aim: clavicle_from_aim.as_mat4(),
        }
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
        let ac_in_clavicle = DVec3::new(0.0, 0.0, CLAVICLE_LENGTH);
        if self.has_scapula {
            sc * ac_in_clavicle
        } else {
            sc * (ac_in_clavicle + ac * DVec3::from_array(GH_IN_SCAPULA))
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
        let in_batch = |index| {
            move |error| Error::Batch {
                index,
                error: Box::new(error),
            }
        };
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

    /// [`Rig::evaluate`] of an input that passed [`validate`].
    #[inline]
    fn evaluate_validated(&self, input: &RigInput) -> Result<RigOutput, Error> {
        match self.evaluate_fast(input)? {
            Some(output) => Ok(output),
            None => self.evaluate_checked(input, &self.frame(input), Girdle::Fast),
        }
    }

    /// A validated input's rotations in f64 and ISB axes: `Th⁻¹ · U` from the
    /// raw quaternions, normalised once (their f32 components square without
    /// overflow in f64).
    fn frame(&self, input: &RigInput) -> Frame {
        let (thorax, upper_arm) = (input.thorax.as_dquat(), input.upper_arm.as_dquat());
        Frame {
            upper_arm_in_thorax: self.to_isb((thorax.conjugate() * upper_arm).normalize()),
            clavicle_local: input.clavicle_local.as_dquat(),
        }
    }

    /// A rotation in the rig's axes, in ISB axes.
    fn to_isb(&self, q: DQuat) -> DQuat {
        let v = self.axes_to_isb * q.xyz() * self.handedness;
        DQuat::from_xyzw(v.x, v.y, v.z, q.w)
    }

    /// A rotation in ISB axes, in the rig's axes.
    fn in_rig_axes(&self, q: DQuat) -> DQuat {
        let v = self.isb_to_axes * q.xyz() * self.handedness;
        DQuat::from_xyzw(v.x, v.y, v.z, q.w)
    }

    /// The clavicle's turn from its bind aim for a data line (right-side
    /// axes, not unit): its aim is the bind aim plus the line's change, and
    /// `R = q_y(protraction) · q_x(−elevation)` is built from the half
    /// angles of the unnormalised angle vectors, with one normalisation.
    fn clavicle_aim(&self, line: DVec3) -> DQuat {
        let horizontal = (line.x * line.x + line.z * line.z).sqrt();
        let length = (horizontal * horizontal + line.y * line.y).sqrt();
        let (e_cos, e_sin) = self.aim_offset.elevation.times(horizontal, line.y);
        let (p_cos, p_sin) = self.aim_offset.protraction.times(line.z, line.x);
        // Half angles: (r + cos, sin) for an angle vector of length r.
        let (ec, es) = (length + e_cos, e_sin);
        let (pc, ps) = (horizontal + p_cos, p_sin);
        let q = DQuat::from_xyzw(-pc * es, ps * ec, ps * es, pc * ec);
        let norm = q.length();
        if norm > 0.0 {
            q / norm
        } else {
            DQuat::IDENTITY
        }
    }

    /// [`Rig::evaluate_checked`] in f32 for a checked input, in the rig's
    /// own axes ([`FastRig`]); `None` where the f64 path must answer (an
    /// upper arm relative to the thorax whose components f32 cannot
    /// normalise, a direction without a baked fit).
    #[inline(always)]
    fn evaluate_fast(&self, input: &RigInput) -> Result<Option<RigOutput>, Error> {
        let Some((upper_arm, arm)) = self.fast_arm(input) else {
            return Ok(None);
        };
        match self.solver.girdle_right_fast(arm)? {
            Some(baked) => self.fast_output(input, upper_arm, &baked),
            None => Ok(None),
        }
    }

    /// [`Rig::evaluate_fast`] of four checked inputs, identical to four
    /// calls, handing each output to `write(k, output)` in order: the baked
    /// map for all four at once (their direction angles side by side), the
    /// single call for any lane it does not answer.
    #[inline]
    fn evaluate_four(
        &self,
        inputs: [RigInput; 4],
        mut write: impl FnMut(usize, RigOutput),
    ) -> Result<(), Error> {
        let arms = inputs.each_ref().map(|input| self.fast_arm(input));
        // Nearly always all four in f32's range (one test, as in arm mode).
        if !arms.iter().all(Option::is_some) {
            for (k, input) in inputs.iter().enumerate() {
                write(k, self.evaluate_validated(input)?);
            }
            return Ok(());
        }
        let arms = arms.map(|arm| arm.unwrap_or((Quat::IDENTITY, Vec3::NEG_Y)));
        let baked = self
            .solver
            .girdle_right_fast_four(arms.map(|(_, arm)| arm))?;
        for (k, input) in inputs.iter().enumerate() {
            let fast = match &baked[k] {
                Some(baked) => self.fast_output_once(input, arms[k].0, baked)?,
                None => None,
            };
            let output = match fast {
                Some(output) => output,
                None => self.evaluate_validated(input)?,
            };
            write(k, output);
        }
        Ok(())
    }

    /// The fast path's upper arm relative to the thorax (any scale within
    /// f32's working range) and the arm direction in the data's frame, or
    /// `None` where f32 cannot scale Th⁻¹ · U.
    #[inline(always)]
    fn fast_arm(&self, input: &RigInput) -> Option<(Quat, Vec3)> {
        let f = &self.fast;
        // Th⁻¹ · U need not be unit: the arm direction's scale does not
        // matter and the upper arm's local rotation is normalised at the end.
        let upper_arm = at_working_scale(input.thorax.conjugate() * input.upper_arm)?;
        Some((
            upper_arm,
            f.arm_from_thorax * scaled_rotation(upper_arm, f.elbow_in_upper_arm),
        ))
    }

    /// [`Rig::fast_output`] as one function that the four lanes of
    /// [`Rig::evaluate_four`] share: inlined into each, the code was four
    /// times as large and the batch slower.
    #[inline(never)]
    fn fast_output_once(
        &self,
        input: &RigInput,
        upper_arm: Quat,
        baked: &Baked,
    ) -> Result<Option<RigOutput>, Error> {
        self.fast_output(input, upper_arm, baked)
    }

    /// The fast path's outputs from the baked girdle of the input's arm
    /// ([`Rig::fast_arm`]); `None` where the f64 path must answer.
    #[inline(always)]
    fn fast_output(
        &self,
        input: &RigInput,
        upper_arm: Quat,
        baked: &Baked,
    ) -> Result<Option<RigOutput>, Error> {
        let f = &self.fast;
        // The data line (SC → GH, or SC → AC with a scapula bone) and the
        // clavicle's aim from it, as clavicle_aim does in f64. Only the
        // line's direction is read, so SC and AC need not be unit: SC → GH
        // is SC·(AC → GH in the clavicle) = SC·ac_in_clavicle + (SC·AC)·GH,
        // both rotations homogeneous (and side by side rather than nested),
        // the first scaled by |AC|² to match the second's |SC|²·|AC|².
        let [sc, ac] = baked.girdle;
        // SC · (AC in the clavicle), AC in the clavicle being
        // (0, 0, CLAVICLE_LENGTH): SC → AC, homogeneous.
        let sc_to_ac = scaled_z_axis(sc) * CLAVICLE_LENGTH as f32;
        let line = if self.has_scapula {
            sc_to_ac
        } else {
            let gh_in_scapula = Vec3::new(
                GH_IN_SCAPULA[0] as f32,
                GH_IN_SCAPULA[1] as f32,
                GH_IN_SCAPULA[2] as f32,
            );
            sc_to_ac * ac.length_squared() + scaled_rotation(baked.chain, gh_in_scapula)
        };
        let horizontal = (line.x * line.x + line.z * line.z).sqrt();
        let length = line.length();
        let turn = |[cos, sin]: [f32; 2], x: f32, y: f32| (cos * x - sin * y, sin * x + cos * y);
        let (e_cos, e_sin) = turn(f.aim_elevation, horizontal, line.y);
        let (p_cos, p_sin) = turn(f.aim_protraction, line.z, line.x);
        let (ec, es) = (length + e_cos, e_sin);
        let (pc, ps) = (horizontal + p_cos, p_sin);
        let aim = Quat::from_xyzw(-pc * es, ps * ec, ps * es, pc * ec);
        let aim_length_squared = aim.length_squared();
        if aim_length_squared.is_nan() || aim_length_squared <= 0.0 {
            return Ok(None);
        }
        let weight = input.weight;
        let data_clavicle = Quat::from_vec4(f.clavicle_from_aim * Vec4::from(aim));
        // Unit only where the clavicle's scale would reach an output (the
        // scapula's, the blend); otherwise the outputs' own normalisation
        // removes it. Scaled after the products (the same rotation), so
        // that the square root runs beside them rather than before.
        let data_clavicle = if self.has_scapula || weight < 1.0 {
            data_clavicle * aim_length_squared.sqrt().recip()
        } else {
            data_clavicle
        };
        let data_scapula = if self.has_scapula {
            let scapula_turn =
                f.data_in_rig_axes(baked.chain.normalize() * f.scapula_data_bind_inverse);
            data_clavicle.conjugate()
                * f.anatomy_in_thorax
                * scapula_turn
                * f.scapula_in_anatomy_bind
        } else {
            Quat::IDENTITY
        };
        let (clavicle, scapula, clavicle_length_squared) = if weight >= 1.0 {
            // G and the constant after the aim are unit: the data clavicle's
            // squared length is the aim's, or 1 where it was normalised.
            let length_squared = if self.has_scapula {
                1.0
            } else {
                aim_length_squared
            };
            (data_clavicle, data_scapula, length_squared)
        } else {
            let Some(animated) = unit_f32(input.clavicle_local.to_array()).map(Quat::from_array)
            else {
                return Ok(None);
            };
            // Both blends unit (to the blend's precision).
            let clavicle = blend_slerp_f32(animated, data_clavicle, weight);
            let scapula = if self.has_scapula {
                blend_slerp_f32(f.scapula_local_bind, data_scapula, weight)
            } else {
                data_scapula
            };
            (clavicle, scapula, 1.0)
        };
        // The upper arm's parent: the scapula bone, or the clavicle itself.
        let parent = if self.has_scapula {
            clavicle * scapula
        } else {
            clavicle
        };
        // The outputs' lengths are known before their products
        // (|parent⁻¹ · U| = |clavicle| · |scapula| · |U|): their square
        // roots run beside the products instead of after them.
        let parent_length_squared = if self.has_scapula {
            clavicle_length_squared * scapula.length_squared()
        } else {
            clavicle_length_squared
        };
        let clavicle_scale = clavicle_length_squared.sqrt().recip();
        let upper_arm_scale = (parent_length_squared * upper_arm.length_squared())
            .sqrt()
            .recip();
        Ok(Some(RigOutput {
            clavicle_local: if weight == 0.0 {
                // Exactly the animation's own rotation, not its round trip.
                input.clavicle_local
            } else {
                clavicle * clavicle_scale
            },
            scapula_local: scapula,
            upper_arm_local: (parent.conjugate() * upper_arm) * upper_arm_scale,
        }))
    }

    fn evaluate_checked(
        &self,
        input: &RigInput,
        frame: &Frame,
        girdle: Girdle,
    ) -> Result<RigOutput, Error> {
        let g = self.anatomy_in_thorax;
        // The humerus direction in the anatomical thorax frame (side-mirrored).
        let arm = side_mirror(
            self.side,
            g.conjugate() * (frame.upper_arm_in_thorax * self.elbow_in_upper_arm),
        );
        let [sc, ac] = match girdle {
            Girdle::Fast => self.solver.girdle_right(arm)?,
            Girdle::Exact => self.solver.girdle_right_exact(arm)?,
        };
        // The clavicle bone's aim: its bind aim plus the data line's change.
        let aim = side_mirror_quat(self.side, self.clavicle_aim(self.data_line(sc, ac)));
        let data_clavicle = g * aim * self.clavicle_after_aim;
        let data_scapula = if self.has_scapula {
            let scapula_turn =
                side_mirror_quat(self.side, sc * ac * self.scapula_data_bind_inverse);
            data_clavicle.conjugate() * g * scapula_turn * self.scapula_in_anatomy_bind
        } else {
            DQuat::IDENTITY
        };
        let weight = f64::from(input.weight);
        let (clavicle, scapula) = if weight >= 1.0 {
            (data_clavicle, data_scapula)
        } else {
            (
                blend_slerp(
                    self.to_isb(frame.clavicle_local.normalize()),
                    data_clavicle,
                    weight,
                ),
                blend_slerp(self.scapula_local_bind, data_scapula, weight),
            )
        };
        let upper_arm = (clavicle * scapula).conjugate() * frame.upper_arm_in_thorax;
        let mut output = self.output(clavicle, scapula, upper_arm);
        if weight == 0.0 {
            // Exactly the animation's own rotation, not its round trip.
            output.clavicle_local = input.clavicle_local;
        }
        Ok(output)
    }
}

/// Which inversion gives rig mode its girdle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Girdle {
    /// Arm mode's fast path (what evaluate calls use).
    Fast,
    /// The reference inversion.
    Exact,
}

/// An input's rotations after the checks, in ISB axes: the upper arm
/// relative to the thorax bone (`Th⁻¹ · U`) and the animation's clavicle.
#[derive(Clone, Copy, Debug)]
struct Frame {
    upper_arm_in_thorax: DQuat,
    clavicle_local: DQuat,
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
