//! Rig mode's batch step for four frames at once, component by component:
//! the fast path's outputs ([`Rig::fast_output`](super::Rig)) for four
//! baked girdles with each scalar operation done for the four in one
//! register, where the single call does the same operations one frame at a
//! time, several of them in one lane of a register.
//!
//! Only the common case: weight 1 and no scapula bone (the other cases take
//! the single call's path lane by lane), and only on x86 and x86-64, whose
//! glam arithmetic (SSE2) the lanes replicate. Every operation is the single
//! call's, in its order (glam's quaternion product and 4 × 4 product
//! written out as glam's SSE2 code computes them, its dot products with
//! glam's grouping), so each output is the single call's bit for bit: the
//! batch tests compare them exactly.

use super::{Rig, RigOutput, CLAVICLE_LENGTH, GH_IN_SCAPULA};
use crate::arm::Baked;
use glam::{Mat4, Quat, Vec4};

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
        let by_quat = Mat4::from_cols(
            self.x * scale,
            self.y * scale,
            self.z * scale,
            self.w * scale,
        )
        .transpose();
        [
            by_quat.x_axis,
            by_quat.y_axis,
            by_quat.z_axis,
            by_quat.w_axis,
        ]
        .map(Quat::from_vec4)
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
    /// Whether [`Rig::fast_outputs_four`] answers frames of these weights:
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
    /// relative to the thorax and its baked girdle: what
    /// [`Rig::fast_output`](super::Rig) gives each, bit for bit; `None` in a
    /// lane where it gives `None` (an aim f32 cannot normalise).
    #[inline(never)]
    pub(super) fn fast_outputs_four(
        &self,
        upper_arms: [Quat; 4],
        baked: [&Baked; 4],
    ) -> [Option<RigOutput>; 4] {
        let f = &self.fast;
        let sc = Lanes::of(baked.map(|b| b.girdle[0]));
        let ac = Lanes::of(baked.map(|b| b.girdle[1]));
        let chain = Lanes::of(baked.map(|b| b.chain));
        let upper_arm = Lanes::of(upper_arms);
        // SC → AC: the written-out z axis of SC (see scaled_z_axis), times
        // the clavicle's length.
        let two = Vec4::splat(2.0);
        let length = Vec4::splat(CLAVICLE_LENGTH as f32);
        let sc_to_ac = [
            two * (sc.x * sc.z + sc.w * sc.y) * length,
            two * (sc.y * sc.z - sc.w * sc.x) * length,
            ((sc.w * sc.w + sc.z * sc.z) - (sc.x * sc.x + sc.y * sc.y)) * length,
        ];
        // AC → GH: GH_IN_SCAPULA rotated by the chain, homogeneous, as
        // scaled_rotation computes it with glam's three-vector operations.
        let gh = GH_IN_SCAPULA.map(|c| Vec4::splat(c as f32));
        let axis = [chain.x, chain.y, chain.z];
        let axis_squared = (axis[0] * axis[0] + axis[1] * axis[1]) + axis[2] * axis[2];
        let along = chain.w * chain.w - axis_squared;
        let projection = two * ((axis[0] * gh[0] + axis[1] * gh[1]) + axis[2] * gh[2]);
        let cross = [
            axis[1] * gh[2] - gh[1] * axis[2],
            axis[2] * gh[0] - gh[2] * axis[0],
            axis[0] * gh[1] - gh[0] * axis[1],
        ];
        let twice_w = two * chain.w;
        let ac_squared = ac.length_squared();
        let line: [Vec4; 3] = std::array::from_fn(|i| {
            let ac_to_gh = (gh[i] * along + axis[i] * projection) + cross[i] * twice_w;
            sc_to_ac[i] * ac_squared + ac_to_gh
        });
        let [x, y, z] = line;
        let horizontal = (x * x + z * z).sqrt();
        let length = ((x * x + y * y) + z * z).sqrt();
        let turn = |[cos, sin]: [f32; 2], a: Vec4, b: Vec4| {
            let (cos, sin) = (Vec4::splat(cos), Vec4::splat(sin));
            (cos * a - sin * b, sin * a + cos * b)
        };
        let (e_cos, e_sin) = turn(f.aim_elevation, horizontal, y);
        let (p_cos, p_sin) = turn(f.aim_protraction, z, x);
        let (ec, es) = (length + e_cos, e_sin);
        let (pc, ps) = (horizontal + p_cos, p_sin);
        let aim = Lanes {
            x: -pc * es,
            y: ps * ec,
            z: ps * es,
            w: pc * ec,
        };
        let aim_squared = aim.length_squared();
        // The single call's test, lane by lane: NaN or not positive.
        let usable = aim_squared.cmpgt(Vec4::ZERO);
        let clavicle = aim.transformed(&f.clavicle_from_aim);
        // At weight 1 without a scapula the clavicle's squared length is
        // the aim's, and so is the upper arm's parent's.
        let scales_clavicle = aim_squared.sqrt().recip();
        let scales_upper_arm = (aim_squared * upper_arm.length_squared()).sqrt().recip();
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
