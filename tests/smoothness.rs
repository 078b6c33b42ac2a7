// SPDX-License-Identifier: MIT OR Apache-2.0
//! Smoothness of the interpolations, measured by finite differences at the
//! interior knots (docs/conventions.md, "What the seed's squad gives").
//!
//! Angular velocity on each side of a knot comes from one-sided second-order
//! differences of rotation vectors taken in the knot's own frame, so the left
//! and right velocities are directly comparable; units are degrees of joint
//! rotation per degree of input.

mod common;

use common::variant_table;
use glam::{DQuat, DVec3};
use shoulder_ik::{angle_between, Interpolation, Joint, Options, Solver};

/// Finite-difference step in degrees of input.
const STEP_DEG: f64 = 0.01;

fn solver(interpolation: Interpolation) -> Solver {
    Solver::new(Options {
        interpolation,
        ..Options::default()
    })
    .unwrap()
}

/// The rotation vector (degrees) from `at` to `to`, in `at`'s frame.
fn rotation_vector_deg(at: DQuat, to: DQuat) -> DVec3 {
    let relative = at.conjugate() * to;
    let relative = if relative.w < 0.0 {
        -relative
    } else {
        relative
    };
    relative.to_scaled_axis() * 180.0 / std::f64::consts::PI
}

/// Angular velocity just before and just after a point, moving along elevation
/// (`along_plane = false`) or along the plane of elevation.
fn velocities(
    solver: &Solver,
    joint: Joint,
    elevation: f64,
    plane: f64,
    along_plane: bool,
) -> (DVec3, DVec3) {
    let at = |offset: f64| {
        let (e, p) = if along_plane {
            (elevation, plane + offset)
        } else {
            (elevation + offset, plane)
        };
        solver.evaluate_f64(e, p).unwrap().joint(joint)
    };
    let centre = at(0.0);
    let v = |offset: f64| rotation_vector_deg(centre, at(offset));
    let h = STEP_DEG;
    let after = (v(h) * 4.0 - v(2.0 * h)) / (2.0 * h);
    let before = -(v(-h) * 4.0 - v(-2.0 * h)) / (2.0 * h);
    (before, after)
}

#[test]
fn along_elevation_squad_is_c1_where_slerp_jumps() {
    let seed = solver(Interpolation::SeedSquad);
    let c1 = solver(Interpolation::C1Squad);
    let slerp = solver(Interpolation::Slerp);
    let elevations = seed.table().elevations_deg().to_vec();
    let mut worst_ratio = f64::INFINITY;
    let (mut squad_max, mut slerp_min, mut slerp_max) = (0.0f64, f64::INFINITY, 0.0f64);
    let mut knots = 0;
    for plane in [0.0, 40.0, 90.0, 20.0, 65.0] {
        for &elevation in &elevations[1..elevations.len() - 1] {
            for joint in Joint::ALL {
                let jump = |solver: &Solver| {
                    let (before, after) = velocities(solver, joint, elevation, plane, false);
                    (after - before).length()
                };
                let (squad_jump, c1_jump, slerp_jump) = (jump(&seed), jump(&c1), jump(&slerp));
                assert!(
                    squad_jump * 50.0 <= slerp_jump,
                    "plane {plane}, elevation {elevation}, {joint:?}: squad {squad_jump}, slerp {slerp_jump}"
                );
                assert!(c1_jump * 50.0 <= slerp_jump);
                worst_ratio = worst_ratio.min(slerp_jump / squad_jump);
                squad_max = squad_max.max(squad_jump);
                slerp_min = slerp_min.min(slerp_jump);
                slerp_max = slerp_max.max(slerp_jump);
                knots += 1;
            }
        }
    }
    assert_eq!(knots, 5 * 17 * 3);
    println!(
        "along elevation, {knots} (plane, knot, joint) cases: squad jump <= {squad_max:.1e} deg/deg, \
         slerp jump {slerp_min:.3}..{slerp_max:.3} deg/deg, smallest slerp/squad ratio {worst_ratio:.0}x"
    );
}

/// Kink (degrees between the directions of motion) and speed ratio (after / before).
fn plane_knot_figures(solver: &Solver, joint: Joint, elevation: f64, plane: f64) -> (f64, f64) {
    let (before, after) = velocities(solver, joint, elevation, plane, true);
    (
        before.angle_between(after).to_degrees(),
        after.length() / before.length(),
    )
}

#[test]
fn across_planes_at_40_deg_elevation() {
    let seed = solver(Interpolation::SeedSquad);
    let c1 = solver(Interpolation::C1Squad);
    let slerp = solver(Interpolation::Slerp);
    let elevation = 40.0;
    let plane = 40.0;
    for joint in Joint::ALL {
        let (seed_kink, seed_ratio) = plane_knot_figures(&seed, joint, elevation, plane);
        let (c1_kink, c1_ratio) = plane_knot_figures(&c1, joint, elevation, plane);
        let (slerp_kink, slerp_ratio) = plane_knot_figures(&slerp, joint, elevation, plane);
        println!(
            "{joint:?} at elevation 40, plane knot 40: kink seed squad {seed_kink:.3} deg, C1 squad {c1_kink:.3} deg, \
             slerp {slerp_kink:.2} deg; speed ratio seed {seed_ratio:.4}, C1 {c1_ratio:.4}, slerp {slerp_ratio:.3}"
        );
        assert!(
            seed_kink <= 0.1,
            "{joint:?}: seed squad kinks by {seed_kink}"
        );
        assert!(c1_kink <= 0.1, "{joint:?}: C1 squad kinks by {c1_kink}");
        assert!(
            slerp_kink >= 2.0,
            "{joint:?}: slerp kinks by only {slerp_kink}"
        );
        assert!(
            (seed_ratio - 0.8).abs() <= 0.02,
            "{joint:?}: seed ratio {seed_ratio}"
        );
        assert!(
            (c1_ratio - 1.0).abs() <= 0.01,
            "{joint:?}: C1 ratio {c1_ratio}"
        );
    }
}

/// At the plane knot 40° and each elevation, every joint of C1 squad turns
/// on without a kink at the same speed (ratio 1), and the seed's squad
/// without a kink at `seed_ratio` of its speed; the cases tried.
fn plane_knot_40_speeds(c1: &Solver, seed: &Solver, elevations: &[f64], seed_ratio: f64) -> usize {
    let mut cases = 0;
    for &elevation in elevations {
        for joint in Joint::ALL {
            let (kink, ratio) = plane_knot_figures(c1, joint, elevation, 40.0);
            assert!(
                kink <= 0.1 && (ratio - 1.0).abs() <= 0.01,
                "{elevation} {joint:?}: {kink} {ratio}"
            );
            let (kink, ratio) = plane_knot_figures(seed, joint, elevation, 40.0);
            assert!(
                kink <= 0.1 && (ratio - seed_ratio).abs() <= 0.02,
                "{elevation} {joint:?}: {kink} {ratio}"
            );
            cases += 1;
        }
    }
    cases
}

#[test]
fn c1_squad_holds_at_every_elevation_across_planes() {
    let c1 = solver(Interpolation::C1Squad);
    let seed = solver(Interpolation::SeedSquad);
    let elevations = [30.0, 47.5, 60.0, 82.0, 105.0, 120.0];
    assert_eq!(plane_knot_40_speeds(&c1, &seed, &elevations, 0.8), 18);
}

#[test]
fn c1_squad_equals_seed_squad_along_elevation_at_plane_knots() {
    let c1 = solver(Interpolation::C1Squad);
    let seed = solver(Interpolation::SeedSquad);
    let mut worst: f64 = 0.0;
    let mut between: f64 = 0.0;
    for step in 0..=900 {
        let elevation = 30.0 + step as f64 * 0.1;
        for plane in [0.0, 40.0, 90.0] {
            let a = c1.evaluate_f64(elevation, plane).unwrap();
            let b = seed.evaluate_f64(elevation, plane).unwrap();
            for joint in Joint::ALL {
                let gap = angle_between(a.joint(joint), b.joint(joint));
                assert!(gap <= 1e-7, "{elevation} {plane} {joint:?}: {gap}");
                worst = worst.max(gap);
            }
        }
        for plane in [15.0, 65.0] {
            let a = c1.evaluate_f64(elevation, plane).unwrap();
            let b = seed.evaluate_f64(elevation, plane).unwrap();
            for joint in Joint::ALL {
                between = between.max(angle_between(a.joint(joint), b.joint(joint)));
            }
        }
    }
    // Between the plane knots the two differ, but only slightly (docs/conventions.md: about half a degree).
    assert!(between > 1e-4 && between.to_degrees() < 1.0, "{between}");
    println!(
        "C1 vs seed squad: at plane knots <= {worst:.1e} rad; between knots up to {:.3} deg",
        between.to_degrees()
    );
}

/// The shipped table with its first plane moved from 0° to 10° (planes 10,
/// 40 and 90: cells of 30° and 50°), so that the spacings across planes
/// differ from the planes themselves.
fn solver_with_first_plane_at_10(interpolation: Interpolation) -> Solver {
    let text = variant_table(|_, _| true, |p, e| (if p == 0.0 { 10.0 } else { p }, e));
    let options = Options {
        interpolation,
        ..Options::default()
    };
    Solver::from_table_text(&text, options).unwrap()
}

/// C1 squad weighs each side of a plane knot by its own cell's width, on
/// tables whose first plane is not 0° too: at the knot between cells of 30°
/// and 50° it keeps the speed (ratio 1) where the seed's squad, which
/// ignores the widths, changes it by their ratio (0.6).
#[test]
fn c1_squad_holds_across_planes_of_unequal_cells_from_any_first_plane() {
    let c1 = solver_with_first_plane_at_10(Interpolation::C1Squad);
    let seed = solver_with_first_plane_at_10(Interpolation::SeedSquad);
    assert_eq!(
        plane_knot_40_speeds(&c1, &seed, &[30.0, 60.0, 105.0], 0.6),
        9
    );
}
