//! Rig mode's reference path in f64 and ISB axes: what the fast path falls
//! back to and is checked against.

use super::{side_mirror, side_mirror_quat, Rig, RigInput, RigOutput};
use crate::arm::blend_slerp;
use crate::error::Error;
use glam::DQuat;

impl Rig {
    /// A validated input's rotations in f64 and ISB axes: `Th⁻¹ · U` from the
    /// raw quaternions, normalised once (their f32 components square without
    /// overflow in f64).
    pub(super) fn frame(&self, input: &RigInput) -> Frame {
        let (thorax, upper_arm) = (input.thorax.as_dquat(), input.upper_arm.as_dquat());
        Frame {
            upper_arm_in_thorax: self.to_isb((thorax.conjugate() * upper_arm).normalize()),
            clavicle_local: input.clavicle_local.as_dquat(),
        }
    }

    /// A rotation in the rig's axes, in ISB axes.
    pub(super) fn to_isb(&self, q: DQuat) -> DQuat {
        let v = self.axes_to_isb * q.xyz() * self.handedness;
        DQuat::from_xyzw(v.x, v.y, v.z, q.w)
    }

    /// A rotation in ISB axes, in the rig's axes.
    pub(super) fn in_rig_axes(&self, q: DQuat) -> DQuat {
        let v = self.isb_to_axes * q.xyz() * self.handedness;
        DQuat::from_xyzw(v.x, v.y, v.z, q.w)
    }

    pub(super) fn evaluate_checked(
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
        let aim = side_mirror_quat(
            self.side,
            self.aim_offset.aim_of_line(self.data_line(sc, ac)),
        );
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
pub(super) enum Girdle {
    /// Arm mode's fast path (what evaluate calls use).
    Fast,
    /// The reference inversion.
    Exact,
}

/// An input's rotations after the checks, in ISB axes: the upper arm
/// relative to the thorax bone (`Th⁻¹ · U`) and the animation's clavicle.
#[derive(Clone, Copy, Debug)]
pub(super) struct Frame {
    upper_arm_in_thorax: DQuat,
    clavicle_local: DQuat,
}
