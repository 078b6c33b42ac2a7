// SPDX-License-Identifier: MIT OR Apache-2.0
//! The data map extended to every arm direction: for any nominal
//! (elevation θ, plane ψ), where the extended data chain points the humerus
//! (its angle offsets from the nominal ones), the girdle (SC, AC) and the
//! humerus's twist.
//!
//! Inside the table it is the data. Outside it is a model, built from the
//! data and from what other studies measured where the table has none
//! (README, "Arm mode"; the validation report's "Outside the data"):
//!
//! - **Arm hanging (θ below the table).** Each plane keeps its own measured
//!   posture and continues its measured rhythm slowly: the Y-X'-Z'' angles of
//!   the clavicle (SC) and the scapula (ST = SC·AC) go on at fractions of the
//!   rates of the table's first 30° ([`REST_CLAVICLE_RATE`],
//!   [`REST_SCAPULA_RATE`]). Only near the hanging arm, below
//!   [`REST_CONVERGE_DEG`], do the planes converge (linearly) to one resting
//!   girdle: their mean at 0°, pulled toward the frontal plane's
//!   ([`REST_FRONTAL_PULL`]).
//! - **Arm overhead (θ above the table).** The clavicle goes on at the rates
//!   other studies measured there ([`OVERHEAD_CLAVICLE_RATES_DEG`]); the
//!   scapula continues the table's last 30° ([`OVERHEAD_SCAPULA_RATE`]).
//!   Within [`OVERHEAD_CONVERGE_DEG`] of straight up the planes converge to
//!   one overhead girdle, their mean at 180°.
//! - **Planes outside the table.** The nearest edge plane is held for 60°
//!   beyond each edge (a quarter of the gap, if the gap is smaller); behind
//!   the back the two edge planes blend, linearly in the plane (a slerp at
//!   constant speed, which the baked map fits with few terms).
//! - **The direction map** is extended through its offsets: the elevation
//!   offset fades linearly to zero at both poles, the plane offset is the
//!   edge's.
//!
//! The extension is smooth inside each [`Patch`] (a band of elevation by a
//! sector of planes) and only continuous across patch boundaries, which lie
//! on the table's knots and the zones' limits. Every patch's formula also
//! holds a little beyond its patch (its own continuation), so that the baked
//! map can fit each patch on its own.

use super::geometry::{blend_slerp, twist_rad, HUMERUS_AXIS};
use crate::cell::Cell;
use crate::interpolation::align_hemisphere;
use crate::rotation::{wrap_angle, EulerSequence};
use glam::DQuat;

/// Below this nominal elevation (degrees) the planes' resting girdles
/// converge to one (at most 0.6 of the table's lowest elevation). A trade:
/// measured planes still differ near the hanging arm (Henninger et al. 2020:
/// the scapula by 9° between the frontal and sagittal planes at 15°), which a
/// wider zone would blur; a narrower one would sweep the girdle across the
/// planes faster near the pole (rig mode's clavicle would outrun 0.7 times
/// the arm, the bound its tests hold).
pub(crate) const REST_CONVERGE_DEG: f64 = 17.0;

/// The resting girdle: the planes' mean at 0°, pulled this far (a slerp
/// weight) toward the posture of the plane nearest the frontal one. The arm
/// hangs at the side, where abduction starts; and the frontal clavicle then
/// keeps the slow rhythm measured below 30° (Sahara et al. 2006) although the
/// planes converge over a wide zone.
pub(crate) const REST_FRONTAL_PULL: f64 = 0.4;

/// The clavicle below the table: its Y-X'-Z'' angles (protraction,
/// elevation, axial rotation) continue at these fractions of the rates of
/// the table's first 30° in each plane. Measured clavicles barely move below
/// 30° (Sahara et al. 2006, Fung et al. 2001: 0.02–0.13°/°), their elevation
/// least of all.
pub(crate) const REST_CLAVICLE_RATE: [f64; 3] = [0.25, 0.1, 0.25];

/// The scapula (ST) below the table: fractions of the first 30°'s rates of
/// its internal rotation, upward rotation and tilt. The tilt is damped more:
/// measured scapulae tilt by 0.02–0.10°/° toward rest, where the table's
/// first degrees would give 0.16–0.19.
pub(crate) const REST_SCAPULA_RATE: [f64; 3] = [0.75, 0.75, 0.4];

/// Within this many degrees of straight up the planes' girdles converge to
/// one (at most half the gap between the table's top and 180°): over the
/// whole last 30°, where the measured planes draw together, so that the
/// overhead pole is no steeper than the data.
pub(crate) const OVERHEAD_CONVERGE_DEG: f64 = 30.0;

/// The clavicle above the table, degrees of Y-X'-Z'' angle per degree of
/// elevation: retraction and elevation (negative X') at the middle of what
/// Sahara et al. 2006 and Fung et al. 2001 measured there (−0.14 to −0.27
/// and 0 to +0.22°/°), posterior axial rotation near the low end of theirs
/// (+0.19 to +0.33°/°), where the two studies overlap.
pub(crate) const OVERHEAD_CLAVICLE_RATES_DEG: [f64; 3] = [-0.2, -0.11, 0.21];

/// The scapula above the table: fractions of the last 30°'s rates of its
/// internal rotation, upward rotation and tilt.
pub(crate) const OVERHEAD_SCAPULA_RATE: [f64; 3] = [1.0, 1.0, 1.0];

/// Overhead the scapula slows towards straight up, as it nears the ends of
/// its range: its rates fall linearly to this much less than at the table's
/// edge by 180° (to half).
pub(crate) const OVERHEAD_SCAPULA_SLOWING: f64 = 0.5;

/// Width (degrees) of the zone beyond each edge plane where that plane is held.
const PLANE_HOLD_DEG: f64 = 60.0;

/// Span (degrees) of data whose mean rates the rest and overhead zones continue.
const RATE_SPAN_DEG: f64 = 30.0;

/// The source of the data: each table cell's own formula (the exact method
/// or its polynomial form), valid for any weights, so that a patch can be
/// continued beyond its cell.
pub(crate) trait CellSource {
    /// The table's elevation knots (degrees).
    fn elevations(&self) -> &[f64];
    /// The table's plane knots (degrees).
    fn planes(&self) -> &[f64];
    /// SC, AC, GH (right side) of elevation cell `i` and plane cell `j` at
    /// the weights `t_elevation`, `t_plane` (any real numbers).
    fn pose_in_cell(&self, i: usize, j: usize, t_elevation: f64, t_plane: f64) -> [DQuat; 3];
}

/// A band of nominal elevation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Band {
    /// From the hanging arm up to [`REST_CONVERGE_DEG`]: converging to rest.
    RestConverge,
    /// From there up to the table: each plane's own slow continuation.
    Rest,
    /// A table elevation cell.
    Data(usize),
    /// Above the table, each plane's own continuation.
    Overhead,
    /// The last degrees to straight up: converging to the overhead girdle.
    OverheadConverge,
}

impl Band {
    /// The band's name in fit reports ([`crate::ArmPieceReport::band`]).
    pub(crate) fn name(self) -> &'static str {
        match self {
            Band::RestConverge => "rest converging",
            Band::Rest => "rest",
            Band::Data(_) => "table",
            Band::Overhead => "overhead",
            Band::OverheadConverge => "overhead converging",
        }
    }
}

/// A sector of nominal planes of elevation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Sector {
    /// Beyond the lowest plane: that plane held.
    HoldLow,
    /// A table plane cell.
    Data(usize),
    /// Beyond the highest plane: that plane held.
    HoldHigh,
    /// Behind the back: the highest plane blending into the lowest.
    Behind,
}

impl Sector {
    /// The sector's name in fit reports ([`crate::ArmPieceReport::sector`]).
    pub(crate) fn name(self) -> &'static str {
        match self {
            Sector::HoldLow => "held low",
            Sector::Data(_) => "table",
            Sector::HoldHigh => "held high",
            Sector::Behind => "behind",
        }
    }
}

/// Where one formula of the extension holds: a band by a sector, with its
/// bounds in degrees (the plane bounds in the turn that starts at the
/// lowest plane minus the hold).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Patch {
    pub(crate) band: Band,
    pub(crate) sector: Sector,
    pub(crate) elevation_deg: [f64; 2],
    pub(crate) plane_deg: [f64; 2],
}

impl Patch {
    /// Whether the patch is the data itself.
    pub(crate) fn inside_table(&self) -> bool {
        matches!((self.band, self.sector), (Band::Data(_), Sector::Data(_)))
    }
}

/// What the extended data gives at one nominal (θ, ψ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Sample {
    /// Chain elevation minus nominal elevation (degrees).
    pub(crate) elevation_offset: f64,
    /// Chain plane minus nominal plane (degrees, wrapped).
    pub(crate) plane_offset: f64,
    /// SC and AC (right side).
    pub(crate) girdle: [DQuat; 2],
    /// The humerus's twist about its axis (radians), see [`twist_rad`].
    pub(crate) twist: f64,
}

impl Sample {
    /// `(1 − weight) · self + weight · other`, slerping the girdle.
    fn blend(&self, other: &Sample, weight: f64) -> Sample {
        let mix = |a: f64, b: f64| a + (b - a) * weight;
        Sample {
            elevation_offset: mix(self.elevation_offset, other.elevation_offset),
            plane_offset: self.plane_offset
                + wrap_angle(other.plane_offset - self.plane_offset, 180.0) * weight,
            girdle: [0, 1].map(|k| blend_slerp(self.girdle[k], other.girdle[k], weight)),
            twist: self.twist + wrap_angle(other.twist - self.twist, std::f64::consts::PI) * weight,
        }
    }
}

/// A plane column of the data: plane cell `cell` at weight `t` (0 or 1 for
/// the edge planes themselves).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Column {
    cell: usize,
    t: f64,
    /// The column's own nominal plane (degrees), from which offsets count.
    plane_deg: f64,
}

/// How much of a plane's own girdle is kept at `x` (0 at the pole, 1 at the
/// edge of the convergence zone): linear, so that the planes' differences
/// shrink in proportion to the distance from the pole, as a smooth map on
/// the sphere does near a point. A smoothstep would keep them longer and
/// then collapse them 1.5 times as fast, which a clavicle sweeping across
/// the planes near the hanging arm shows.
fn fade(x: f64) -> f64 {
    x
}

/// Normalised mean of nearby unit quaternions.
fn mean_rotation(rotations: &[DQuat]) -> DQuat {
    let first = rotations[0];
    rotations
        .iter()
        .fold(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), |sum, &q| {
            sum + align_hemisphere(first, q)
        })
        .normalize()
}

/// The extension of one table's data map.
#[derive(Clone, Debug)]
pub(crate) struct Extension {
    elevations: Vec<f64>,
    planes: Vec<f64>,
    /// The bands' limits: rest convergence, the table, overhead convergence.
    rest_converge_deg: f64,
    overhead_converge_deg: f64,
    /// Width of each edge plane's hold sector, and of the sector behind.
    hold_deg: f64,
    behind_deg: f64,
    /// SC and ST of the resting and overhead girdles (right side).
    rest: [DQuat; 2],
    overhead: [DQuat; 2],
    /// The planes' mean twist at the table's lowest elevation (radians).
    rest_twist: f64,
}

impl Extension {
    /// The extension of `source`'s table; derives the resting and overhead
    /// girdles from its data.
    pub(crate) fn new(source: &impl CellSource) -> Extension {
        let elevations = source.elevations().to_vec();
        let planes = source.planes().to_vec();
        let (low, high) = (elevations[0], elevations[elevations.len() - 1]);
        let gap = 360.0 - (planes[planes.len() - 1] - planes[0]);
        let hold_deg = PLANE_HOLD_DEG.min(gap / 4.0);
        let mut extension = Extension {
            rest_converge_deg: REST_CONVERGE_DEG.min(0.6 * low),
            overhead_converge_deg: 180.0 - OVERHEAD_CONVERGE_DEG.min((180.0 - high) / 2.0),
            hold_deg,
            behind_deg: gap - 2.0 * hold_deg,
            elevations,
            planes,
            rest: [DQuat::IDENTITY; 2],
            overhead: [DQuat::IDENTITY; 2],
            rest_twist: 0.0,
        };
        // The resting and overhead girdles: every table plane's own
        // continuation at 0° and 180°, averaged.
        let columns: Vec<Column> = (0..extension.planes.len())
            .map(|k| extension.knot_column(k))
            .collect();
        let at = |elevation: f64, column: &Column| {
            let [sc, ac] = extension.continuation(source, elevation, column, elevation < 90.0);
            [sc, sc * ac]
        };
        let average = |elevation: f64| {
            let postures: Vec<[DQuat; 2]> = columns.iter().map(|c| at(elevation, c)).collect();
            [0, 1].map(|k| mean_rotation(&postures.iter().map(|p| p[k]).collect::<Vec<_>>()))
        };
        let (mean_rest, overhead) = (average(0.0), average(180.0));
        let frontal = columns
            .iter()
            .min_by(|a, b| a.plane_deg.abs().total_cmp(&b.plane_deg.abs()))
            .map(|column| at(0.0, column))
            .expect("a table has planes");
        let rest = [0, 1].map(|k| blend_slerp(mean_rest[k], frontal[k], REST_FRONTAL_PULL));
        let twists: Vec<f64> = columns
            .iter()
            .map(|c| extension.data_sample(source, 0, 0.0, c).twist)
            .collect();
        extension.rest_twist = twists[0]
            + twists
                .iter()
                .map(|&t| wrap_angle(t - twists[0], std::f64::consts::PI))
                .sum::<f64>()
                / twists.len() as f64;
        extension.rest = rest;
        extension.overhead = overhead;
        extension
    }

    /// SC and AC with the arm hanging, the same for every plane.
    pub(crate) fn rest_girdle(&self) -> [DQuat; 2] {
        [self.rest[0], self.rest[0].conjugate() * self.rest[1]]
    }

    /// SC and AC with the arm straight up.
    pub(crate) fn overhead_girdle(&self) -> [DQuat; 2] {
        [
            self.overhead[0],
            self.overhead[0].conjugate() * self.overhead[1],
        ]
    }

    /// The column of a plane knot.
    fn knot_column(&self, knot: usize) -> Column {
        let last = self.planes.len() - 1;
        let (cell, t) = if knot < last {
            (knot, 0.0)
        } else {
            (last - 1, 1.0)
        };
        Column {
            cell,
            t,
            plane_deg: self.planes[knot],
        }
    }

    /// The bands of elevation with their limits (degrees), ascending.
    pub(crate) fn bands(&self) -> Vec<(Band, [f64; 2])> {
        let (low, high) = (
            self.elevations[0],
            self.elevations[self.elevations.len() - 1],
        );
        let mut bands = Vec::new();
        if low > 0.0 {
            bands.push((Band::RestConverge, [0.0, self.rest_converge_deg]));
            bands.push((Band::Rest, [self.rest_converge_deg, low]));
        }
        for i in 0..self.elevations.len() - 1 {
            bands.push((Band::Data(i), [self.elevations[i], self.elevations[i + 1]]));
        }
        if high < 180.0 {
            bands.push((Band::Overhead, [high, self.overhead_converge_deg]));
            bands.push((Band::OverheadConverge, [self.overhead_converge_deg, 180.0]));
        }
        bands
    }

    /// The sectors of planes with their limits (degrees), ascending over one
    /// turn from the lowest plane minus the hold.
    pub(crate) fn sectors(&self) -> Vec<(Sector, [f64; 2])> {
        let (lowest, highest) = (self.planes[0], self.planes[self.planes.len() - 1]);
        let mut sectors = vec![(Sector::HoldLow, [lowest - self.hold_deg, lowest])];
        for j in 0..self.planes.len() - 1 {
            sectors.push((Sector::Data(j), [self.planes[j], self.planes[j + 1]]));
        }
        sectors.push((Sector::HoldHigh, [highest, highest + self.hold_deg]));
        sectors.push((
            Sector::Behind,
            [
                highest + self.hold_deg,
                highest + self.hold_deg + self.behind_deg,
            ],
        ));
        sectors
    }

    /// Whether a nominal point lies in the table, up to `margin_deg` beyond it.
    pub(crate) fn within_table(&self, elevation_deg: f64, plane_deg: f64, margin_deg: f64) -> bool {
        let [low, high] = self.table_elevations_deg();
        let [lowest, highest] = self.table_planes_deg();
        let plane = self.wrap_plane(plane_deg);
        (low - margin_deg..=high + margin_deg).contains(&elevation_deg)
            && (lowest - margin_deg..=highest + margin_deg).contains(&plane)
    }

    /// The table's lowest and highest elevations (degrees).
    pub(crate) fn table_elevations_deg(&self) -> [f64; 2] {
        [
            self.elevations[0],
            self.elevations[self.elevations.len() - 1],
        ]
    }

    /// The table's lowest and highest planes (degrees).
    pub(crate) fn table_planes_deg(&self) -> [f64; 2] {
        [self.planes[0], self.planes[self.planes.len() - 1]]
    }

    /// A plane brought into the turn of [`Extension::sectors`].
    pub(crate) fn wrap_plane(&self, plane_deg: f64) -> f64 {
        let start = self.planes[0] - self.hold_deg;
        start + (plane_deg - start).rem_euclid(360.0)
    }

    /// The patch that holds a nominal point (θ clamped to [0, 180]).
    pub(crate) fn patch_at(&self, elevation_deg: f64, plane_deg: f64) -> Patch {
        let elevation = elevation_deg.clamp(0.0, 180.0);
        let plane = self.wrap_plane(plane_deg);
        let bands = self.bands();
        let sectors = self.sectors();
        let (band, elevation_range) = *bands
            .iter()
            .find(|(_, [_, top])| elevation <= *top)
            .unwrap_or(&bands[bands.len() - 1]);
        let (sector, plane_range) = *sectors
            .iter()
            .find(|(_, [_, end])| plane <= *end)
            .unwrap_or(&sectors[sectors.len() - 1]);
        Patch {
            band,
            sector,
            elevation_deg: elevation_range,
            plane_deg: plane_range,
        }
    }

    /// The extended data at a nominal point, from the patch that holds it.
    pub(crate) fn sample_at(
        &self,
        source: &impl CellSource,
        elevation_deg: f64,
        plane_deg: f64,
    ) -> Sample {
        let patch = self.patch_at(elevation_deg, plane_deg);
        self.sample(source, &patch, elevation_deg, self.wrap_plane(plane_deg))
    }

    /// The extended data at a nominal point by one patch's formula, also a
    /// little beyond the patch (its own continuation). `plane_deg` counts in
    /// the turn of [`Extension::sectors`].
    pub(crate) fn sample(
        &self,
        source: &impl CellSource,
        patch: &Patch,
        elevation_deg: f64,
        plane_deg: f64,
    ) -> Sample {
        let highest = self.planes[self.planes.len() - 1];
        let column = |sector: Sector| -> Column {
            match sector {
                Sector::HoldLow => self.knot_column(0),
                Sector::HoldHigh | Sector::Behind => self.knot_column(self.planes.len() - 1),
                Sector::Data(j) => Column {
                    cell: j,
                    t: (plane_deg - self.planes[j]) / (self.planes[j + 1] - self.planes[j]),
                    plane_deg,
                },
            }
        };
        let mut sample = match patch.sector {
            Sector::Behind => {
                let from =
                    self.band_sample(source, patch.band, elevation_deg, &column(Sector::HoldHigh));
                let to =
                    self.band_sample(source, patch.band, elevation_deg, &column(Sector::HoldLow));
                let x = (plane_deg - highest - self.hold_deg) / self.behind_deg;
                from.blend(&to, x)
            }
            sector => self.band_sample(source, patch.band, elevation_deg, &column(sector)),
        };
        sample.plane_offset = wrap_angle(sample.plane_offset, 180.0);
        sample
    }

    /// One column's sample in a band.
    fn band_sample(
        &self,
        source: &impl CellSource,
        band: Band,
        elevation_deg: f64,
        column: &Column,
    ) -> Sample {
        let (low, high) = (
            self.elevations[0],
            self.elevations[self.elevations.len() - 1],
        );
        match band {
            Band::Data(i) => {
                let t = (elevation_deg - self.elevations[i])
                    / (self.elevations[i + 1] - self.elevations[i]);
                self.data_sample(source, i, t, column)
            }
            Band::Rest | Band::RestConverge => {
                let edge = self.data_sample(source, 0, 0.0, column);
                let mut sample = Sample {
                    elevation_offset: edge.elevation_offset * (elevation_deg / low),
                    plane_offset: edge.plane_offset,
                    girdle: self.continuation(source, elevation_deg, column, true),
                    twist: edge.twist,
                };
                if band == Band::RestConverge {
                    let rest = Sample {
                        girdle: self.rest_girdle(),
                        twist: self.rest_twist,
                        ..sample
                    };
                    sample = rest.blend(&sample, fade(elevation_deg / self.rest_converge_deg));
                }
                sample
            }
            Band::Overhead | Band::OverheadConverge => {
                let last = self.elevations.len() - 2;
                let edge = self.data_sample(source, last, 1.0, column);
                let mut sample = Sample {
                    elevation_offset: edge.elevation_offset
                        * ((180.0 - elevation_deg) / (180.0 - high)),
                    plane_offset: edge.plane_offset,
                    girdle: self.continuation(source, elevation_deg, column, false),
                    twist: edge.twist,
                };
                if band == Band::OverheadConverge {
                    let overhead = Sample {
                        girdle: self.overhead_girdle(),
                        ..sample
                    };
                    let x = (180.0 - elevation_deg) / (180.0 - self.overhead_converge_deg);
                    sample = overhead.blend(&sample, fade(x));
                }
                sample
            }
        }
    }

    /// The data of a column at elevation cell `i`, weight `t` (any).
    fn data_sample(&self, source: &impl CellSource, i: usize, t: f64, column: &Column) -> Sample {
        let [sc, ac, gh] = source.pose_in_cell(i, column.cell, t, column.t);
        let humerus = sc * ac * gh;
        let (elevation, plane) = super::geometry::direction_angles_deg(humerus * HUMERUS_AXIS);
        let nominal = self.elevations[i] + t * (self.elevations[i + 1] - self.elevations[i]);
        Sample {
            elevation_offset: elevation - nominal,
            plane_offset: wrap_angle(plane - column.plane_deg, 180.0),
            girdle: [sc, ac],
            twist: twist_rad(humerus),
        }
    }

    /// SC and AC of a column continued beyond the table to `elevation_deg`,
    /// `below` it or above it (the formula holds on either side of the edge,
    /// so that a zone's patch continues past its bounds): the Y-X'-Z'' angles
    /// of SC and ST go on from the edge at the zone's rates.
    fn continuation(
        &self,
        source: &impl CellSource,
        elevation_deg: f64,
        column: &Column,
        below: bool,
    ) -> [DQuat; 2] {
        let (low, high) = (
            self.elevations[0],
            self.elevations[self.elevations.len() - 1],
        );
        let span = RATE_SPAN_DEG.min(high - low);
        let at = |elevation: f64| {
            let cell = Cell::locate(&self.elevations, elevation);
            let [sc, ac, _] = source.pose_in_cell(cell.index, column.cell, cell.t, column.t);
            [sc, sc * ac]
        };
        let angles = |q: DQuat| EulerSequence::YXZ.from_quat(q);
        let to_quat = |a: [f64; 3]| EulerSequence::YXZ.to_quat(a);
        let (edge, inner) = if below {
            (at(low), at(low + span))
        } else {
            (at(high), at(high - span))
        };
        let distance = if below {
            low - elevation_deg
        } else {
            elevation_deg - high
        };
        // Overhead the scapula slows towards straight up: its rate falls
        // linearly by OVERHEAD_SCAPULA_SLOWING of itself by 180°.
        let scapula_distance = if below {
            distance
        } else {
            distance - OVERHEAD_SCAPULA_SLOWING * distance * distance / (2.0 * (180.0 - high))
        };
        let continued = |edge: DQuat,
                         inner: DQuat,
                         per_span: Option<[f64; 3]>,
                         fixed: Option<[f64; 3]>,
                         distance: f64| {
            let (e, i) = (angles(edge), angles(inner));
            let mut out = [0.0; 3];
            for k in 0..3 {
                let rate_per_degree = match (per_span, fixed) {
                    (_, Some(rates)) => rates[k].to_radians(),
                    (Some(factors), None) => {
                        factors[k] * wrap_angle(e[k] - i[k], std::f64::consts::PI) / span
                    }
                    (None, None) => 0.0,
                };
                out[k] = e[k] + rate_per_degree * distance;
            }
            to_quat(out)
        };
        let (sc, st) = if below {
            (
                continued(edge[0], inner[0], Some(REST_CLAVICLE_RATE), None, distance),
                continued(edge[1], inner[1], Some(REST_SCAPULA_RATE), None, distance),
            )
        } else {
            (
                continued(
                    edge[0],
                    inner[0],
                    None,
                    Some(OVERHEAD_CLAVICLE_RATES_DEG),
                    distance,
                ),
                continued(
                    edge[1],
                    inner[1],
                    Some(OVERHEAD_SCAPULA_RATE),
                    None,
                    scapula_distance,
                ),
            )
        };
        [sc, sc.conjugate() * st]
    }
}
