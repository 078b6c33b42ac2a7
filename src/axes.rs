// SPDX-License-Identifier: MIT OR Apache-2.0
//! Engine axis conventions: re-expressing rotations and vectors given in the
//! ISB axes of this library in the axes of a game engine or file format.
//!
//! | axes | handedness | x | y | z |
//! |---|---|---|---|---|
//! | ISB (this library) | right | anterior (forward) | superior (up) | right |
//! | Unity | left | right | up | forward |
//! | Unreal | left | forward | right | up |
//! | glTF (and Blender's glTF export) | right | left | up | forward |
//!
//! A vector converts as `v_engine = P v_isb` with the signed permutation `P`
//! of the table. A rotation `R` converts as `P R Pᵀ`; for a quaternion
//! (v, w) that is `(det(P) · P v, w)`: the vector part is permuted like a
//! vector and, when the handedness changes (det P = −1), negated. So rotating
//! a converted vector by the converted quaternion gives the converted result
//! of the rotation in ISB axes — in every engine, with the engine's own
//! quaternion-times-vector (tested).

use glam::{DMat3, DQuat, DVec3, Mat3, Quat, Vec3};

/// A set of coordinate axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axes {
    /// x anterior, y superior, z right: the library's own (right-handed).
    Isb,
    /// x right, y up, z forward (left-handed).
    Unity,
    /// x forward, y right, z up (left-handed).
    Unreal,
    /// x left, y up, z forward (right-handed; the character faces +z).
    Gltf,
}

impl Axes {
    /// Every set of axes, in the order of their C values (0..3).
    pub const ALL: [Axes; 4] = [Axes::Isb, Axes::Unity, Axes::Unreal, Axes::Gltf];

    /// `P`: the matrix taking ISB coordinates to these axes.
    pub fn from_isb(self) -> Mat3 {
        // Columns are the images of ISB x (forward), y (up), z (right).
        match self {
            Axes::Isb => Mat3::IDENTITY,
            Axes::Unity => Mat3::from_cols(Vec3::Z, Vec3::Y, Vec3::X),
            Axes::Unreal => Mat3::from_cols(Vec3::X, Vec3::Z, Vec3::Y),
            Axes::Gltf => Mat3::from_cols(Vec3::Z, Vec3::Y, Vec3::NEG_X),
        }
    }

    /// Whether these axes are left-handed.
    pub fn is_left_handed(self) -> bool {
        self.from_isb().determinant() < 0.0
    }
}

/// A vector given in `from` axes, expressed in `to` axes.
pub fn convert_vec3(v: Vec3, from: Axes, to: Axes) -> Vec3 {
    to.from_isb() * (from.from_isb().transpose() * v)
}

/// A rotation given in `from` axes, expressed in `to` axes.
pub fn convert_quat(q: Quat, from: Axes, to: Axes) -> Quat {
    let to_isb = |q: Quat, axes: Axes| {
        let p = axes.from_isb().transpose();
        let v = p * Vec3::new(q.x, q.y, q.z) * p.determinant();
        Quat::from_xyzw(v.x, v.y, v.z, q.w)
    };
    let from_isb = |q: Quat, axes: Axes| {
        let p = axes.from_isb();
        let v = p * Vec3::new(q.x, q.y, q.z) * p.determinant();
        Quat::from_xyzw(v.x, v.y, v.z, q.w)
    };
    from_isb(to_isb(q, from), to)
}

impl Axes {
    /// [`Axes::from_isb`] in f64 (a signed permutation: the same numbers).
    pub(crate) fn isb_matrix_f64(self) -> DMat3 {
        self.from_isb().as_dmat3()
    }
}

/// [`convert_vec3`] in f64, from these axes to ISB.
pub(crate) fn vec3_to_isb(v: DVec3, from: Axes) -> DVec3 {
    from.isb_matrix_f64().transpose() * v
}

/// [`convert_quat`] in f64, from these axes to ISB.
pub(crate) fn quat_to_isb(q: DQuat, from: Axes) -> DQuat {
    let p = from.isb_matrix_f64().transpose();
    let v = p * q.xyz() * p.determinant();
    DQuat::from_xyzw(v.x, v.y, v.z, q.w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn handedness_as_documented() {
        assert!(!Axes::Isb.is_left_handed());
        assert!(Axes::Unity.is_left_handed());
        assert!(Axes::Unreal.is_left_handed());
        assert!(!Axes::Gltf.is_left_handed());
    }

    #[test]
    fn named_directions_land_where_the_engines_expect_them() {
        let forward = Vec3::X; // ISB anterior
        let up = Vec3::Y;
        let right = Vec3::Z;
        assert_eq!(convert_vec3(forward, Axes::Isb, Axes::Unity), Vec3::Z);
        assert_eq!(convert_vec3(right, Axes::Isb, Axes::Unity), Vec3::X);
        assert_eq!(convert_vec3(forward, Axes::Isb, Axes::Unreal), Vec3::X);
        assert_eq!(convert_vec3(right, Axes::Isb, Axes::Unreal), Vec3::Y);
        assert_eq!(convert_vec3(up, Axes::Isb, Axes::Unreal), Vec3::Z);
        assert_eq!(convert_vec3(forward, Axes::Isb, Axes::Gltf), Vec3::Z);
        assert_eq!(convert_vec3(right, Axes::Isb, Axes::Gltf), Vec3::NEG_X);
    }

    #[test]
    fn rotating_then_converting_equals_converting_then_rotating() {
        let mut tried = 0;
        for i in 0..200 {
            let f = i as f32;
            let axis =
                Vec3::new((f * 0.7).sin(), (f * 1.3).cos(), (f * 0.4).sin() + 0.1).normalize();
            let q = Quat::from_axis_angle(axis, f * 0.37);
            let v = Vec3::new((f * 0.2).cos(), (f * 0.9).sin(), 0.5);
            for from in Axes::ALL {
                for to in Axes::ALL {
                    let rotated_then_converted = convert_vec3(q * v, from, to);
                    let converted_then_rotated =
                        convert_quat(q, from, to) * convert_vec3(v, from, to);
                    assert!((rotated_then_converted - converted_then_rotated).length() < 1e-5);
                    // There and back is the identity.
                    let back = convert_quat(convert_quat(q, from, to), to, from);
                    assert!(back.dot(q).abs() > 1.0 - 1e-6);
                    tried += 1;
                }
            }
        }
        assert_eq!(tried, 3200);
    }
}
