// SPDX-License-Identifier: MIT OR Apache-2.0
//! "Outside the data": arm mode's girdle where the table has no data (below
//! 30°, above 120°) against independent studies' measured shoulders
//! (`reference_curves/`, validation data only; PROVENANCE.md there).
//!
//! The measure: for each study and plane, the library's arm mode at the
//! study's elevations (the humerus direction's own elevation, in the plane
//! 0, 40 or 90), the best constant rotation offset fitted on the three knots
//! next to the table's edge (30–40° for the rest zone, 110–120° for the
//! overhead zone), applied to the segment frame (`library · offset`), then
//! the RMS angle beyond the edge: the "anchored RMS". Absolute orientation
//! differs between studies by 8–23° (landmarks, subjects), so motion is
//! compared, not position. "Held" is the girdle held at its edge value.

use glam::DQuat;
use shoulder_ik::{angle_between, direction_from_angles_deg, EulerSequence, Solver};
use std::path::Path;

/// Which segment a curve measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Segment {
    /// The clavicle in the thorax (SC).
    Clavicle,
    /// The scapula in the thorax (ST = SC·AC).
    Scapula,
}

/// One reference curve: a study's mean girdle at 5° knots of elevation.
#[derive(Clone, Debug)]
pub struct Curve {
    pub study: &'static str,
    pub file: &'static str,
    pub segment: Segment,
    pub plane_deg: f64,
    /// (elevation deg, rotation in the thorax).
    pub knots: Vec<(f64, DQuat)>,
}

/// The reference curves handed to the project, read from `reference_curves/`.
pub fn curves() -> Vec<Curve> {
    let directory = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference_curves");
    let list = [
        (
            "Henninger 2020",
            "henninger2020_ST_frontal.csv",
            Segment::Scapula,
            0.0,
        ),
        (
            "Henninger 2020",
            "henninger2020_ST_scapular.csv",
            Segment::Scapula,
            40.0,
        ),
        (
            "Henninger 2020",
            "henninger2020_ST_sagittal.csv",
            Segment::Scapula,
            90.0,
        ),
        (
            "Sahara 2006",
            "sahara2006_SC_frontal.csv",
            Segment::Clavicle,
            0.0,
        ),
    ];
    list.iter()
        .map(|&(study, file, segment, plane_deg)| {
            let text = std::fs::read_to_string(directory.join(file)).expect(file);
            let knots = text
                .lines()
                .filter(|line| !line.starts_with('#') && !line.starts_with("elevation"))
                .filter_map(|line| {
                    let v: Vec<f64> = line
                        .split(',')
                        .filter_map(|f| f.trim().parse().ok())
                        .collect();
                    (v.len() == 4).then(|| {
                        (
                            v[0],
                            EulerSequence::YXZ.to_quat([v[1], v[2], v[3]].map(f64::to_radians)),
                        )
                    })
                })
                .collect();
            Curve {
                study,
                file,
                segment,
                plane_deg,
                knots,
            }
        })
        .collect()
}

/// Which side of the table a zone lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Zone {
    /// Below the table's lowest elevation (30°).
    Rest,
    /// Above its highest (120°).
    Overhead,
}

/// The comparison of one curve in one zone.
#[derive(Clone, Debug)]
pub struct Comparison {
    pub curve: Curve,
    pub zone: Zone,
    /// Anchored RMS (degrees) of the library's girdle and of the held one.
    pub library_rms_deg: f64,
    pub held_rms_deg: f64,
    /// Rates (degrees of Y-X'-Z'' angle per degree of elevation, fitted over
    /// the knots beyond the edge) of the study, the library.
    pub study_rates: [f64; 3],
    pub library_rates: [f64; 3],
    /// The knots beyond the edge that were compared.
    pub knots: usize,
    /// The table's edge on this zone's side (degrees of elevation).
    pub edge_deg: f64,
    /// The anchoring offset: `library · offset ≈ study` on the anchor knots.
    pub offset: DQuat,
}

/// A zone's curves for the figure: Y-X'-Z'' angles (degrees) over elevation
/// of the anchored library, the anchored held girdle and the study, from
/// 15° inside the table's edge out to the pole.
#[derive(Clone, Debug)]
pub struct ZoneCurves {
    pub library: Vec<(f64, [f64; 3])>,
    pub held: Vec<(f64, [f64; 3])>,
    pub study: Vec<(f64, [f64; 3])>,
}

/// Degrees of Y-X'-Z'' angles, Y unwrapped next to `near`.
fn angles_deg(q: DQuat, near: f64) -> [f64; 3] {
    let mut a = EulerSequence::YXZ.from_quat(q).map(f64::to_degrees);
    a[0] = near + (a[0] - near + 180.0).rem_euclid(360.0) - 180.0;
    a
}

impl Comparison {
    /// The elevations (degrees) the zone's figure spans.
    pub fn span_deg(&self) -> [f64; 2] {
        match self.zone {
            Zone::Rest => [0.0, self.edge_deg + 15.0],
            Zone::Overhead => [self.edge_deg - 15.0, 180.0],
        }
    }

    /// The curves of the zone's figure, the library's and the held girdle
    /// sampled every degree.
    pub fn zone_curves(&self, solver: &Solver) -> ZoneCurves {
        let [from, to] = self.span_deg();
        let near = angles_deg(self.curve.knots[0].1, 0.0)[0];
        let at = |e: f64| library(solver, self.curve.segment, e, self.curve.plane_deg);
        let clamp = |e: f64| match self.zone {
            Zone::Rest => e.max(self.edge_deg),
            Zone::Overhead => e.min(self.edge_deg),
        };
        let steps = (to - from).round() as usize;
        let sampled = |girdle: &dyn Fn(f64) -> DQuat| -> Vec<(f64, [f64; 3])> {
            (0..=steps)
                .map(|k| {
                    let e = from + k as f64;
                    (e, angles_deg(girdle(e) * self.offset, near))
                })
                .collect()
        };
        ZoneCurves {
            library: sampled(&at),
            held: sampled(&|e| at(clamp(e))),
            study: self
                .curve
                .knots
                .iter()
                .filter(|(e, _)| (from..=to).contains(e))
                .map(|&(e, q)| (e, angles_deg(q, near)))
                .collect(),
        }
    }
}

/// The library's segment rotation for a humerus direction of elevation
/// `elevation_deg` in plane `plane_deg` (the direction's own angles).
pub fn library(solver: &Solver, segment: Segment, elevation_deg: f64, plane_deg: f64) -> DQuat {
    let d = direction_from_angles_deg(elevation_deg, plane_deg);
    let pose = solver.evaluate_direction_exact(d).expect("a direction");
    match segment {
        Segment::Clavicle => pose.sc,
        Segment::Scapula => pose.sc * pose.ac,
    }
}

/// The best constant offset `R` with `library · R ≈ study` over the pairs
/// (the normalised mean of `library⁻¹ · study`, which minimises the chordal
/// distance and is within rounding of the angular optimum for nearby pairs).
fn offset(pairs: &[(DQuat, DQuat)]) -> DQuat {
    let first = pairs[0].0.conjugate() * pairs[0].1;
    pairs
        .iter()
        .map(|(l, s)| l.conjugate() * *s)
        .fold(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), |sum, q| {
            sum + if q.dot(first) < 0.0 { -q } else { q }
        })
        .normalize()
}

/// The slope of `values` over `elevations` (least squares), per angle.
fn rates(elevations: &[f64], rotations: &[DQuat]) -> [f64; 3] {
    let angles: Vec<[f64; 3]> = rotations
        .iter()
        .map(|q| EulerSequence::YXZ.from_quat(*q).map(f64::to_degrees))
        .collect();
    let n = elevations.len() as f64;
    let mean_e = elevations.iter().sum::<f64>() / n;
    let mut slopes = [0.0; 3];
    for (k, slope) in slopes.iter_mut().enumerate() {
        // Unwrap against the first value so that ±180 does not break the fit.
        let first = angles[0][k];
        let values: Vec<f64> = angles
            .iter()
            .map(|a| first + (a[k] - first + 180.0).rem_euclid(360.0) - 180.0)
            .collect();
        let mean_v = values.iter().sum::<f64>() / n;
        let (mut sxy, mut sxx) = (0.0, 0.0);
        for (e, v) in elevations.iter().zip(&values) {
            sxy += (e - mean_e) * (v - mean_v);
            sxx += (e - mean_e) * (e - mean_e);
        }
        *slope = sxy / sxx;
    }
    slopes
}

/// The comparisons of every curve in both zones, for one solver (right side).
pub fn compare(solver: &Solver) -> Vec<Comparison> {
    let table = solver.table();
    let low = table.elevations_deg()[0];
    let high = table.elevations_deg()[table.elevations_deg().len() - 1];
    let mut out = Vec::new();
    for curve in curves() {
        for zone in [Zone::Rest, Zone::Overhead] {
            // The anchor: the three knots next to the edge inside the table;
            // compared: every knot beyond it.
            let anchor_range = match zone {
                Zone::Rest => low..=low + 10.0,
                Zone::Overhead => high - 10.0..=high,
            };
            let anchor: Vec<&(f64, DQuat)> = curve
                .knots
                .iter()
                .filter(|(e, _)| anchor_range.contains(e))
                .collect();
            let beyond: Vec<&(f64, DQuat)> = curve
                .knots
                .iter()
                .filter(|(e, _)| match zone {
                    Zone::Rest => *e < low,
                    Zone::Overhead => *e > high,
                })
                .collect();
            if anchor.len() < 3 || beyond.is_empty() {
                continue;
            }
            let edge = match zone {
                Zone::Rest => low,
                Zone::Overhead => high,
            };
            let at = |e: f64| library(solver, curve.segment, e, curve.plane_deg);
            let held = |e: f64| {
                let clamped = if zone == Zone::Rest {
                    e.max(edge)
                } else {
                    e.min(edge)
                };
                at(clamped)
            };
            let anchor_offset = |girdle: &dyn Fn(f64) -> DQuat| {
                let pairs: Vec<(DQuat, DQuat)> =
                    anchor.iter().map(|(e, s)| (girdle(*e), *s)).collect();
                offset(&pairs)
            };
            let rms = |girdle: &dyn Fn(f64) -> DQuat| {
                let r = anchor_offset(girdle);
                let sum: f64 = beyond
                    .iter()
                    .map(|(e, s)| angle_between(girdle(*e) * r, *s).to_degrees().powi(2))
                    .sum();
                (sum / beyond.len() as f64).sqrt()
            };
            let elevations: Vec<f64> = beyond.iter().map(|(e, _)| *e).collect();
            let study: Vec<DQuat> = beyond.iter().map(|(_, s)| *s).collect();
            let mine: Vec<DQuat> = elevations.iter().map(|&e| at(e)).collect();
            out.push(Comparison {
                library_rms_deg: rms(&at),
                held_rms_deg: rms(&held),
                study_rates: rates(&elevations, &study),
                library_rates: rates(&elevations, &mine),
                knots: beyond.len(),
                edge_deg: edge,
                offset: anchor_offset(&at),
                curve: curve.clone(),
                zone,
            });
        }
    }
    out
}
