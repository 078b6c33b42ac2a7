// SPDX-License-Identifier: MIT OR Apache-2.0
//! The report's statements, checked: if one of these fails, docs/REPORT.md
//! says something that is no longer true.

use shoulder_ik_report::*;

#[test]
fn figure_13_kinks_speeds_and_accelerations() {
    let sweeps = protraction();
    let [slerp, seed, c1] = [&sweeps[0], &sweeps[1], &sweeps[2]];
    assert!(slerp.kink_deg >= 1.0, "slerp kink {}", slerp.kink_deg);
    assert!(seed.kink_deg <= 0.1 && c1.kink_deg <= 0.1);
    assert!(
        (seed.speed_ratio - 0.8).abs() <= 0.02,
        "{}",
        seed.speed_ratio
    );
    assert!((c1.speed_ratio - 1.0).abs() <= 0.01, "{}", c1.speed_ratio);
    // "The smallest integrated squared acceleration is C1 squad's."
    assert!(c1.squared_acceleration < seed.squared_acceleration);
    assert!(c1.squared_acceleration < slerp.squared_acceleration);
    // The sweep goes from the side toward the front.
    let (first, last) = (sweeps[1].path[0].1, sweeps[1].path.last().unwrap().1);
    assert!(first.z > last.z && last.x > first.x);
}

#[test]
fn curves_pass_through_the_measured_points() {
    let curves = angle_curves();
    assert_eq!(curves.len(), 9);
    for c in &curves {
        assert_eq!(c.planes.len(), 3);
        assert!(
            c.node_error_deg < 1e-3,
            "{:?} {}: {}",
            c.joint,
            c.angle,
            c.node_error_deg
        );
    }
}

#[test]
fn cross_validation_errors() {
    let by_elevation = cross_validation_elevations();
    let names: Vec<&str> = by_elevation.iter().map(|p| p.name).collect();
    assert_eq!(
        names,
        ["seed squad", "C1 squad", "slerp", "linear Euler angles"]
    );
    for p in &by_elevation {
        for joint in 0..3 {
            assert!(
                p.mean_deg[joint] > 0.0 && p.max_deg[joint] < 1.5,
                "{} {joint}",
                p.name
            );
        }
    }
    // On uniform elevation knots the C1 squad is the seed's squad.
    for joint in 0..3 {
        assert!((by_elevation[0].mean_deg[joint] - by_elevation[1].mean_deg[joint]).abs() < 1e-6);
    }
    // With two planes every method is slerp across planes: squads equal slerp.
    let by_plane = cross_validation_scapular_plane();
    for joint in 0..3 {
        assert!((by_plane[0].mean_deg[joint] - by_plane[2].mean_deg[joint]).abs() < 1e-3);
        assert!(by_plane[0].max_deg[joint] < 6.0);
    }
}

#[test]
fn the_rhythm_is_about_two_to_one() {
    for r in rhythm() {
        assert!(
            (1.5..=2.6).contains(&r.ratio),
            "plane {}: {}",
            r.plane_deg,
            r.ratio
        );
        // Both grow with elevation.
        assert!(
            r.curve.last().unwrap().1 > r.curve[0].1 && r.curve.last().unwrap().2 > r.curve[0].2
        );
    }
}

#[test]
fn the_report_is_written() {
    let folder = std::env::temp_dir().join(format!("shoulder-ik-report-{}", std::process::id()));
    let markdown = write::write_report(&folder).unwrap();
    for file in [
        "REPORT.md",
        "figure13_elbow.svg",
        "joint_angles.svg",
        "rhythm.svg",
    ] {
        let bytes = std::fs::metadata(folder.join(file)).unwrap().len();
        assert!(bytes > 1000, "{file}: {bytes} bytes");
    }
    for heading in [
        "Figure 13",
        "Cross-validation",
        "Scapulohumeral rhythm",
        "Arm mode over the sphere",
    ] {
        assert!(markdown.contains(heading), "{heading}");
    }
    std::fs::remove_dir_all(&folder).unwrap();
}

/// "Outside the data": the targets the extension was built to (issue "The
/// girdle where the data stops") and the report's claim that the model beats
/// holding the girdle still in every row.
#[test]
fn outside_the_data_follows_measured_shoulders() {
    use shoulder_ik::{Options, Solver};
    use shoulder_ik_report::outside::{compare, Segment, Zone};
    let solver = Solver::new(Options::default()).unwrap();
    let comparisons = compare(&solver);
    assert_eq!(comparisons.len(), 8, "four curves, two zones each");
    for c in &comparisons {
        let name = format!(
            "{} {:?} {} {:?}",
            c.curve.study, c.curve.segment, c.curve.plane_deg, c.zone
        );
        assert!(c.knots >= 3, "{name}: {} knots", c.knots);
        assert!(
            c.library_rms_deg < c.held_rms_deg,
            "{name}: not closer than holding"
        );
        let limit = match (c.curve.segment, c.zone) {
            (Segment::Scapula, Zone::Rest) => 1.2,
            (Segment::Scapula, Zone::Overhead) => 2.5,
            (Segment::Clavicle, Zone::Rest) => 1.5,
            (Segment::Clavicle, Zone::Overhead) => 4.0,
        };
        assert!(
            c.library_rms_deg <= limit,
            "{name}: {} > {limit}",
            c.library_rms_deg
        );
        match (c.curve.segment, c.zone) {
            // Posterior tilt changes toward rest at most 0.10 deg/deg.
            (Segment::Scapula, Zone::Rest) => {
                assert!(
                    c.library_rates[2].abs() <= 0.10,
                    "{name}: tilt {}",
                    c.library_rates[2]
                )
            }
            // A calm clavicle below the table, at the measured rates.
            (Segment::Clavicle, Zone::Rest) => {
                for k in 0..3 {
                    let gap = (c.library_rates[k] - c.study_rates[k]).abs();
                    assert!(gap <= 0.05, "{name}: rate {k} off by {gap}");
                }
            }
            _ => {}
        }
        // The figure's curves: the anchored library meets the study near the edge.
        let curves = c.zone_curves(&solver);
        assert!(!curves.study.is_empty() && curves.library.len() > 30);
    }
}
