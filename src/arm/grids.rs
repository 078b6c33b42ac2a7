// SPDX-License-Identifier: MIT OR Apache-2.0
//! The tables arm mode starts its solves from: a coarse grid of inversions
//! over the sphere of directions (seeds), and a grid of the data chain's
//! angle offsets inside the table whose lines include every knot (first
//! guesses).

use super::geometry::{bilinear, solve_2x2};
use crate::cell::Lookup;
use crate::rotation::wrap_angle;

/// Grid spacing (degrees) of the seeds over elevation 0..180 and plane
/// −180..180, and the grid's rows and columns.
pub(super) const SEED_STEP_DEG: f64 = 10.0;
pub(super) const SEED_ROWS: usize = 19;
pub(super) const SEED_COLUMNS: usize = 37;

/// Largest spacing (degrees) of the nominal grid inside each table cell.
pub(super) const NOMINAL_STEP_DEG: f64 = 5.0;

/// Newton steps on the nominal grid's bilinear model for a first guess, and
/// the step (degrees) that ends them. From the affine start a degree or two
/// away, one step lands within a few hundredths of a degree (the error goes
/// as the step squared), about as close as the model itself is to the data;
/// the Newton steps on the surface that follow do the rest.
pub(super) const GUESS_STEPS: usize = 6;
pub(super) const GUESS_TOLERANCE_DEG: f64 = 5.0;

/// How far (degrees) outside the table a final guess may lie to be put on its edge.
pub(super) const GUESS_EDGE_DEG: f64 = 0.5;

/// How far (degrees) outside the table a guess may wander before it is given up.
pub(super) const GUESS_MARGIN_DEG: f64 = 5.0;

/// One axis of the nominal grid: its lines, and for evenly spaced lines (the
/// shipped table's) the spacing's reciprocal, so that locating a value costs
/// a multiplication instead of a division or a scan.
#[derive(Clone, Debug)]
pub(super) struct GridAxis {
    pub(super) lines: Vec<f64>,
    pub(super) lookup: Lookup,
    /// First line, and the reciprocal of the spacing, when it is even.
    pub(super) even: Option<(f64, f64)>,
}

impl GridAxis {
    /// The knots with every cell split into equal parts of at most [`NOMINAL_STEP_DEG`].
    pub(super) fn new(knots: &[f64]) -> GridAxis {
        let mut lines = vec![knots[0]];
        for pair in knots.windows(2) {
            let parts = ((pair[1] - pair[0]) / NOMINAL_STEP_DEG).ceil().max(1.0) as usize;
            lines.extend(
                (1..=parts).map(|k| pair[0] + (pair[1] - pair[0]) * k as f64 / parts as f64),
            );
        }
        let step = lines[1] - lines[0];
        let even = lines
            .windows(2)
            .all(|w| ((w[1] - w[0]) - step).abs() <= 1e-9 * step)
            .then_some((lines[0], 1.0 / step))
            .filter(|_| lines.len() < i32::MAX as usize);
        GridAxis {
            lookup: Lookup::new(&lines),
            lines,
            even,
        }
    }

    /// The grid cell of a value (clamped to the axis), the weight in it, and
    /// the reciprocal of its width.
    #[inline(always)]
    pub(super) fn locate(&self, value: f64) -> (usize, f64, f64) {
        let cells = self.lines.len() - 1;
        match self.even {
            Some((first, inverse_step)) => {
                let x = ((value - first) * inverse_step).clamp(0.0, cells as f64);
                // Through i32, whose conversions are single instructions.
                let index = (x as i32).min(cells as i32 - 1);
                (index as usize, x - f64::from(index), inverse_step)
            }
            None => {
                let cell = self.lookup.locate(&self.lines, value);
                let width = self.lines[cell.index + 1] - self.lines[cell.index];
                (cell.index, cell.t, 1.0 / width)
            }
        }
    }

    /// A value clamped to the axis's lines.
    pub(super) fn clamp(&self, value: f64) -> f64 {
        value.clamp(self.lines[0], self.lines[self.lines.len() - 1])
    }

    /// Whether a value lies within `margin` of the axis's lines.
    pub(super) fn covers(&self, value: f64, margin: f64) -> bool {
        (self.lines[0] - margin..=self.lines[self.lines.len() - 1] + margin).contains(&value)
    }
}

/// The data chain's humerus angles minus the nominal angles, `(e − θ, p − ψ)`,
/// on a grid of nominal points inside the table whose lines include every
/// knot (each cell split into parts of at most [`NOMINAL_STEP_DEG`]), so no
/// grid cell straddles a knot, where the data surface may bend. Solving
/// `x + offsets(x) = target` on its bilinear model costs no surface
/// evaluation and lands within about 1e-3 rad of the answer.
#[derive(Clone, Debug)]
pub(super) struct NominalGrid {
    pub(super) elevations: GridAxis,
    pub(super) planes: GridAxis,
    /// `offsets[plane_line * elevation lines + elevation_line]`, degrees (f32:
    /// this grid is read on every solve inside the table, where converting
    /// fixed point costs more than the memory it saves).
    pub(super) offsets: Vec<[f32; 2]>,
    /// The chain angles' range over the grid, `[[elevation low, high], [plane
    /// low, high]]` (degrees), widened by [`GUESS_MARGIN_DEG`]: targets
    /// outside it cannot be inside the table.
    pub(super) image: [[f64; 2]; 2],
    /// The affine map from chain angles to nominal angles that fits the grid
    /// best (least squares): `nominal ≈ inverse[k][0] * e + inverse[k][1] * p
    /// + inverse[k][2]`, where the guess starts, a degree or two from it.
    pub(super) inverse: [[f64; 3]; 2],
}

impl NominalGrid {
    /// The least-squares affine map from the nodes' chain angles to their
    /// nominal angles (normal equations, 3 × 3).
    pub(super) fn affine_inverse(&self) -> [[f64; 3]; 2] {
        let rows = self.elevations.lines.len();
        let mut normal = [[0.0f64; 3]; 3];
        let mut right = [[0.0f64; 3]; 2];
        for (index, offsets) in self.offsets.iter().enumerate() {
            let nominal = [
                self.elevations.lines[index % rows],
                self.planes.lines[index / rows],
            ];
            let chain = [
                nominal[0] + f64::from(offsets[0]),
                nominal[1] + f64::from(offsets[1]),
                1.0,
            ];
            for a in 0..3 {
                for b in 0..3 {
                    normal[a][b] += chain[a] * chain[b];
                }
                for k in 0..2 {
                    right[k][a] += chain[a] * nominal[k];
                }
            }
        }
        // Cramer's rule on the symmetric 3 × 3 system, for each output.
        let determinant = |m: &[[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let whole = determinant(&normal);
        if whole.abs() < 1e-12 || !whole.is_finite() {
            // No fit (a degenerate grid): start at the target itself.
            return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        }
        right.map(|b| {
            [0, 1, 2].map(|column| {
                let mut m = normal;
                for (row, value) in b.iter().enumerate() {
                    m[row][column] = *value;
                }
                determinant(&m) / whole
            })
        })
    }

    /// The range of the chain angles over the grid's nodes, widened by the margin.
    pub(super) fn image_bounds(&self) -> [[f64; 2]; 2] {
        let mut image = [[f64::INFINITY, f64::NEG_INFINITY]; 2];
        let rows = self.elevations.lines.len();
        for (index, offsets) in self.offsets.iter().enumerate() {
            let nominal = [
                self.elevations.lines[index % rows],
                self.planes.lines[index / rows],
            ];
            for k in 0..2 {
                let angle = nominal[k] + f64::from(offsets[k]);
                image[k] = [image[k][0].min(angle), image[k][1].max(angle)];
            }
        }
        image.map(|[low, high]| [low - GUESS_MARGIN_DEG, high + GUESS_MARGIN_DEG])
    }

    /// The grid lines for a table's knots (no offsets yet).
    pub(super) fn lines(elevations: &[f64], planes: &[f64]) -> NominalGrid {
        NominalGrid {
            elevations: GridAxis::new(elevations),
            planes: GridAxis::new(planes),
            offsets: Vec::new(),
            image: [[0.0; 2]; 2],
            inverse: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        }
    }

    pub(super) fn heap_bytes(&self) -> usize {
        (self.elevations.lines.capacity() + self.planes.lines.capacity()) * 8
            + self.offsets.capacity() * std::mem::size_of::<[f32; 2]>()
    }

    /// The nominal point whose bilinear offsets reach the target angles
    /// (degrees), by Newton's method on the model; `None` when the grid is
    /// empty or the point is not inside the table.
    pub(super) fn first_guess(
        &self,
        target_elevation: f64,
        target_plane: f64,
    ) -> Option<(f64, f64)> {
        let within = |value: f64, [low, high]: [f64; 2]| (low..=high).contains(&value);
        if self.offsets.is_empty()
            || !(within(target_elevation, self.image[0]) && within(target_plane, self.image[1]))
        {
            return None;
        }
        let rows = self.elevations.lines.len();
        let start = |k: usize| {
            let [a, b, c] = self.inverse[k];
            a * target_elevation + b * target_plane + c
        };
        let (mut elevation, mut plane) = (start(0), start(1));
        for _ in 0..GUESS_STEPS {
            let (row, u, inverse_width_e) = self.elevations.locate(elevation);
            let (line, v, inverse_width_p) = self.planes.locate(plane);
            let at = |row: usize, line: usize| self.offsets[line * rows + row].map(f64::from);
            let (offset, d_u, d_v) = bilinear(at, (row, line), u, v);
            let residual = [
                elevation + offset[0] - target_elevation,
                plane + offset[1] - target_plane,
            ];
            let jacobian = [
                [1.0 + d_u[0] * inverse_width_e, d_v[0] * inverse_width_p],
                [d_u[1] * inverse_width_e, 1.0 + d_v[1] * inverse_width_p],
            ];
            let step = solve_2x2(jacobian, residual, 1e-6)?;
            elevation -= step[0];
            plane -= step[1];
            if step[0].abs() + step[1].abs() < GUESS_TOLERANCE_DEG {
                break;
            }
            // Far outside the table, the answer is not in it: stop early.
            if !(self.elevations.covers(elevation, GUESS_MARGIN_DEG)
                && self.planes.covers(plane, GUESS_MARGIN_DEG))
            {
                return None;
            }
        }
        // A guess just outside is put on the table's edge: answers on the edge
        // (the data's own edge nodes) are common, and the model is coarse.
        (self.elevations.covers(elevation, GUESS_EDGE_DEG)
            && self.planes.covers(plane, GUESS_EDGE_DEG))
        .then(|| (self.elevations.clamp(elevation), self.planes.clamp(plane)))
    }
}

/// A pair of angle offsets for the arm grids, in thousandths of a degree:
/// within ±32.767° (larger offsets saturate: the guess is then poorer and
/// the iterations after it take longer, nothing else), to 0.0005°, which is
/// far finer than the grids interpolate. Half the size of two f32.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct FixedOffsets([i16; 2]);

impl FixedOffsets {
    const UNIT_DEG: f64 = 1e-3;

    pub(super) fn new(degrees: [f64; 2]) -> FixedOffsets {
        // `as` saturates, and NaN becomes 0.
        FixedOffsets(degrees.map(|d| (d / Self::UNIT_DEG).round() as i16))
    }

    #[inline]
    pub(super) fn degrees(self) -> [f64; 2] {
        self.0.map(|units| f64::from(units) * Self::UNIT_DEG)
    }
}

/// The inversion's offsets `(θ − e, ψ − p)` at grid directions (e, p).
#[derive(Clone, Debug, Default)]
pub(super) struct SeedGrid {
    pub(super) offsets: Vec<FixedOffsets>,
}

/// A seed and the local inverse Jacobian ∂(θ, ψ)/∂(e, p) of the inversion.
pub(super) struct Seed {
    pub(super) elevation_deg: f64,
    pub(super) plane_deg: f64,
    pub(super) inverse_jacobian: [[f64; 2]; 2],
}

impl SeedGrid {
    /// Bilinear interpolation of the offsets and their gradient at (e, p).
    pub(super) fn seed(&self, elevation_deg: f64, plane_deg: f64) -> Option<Seed> {
        if self.offsets.is_empty() {
            return None;
        }
        let row_f = (elevation_deg / SEED_STEP_DEG).clamp(0.0, (SEED_ROWS - 1) as f64);
        let column_f = ((wrap_angle(plane_deg, 180.0) + 180.0) / SEED_STEP_DEG)
            .clamp(0.0, (SEED_COLUMNS - 1) as f64);
        let row = (row_f as usize).min(SEED_ROWS - 2);
        let column = (column_f as usize).min(SEED_COLUMNS - 2);
        let (u, v) = (row_f - row as f64, column_f - column as f64);
        let at = |r: usize, c: usize| self.offsets[r * SEED_COLUMNS + c].degrees();
        let (offset, d_u, d_v) = bilinear(at, (row, column), u, v);
        let (d_elevation, d_plane) = (
            d_u.map(|d| d / SEED_STEP_DEG),
            d_v.map(|d| d / SEED_STEP_DEG),
        );
        Some(Seed {
            elevation_deg: elevation_deg + offset[0],
            plane_deg: plane_deg + offset[1],
            inverse_jacobian: [
                [1.0 + d_elevation[0], d_plane[0]],
                [d_elevation[1], 1.0 + d_plane[1]],
            ],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_offsets_round_to_a_thousandth_and_saturate() {
        let back = FixedOffsets::new([1.23456, -17.0004]).degrees();
        assert!((back[0] - 1.235).abs() < 1e-12 && (back[1] + 17.0).abs() < 1e-12);
        assert_eq!(
            FixedOffsets::new([100.0, f64::NAN]).degrees(),
            [32.767, 0.0]
        );
    }
}
