// SPDX-License-Identifier: MIT OR Apache-2.0
//! The data's clavicle line, the direction rig mode's clavicle bone
//! follows: from SC to GH in a landmark model of the girdle, and its aim,
//! the rotation that turns the lateral axis to it. Baked with the girdle
//! (the aim of SC → GH), so that rig mode reads it from one polynomial
//! rather than building it from SC and AC on every frame.

use glam::{DQuat, DVec3};

/// The length of the clavicle from SC to AC (metres) in the landmark model
/// that places GH for the data's clavicle line: a rounded adult value, the
/// viewer's. Only the direction of SC → GH is used, so only proportions matter.
pub const CLAVICLE_LENGTH: f64 = 0.15;

/// The glenohumeral joint centre in the scapula frame (metres from AC; x
/// anterior, y superior, z lateral): below the acromion, as in the viewer.
pub const GH_IN_SCAPULA: [f64; 3] = [-0.005, -0.04, 0.005];

/// SC → AC in the clavicle frame of the landmark model.
pub(crate) const AC_IN_CLAVICLE: DVec3 = DVec3::new(0.0, 0.0, CLAVICLE_LENGTH);

/// The line from SC to GH for a girdle (SC, AC; right-side anatomical axes,
/// not unit).
pub(crate) fn gh_line(sc: DQuat, ac: DQuat) -> DVec3 {
    sc * (AC_IN_CLAVICLE + ac * DVec3::from_array(GH_IN_SCAPULA))
}

/// The aim of a line (any length): `q_y(β) · q_x(−α)`, with α the line's
/// elevation above the horizontal plane and β its protraction about the
/// vertical from lateral (+z) towards anterior (+x); it takes +z to the
/// line. `None` for a vertical or zero line, whose protraction is undefined.
pub(crate) fn line_aim(line: DVec3) -> Option<DQuat> {
    turned_line_aim(line, |x, y| (x, y), |x, y| (x, y))
}

/// [`line_aim`] with the line's elevation and protraction turned further:
/// `turn_elevation` and `turn_protraction` rotate an angle vector (x, y) =
/// r · (cos, sin) by the added angle (rig mode's bind offsets). Built from
/// the half angles of the unnormalised angle vectors ((r + cos, sin) for an
/// angle vector of length r, so each half angle within a quarter turn),
/// with one normalisation: so its w is positive wherever it is defined.
pub(crate) fn turned_line_aim(
    line: DVec3,
    turn_elevation: impl FnOnce(f64, f64) -> (f64, f64),
    turn_protraction: impl FnOnce(f64, f64) -> (f64, f64),
) -> Option<DQuat> {
    let horizontal = (line.x * line.x + line.z * line.z).sqrt();
    let length = (horizontal * horizontal + line.y * line.y).sqrt();
    let (e_cos, e_sin) = turn_elevation(horizontal, line.y);
    let (p_cos, p_sin) = turn_protraction(line.z, line.x);
    let (ec, es) = (length + e_cos, e_sin);
    let (pc, ps) = (horizontal + p_cos, p_sin);
    let q = DQuat::from_xyzw(-pc * es, ps * ec, ps * es, pc * ec);
    let norm = q.length();
    (norm > 0.0 && norm.is_finite()).then(|| q / norm)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The aim takes the lateral axis to the line, and its w is positive.
    #[test]
    fn the_aim_turns_the_lateral_axis_to_the_line() {
        let mut count = 0;
        for i in 0..40 {
            for j in 0..40 {
                let elevation = -85.0 + 170.0 * i as f64 / 39.0;
                let protraction = -175.0 + 350.0 * j as f64 / 39.0;
                let (e, p) = (elevation.to_radians(), protraction.to_radians());
                let line = DVec3::new(e.cos() * p.sin(), e.sin(), e.cos() * p.cos()) * 0.2;
                let aim = line_aim(line).unwrap();
                assert!((aim * DVec3::Z - line.normalize()).length() < 1e-12);
                assert!(aim.w > 0.0);
                count += 1;
            }
        }
        assert_eq!(count, 1600);
        assert!(line_aim(DVec3::Y).is_none());
        assert!(line_aim(DVec3::ZERO).is_none());
    }
}
