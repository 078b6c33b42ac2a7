//! The direction grid: a chart of the sphere that needs no square root or
//! arctangent, and per cell the pieces that hold its directions' answers.

use super::super::geometry::select;
use super::lookup::direction_angles_deg;
use super::BakedMap;
use crate::parallel::{build_threads, map_indices};
use glam::{Vec3, Vec4};
use std::sync::Arc;

/// The direction grid that names candidate pieces: rows by the height
/// coordinate, columns by the turn coordinate of [`grid_chart`] (cells of
/// 1.4–2.7° of elevation by 1.9–3.8° of plane).
const GRID_ROWS: usize = 60;
const GRID_COLUMNS: usize = 120;
/// Directions per side of a grid cell that name its candidates, its edges
/// and corners among them (the pieces that only enter a cell at its edge
/// are named too: sampled inside it alone, the walk answered 1.4% of
/// uniformly random humeri and 2.7% of the data chain's, with them 0.5% and
/// 1.6%; with up to four candidates per cell, 0.003% and 0.005%: the rest
/// were cells around the table's knots, where three or four pieces meet).
const GRID_SPREAD: usize = 3;

/// The grid's mark of a candidate slot without a piece.
pub(super) const NO_PIECE: u16 = u16::MAX;

/// The grid's chart of the sphere of directions (any positive scale):
/// height `y / (|x| + |y| + |z|)` from −1 (hanging) to 1 (straight up),
/// and turn, a monotone stand-in for the plane angle from 0 (−180°)
/// through 2 (0°, the front) to 4 (180°): the diamond angle of (x, z),
/// `x / (|x| + |z|)` by quadrant. Neither needs a square root or an
/// arctangent, so the grid and the pieces it names are read while the
/// direction's angles are still being computed (rather than after them).
#[inline(always)]
fn grid_chart(direction: Vec3) -> [f32; 2] {
    let Vec3 { x, y, z } = direction;
    let around = x.abs() + z.abs();
    // Both divisions in the lanes of one; straight up or down (no
    // horizontal part), the front's turn, where the angles give plane 0.
    let ratios = Vec4::new(y, x, 0.0, 0.0) / Vec4::new(around + y.abs(), around, 1.0, 1.0);
    let across = select(around > 0.0, ratios.y, 0.0);
    let turn = select(
        z >= 0.0,
        2.0 + across,
        select(x >= 0.0, 4.0 - across, -across),
    );
    [ratios.x, turn]
}

/// Nodes per row of the stored grid: the columns, then a copy of the last
/// (where the turn is exactly 4, the plane exactly 180°); and rows stored:
/// the rows, then a copy of the last (the arm exactly straight up). With
/// them, a cell's coordinates need no clamp to the grid.
pub(super) const NODE_COLUMNS: usize = GRID_COLUMNS + 1;
pub(super) const NODE_ROWS: usize = GRID_ROWS + 1;

/// The grid node of a direction (any positive scale) by [`grid_chart`],
/// in the stored grid ([`NODE_COLUMNS`] per row).
///
/// The chart's height lies in −1..=1 and its turn in 0..=4 for every
/// finite direction (each a ratio to a sum that holds its numerator, which
/// f32 rounds no further out), so the row lies in 0..=60 and the column in
/// 0..=120: the stored grid's last row and column take the top edges, and
/// the clamp the row and column took (on the chain of loads every
/// evaluation waits on) is not needed. Through i32, whose conversion is one
/// instruction (and its saturation's tests beside it; NaN gives 0); to
/// usize it takes a dozen.
#[inline(always)]
pub(super) fn grid_cell(direction: Vec3) -> usize {
    let [height, turn] = grid_chart(direction);
    node_at(height, turn)
}

/// The stored grid's node at chart coordinates (height, turn) of
/// [`grid_chart`].
#[inline(always)]
fn node_at(height: f32, turn: f32) -> usize {
    let row = ((height + 1.0) * (GRID_ROWS as f32 / 2.0)) as i32 as usize;
    let column = (turn * (GRID_COLUMNS as f32 / 4.0)) as i32 as usize;
    row * NODE_COLUMNS + column
}

/// [`grid_cell`] of four directions given component by component (any
/// positive scales), lane by lane the same nodes: the chart's two divisions
/// for all four lanes in two, where four single charts take four (one per
/// direction, its two ratios in the lanes of one), and its selects four at
/// a time. Batches through the C ABI on the Zen 5 machine (`glm_peer`, five
/// runs alternating): arm, rig and direction batches 4-7% faster on random,
/// hanging and overhead arms, on the data chain within 1%.
#[inline(always)]
pub(super) fn grid_cells_four(x: Vec4, y: Vec4, z: Vec4) -> [usize; 4] {
    let around = x.abs() + z.abs();
    let height = y / (around + y.abs());
    let across = Vec4::select(around.cmpgt(Vec4::ZERO), x / around, Vec4::ZERO);
    let turn = Vec4::select(
        z.cmpge(Vec4::ZERO),
        2.0 + across,
        Vec4::select(x.cmpge(Vec4::ZERO), 4.0 - across, -across),
    );
    std::array::from_fn(|k| node_at(height[k], turn[k]))
}

/// The direction (f32, unit in the chart's L1 sense) at chart coordinates
/// (height, turn) of [`grid_chart`], for the grid's build.
fn chart_direction(height: f64, turn: f64) -> Vec3 {
    // The turn's point on the diamond |x| + |z| = 1, then scaled so that
    // |x| + |y| + |z| = 1.
    let (x, z) = if turn < 1.0 {
        (-turn, -(1.0 - turn))
    } else if turn <= 3.0 {
        (turn - 2.0, 1.0 - (turn - 2.0).abs())
    } else {
        (4.0 - turn, -(1.0 - (4.0 - turn)))
    };
    let around = 1.0 - height.abs();
    Vec3::new((around * x) as f32, height as f32, (around * z) as f32)
}

impl BakedMap {
    /// The direction grid of a map of fitted pieces: up to four candidate
    /// pieces per node ([`NO_PIECE`] after the second where there are
    /// fewer), the pieces that hold the answer most often over a spread
    /// of directions in the node's cell of [`grid_chart`] (the most
    /// frequent first; the second is where a piece boundary crosses the
    /// cell), as the walk finds them from the nominal lookup of the
    /// direction's own angles. Nodes where the walk never settles take a
    /// named neighbour's candidates.
    pub(super) fn grid(map: &Arc<BakedMap>) -> Vec<[u16; 4]> {
        const UNNAMED: [u16; 4] = [NO_PIECE; 4];
        // Row by row, each on its own (on up to build_threads()).
        let map = Arc::clone(map);
        let rows = map_indices(GRID_ROWS, build_threads(), move |row| {
            let mut nodes = vec![UNNAMED; GRID_COLUMNS];
            let mut held: Vec<(usize, usize)> = Vec::new();
            for (column, node) in nodes.iter_mut().enumerate() {
                held.clear();
                // The cell's centre first (GRID_SPREAD is odd), from the
                // nominal lookup of its own angles; the other directions
                // start from the centre's piece, which nearly always holds
                // them (one polynomial each, where the lookup's guess would
                // take a walk of several).
                let mut start = None;
                let centre = GRID_SPREAD * GRID_SPREAD / 2;
                for k in (centre..GRID_SPREAD * GRID_SPREAD).chain(0..centre) {
                    let [a, b] = [k / GRID_SPREAD, k % GRID_SPREAD]
                        .map(|i| i as f64 / (GRID_SPREAD - 1) as f64);
                    let [e, p] = direction_angles_deg(chart_direction(
                        -1.0 + (row as f64 + a) * 2.0 / GRID_ROWS as f64,
                        (column as f64 + b) * 4.0 / GRID_COLUMNS as f64,
                    ));
                    let from = start.unwrap_or_else(|| map.piece_at(f64::from(e), f64::from(p)));
                    if let Some((piece, _)) = map.walk(from, e, p) {
                        start = start.or(Some(piece));
                        match held.iter_mut().find(|(named, _)| *named == piece) {
                            Some((_, count)) => *count += 1,
                            None => held.push((piece, 1)),
                        }
                    }
                }
                held.sort_by_key(|&(piece, count)| (std::cmp::Reverse(count), piece));
                if let Some(&(first, _)) = held.first() {
                    let named = |k: usize| held.get(k).map(|&(piece, _)| piece as u16);
                    let second = named(1).unwrap_or(first as u16);
                    *node = [
                        first as u16,
                        second,
                        named(2).unwrap_or(NO_PIECE),
                        named(3).unwrap_or(NO_PIECE),
                    ];
                }
            }
            nodes
        });
        let mut grid: Vec<[u16; 4]> = rows.concat();
        // Unnamed nodes take a named neighbour's candidates.
        for _ in 0..GRID_ROWS + GRID_COLUMNS {
            let mut changed = false;
            for row in 0..GRID_ROWS {
                for column in 0..GRID_COLUMNS {
                    if grid[row * GRID_COLUMNS + column] != UNNAMED {
                        continue;
                    }
                    let neighbours = [
                        (row.wrapping_sub(1), column),
                        (row + 1, column),
                        (row, (column + 1) % GRID_COLUMNS),
                        (row, (column + GRID_COLUMNS - 1) % GRID_COLUMNS),
                    ];
                    if let Some(&(r, c)) = neighbours
                        .iter()
                        .find(|&&(r, c)| r < GRID_ROWS && grid[r * GRID_COLUMNS + c] != UNNAMED)
                    {
                        grid[row * GRID_COLUMNS + column] = grid[r * GRID_COLUMNS + c];
                        changed = true;
                    }
                }
            }
            if !changed {
                break;
            }
        }
        for node in grid.iter_mut() {
            if *node == UNNAMED {
                *node = [0, 0, NO_PIECE, NO_PIECE];
            }
        }
        // Stored with a copy of the last column after each row, and of the
        // last row after the rows (see [`NODE_COLUMNS`]).
        (0..NODE_ROWS)
            .flat_map(|row| (0..NODE_COLUMNS).map(move |column| (row, column)))
            .map(|(row, column)| {
                grid[row.min(GRID_ROWS - 1) * GRID_COLUMNS + column.min(GRID_COLUMNS - 1)]
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four directions at once name the nodes each names alone, for
    /// directions of every scale, on the axes and the chart's edges (signed
    /// zeros included) as well as scattered.
    #[test]
    fn four_cells_at_once_are_the_single_cells() {
        let mut unit = crate::test_stream::unit_stream(0x94D0_49BB_1331_11EB);
        let mut directions: Vec<Vec3> = Vec::new();
        for a in [-1.0f32, -0.0, 0.0, 0.5, 1.0] {
            for b in [-1.0f32, -0.0, 0.0, 0.5, 1.0] {
                for c in [-1.0f32, -0.0, 0.0, 0.5, 1.0] {
                    if a != 0.0 || b != 0.0 || c != 0.0 {
                        directions.push(Vec3::new(a, b, c));
                    }
                }
            }
        }
        for k in 0..100_000 {
            let scale = 10f32.powi(k % 9 - 4);
            let mut axis = || (2.0 * unit() - 1.0) as f32;
            directions.push(Vec3::new(axis(), axis(), axis()) * scale);
        }
        for four in directions.chunks_exact(4) {
            let component =
                |f: fn(&Vec3) -> f32| Vec4::from_array(std::array::from_fn(|k| f(&four[k])));
            let cells = grid_cells_four(component(|d| d.x), component(|d| d.y), component(|d| d.z));
            for (k, direction) in four.iter().enumerate() {
                assert_eq!(cells[k], grid_cell(*direction), "{direction:?}");
            }
        }
    }

    /// The grid's chart and its inverse agree at every cell's centre (for
    /// directions of any scale), each centre lies in its own cell, the turn
    /// grows with the plane angle all the way round, and the arm straight
    /// down or up lies in the front's column, where the angles give plane 0.
    #[test]
    fn the_grid_chart_inverts_and_names_its_cells() {
        for row in 0..GRID_ROWS {
            for column in 0..GRID_COLUMNS {
                let height = -1.0 + (row as f64 + 0.5) * 2.0 / GRID_ROWS as f64;
                let turn = (column as f64 + 0.5) * 4.0 / GRID_COLUMNS as f64;
                let direction = chart_direction(height, turn);
                for scale in [1e-3, 1.0, 3.7e3] {
                    let [h, t] = grid_chart(direction * scale);
                    assert!((f64::from(h) - height).abs() < 1e-6, "{row} {column}");
                    assert!((f64::from(t) - turn).abs() < 1e-6, "{row} {column}");
                }
                assert_eq!(grid_cell(direction), row * NODE_COLUMNS + column);
            }
        }
        // Away from the cells' edges, the node is the floor of the chart's
        // coordinates in cells (the top edges in the stored copies), for
        // directions of every scale; on an edge, one of the two beside it.
        let mut unit = crate::test_stream::unit_stream(0x2545_F491_4F6C_DD1D);
        let (mut inside, mut edges) = (0, 0);
        for k in 0..200_000 {
            let scale = 10f32.powi(k % 9 - 4);
            let mut axis = || (2.0 * unit() - 1.0) as f32;
            let direction = Vec3::new(axis(), axis(), axis()) * scale;
            let [h, t] = grid_chart(direction);
            let coordinates = [
                (f64::from(h) + 1.0) * GRID_ROWS as f64 / 2.0,
                f64::from(t) * GRID_COLUMNS as f64 / 4.0,
            ];
            let node = grid_cell(direction);
            let found = [node / NODE_COLUMNS, node % NODE_COLUMNS];
            for (x, got) in coordinates.into_iter().zip(found) {
                if (x - x.round()).abs() < 1e-4 {
                    edges += 1;
                    assert!(got.abs_diff(x.round() as usize) <= 1, "{direction:?}");
                } else {
                    inside += 1;
                    assert_eq!(got, x.floor() as usize, "{direction:?} {x}");
                }
            }
        }
        assert!(inside > 399_000 && edges > 0, "{inside} {edges}");
        let mut last = f32::NEG_INFINITY;
        for k in 0..3600 {
            let plane = (-180.0 + 0.1 * k as f32 + 0.05).to_radians();
            let [_, turn] = grid_chart(Vec3::new(plane.sin(), -0.3, plane.cos()));
            assert!(turn > last, "{k}");
            last = turn;
        }
        // The top edges: in the stored copies of the last row and column.
        for scale in [1e-3, 1.0, 1e3] {
            assert_eq!(grid_cell(Vec3::new(0.0, -scale, 0.0)), GRID_COLUMNS / 2);
            assert_eq!(
                grid_cell(Vec3::new(0.0, scale, -0.0)),
                GRID_ROWS * NODE_COLUMNS + GRID_COLUMNS / 2
            );
            assert_eq!(
                grid_cell(Vec3::new(-0.0, 0.0, -scale)),
                GRID_ROWS / 2 * NODE_COLUMNS + GRID_COLUMNS
            );
            // Anywhere, a node of the stored grid.
            for direction in [
                Vec3::new(scale, scale, scale),
                Vec3::new(-scale, f32::MAX, -scale),
                Vec3::new(f32::MIN_POSITIVE, -scale, -f32::MIN_POSITIVE),
            ] {
                assert!(
                    grid_cell(direction) < NODE_ROWS * NODE_COLUMNS,
                    "{direction:?}"
                );
            }
            assert_eq!(direction_angles_deg(Vec3::new(0.0, -scale, 0.0))[1], 0.0);
        }
    }
}
