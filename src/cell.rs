//! Which cell of a knot sequence a value falls in, and where inside it.
#![forbid(unsafe_code)]

/// The cell `[knots[index], knots[index + 1]]` and the weight
/// `t = (value − knots[index]) / (knots[index + 1] − knots[index])` in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    pub index: usize,
    pub t: f64,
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
pub fn locate(knots: &[f64], value: f64) -> Cell {
    // The number of interior knots <= value is the index of the cell's lower
    // knot. Counting (rather than a binary search) has no data-dependent
    // branch, which is faster for the short knot lists of shoulder tables.
    let interior = &knots[1..knots.len() - 1];
    let index = interior.iter().filter(|&&knot| knot <= value).count();
    let (lower, upper) = (knots[index], knots[index + 1]);
    let t = ((value - lower) / (upper - lower)).clamp(0.0, 1.0);
    Cell { index, t }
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
    fn outside_values_clamp_to_the_ends() {
        let knots = [30.0, 35.0, 40.0];
        assert_eq!(locate(&knots, -1000.0), Cell { index: 0, t: 0.0 });
        assert_eq!(locate(&knots, 1e9), Cell { index: 1, t: 1.0 });
    }

    #[test]
    fn two_knots_have_one_cell() {
        assert_eq!(locate(&[1.0, 3.0], 2.5), Cell { index: 0, t: 0.75 });
    }
}
