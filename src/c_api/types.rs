// SPDX-License-Identifier: MIT OR Apache-2.0
//! The plain-float structs of the C API and their conversions to the Rust
//! types. Nothing here is `unsafe`; reading and writing them through
//! pointers is the job of [`super::boundary`].

use crate::solver::ShoulderPose;
use glam::{Quat, Vec3};

/// A unit quaternion in the order (x, y, z, w), w the scalar part.
/// Beware: glm::quat's constructor takes (w, x, y, z).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikQuat {
    pub x: f32,
    pub y: f32,
    pub z: f32,
    pub w: f32,
}

/// A 3D vector: a direction or a position (metres, or any unit used
/// consistently). In thorax (ISB) axes unless a call names other axes:
/// x anterior, y superior, z to the right.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikVec3 {
    pub x: f32,
    pub y: f32,
    pub z: f32,
}

/// The three joint rotations of a shoulder. Each maps child-segment
/// coordinates to parent-segment coordinates (ISB frames: x anterior,
/// y superior, z lateral), so the humerus in the thorax is sc * ac * gh.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikShoulderPose {
    /// Sternoclavicular joint: clavicle in thorax.
    pub sc: SikQuat,
    /// Acromioclavicular joint: scapula in clavicle.
    pub ac: SikQuat,
    /// Glenohumeral joint: humerus in scapula.
    pub gh: SikQuat,
}

/// The three joints' angles in degrees, each in the intrinsic Euler sequence
/// of the solver's table (the embedded table: SC and AC Y-X'-Z'', GH X-Z'-Y'').
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikJointAngles {
    /// Sternoclavicular: protraction, elevation, rotation for the embedded table.
    pub sc: [f32; 3],
    /// Acromioclavicular: internal rotation, upward rotation, tilt for the embedded table.
    pub ac: [f32; 3],
    /// Glenohumeral: abduction, flexion, axial rotation for the embedded table.
    pub gh: [f32; 3],
}

/// How a solver is built. Start from `sik_options_default()`, which also
/// sets `struct_size`; unknown values are rejected with
/// `SIK_ERROR_INVALID_OPTIONS`, never ignored.
///
/// Extensible: fields are only ever appended, and `struct_size` tells the
/// library which version of the struct the caller was compiled with, so a
/// program built against an older header keeps working with a newer
/// library (the fields it does not know take their defaults).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SikOptions {
    /// `sizeof(SikOptions)` as the caller's header defines it (16 in this
    /// version); any size this library never had is `SIK_ERROR_INVALID_OPTIONS`.
    pub struct_size: u32,
    /// `SIK_INTERPOLATION_SEED_SQUAD` (0, default), `SIK_INTERPOLATION_SLERP` (1) or `SIK_INTERPOLATION_C1_SQUAD` (2).
    pub interpolation: u32,
    /// `SIK_SIDE_RIGHT` (0, default) or `SIK_SIDE_LEFT` (1).
    pub side: u32,
    /// `SIK_OUT_OF_RANGE_CLAMP` (0, default) or `SIK_OUT_OF_RANGE_REJECT` (1).
    pub out_of_range: u32,
}

impl From<SikQuat> for Quat {
    fn from(q: SikQuat) -> Quat {
        Quat::from_xyzw(q.x, q.y, q.z, q.w)
    }
}

impl SikQuat {
    /// The quaternion in glam's form, by one unaligned 16-byte load from
    /// where it lies. From a copy of a struct that holds it, the compiler
    /// split each quaternion into three loads and put them back together by
    /// shuffles (spilling them across the checks' error paths), on the chain
    /// that rig mode's single call starts with: loaded this way, those calls
    /// took 4% less time (`glm_peer`, three runs alternating).
    #[inline(always)]
    pub(crate) fn load(&self) -> Quat {
        // SAFETY: a SikQuat is four initialised f32 in order (repr(C)), the
        // layout of [f32; 4], whose alignment (4) it shares.
        let components = unsafe { &*(self as *const SikQuat).cast::<[f32; 4]>() };
        Quat::from_slice(components)
    }
}

impl From<Quat> for SikQuat {
    fn from(q: Quat) -> SikQuat {
        SikQuat {
            x: q.x,
            y: q.y,
            z: q.z,
            w: q.w,
        }
    }
}

impl From<SikVec3> for Vec3 {
    fn from(v: SikVec3) -> Vec3 {
        Vec3::new(v.x, v.y, v.z)
    }
}

impl From<Vec3> for SikVec3 {
    fn from(v: Vec3) -> SikVec3 {
        SikVec3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl From<SikShoulderPose> for ShoulderPose {
    fn from(pose: SikShoulderPose) -> ShoulderPose {
        ShoulderPose {
            sc: pose.sc.into(),
            ac: pose.ac.into(),
            gh: pose.gh.into(),
        }
    }
}

impl From<ShoulderPose> for SikShoulderPose {
    fn from(pose: ShoulderPose) -> SikShoulderPose {
        SikShoulderPose {
            sc: pose.sc.into(),
            ac: pose.ac.into(),
            gh: pose.gh.into(),
        }
    }
}

impl SikQuat {
    /// The four components, for finiteness checks.
    pub(crate) fn components(&self) -> [f32; 4] {
        [self.x, self.y, self.z, self.w]
    }
}

impl SikVec3 {
    /// The three components, for finiteness checks.
    pub(crate) fn components(&self) -> [f32; 3] {
        [self.x, self.y, self.z]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::mem::{align_of, offset_of, size_of};

    #[test]
    fn layouts_are_plain_floats() {
        assert_eq!((size_of::<SikQuat>(), align_of::<SikQuat>()), (16, 4));
        assert_eq!(offset_of!(SikQuat, w), 12);
        assert_eq!(size_of::<SikVec3>(), 12);
        assert_eq!(size_of::<SikShoulderPose>(), 48);
        assert_eq!(offset_of!(SikShoulderPose, gh), 32);
        assert_eq!(size_of::<SikOptions>(), 16);
        assert_eq!(offset_of!(SikOptions, out_of_range), 12);
        assert_eq!(size_of::<SikJointAngles>(), 36);
        assert_eq!(offset_of!(SikJointAngles, gh), 24);
    }

    #[test]
    fn conversions_keep_the_component_order() {
        let q = SikQuat {
            x: 1.0,
            y: 2.0,
            z: 3.0,
            w: 4.0,
        };
        let rust: Quat = q.into();
        assert_eq!(rust.to_array(), [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(SikQuat::from(rust), q);
        let v = SikVec3 {
            x: 5.0,
            y: 6.0,
            z: 7.0,
        };
        assert_eq!(SikVec3::from(Vec3::from(v)), v);
    }
}
