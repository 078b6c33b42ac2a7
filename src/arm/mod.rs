// SPDX-License-Identifier: MIT OR Apache-2.0
//! Arm-driven mode: from the direction of the humerus to the girdle pose
//! that the data gives for it, over the whole sphere of arm directions.
//!
//! The data chain does not point its humerus along the nominal (elevation,
//! plane) of the table: frontal trials lie near a plane of 7°, sagittal near
//! 73°. So the girdle for a requested arm direction `d` is found by
//! inverting the data map `G(θ, ψ)` (the direction of SC·AC·GH at nominal
//! (θ, ψ)), extended to every direction ([`extension`]): the girdle is the
//! extended data's SC and AC at the (θ, ψ) that `G` sends to `d`.
//!
//! - [`extension`]: the extended map, patch by patch (the model outside
//!   the table: rest and overhead zones, held and blended planes).
//! - [`reference`](mod@reference): its inversion by Newton's method, exact and slow: the
//!   reference the fast path is built from and checked against.
//! - [`baked`]: the fast path: each patch's inverse fitted by polynomials in
//!   the direction's angles when the solver is built; a lookup and a small
//!   evaluation at run time.
//! - [`geometry`]: arm directions, the hanging arm's swing and the twist.
//! - [`line`](mod@line): the data's clavicle line (SC → GH) and its aim, which rig
//!   mode's clavicle follows and the baked map gives beside the girdle.
//!
//! The humerus's own axial rotation, for callers that give only a direction,
//! is the data's twist about the humerus axis relative to the minimal swing
//! from the hanging arm, extended like the girdle. A continuous axial
//! rotation over the whole sphere cannot exist (the hairy ball theorem);
//! this one is continuous everywhere except exactly overhead.

mod baked;
mod extension;
mod geometry;
mod kernel;
mod line;
mod reference;

pub(crate) use extension::CellSource;
pub(crate) use geometry::{blend_slerp, blend_slerp_f32};
pub use geometry::{
    direction_angles_deg, direction_from_angles_deg, swing_from_hanging, HUMERUS_AXIS,
};
pub(crate) use geometry::{
    scaled_hanging_axis, scaled_rotation, scaled_z_axis, swing_from_hanging_f32,
    swing_then_twist_f32, swings_from_hanging_f32_four,
};

use baked::BakedMap;
pub(crate) use baked::{Baked, BakedAim, Located};
pub(crate) use line::{gh_line, line_aim, turned_line_aim, AC_IN_CLAVICLE};
pub use line::{CLAVICLE_LENGTH, GH_IN_SCAPULA};

/// How far (degrees of nominal angle) beyond the table an answer still counts
/// as inside it: above the baked map's precision of the nominal angles
/// (3e-4°), so that directions of the data's own edge nodes are inside.
const EDGE_TOLERANCE_DEG: f64 = 1e-3;
use crate::parallel::unshared;
use extension::Extension;
use glam::{DQuat, DVec3, Vec3};
use std::sync::Arc;

/// Where arm mode placed a direction on the data, and the girdle there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmSolution {
    /// The nominal humerothoracic elevation (degrees) whose extended data
    /// chain points the humerus along the requested direction.
    pub elevation_deg: f64,
    /// The nominal plane of elevation (degrees); outside the table's planes
    /// it is given in [lowest plane − hold, lowest plane − hold + 360).
    pub plane_deg: f64,
    /// Whether (elevation, plane) lies in the table, where the girdle is the data's.
    pub inside_table: bool,
    /// SC (clavicle in thorax) and AC (scapula in clavicle), right side.
    pub girdle: [DQuat; 2],
    /// The data's twist of the humerus about its axis (radians, see
    /// [`swing_from_hanging`]), when it was asked for.
    pub twist_rad: Option<f64>,
    /// The angle (degrees) between the direction and the extended chain's
    /// humerus at (elevation, plane), measured on the exact surface.
    pub residual_deg: f64,
}

/// The whole-sphere extension of one table's data map and its baked inversion.
#[derive(Clone, Debug)]
pub(crate) struct ArmModel {
    extension: Extension,
    baked: BakedMap,
}

impl ArmModel {
    /// The extension of `exact`'s data and its inversion baked on `fast`
    /// (the same data, as the fast path gives it).
    pub(crate) fn new(
        exact: &impl CellSource,
        fast: Arc<impl CellSource + Send + Sync + 'static>,
    ) -> ArmModel {
        // Shared with the build's helper threads, then taken back whole.
        let extension = Arc::new(Extension::new(exact));
        let baked = BakedMap::new(&extension, fast, EDGE_TOLERANCE_DEG);
        ArmModel {
            extension: unshared(extension),
            baked,
        }
    }

    /// [`BakedMap::drop_aim_fits`] (for tests).
    #[cfg(test)]
    pub(crate) fn drop_aim_fits(&mut self, keep: impl Fn(usize) -> bool) {
        self.baked.drop_aim_fits(keep);
    }

    /// SC and AC with the arm hanging, the same for every plane.
    pub(crate) fn rest_girdle(&self) -> [DQuat; 2] {
        self.extension.rest_girdle()
    }

    /// SC and AC with the arm straight up.
    pub(crate) fn overhead_girdle(&self) -> [DQuat; 2] {
        self.extension.overhead_girdle()
    }

    /// The girdle (and the twist, if asked) for a unit direction of the
    /// right humerus, from the baked map; where it has no fit, from the
    /// reference inversion on `exact`. The residual is not measured (0).
    pub(crate) fn solve(
        &self,
        exact: &impl CellSource,
        direction: DVec3,
        twist: bool,
    ) -> ArmSolution {
        match self.fast(direction.as_vec3(), twist) {
            Some(baked) => ArmSolution {
                elevation_deg: f64::from(baked.nominal_deg[0]),
                plane_deg: f64::from(baked.nominal_deg[1]),
                inside_table: baked.inside_table,
                girdle: baked.unit_girdle().map(|q| q.as_dquat()),
                twist_rad: twist.then(|| 2.0 * f64::from(baked.twist_tan).atan()),
                residual_deg: 0.0,
            },
            None => self.solve_exactly(exact, direction),
        }
    }

    /// The baked map's answer in f32 (the run time's fast path), or `None`
    /// where the reference must answer. `inside_table` counts answers on
    /// the table's edges as inside: they may come from the patch beyond,
    /// which meets the data there.
    #[inline]
    pub(crate) fn fast(&self, direction: Vec3, twist: bool) -> Option<Baked> {
        self.baked.evaluate(direction, twist)
    }

    /// Four directions located for [`ArmModel::fast_located`] (their
    /// angles side by side), each as [`ArmModel::fast`] locates it.
    #[inline]
    pub(crate) fn locate_four(&self, directions: [Vec3; 4]) -> [Located; 4] {
        baked::locate_four(directions)
    }

    /// [`ArmModel::fast`] of a direction located by [`ArmModel::locate_four`].
    #[inline]
    pub(crate) fn fast_located(&self, located: Located, twist: bool) -> Option<Baked> {
        self.baked.evaluate_located(located, twist)
    }

    /// The aim of the clavicle line SC → GH from its polynomial, for a
    /// direction of the right humerus (any positive scale); `None` where
    /// the baked map has none there.
    #[inline]
    pub(crate) fn fast_line_aim(&self, direction: Vec3) -> Option<BakedAim> {
        self.baked.line_aim(direction)
    }

    /// [`ArmModel::fast_line_aim`] of a direction located by
    /// [`ArmModel::locate_four`].
    #[inline]
    pub(crate) fn fast_line_aim_located(&self, located: Located) -> Option<BakedAim> {
        self.baked.line_aim_located(located)
    }

    /// [`ArmModel::fast`] of four directions, identical to four calls.
    #[inline]
    pub(crate) fn fast_four(&self, directions: [Vec3; 4], twist: bool) -> [Option<Baked>; 4] {
        self.baked.evaluate_four(directions, twist)
    }

    /// The reference inversion on `exact`, with the twist and the residual.
    pub(crate) fn solve_exactly(&self, exact: &impl CellSource, direction: DVec3) -> ArmSolution {
        let inverted = reference::invert(&self.extension, exact, direction);
        ArmSolution {
            elevation_deg: inverted.elevation_deg,
            plane_deg: inverted.plane_deg,
            inside_table: self.extension.within_table(
                inverted.elevation_deg,
                inverted.plane_deg,
                EDGE_TOLERANCE_DEG,
            ),
            girdle: inverted.sample.girdle,
            twist_rad: Some(inverted.sample.twist),
            residual_deg: inverted.residual_deg,
        }
    }

    /// Where a direction lies on the data, to the reference's precision:
    /// the reference inversion, with its residual.
    pub(crate) fn posture(&self, exact: &impl CellSource, direction: DVec3) -> ArmSolution {
        self.solve_exactly(exact, direction)
    }

    /// Heap bytes held.
    pub(crate) fn heap_bytes(&self) -> usize {
        self.baked.heap_bytes()
    }

    /// The baked map's pieces, how many of them the reference answers, and
    /// its worst girdle fit error (radians).
    pub(crate) fn fit_report(&self) -> (usize, usize, f64) {
        let (pieces, exact) = self.baked.piece_counts();
        (pieces, exact, self.baked.worst_error_rad())
    }

    /// The baked map's pieces as the fit report tells of them.
    pub(crate) fn piece_reports(&self) -> Vec<crate::report::ArmPieceReport> {
        self.baked.piece_reports()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interpolation::Interpolation;
    use crate::paper::PaperModel;
    use crate::table::MotionTable;

    /// The model's four-lane paths (what the batches call) give what its
    /// single lookups give, bit for bit, and answer from the baked map
    /// itself: a batch lane the fast path leaves is answered by the single
    /// call, so a four-lane path that gave up would only be slow.
    #[test]
    fn the_four_lane_paths_answer_as_the_single_lookups() {
        let table = MotionTable::embedded().unwrap();
        let paper = PaperModel::new(table, Interpolation::SeedSquad);
        let model = ArmModel::new(&paper, Arc::new(paper.clone()));
        let mut unit = crate::test_stream::unit_stream(0x2545_F491_4F6C_DD1D);
        let mut axis = || 2.0 * unit() as f32 - 1.0;
        for _ in 0..1_000 {
            let four: [Vec3; 4] = std::array::from_fn(|_| Vec3::new(axis(), axis(), axis()));
            for twist in [false, true] {
                let single = four.map(|direction| model.fast(direction, twist));
                assert!(single.iter().all(Option::is_some), "{four:?}");
                assert_eq!(model.fast_four(four, twist), single, "{four:?}");
                let lanes = model
                    .locate_four(four)
                    .map(|located| model.fast_located(located, twist));
                assert_eq!(lanes, single, "{four:?}");
            }
            let aims = four.map(|direction| model.fast_line_aim(direction));
            assert!(aims.iter().all(Option::is_some), "{four:?}");
            let lanes = model
                .locate_four(four)
                .map(|located| model.fast_line_aim_located(located));
            assert_eq!(lanes, aims, "{four:?}");
        }
    }
}
