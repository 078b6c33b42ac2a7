// SPDX-License-Identifier: MIT OR Apache-2.0
//! Which cell of a knot sequence a value falls in, and where inside it.

/// The cell `[knots[index], knots[index + 1]]` and the weight
/// `t = (value − knots[index]) / (knots[index + 1] − knots[index])` in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// The index of the cell's lower knot.
    pub index: usize,
    /// Where the value lies between the two knots, in [0, 1].
    pub t: f64,
}

/// Knot lists up to this many interior knots are counted, longer ones searched.
const SHORT_KNOT_LIST: usize = 16;

impl Cell {
    /// The cell of `value` among strictly ascending `knots` (at least two),
    /// clamped to the first or last cell: what paper mode interpolates in.
    pub fn locate(knots: &[f64], value: f64) -> Cell {
        locate(knots, value)
    }
}

/// Locates `value` among strictly ascending `knots` (at least two). Values
/// outside the knots are clamped to the first or last cell's end; the caller
/// decides beforehand whether clamping is allowed.
///
/// The weight uses the real spacing of the cell, so uneven knots (such as the
/// planes 0, 40, 90) give `t = (value − lower) / (upper − lower)`: the seed
/// paper's `/40` and `/50`. A value exactly on an interior knot belongs to the
/// cell that starts there (t = 0).
#[inline]
pub(crate) fn locate(knots: &[f64], value: f64) -> Cell {
    // The number of interior knots <= value is the index of the cell's lower
    // knot. Counting has no data-dependent branch, which is faster for the
    // short knot lists of shoulder tables; long ones take a binary search, so
    // that a lookup is logarithmic in the number of knots.
    let interior = &knots[1..knots.len() - 1];
    let index = if interior.len() <= SHORT_KNOT_LIST {
        interior.iter().filter(|&&knot| knot <= value).count()
    } else {
        interior.partition_point(|&knot| knot <= value)
    };
    let (lower, upper) = (knots[index], knots[index + 1]);
    let t = ((value - lower) / (upper - lower)).clamp(0.0, 1.0);
    Cell { index, t }
}

/// Cell lookup for one knot sequence, with a shortcut for uniform spacing
/// (the elevations of the shipped table): one division instead of a scan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Lookup {
    /// First knot and spacing, when all spacings are equal.
    uniform: Option<(f64, f64)>,
    cells: usize,
}

impl Lookup {
    /// Analyses strictly ascending `knots` (at least two).
    pub(crate) fn new(knots: &[f64]) -> Lookup {
        let step = knots[1] - knots[0];
        let uniform = knots
            .windows(2)
            .all(|w| w[1] - w[0] == step)
            .then_some((knots[0], step))
            .filter(|_| knots.len() < i32::MAX as usize);
        Lookup {
            uniform,
            cells: knots.len() - 1,
        }
    }

    /// Same result as [`locate`] on the knots it was made from.
    #[inline]
    pub(crate) fn locate(&self, knots: &[f64], value: f64) -> Cell {
        match self.uniform {
            Some((first, step)) => {
                let x = ((value - first) / step).clamp(0.0, self.cells as f64);
                // Through i32, whose conversions are single instructions (the
                // cell count is far below i32::MAX; see `Lookup::new`).
                let index = (x as i32).min(self.cells as i32 - 1);
                Cell {
                    index: index as usize,
                    t: (x - f64::from(index)).clamp(0.0, 1.0),
                }
            }
            None => locate(knots, value),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interior_values_and_knots() {
        let planes = [0.0, 40.0, 90.0];
        assert_eq!(locate(&planes, 50.0), Cell { index: 1, t: 0.2 });
        assert_eq!(locate(&planes, 40.0), Cell { index: 1, t: 0.0 });
        assert_eq!(locate(&planes, 0.0), Cell { index: 0, t: 0.0 });
        assert_eq!(locate(&planes, 90.0), Cell { index: 1, t: 1.0 });
        assert_eq!(locate(&planes, 20.0), Cell { index: 0, t: 0.5 });
    }

    #[test]
    fn long_knot_lists_are_searched_like_short_ones_are_counted() {
        // Uneven knots, long enough for the binary search.
        let knots: Vec<f64> = (0..200).map(|i| (i * i) as f64 * 0.01 + i as f64).collect();
        assert!(knots.len() - 2 > SHORT_KNOT_LIST);
        for step in -50..4000 {
            let value = step as f64 * 0.1;
            let cell = locate(&knots, value);
            let counted = knots[1..knots.len() - 1]
                .iter()
                .filter(|&&k| k <= value)
                .count();
            assert_eq!(cell.index, counted, "{value}");
            assert!((0.0..=1.0).contains(&cell.t));
        }
    }

    #[test]
    fn outside_values_clamp_to_the_ends() {
        let knots = [30.0, 35.0, 40.0];
        assert_eq!(locate(&knots, -1000.0), Cell { index: 0, t: 0.0 });
        assert_eq!(locate(&knots, 1e9), Cell { index: 1, t: 1.0 });
    }

    #[test]
    fn uniform_lookup_agrees_with_the_scan() {
        let elevations: Vec<f64> = (0..19).map(|i| 30.0 + 5.0 * i as f64).collect();
        let uniform = Lookup::new(&elevations);
        assert!(uniform.uniform.is_some());
        let planes = [0.0, 40.0, 90.0];
        assert!(Lookup::new(&planes).uniform.is_none());
        for step in -100..=1400 {
            let value = step as f64 * 0.1 + 0.003 * (step % 7) as f64;
            let (a, b) = (
                uniform.locate(&elevations, value),
                locate(&elevations, value),
            );
            assert_eq!(a.index, b.index, "{value}");
            assert!((a.t - b.t).abs() < 1e-12, "{value}");
        }
        for knot in &elevations {
            assert_eq!(
                uniform.locate(&elevations, *knot),
                locate(&elevations, *knot)
            );
        }
    }

    #[test]
    fn two_knots_have_one_cell() {
        assert_eq!(locate(&[1.0, 3.0], 2.5), Cell { index: 0, t: 0.75 });
    }
}
