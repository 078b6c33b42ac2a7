// SPDX-License-Identifier: MIT OR Apache-2.0
//! Rotations: the intrinsic Euler sequences the table is written in, their
//! conversion to and from quaternions, and the sagittal mirror for the left side.
//!
//! Conventions (docs/conventions.md, "Euler sequences and signs"): a joint rotation maps
//! child coordinates to parent coordinates; an intrinsic sequence A-B'-C'' with
//! angles (a, b, c) is the product `q_A(a) * q_B(b) * q_C(c)` (each later
//! rotation about the already rotated axis, i.e. post-multiplied); quaternions
//! are (x, y, z, w) with `q_axis(angle) = (sin(angle/2) * axis, cos(angle/2))`.
//! All conversions are computed in f64.

use glam::{DQuat, DVec3, Quat};
use std::fmt;

/// A coordinate axis of a segment frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The frame's x axis (anterior in ISB frames).
    X,
    /// The frame's y axis (superior).
    Y,
    /// The frame's z axis (lateral, to the right).
    Z,
}

impl Axis {
    fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    fn unit(self) -> DVec3 {
        match self {
            Axis::X => DVec3::X,
            Axis::Y => DVec3::Y,
            Axis::Z => DVec3::Z,
        }
    }

    fn letter(self) -> char {
        match self {
            Axis::X => 'X',
            Axis::Y => 'Y',
            Axis::Z => 'Z',
        }
    }

    fn from_letter(letter: char) -> Option<Axis> {
        match letter {
            'X' | 'x' => Some(Axis::X),
            'Y' | 'y' => Some(Axis::Y),
            'Z' | 'z' => Some(Axis::Z),
            _ => None,
        }
    }
}

/// An intrinsic sequence of three elementary rotations such as Y-X'-Z''.
///
/// Any of the 12 sequences whose neighbouring axes differ is allowed, so that
/// tables from other studies can keep the sequence they were published in:
/// six Cardan/Tait-Bryan sequences (three different axes) and six proper Euler
/// sequences (first axis repeated last, such as the ISB humerothoracic Y-X'-Y'').
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerSequence {
    axes: [Axis; 3],
}

impl EulerSequence {
    /// Y-X'-Z'': the ISB sequence of the sternoclavicular and acromioclavicular joints.
    pub const YXZ: EulerSequence = EulerSequence {
        axes: [Axis::Y, Axis::X, Axis::Z],
    };
    /// X-Z'-Y'': the sequence of the glenohumeral joint in the shipped table.
    pub const XZY: EulerSequence = EulerSequence {
        axes: [Axis::X, Axis::Z, Axis::Y],
    };
    /// Y-X'-Y'': the ISB humerothoracic sequence (plane of elevation, elevation, axial rotation).
    pub const YXY: EulerSequence = EulerSequence {
        axes: [Axis::Y, Axis::X, Axis::Y],
    };

    /// A sequence from its three axes; `None` when two neighbouring axes are equal.
    pub fn new(axes: [Axis; 3]) -> Option<EulerSequence> {
        (axes[0] != axes[1] && axes[1] != axes[2]).then_some(EulerSequence { axes })
    }

    /// Parses the notation `A-B'-C''` (for example `Y-X'-Z''`); the primes are
    /// required because they are what says the sequence is intrinsic.
    pub fn parse(text: &str) -> Option<EulerSequence> {
        let mut parts = text.trim().split('-');
        let first = parts.next()?;
        let second = parts.next()?;
        let third = parts.next()?;
        if parts.next().is_some() {
            return None;
        }
        let axis_with_primes = |part: &str, primes: usize| -> Option<Axis> {
            let mut chars = part.chars();
            let axis = Axis::from_letter(chars.next()?)?;
            let rest = chars.as_str();
            (rest.len() == primes && rest.chars().all(|c| c == '\'')).then_some(axis)
        };
        EulerSequence::new([
            axis_with_primes(first, 0)?,
            axis_with_primes(second, 1)?,
            axis_with_primes(third, 2)?,
        ])
    }

    /// The three axes, first rotation first.
    pub fn axes(self) -> [Axis; 3] {
        self.axes
    }

    /// The rotation `q_A(a) * q_B(b) * q_C(c)` for angles in radians.
    pub fn to_quat(self, angles_rad: [f64; 3]) -> DQuat {
        let [a, b, c] = self.axes;
        DQuat::from_axis_angle(a.unit(), angles_rad[0])
            * DQuat::from_axis_angle(b.unit(), angles_rad[1])
            * DQuat::from_axis_angle(c.unit(), angles_rad[2])
    }

    /// The angles (radians) of this sequence that give `rotation`.
    ///
    /// Of the two solutions, this returns the one whose middle angle lies in
    /// [-90°, 90°] for Cardan sequences and in [0°, 180°] for proper Euler
    /// sequences. At gimbal lock the third angle is set to zero.
    pub fn from_quat(self, rotation: DQuat) -> [f64; 3] {
        let m = rotation_matrix(rotation.normalize());
        let [a, b, c] = self.axes;
        let (i, j) = (a.index(), b.index());
        if a != c {
            let k = c.index();
            let parity = permutation_parity(i, j, k);
            let middle = (parity * m[i][k]).atan2((m[i][i] * m[i][i] + m[i][j] * m[i][j]).sqrt());
            if (parity * m[i][k]).abs() > 1.0 - 1e-12 {
                // Gimbal lock: only first ± third is defined.
                let first = (parity * m[k][j]).atan2(m[j][j]);
                return [first, middle, 0.0];
            }
            let first = (-parity * m[j][k]).atan2(m[k][k]);
            let third = (-parity * m[i][j]).atan2(m[i][i]);
            [first, middle, third]
        } else {
            let k = 3 - i - j;
            let parity = permutation_parity(i, j, k);
            let sin_middle = (m[i][j] * m[i][j] + m[i][k] * m[i][k]).sqrt();
            let middle = sin_middle.atan2(m[i][i]);
            if sin_middle < 1e-12 {
                let first = (-parity * m[j][k]).atan2(m[j][j]);
                return [first, middle, 0.0];
            }
            let first = m[j][i].atan2(-parity * m[k][i]);
            let third = m[i][j].atan2(parity * m[i][k]);
            [first, middle, third]
        }
    }
}

impl fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = self.axes;
        write!(f, "{}-{}'-{}''", a.letter(), b.letter(), c.letter())
    }
}

/// +1 when (i, j, k) is a cyclic order of (0, 1, 2), −1 otherwise.
fn permutation_parity(i: usize, j: usize, k: usize) -> f64 {
    if (j + 3 - i) % 3 == 1 && (k + 3 - j) % 3 == 1 {
        1.0
    } else {
        -1.0
    }
}

/// Row-major rotation matrix: `m[row][column]`, mapping child to parent coordinates.
fn rotation_matrix(q: DQuat) -> [[f64; 3]; 3] {
    let columns = glam::DMat3::from_quat(q).to_cols_array_2d();
    let mut m = [[0.0; 3]; 3];
    for (column, values) in columns.iter().enumerate() {
        for (row, value) in values.iter().enumerate() {
            m[row][column] = *value;
        }
    }
    m
}

/// The ISB humerothoracic angles of a right humerus orientation (humerus in
/// thorax), in degrees: `[plane of elevation, elevation, axial rotation]`.
///
/// This is the Y-X'-Y'' decomposition written so that elevation is positive:
/// ISB elevates the right arm by a negative X' angle, so of the two Y-X'-Y''
/// solutions this takes the one with X' <= 0 and returns its negation. Plane
/// and axial rotation lie in (-180, 180]. A left humerus must be mirrored
/// ([`mirror_sagittal_f64`]) first.
pub fn humerothoracic_deg(humerus_in_thorax: DQuat) -> [f64; 3] {
    let [plane, elevation, axial] = EulerSequence::YXY.from_quat(humerus_in_thorax);
    // (a, b, c) and (a + 180, -b, c + 180) are the same rotation.
    let wrap = |angle: f64| wrap_angle(angle, std::f64::consts::PI);
    [
        wrap(plane + std::f64::consts::PI).to_degrees(),
        elevation.to_degrees(),
        wrap(axial + std::f64::consts::PI).to_degrees(),
    ]
}

/// `angle` wrapped into (−half_turn, half_turn]: half_turn 180 for degrees, π for radians.
pub(crate) fn wrap_angle(angle: f64, half_turn: f64) -> f64 {
    // Most angles are already in range or one turn away: skip the division
    // of rem_euclid for them (arm mode calls this several times per sample).
    if angle > -half_turn && angle <= half_turn {
        return angle;
    }
    if angle > -3.0 * half_turn && angle <= -half_turn {
        return angle + 2.0 * half_turn;
    }
    if angle > half_turn && angle <= 3.0 * half_turn {
        return angle - 2.0 * half_turn;
    }
    let wrapped = angle.rem_euclid(2.0 * half_turn);
    if wrapped > half_turn {
        wrapped - 2.0 * half_turn
    } else {
        wrapped
    }
}

/// The mirror image across the sagittal plane, for the left side:
/// `M * R * M` with `M = diag(1, 1, -1)`, which is (x, y, z, w) -> (-x, -y, z, w).
pub fn mirror_sagittal(q: Quat) -> Quat {
    Quat::from_xyzw(-q.x, -q.y, q.z, q.w)
}

/// [`mirror_sagittal`] in f64.
pub fn mirror_sagittal_f64(q: DQuat) -> DQuat {
    DQuat::from_xyzw(-q.x, -q.y, q.z, q.w)
}

/// The angle (radians, in [0, π]) of the rotation that takes `a` to `b`;
/// `q` and `-q` count as the same rotation.
pub fn angle_between(a: DQuat, b: DQuat) -> f64 {
    let relative = a.conjugate() * b;
    2.0 * relative.xyz().length().atan2(relative.w.abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL_AXES: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    fn all_sequences() -> Vec<EulerSequence> {
        let mut sequences = Vec::new();
        for a in ALL_AXES {
            for b in ALL_AXES {
                for c in ALL_AXES {
                    if let Some(sequence) = EulerSequence::new([a, b, c]) {
                        sequences.push(sequence);
                    }
                }
            }
        }
        sequences
    }

    #[test]
    fn there_are_twelve_sequences_and_each_round_trips() {
        let sequences = all_sequences();
        assert_eq!(sequences.len(), 12);
        let mut tried = 0;
        for sequence in sequences {
            let proper = sequence.axes[0] == sequence.axes[2];
            for step in 0..200 {
                let s = step as f64;
                let first = (s * 0.731).sin() * 3.0;
                let middle = if proper {
                    0.05 + (s * 0.413).sin().abs() * 3.0
                } else {
                    (s * 0.413).sin() * 1.5
                };
                let third = (s * 1.177).cos() * 3.0;
                let q = sequence.to_quat([first, middle, third]);
                let angles = sequence.from_quat(q);
                let back = sequence.to_quat(angles);
                assert!(
                    angle_between(q, back) < 1e-10,
                    "{sequence}: {:?} -> {:?}",
                    [first, middle, third],
                    angles
                );
                assert!(
                    (angles[1] - middle).abs() < 1e-9,
                    "{sequence}: middle angle"
                );
                tried += 1;
            }
        }
        assert_eq!(tried, 2400);
    }

    #[test]
    fn gimbal_lock_still_round_trips() {
        for sequence in all_sequences() {
            let proper = sequence.axes[0] == sequence.axes[2];
            let middle = if proper {
                0.0
            } else {
                std::f64::consts::FRAC_PI_2
            };
            let q = sequence.to_quat([0.4, middle, 0.3]);
            let back = sequence.to_quat(sequence.from_quat(q));
            assert!(angle_between(q, back) < 1e-6, "{sequence}");
        }
    }

    #[test]
    fn notation_parses_and_prints() {
        assert_eq!(EulerSequence::parse("Y-X'-Z''"), Some(EulerSequence::YXZ));
        assert_eq!(EulerSequence::parse(" X-Z'-Y'' "), Some(EulerSequence::XZY));
        assert_eq!(EulerSequence::YXY.to_string(), "Y-X'-Y''");
        for bad in [
            "YXZ",
            "Y-X-Z",
            "Y-Y'-Z''",
            "Y-X'-Z'",
            "Y-X'-Z''-X'''",
            "W-X'-Z''",
            "",
        ] {
            assert_eq!(EulerSequence::parse(bad), None, "{bad}");
        }
    }

    #[test]
    fn humerothoracic_angles_follow_isb() {
        // Plane 40, elevation 90 (a negative X' angle), axial 10.
        let h = EulerSequence::YXY.to_quat([
            40f64.to_radians(),
            -90f64.to_radians(),
            10f64.to_radians(),
        ]);
        let [plane, elevation, axial] = humerothoracic_deg(h);
        assert!((plane - 40.0).abs() < 1e-9, "{plane}");
        assert!((elevation - 90.0).abs() < 1e-9, "{elevation}");
        assert!((axial - 10.0).abs() < 1e-9, "{axial}");
        let h = EulerSequence::YXY.to_quat([
            -20f64.to_radians(),
            -30f64.to_radians(),
            170f64.to_radians(),
        ]);
        let [plane, elevation, axial] = humerothoracic_deg(h);
        assert!(
            (plane + 20.0).abs() < 1e-9
                && (elevation - 30.0).abs() < 1e-9
                && (axial - 170.0).abs() < 1e-9
        );
    }

    /// Wrapping lands in (−half_turn, half_turn] and keeps the angle's
    /// class modulo a turn; an angle already in range comes back bit for bit
    /// (the callers subtract wrapped angles near zero, where a round trip
    /// through `rem_euclid` would leave an error of an ulp of a turn).
    #[test]
    fn wrap_angle_lands_in_range_and_keeps_in_range_angles_exactly() {
        for half_turn in [180.0, std::f64::consts::PI] {
            // The range's ends: the upper one is in, the lower one is not.
            for (angle, wrapped) in [
                (half_turn, half_turn),
                (-half_turn, half_turn),
                (3.0 * half_turn, half_turn),
                (-3.0 * half_turn, half_turn),
                (2.0 * half_turn, 0.0),
                (-2.0 * half_turn, 0.0),
            ] {
                assert_eq!(
                    wrap_angle(angle, half_turn),
                    wrapped,
                    "{angle} ({half_turn})"
                );
            }
            let mut next = crate::test_stream::unit_stream(0x3a9_0e1);
            for _ in 0..20_000 {
                let in_range = (next() * 2.0 - 1.0) * half_turn;
                if in_range == -half_turn {
                    continue;
                }
                assert_eq!(
                    wrap_angle(in_range, half_turn).to_bits(),
                    in_range.to_bits()
                );
                // One, two and many turns away, on either side.
                for turns in [1.0, -1.0, 2.0, -2.0, 7.0, -7.0, 1e6, -1e6] {
                    let angle = in_range + turns * 2.0 * half_turn;
                    let wrapped = wrap_angle(angle, half_turn);
                    assert!(
                        wrapped > -half_turn && wrapped <= half_turn,
                        "{angle} -> {wrapped}"
                    );
                    // Within the rounding of the shifted angle (an ulp of it).
                    let tolerance = 4.0 * f64::EPSILON * angle.abs().max(half_turn);
                    let difference = wrapped - in_range;
                    let off_by_a_turn = (difference.abs() - 2.0 * half_turn).abs();
                    assert!(
                        difference.abs() <= tolerance || off_by_a_turn <= tolerance,
                        "{angle} -> {wrapped}, not {in_range}"
                    );
                }
            }
        }
    }

    #[test]
    fn mirror_matches_the_matrix_definition() {
        let q = EulerSequence::YXZ.to_quat([0.3, -0.2, 0.5]);
        let m = glam::DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
        let expected = DQuat::from_mat3(&(m * glam::DMat3::from_quat(q) * m));
        assert!(angle_between(mirror_sagittal_f64(q), expected) < 1e-12);
    }
}
