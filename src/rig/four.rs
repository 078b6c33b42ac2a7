//! Rig mode's batch steps for four frames at once, component by component,
//! with each scalar operation done for the four in one register where the
//! single call does the same operations one frame at a time, several of
//! them in one lane of a register: the arm directions from the inputs
//! ([`Rig::fast_arms_four`], every rig and weight: rig batches 8–12%
//! faster on every set, `glm_peer`), and the fast path's outputs
//! ([`Rig::aim_output`](super::Rig)) from four baked aims of the clavicle
//! line (only the common case, weight 1 and no scapula bone; the other
//! cases take the single call's path lane by lane).
//!
//! Only on x86 and x86-64, whose glam arithmetic (SSE2) the lanes
//! replicate. Every operation is the single call's, in its order (glam's
//! quaternion product and 4 × 4 product written out as glam's SSE2 code
//! computes them, its dot products with glam's grouping), so each output
//! is the single call's bit for bit: the batch tests compare them exactly.

use super::{Rig, RigInput, RigOutput};
use crate::solver::WORKING_SCALE;
use glam::{Mat4, Quat, Vec3, Vec4};

/// Four quaternions by component: lane k of `x` is quaternion k's x.
#[derive(Clone, Copy, Debug)]
struct Lanes {
    x: Vec4,
    y: Vec4,
    z: Vec4,
    w: Vec4,
}

impl Lanes {
    /// Four quaternions (x, y, z, w) turned into component registers.
    #[inline(always)]
    fn of(quats: [Quat; 4]) -> Lanes {
        let [a, b, c, d] = quats.map(Vec4::from);
        let by_component = Mat4::from_cols(a, b, c, d).transpose();
        Lanes {
            x: by_component.x_axis,
            y: by_component.y_axis,
            z: by_component.z_axis,
            w: by_component.w_axis,
        }
    }

    /// The four quaternions back, each scaled by its lane of `scale`.
    #[inline(always)]
    fn scaled_quats(self, scale: Vec4) -> [Quat; 4] {
        Lanes {
            x: self.x * scale,
            y: self.y * scale,
            z: self.z * scale,
            w: self.w * scale,
        }
        .quats()
    }

    /// `self⁻¹ · right` for each lane as glam's SSE2 quaternion product
    /// computes `self.conjugate() * right` (its two partial sums, each
    /// grouped as there; the sign flips are exact).
    #[inline(always)]
    fn conjugate_times(self, right: Lanes) -> Lanes {
        let (lx, ly, lz, lw) = (-self.x, -self.y, -self.z, self.w);
        let r = right;
        Lanes {
            x: (lw * r.x + lx * r.w) + (ly * r.z - lz * r.y),
            y: (lw * r.y - lx * r.z) + (lz * r.x + ly * r.w),
            z: (lw * r.z + lx * r.y) + (lz * r.w - ly * r.x),
            w: (lw * r.w - lx * r.x) - (lz * r.z + ly * r.y),
        }
    }

    /// Each lane's squared length with glam's grouping, (x² + z²) + (y² + w²).
    #[inline(always)]
    fn length_squared(self) -> Vec4 {
        (self.x * self.x + self.z * self.z) + (self.y * self.y + self.w * self.w)
    }

    /// The four quaternions back.
    #[inline(always)]
    fn quats(self) -> [Quat; 4] {
        let by_quat = Mat4::from_cols(self.x, self.y, self.z, self.w).transpose();
        [
            by_quat.x_axis,
            by_quat.y_axis,
            by_quat.z_axis,
            by_quat.w_axis,
        ]
        .map(Quat::from_vec4)
    }

    /// Each lane's [`scaled_hanging_axis`](crate::arm::scaled_hanging_axis)
    /// times `sign`, component by component in the single call's order.
    #[inline(always)]
    fn scaled_hanging_axes(self, sign: f32) -> [Vec3; 4] {
        let Lanes { x, y, z, w } = self;
        let sign = Vec4::splat(sign);
        let axis_x = (w * z - x * y) * 2.0 * sign;
        let axis_y = ((x * x + z * z) - (w * w + y * y)) * sign;
        let axis_z = (y * z + w * x) * -2.0 * sign;
        std::array::from_fn(|k| Vec3::new(axis_x[k], axis_y[k], axis_z[k]))
    }

    /// `matrix · q` for each lane, glam's column order:
    /// ((c₀·x + c₁·y) + c₂·z) + c₃·w.
    #[inline(always)]
    fn transformed(self, matrix: &Mat4) -> Lanes {
        let component = |row: usize| {
            let c = |column: &Vec4| Vec4::splat(column[row]);
            ((c(&matrix.x_axis) * self.x + c(&matrix.y_axis) * self.y) + c(&matrix.z_axis) * self.z)
                + c(&matrix.w_axis) * self.w
        };
        Lanes {
            x: component(0),
            y: component(1),
            z: component(2),
            w: component(3),
        }
    }
}

impl Rig {
    /// [`Rig::fast_arm`] of four inputs, component by component where glam
    /// computes with SSE2 (as [`Rig::four_at_once`] explains) and every
    /// lane's Th⁻¹ · U lies in f32's working scale, as nearly always: the
    /// single call's values bit for bit (its quaternion product, its
    /// squared length's test, the constant 4 × 4 product and the hanging
    /// axis, each in its order); otherwise lane by lane through it.
    #[inline(always)]
    pub(super) fn fast_arms_four(&self, inputs: &[RigInput; 4]) -> [Option<(Quat, Vec3)>; 4] {
        if cfg!(target_feature = "sse2") {
            let thorax = Lanes::of(inputs.each_ref().map(|input| input.thorax));
            let upper_arm = Lanes::of(inputs.each_ref().map(|input| input.upper_arm));
            let relative = thorax.conjugate_times(upper_arm);
            let length_squared = relative.length_squared();
            // at_working_scale's range, in every lane.
            let in_range = length_squared.cmpge(Vec4::splat(WORKING_SCALE[0]))
                & length_squared.cmplt(Vec4::splat(WORKING_SCALE[1]));
            if in_range.all() {
                let directions = relative
                    .transformed(&self.fast.arm_turn)
                    .scaled_hanging_axes(self.fast.arm_sign);
                let upper_arms = relative.quats();
                return std::array::from_fn(|k| Some((upper_arms[k], directions[k])));
            }
        }
        inputs.each_ref().map(|input| self.fast_arm(input))
    }

    /// Whether [`Rig::aim_outputs_four`] answers frames of these weights:
    /// all at weight 1, on a rig without a scapula bone.
    ///
    /// Only where glam computes with SSE2 (x86 and x86-64): the lanes
    /// replicate that arithmetic, and its NEON (ARM64) code groups a
    /// quaternion's squared length as (x² + y²) + (z² + w²) instead, so
    /// there the lanes would differ from the single calls in the last bit.
    #[inline(always)]
    pub(super) fn four_at_once(&self, weights: [f32; 4]) -> bool {
        cfg!(target_feature = "sse2")
            && !self.has_scapula
            && weights.iter().all(|&weight| weight >= 1.0)
    }

    /// The fast path's outputs for four frames at weight 1 on a rig without
    /// a scapula bone ([`Rig::four_at_once`]), from each frame's upper arm
    /// relative to the thorax and the baked aim of its clavicle line: what
    /// [`Rig::aim_output`](super::Rig) gives each, bit for bit; `None` in a
    /// lane where it gives `None` (an aim whose w is zero or NaN).
    #[inline(never)]
    pub(super) fn aim_outputs_four(
        &self,
        upper_arms: [Quat; 4],
        line_aims: [Quat; 4],
    ) -> [Option<RigOutput>; 4] {
        let f = &self.fast;
        let line_aim = Lanes::of(line_aims);
        let upper_arm = Lanes::of(upper_arms);
        // The aim's w, as glam's SSE2 dot product groups it:
        // (x·x' + z·z') + (y·y' + w·w').
        let row = f.aim_w_from_line_aim;
        let aim_w = (Vec4::splat(row.x) * line_aim.x + Vec4::splat(row.z) * line_aim.z)
            + (Vec4::splat(row.y) * line_aim.y + Vec4::splat(row.w) * line_aim.w);
        // The single call's test, lane by lane: neither NaN nor zero.
        let usable = aim_w.cmpne(Vec4::ZERO) & aim_w.cmpeq(aim_w);
        let clavicle = line_aim.transformed(&f.clavicle_from_line_aim);
        let aim_squared = line_aim.length_squared();
        let sign = Vec4::ONE.copysign(aim_w);
        let scales_clavicle = aim_squared.sqrt().recip() * sign;
        let scales_upper_arm = (aim_squared * upper_arm.length_squared()).sqrt().recip() * sign;
        let clavicles = clavicle.scaled_quats(scales_clavicle);
        let upper_arms = clavicle
            .conjugate_times(upper_arm)
            .scaled_quats(scales_upper_arm);
        let usable = usable.bitmask();
        std::array::from_fn(|k| {
            (usable & (1 << k) != 0).then_some(RigOutput {
                clavicle_local: clavicles[k],
                scapula_local: Quat::IDENTITY,
                upper_arm_local: upper_arms[k],
            })
        })
    }
}
