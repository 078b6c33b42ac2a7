//! Rig mode's per-frame fast path in f32, in the rig's own axes: one
//! constant matrix carries the arm into the data's frame and another brings
//! the clavicle's aim back.

use super::{Rig, RigInput, RigOutput, CLAVICLE_LENGTH, GH_IN_SCAPULA};
use crate::arm::{blend_slerp_f32, scaled_hanging_axis, scaled_rotation, scaled_z_axis, Baked};
use crate::error::Error;
use crate::solver::{at_working_scale, unit_f32, Side};
use glam::{DMat3, DMat4, DQuat, DVec3, DVec4, Mat3, Mat4, Quat, Vec3, Vec4};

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
pub(super) struct FastRig {
    /// The arm direction in the data's frame from the upper arm relative to
    /// the thorax (`Th⁻¹ · U`, rig axes), as `arm_sign` times the hanging
    /// axis of `a · (Th⁻¹ · U) · E`, this matrix being that product (linear
    /// in the quaternion; x, y, z, w order): `E` turns the hanging axis to
    /// the elbow's direction in the upper arm's frame, and `a` is the
    /// rotation `arm_sign · S · G⁻¹ · P` (`P` the rig's axes to ISB, `S` the
    /// side's mirror, z → −z on the left: an orthogonal matrix, so a
    /// rotation or, in three dimensions, a rotation's negative). One 4 × 4
    /// product and the hanging axis's dozen operations instead of a general
    /// vector rotation and a 3 × 3 product (40 instructions fewer; through
    /// the C ABI rig singles 3-4% faster, batches 2-4%).
    pub(super) arm_turn: Mat4,
    /// `det(S · G⁻¹ · P)`: +1 or −1.
    pub(super) arm_sign: f32,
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
    pub(super) aim_elevation: [f32; 2],
    pub(super) aim_protraction: [f32; 2],
    /// The data's clavicle from the aim, `G · D(aim) · C` with `D` the
    /// data's rotation in rig axes ([`FastRig::data_in_rig_axes`]) and `C`
    /// [`Rig::clavicle_after_aim`]: linear in the aim's components, so one
    /// 4 × 4 product (x, y, z, w order) instead of two quaternion products
    /// and an axes change.
    pub(super) clavicle_from_aim: Mat4,
    /// The data's clavicle from the baked aim of the line SC → GH
    /// ([`line_aim`](crate::arm::line_aim)), `A₀ = q_y(β) · q_x(−α)`: the
    /// rig's aim adds its bind offsets to the line's angles, and turns about
    /// one axis add, so the aim is `q_y(Δβ) · A₀ · q_x(−Δα)`, linear in
    /// `A₀`; this matrix is that product followed by
    /// [`FastRig::clavicle_from_aim`], one 4 × 4 product in all.
    pub(super) clavicle_from_line_aim: Mat4,
    /// The aim's w from `A₀` (the last row of the offsets' product): the f64
    /// path builds the aim from half angles it keeps within a quarter turn,
    /// which is the product above times the sign of its w.
    pub(super) aim_w_from_line_aim: Vec4,
}

impl FastRig {
    /// Placeholders until [`Rig::fast_constants`] derives the constants
    /// from the f64 ones, which it needs the rest of the rig for.
    pub(super) const UNSET: FastRig = FastRig {
        arm_turn: Mat4::IDENTITY,
        arm_sign: 1.0,
        anatomy_in_thorax: Quat::IDENTITY,
        data_to_rig: Mat3::IDENTITY,
        scapula_local_bind: Quat::IDENTITY,
        scapula_in_anatomy_bind: Quat::IDENTITY,
        scapula_data_bind_inverse: Quat::IDENTITY,
        aim_elevation: [1.0, 0.0],
        aim_protraction: [1.0, 0.0],
        clavicle_from_aim: Mat4::IDENTITY,
        clavicle_from_line_aim: Mat4::IDENTITY,
        aim_w_from_line_aim: Vec4::W,
    };

    /// A data-frame (right-side) rotation as a rotation in the rig's axes,
    /// mirrored for the side.
    #[inline(always)]
    fn data_in_rig_axes(&self, q: Quat) -> Quat {
        let v = self.data_to_rig * Vec3::new(q.x, q.y, q.z);
        Quat::from_xyzw(v.x, v.y, v.z, q.w)
    }
}

/// `1/√a` and `1/√b` in the lanes of one square root and one division:
/// the values of `a.sqrt().recip()` and `b.sqrt().recip()` (each lane
/// rounds as the scalar operation does), with a square root and a division
/// fewer per call (rig singles 0.4-1% faster through the C ABI on the Zen 5
/// machine, `glm_peer`, five runs alternating).
#[inline(always)]
fn inverse_square_roots(a: f32, b: f32) -> [f32; 2] {
    let inverse = Vec4::ONE / Vec4::new(a, b, 1.0, 1.0).sqrt();
    [inverse.x, inverse.y]
}

/// The linear map `q ↦ left · q · right` on quaternions as a 4 × 4 matrix
/// (x, y, z, w order): column k is the image of the k-th basis quaternion.
fn product_matrix(left: DQuat, right: DQuat) -> DMat4 {
    let image = |basis: DVec4| DVec4::from(left * DQuat::from_vec4(basis) * right);
    DMat4::from_cols(
        image(DVec4::X),
        image(DVec4::Y),
        image(DVec4::Z),
        image(DVec4::W),
    )
}

impl Rig {
    /// The f64 constants in the form the fast path reads (see [`FastRig`]).
    pub(super) fn fast_constants(&self) -> FastRig {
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
        // The aim's bind offsets, q_y(Δβ) on the left and q_x(−Δα) on the
        // right of the line's own aim (see clavicle_from_line_aim).
        let (protraction, elevation) = (
            self.aim_offset.protraction.half(),
            self.aim_offset.elevation.half(),
        );
        let offsets = product_matrix(
            DQuat::from_xyzw(0.0, protraction.sin, 0.0, protraction.cos),
            DQuat::from_xyzw(-elevation.sin, 0.0, 0.0, elevation.cos),
        );
        let arm_from_thorax = DMat3::from_diagonal(mirror)
            * DMat3::from_quat(self.anatomy_in_thorax.conjugate())
            * to_isb;
        let arm_sign = arm_from_thorax.determinant().signum();
        let arm_rotation = DQuat::from_mat3(&(arm_from_thorax * arm_sign));
        let elbow = to_isb.transpose() * self.elbow_in_upper_arm;
        FastRig {
            arm_turn: product_matrix(
                arm_rotation,
                DQuat::from_rotation_arc(DVec3::NEG_Y, elbow.normalize()),
            )
            .as_mat4(),
            arm_sign: arm_sign as f32,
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
            clavicle_from_line_aim: (clavicle_from_aim * offsets).as_mat4(),
            aim_w_from_line_aim: offsets.row(3).as_vec4(),
        }
    }

    /// [`Rig::evaluate_checked`] in f32 for a checked input, in the rig's
    /// own axes ([`FastRig`]); `None` where the f64 path must answer (an
    /// upper arm relative to the thorax whose components f32 cannot
    /// normalise, a direction without a baked fit).
    #[inline(always)]
    pub(super) fn evaluate_fast(&self, input: &RigInput) -> Result<Option<RigOutput>, Error> {
        let Some((upper_arm, arm)) = self.fast_arm(input) else {
            return Ok(None);
        };
        if !self.has_scapula {
            if let Some(baked) = self.solver.line_aim_right_fast(arm)? {
                return Ok(self.aim_output(input, upper_arm, baked.aim));
            }
        }
        match self.solver.girdle_right_fast(arm)? {
            Some(baked) => self.fast_output(input, upper_arm, &baked),
            None => Ok(None),
        }
    }

    /// [`Rig::evaluate_fast`] of four checked inputs, identical to four
    /// calls, handing each output to `write(k, output)` in order: the arm
    /// directions and the baked map for all four at once (the directions
    /// component by component, their angles side by side), the single call
    /// for any lane they do not answer.
    #[inline]
    pub(super) fn evaluate_four(
        &self,
        inputs: [RigInput; 4],
        mut write: impl FnMut(usize, RigOutput),
    ) -> Result<(), Error> {
        let arms = self.fast_arms_four(&inputs);
        // Nearly always all four in f32's range (one test, as in arm mode).
        if !arms.iter().all(Option::is_some) {
            for (k, input) in inputs.iter().enumerate() {
                write(k, self.evaluate_validated(input)?);
            }
            return Ok(());
        }
        let arms = arms.map(|arm| arm.unwrap_or((Quat::IDENTITY, Vec3::NEG_Y)));
        let upper_arms = arms.map(|(upper_arm, _)| upper_arm);
        let directions = arms.map(|(_, arm)| arm);
        if self.has_scapula {
            let baked = self.solver.girdle_right_fast_four(directions)?;
            for (k, input) in inputs.iter().enumerate() {
                let fast = match &baked[k] {
                    Some(baked) => self.fast_output_once(input, upper_arms[k], baked)?,
                    None => None,
                };
                let output = match fast {
                    Some(output) => output,
                    None => self.evaluate_validated(input)?,
                };
                write(k, output);
            }
            return Ok(());
        }
        let aims = self.solver.line_aim_right_fast_four(directions)?;
        // The common case four at once, component by component.
        let outputs = match aims {
            [Some(a), Some(b), Some(c), Some(d)]
                if self.four_at_once(inputs.map(|input| input.weight)) =>
            {
                self.aim_outputs_four(upper_arms, [a.aim, b.aim, c.aim, d.aim])
            }
            _ => std::array::from_fn(|k| {
                let aim = aims[k]?;
                self.aim_output_once(&inputs[k], upper_arms[k], aim.aim)
            }),
        };
        for (k, input) in inputs.iter().enumerate() {
            let output = match outputs[k] {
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
    pub(super) fn fast_arm(&self, input: &RigInput) -> Option<(Quat, Vec3)> {
        let f = &self.fast;
        // Th⁻¹ · U need not be unit: the arm direction's scale does not
        // matter and the upper arm's local rotation is normalised at the end.
        let upper_arm = at_working_scale(input.thorax.conjugate() * input.upper_arm)?;
        let turned = Quat::from_vec4(f.arm_turn * Vec4::from(upper_arm));
        Some((upper_arm, scaled_hanging_axis(turned) * f.arm_sign))
    }

    /// [`Rig::aim_output`] as one function that the four lanes of
    /// [`Rig::evaluate_four`] share, where they are not answered at once.
    #[inline(never)]
    fn aim_output_once(
        &self,
        input: &RigInput,
        upper_arm: Quat,
        line_aim: Quat,
    ) -> Option<RigOutput> {
        self.aim_output(input, upper_arm, line_aim)
    }

    /// The fast path's outputs on a rig without a scapula bone from the
    /// baked aim of the data's clavicle line SC → GH (`A₀`, within its fit
    /// of unit length) and the upper arm relative to the thorax
    /// ([`Rig::fast_arm`]): the data clavicle is one 4 × 4 product of `A₀`
    /// ([`FastRig::clavicle_from_line_aim`]), where building the aim from
    /// SC and AC took the line, two square roots and the half angles.
    /// `None` where the f64 path must answer (an aim whose w is zero or NaN,
    /// where the f64 path's half angles turn over).
    #[inline(always)]
    fn aim_output(&self, input: &RigInput, upper_arm: Quat, line_aim: Quat) -> Option<RigOutput> {
        let f = &self.fast;
        let line_aim = Vec4::from(line_aim);
        // The f64 path's aim is this one times the sign of its w.
        let aim_w = f.aim_w_from_line_aim.dot(line_aim);
        if aim_w.is_nan() || aim_w == 0.0 {
            return None;
        }
        let data_clavicle = Quat::from_vec4(f.clavicle_from_line_aim * line_aim);
        // |data_clavicle| = |A₀|: the product is a rotation's.
        let aim_length_squared = line_aim.length_squared();
        let weight = input.weight;
        let (clavicle, clavicle_length_squared, sign) = if weight >= 1.0 {
            (data_clavicle, aim_length_squared, 1.0f32.copysign(aim_w))
        } else {
            let animated = unit_f32(input.clavicle_local.to_array()).map(Quat::from_array)?;
            // The blend takes the shorter way to either sign; unit.
            let data_clavicle = data_clavicle * aim_length_squared.sqrt().recip();
            (blend_slerp_f32(animated, data_clavicle, weight), 1.0, 1.0)
        };
        // The outputs' lengths are known before their products: their
        // square roots run beside the products instead of after them.
        let [clavicle_scale, upper_arm_scale] = inverse_square_roots(
            clavicle_length_squared,
            clavicle_length_squared * upper_arm.length_squared(),
        )
        .map(|scale| scale * sign);
        Some(RigOutput {
            clavicle_local: if weight == 0.0 {
                // Exactly the animation's own rotation, not its round trip.
                input.clavicle_local
            } else {
                clavicle * clavicle_scale
            },
            scapula_local: Quat::IDENTITY,
            upper_arm_local: (clavicle.conjugate() * upper_arm) * upper_arm_scale,
        })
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
            // The general rotation, not a constant product's hanging axis
            // as for the arm: that was slower here (it lengthens the chain
            // of steps after the girdle).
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
        let [clavicle_scale, upper_arm_scale] = inverse_square_roots(
            clavicle_length_squared,
            parent_length_squared * upper_arm.length_squared(),
        );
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
}

#[cfg(test)]
mod tests {
    use super::super::aim::{Aim, Turn};
    use super::super::exact::Girdle;
    use super::super::{Bone, RigDescription};
    use super::*;
    use crate::arm::line_aim;
    use crate::axes::Axes;
    use crate::solver::{Options, Solver};

    /// The k-th of `count` unit directions spread over the sphere along a
    /// spiral from straight up to straight down.
    fn spiral(k: usize, count: usize) -> Vec3 {
        let height = 1.0 - 2.0 * (k as f32 + 0.5) / count as f32;
        let around = 2.4 * k as f32;
        let radius = (1.0 - height * height).sqrt();
        Vec3::new(radius * around.sin(), height, radius * around.cos())
    }

    /// The fast path on the baked aim gives the f64 path's quaternions, sign
    /// included, whatever the bind's offsets (no real bind needs the larger
    /// ones, so they are set on a rig directly): where the f64 path's half
    /// angles turn over, the fast path's sign follows, and a batch's four
    /// frames at once give its single calls. Frames over the sphere; both
    /// signs occur.
    #[test]
    fn the_fast_path_keeps_the_f64_paths_sign_for_every_offset() {
        let solver = Solver::new(Options::default()).unwrap();
        let bone = |position: Vec3| Bone {
            rotation: Quat::IDENTITY,
            position,
        };
        let description = RigDescription {
            axes: Axes::Isb,
            up: None,
            forward: None,
            thorax: bone(Vec3::ZERO),
            clavicle: bone(Vec3::new(0.02, 0.0, 0.025)),
            scapula: None,
            upper_arm: bone(Vec3::new(-0.02, 0.01, 0.19)),
            elbow: Vec3::new(-0.02, -0.28, 0.19),
        };
        let base = Rig::new(&solver, &description).unwrap();
        let turn = |deg: f64| Turn {
            cos: deg.to_radians().cos(),
            sin: deg.to_radians().sin(),
        };
        let (mut flipped, mut kept) = (0, 0);
        for protraction in [-175.0, -120.0, -40.0, 0.0, 40.0, 120.0, 175.0] {
            for elevation in [-160.0, -90.0, 0.0, 90.0, 160.0] {
                let mut rig = base.clone();
                rig.aim_offset = Aim {
                    elevation: turn(elevation),
                    protraction: turn(protraction),
                };
                rig.fast = rig.fast_constants();
                let mut inputs = Vec::new();
                for k in 0..60 {
                    let elbow = spiral(k, 60);
                    let input = RigInput {
                        thorax: Quat::IDENTITY,
                        upper_arm: Quat::from_rotation_arc(Vec3::NEG_Y, elbow),
                        clavicle_local: Quat::IDENTITY,
                        weight: 1.0,
                    };
                    inputs.push(input);
                    let Some(fast) = rig.evaluate_fast(&input).unwrap() else {
                        continue;
                    };
                    let reference = rig
                        .evaluate_checked(&input, &rig.frame(&input), Girdle::Fast)
                        .unwrap();
                    for (got, want) in [
                        (fast.clavicle_local, reference.clavicle_local),
                        (fast.upper_arm_local, reference.upper_arm_local),
                    ] {
                        assert!(
                            (got - want).length() < 1e-5,
                            "{protraction} {elevation} {k}: {got:?} {want:?}"
                        );
                    }
                    let (_, arm) = rig.fast_arm(&input).unwrap();
                    let aim = solver.line_aim_right_fast(arm).unwrap().unwrap().aim;
                    if rig.fast.aim_w_from_line_aim.dot(Vec4::from(aim)) < 0.0 {
                        flipped += 1;
                    } else {
                        kept += 1;
                    }
                }
                // Four at a time (x86), the same bit for bit.
                let mut batch = vec![rig.bind_locals(); inputs.len()];
                rig.evaluate_batch(&inputs, &mut batch).unwrap();
                for (input, batched) in inputs.iter().zip(&batch) {
                    assert_eq!(*batched, rig.evaluate(input).unwrap());
                }
            }
        }
        assert!(flipped > 100 && kept > 100, "{flipped} {kept}");
    }

    /// A rig without a scapula bone where pieces have no aim polynomial
    /// (a table whose aim fits miss their tolerance; here every other
    /// piece's dropped) answers there from the baked girdle instead: the
    /// f64 path's outputs, sign included, and within 1e-5 of the rig on
    /// the full map, at weights 1, 0.5 and 0, both sides; a batch, whose
    /// groups of four mix both paths, gives its single calls bit for bit.
    #[test]
    fn without_an_aim_polynomial_the_girdle_answers() {
        for side in [Side::Right, Side::Left] {
            let solver = Solver::new(Options {
                side,
                ..Options::default()
            })
            .unwrap();
            let thinned = solver.without_aim_fits(|piece| piece % 2 == 0);
            let bone = |rotation: Quat, position: Vec3| Bone { rotation, position };
            let tilt = Quat::from_euler(glam::EulerRot::YXZ, 0.3, -0.2, 0.1);
            let mirror = |v: Vec3| match side {
                Side::Right => v,
                Side::Left => Vec3::new(-v.x, v.y, v.z),
            };
            let description = RigDescription {
                axes: Axes::Unity,
                up: None,
                forward: None,
                thorax: bone(tilt, Vec3::ZERO),
                clavicle: bone(tilt, mirror(Vec3::new(0.02, 0.0, 0.025))),
                scapula: None,
                upper_arm: bone(tilt.inverse(), mirror(Vec3::new(0.17, 0.01, 0.02))),
                elbow: mirror(Vec3::new(0.19, -0.27, 0.03)),
            };
            let rig = Rig::new(&thinned, &description).unwrap();
            let full = Rig::new(&solver, &description).unwrap();
            let animated = Quat::from_euler(glam::EulerRot::XYZ, 0.2, -0.1, 0.3);
            let (mut from_girdle, mut from_aim, mut answered) = (0, 0, 0);
            let mut inputs = Vec::new();
            for k in 0..600 {
                let elbow = spiral(k, 600);
                let weight = [1.0, 0.5, 0.0][k % 3];
                let input = RigInput {
                    thorax: tilt,
                    upper_arm: tilt * Quat::from_rotation_arc(Vec3::NEG_Y, elbow),
                    clavicle_local: animated,
                    weight,
                };
                inputs.push(input);
                let (_, arm) = rig.fast_arm(&input).unwrap();
                if thinned.line_aim_right_fast(arm).unwrap().is_some() {
                    from_aim += 1;
                } else if solver.line_aim_right_fast(arm).unwrap().is_some() {
                    from_girdle += 1;
                }
                let Some(fast) = rig.evaluate_fast(&input).unwrap() else {
                    continue;
                };
                answered += 1;
                let reference = rig
                    .evaluate_checked(&input, &rig.frame(&input), Girdle::Fast)
                    .unwrap();
                let on_full_map = full.evaluate(&input).unwrap();
                for (got, want, other) in [
                    (
                        fast.clavicle_local,
                        reference.clavicle_local,
                        on_full_map.clavicle_local,
                    ),
                    (
                        fast.upper_arm_local,
                        reference.upper_arm_local,
                        on_full_map.upper_arm_local,
                    ),
                ] {
                    assert!((got - want).length() < 1e-5, "{k}: {got:?} {want:?}");
                    assert!((got - other).length() < 1e-5, "{k}: {got:?} {other:?}");
                }
                assert_eq!(fast.scapula_local, Quat::IDENTITY);
                if weight == 0.0 {
                    assert_eq!(fast.clavicle_local, animated);
                }
            }
            assert!(
                from_girdle > 100 && from_aim > 100 && answered > 590,
                "{from_girdle} {from_aim} {answered}"
            );
            let mut batch = vec![rig.bind_locals(); inputs.len()];
            rig.evaluate_batch(&inputs, &mut batch).unwrap();
            for (input, batched) in inputs.iter().zip(&batch) {
                assert_eq!(*batched, rig.evaluate(input).unwrap());
            }
        }
    }

    /// Four inputs' arm directions at once are each input's own, bit for
    /// bit, on a rig with general axes (its 4 × 4 product full), for
    /// thoraxes and upper arms of every scale: groups all within f32's
    /// working scale (answered component by component) and groups with a
    /// lane outside it, or one f32 cannot normalise (lane by lane).
    #[test]
    fn four_arms_at_once_are_the_single_calls_arms() {
        let solver = Solver::new(Options::default()).unwrap();
        let bone = |rotation: Quat, position: Vec3| Bone { rotation, position };
        let tilt = Quat::from_euler(glam::EulerRot::YXZ, 0.3, -0.2, 0.1);
        let description = RigDescription {
            axes: Axes::Unity,
            up: None,
            forward: None,
            thorax: bone(tilt, Vec3::ZERO),
            clavicle: bone(tilt, Vec3::new(0.02, 0.0, 0.025)),
            scapula: None,
            upper_arm: bone(tilt.inverse(), Vec3::new(0.17, 0.01, 0.02)),
            elbow: Vec3::new(0.19, -0.27, 0.03),
        };
        let rig = Rig::new(&solver, &description).unwrap();
        let mut stream = crate::test_stream::unit_stream(0x2545_F491_4F6C_DD1D);
        let mut unit = move || stream() as f32;
        let (mut at_once, mut lane_by_lane) = (0, 0);
        for group in 0..4000 {
            let inputs: [RigInput; 4] = std::array::from_fn(|_| {
                let mut quat = || {
                    let q = Quat::from_xyzw(unit() - 0.5, unit() - 0.5, unit() - 0.5, unit() - 0.5);
                    // Mostly near unit; every 16th group scaled widely.
                    let exponent = if group % 16 == 0 {
                        24.0 * unit() - 12.0
                    } else {
                        0.0
                    };
                    q * 10f32.powf(exponent)
                };
                RigInput {
                    thorax: quat(),
                    upper_arm: quat(),
                    clavicle_local: Quat::IDENTITY,
                    weight: 1.0,
                }
            });
            let singles = inputs.each_ref().map(|input| rig.fast_arm(input));
            assert_eq!(rig.fast_arms_four(&inputs), singles, "group {group}");
            let [low, high] = crate::solver::WORKING_SCALE;
            let in_range = inputs.iter().all(|input| {
                let q = input.thorax.conjugate() * input.upper_arm;
                (low..high).contains(&q.length_squared())
            });
            if in_range {
                at_once += 1;
            } else {
                lane_by_lane += 1;
            }
        }
        assert!(
            at_once > 3000 && lane_by_lane > 50,
            "{at_once} {lane_by_lane}"
        );
    }

    /// The f64 path's aim for a line and a bind offset (the offset's turns
    /// added to the line's angles, half angles kept within a quarter turn)
    /// is the line's own aim between the offset's two turns, times the sign
    /// of that product's w: what the fast path's constant matrix and sign
    /// compute. Lines all around (not vertical) and offsets of every size,
    /// so that both signs occur.
    #[test]
    fn the_offset_aim_is_the_line_aim_between_the_offsets_turns() {
        let turn = |deg: f64| Turn {
            cos: deg.to_radians().cos(),
            sin: deg.to_radians().sin(),
        };
        let (mut flipped, mut kept) = (0, 0);
        for i in 0..24 {
            for j in 0..24 {
                let offset = Aim {
                    elevation: turn(-170.0 + 340.0 * i as f64 / 23.0),
                    protraction: turn(-175.0 + 350.0 * j as f64 / 23.0),
                };
                let (protraction, elevation) = (offset.protraction.half(), offset.elevation.half());
                let offsets = product_matrix(
                    DQuat::from_xyzw(0.0, protraction.sin, 0.0, protraction.cos),
                    DQuat::from_xyzw(-elevation.sin, 0.0, 0.0, elevation.cos),
                );
                for k in 0..30 {
                    let (e, p) = (
                        (-80.0 + 5.3 * k as f64).to_radians(),
                        (37.0 * k as f64).to_radians(),
                    );
                    let line = DVec3::new(e.cos() * p.sin(), e.sin(), e.cos() * p.cos()) * 0.17;
                    let expected = offset.aim_of_line(line);
                    let aim = offsets * DVec4::from(line_aim(line).unwrap());
                    let sign = aim.w.signum();
                    if sign < 0.0 {
                        flipped += 1;
                    } else {
                        kept += 1;
                    }
                    let got = DQuat::from_vec4(aim * sign);
                    assert!(
                        (got - expected).length() < 1e-12,
                        "{i} {j} {k}: {got:?} {expected:?}"
                    );
                }
            }
        }
        assert!(flipped > 1000 && kept > 1000, "{flipped} {kept}");
    }
}
