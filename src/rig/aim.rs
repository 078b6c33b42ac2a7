//! The clavicle's aim: a direction's elevation and protraction as turns
//! (unit complex numbers), so that the hot path adds and halves angles
//! without trigonometry.

use crate::arm::turned_line_aim;
use glam::{DQuat, DVec3};

/// An angle as a unit complex number (cos, sin): sums are products, and the
/// half angle needs one square root, so the hot path calls no trigonometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Turn {
    pub(super) cos: f64,
    pub(super) sin: f64,
}

impl Turn {
    /// The angle of the vector (x, y) from the x axis; `None` for a zero vector.
    pub(super) fn of(x: f64, y: f64) -> Option<Turn> {
        // Never overflows here: components of unit vectors and quaternions.
        let length = (x * x + y * y).sqrt();
        (length > 0.0).then(|| Turn {
            cos: x / length,
            sin: y / length,
        })
    }

    pub(super) fn plus(self, other: Turn) -> Turn {
        Turn {
            cos: self.cos * other.cos - self.sin * other.sin,
            sin: self.sin * other.cos + self.cos * other.sin,
        }
    }

    /// This turn applied to the (not necessarily unit) vector (x, y).
    pub(super) fn times(self, x: f64, y: f64) -> (f64, f64) {
        (self.cos * x - self.sin * y, self.sin * x + self.cos * y)
    }

    pub(super) fn minus(self, other: Turn) -> Turn {
        self.plus(Turn {
            cos: other.cos,
            sin: -other.sin,
        })
    }

    /// (cos, sin) of half the angle, for angles in (−180°, 180°).
    pub(super) fn half(self) -> Turn {
        Turn::of(1.0 + self.cos, self.sin).unwrap_or(Turn { cos: 0.0, sin: 1.0 })
    }
}

/// A direction's elevation (above the horizontal plane) and protraction
/// (about the vertical, from lateral towards anterior) in right-side
/// anatomical axes: x anterior, y up, z lateral.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Aim {
    pub(super) elevation: Turn,
    pub(super) protraction: Turn,
}

impl Aim {
    pub(super) fn of(direction: DVec3) -> Option<Aim> {
        let horizontal = (direction.x * direction.x + direction.z * direction.z).sqrt();
        Some(Aim {
            elevation: Turn::of(horizontal, direction.y)?,
            protraction: Turn::of(direction.z, direction.x)?,
        })
    }

    /// The clavicle's turn for a data line (right-side axes, not unit) when
    /// this aim is the offset between the clavicle's bind aim and the data
    /// line's at bind: its aim is the line's plus this offset
    /// ([`turned_line_aim`]); the identity where the line has no aim.
    pub(super) fn aim_of_line(self, line: DVec3) -> DQuat {
        turned_line_aim(
            line,
            |x, y| self.elevation.times(x, y),
            |x, y| self.protraction.times(x, y),
        )
        .unwrap_or(DQuat::IDENTITY)
    }

    /// The rotation that takes the lateral axis (+z) to this aim:
    /// `q_y(protraction) · q_x(−elevation)`.
    pub(super) fn rotation(self) -> DQuat {
        let (p, e) = (self.protraction.half(), self.elevation.half());
        DQuat::from_xyzw(0.0, p.sin, 0.0, p.cos) * DQuat::from_xyzw(-e.sin, 0.0, 0.0, e.cos)
    }
}
