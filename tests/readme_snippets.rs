// SPDX-License-Identifier: MIT OR Apache-2.0
//! The README's Rust snippets, compiled and run. Each one stands below this
//! file's `// snippet: NAME` line, indented as a function body, up to the
//! next `// end of snippet` line; `the_readme_shows_these_snippets` checks that
//! the block below the README's `<!-- snippet: NAME -->` line is exactly that
//! text, so the README cannot drift from code that builds. (The C, C++, C#,
//! Python, Blender and Unreal snippets are run by their suites under ctest,
//! from the same markers.)

use shoulder_ik::{Error, HUMERUS_AXIS};

const README: &str = include_str!("../README.md");
const THIS_FILE: &str = include_str!("readme_snippets.rs");

/// "Rust API": a solver, paper mode at (90°, 40°), the humerus of the chain.
#[rustfmt::skip] // the README's layout, comments aligned
fn rust_solver() -> Result<(shoulder_ik::Solver, glam::Quat), Error> {
    // snippet: rust_solver
    use shoulder_ik::{Interpolation, Options, OutOfRange, Side, Solver};

    let solver = Solver::new(Options {
        interpolation: Interpolation::SeedSquad, // or Slerp, C1Squad
        side: Side::Right,                       // or Left
        out_of_range: OutOfRange::Clamp,         // or Reject
    })?;
    let pose = solver.evaluate(90.0, 40.0)?;     // elevation, plane in degrees
    let humerus_in_thorax = pose.sc * pose.ac * pose.gh;
    // end of snippet
    Ok((solver, humerus_in_thorax))
}

#[test]
fn the_rust_api_snippet_runs() {
    let (solver, humerus) = rust_solver().expect("the README's solver and pose");
    // The README's printed pose (`pose 90 40`): the chain's ISB angles.
    let [plane_deg, elevation_deg, _axial_deg] =
        shoulder_ik::humerothoracic_deg(humerus.as_dquat());
    assert!((elevation_deg - 90.87).abs() < 0.01, "{elevation_deg}");
    assert!((plane_deg - 41.04).abs() < 0.01, "{plane_deg}");
    assert_eq!(solver.options().side, shoulder_ik::Side::Right);
}

#[test]
#[rustfmt::skip] // the README's layout, comments aligned
#[allow(unused_variables)] // the README's first `pose`, shadowed by its second
fn the_arm_mode_snippet_runs() {
    let (solver, humerus_in_thorax) = rust_solver().expect("the README's solver and pose");
    let direction = (|| -> Result<_, Error> {
        // snippet: rust_arm_mode
        let pose = solver.evaluate_arm(humerus_in_thorax)?;         // full orientation (glam::Quat)
        let pose = solver.evaluate_direction(glam::Vec3::new(0.6, -0.2, 0.77))?; // GH→elbow direction only
        // end of snippet
        Ok(pose)
    })()
    .expect("the README's arm-mode calls");
    // Direction mode's humerus points where asked (the humerus's long axis,
    // GH to elbow, in the thorax).
    let chain = (direction.sc * direction.ac * direction.gh).as_dquat();
    let pointing = chain * HUMERUS_AXIS;
    let wanted = glam::DVec3::new(0.6, -0.2, 0.77).normalize();
    assert!(pointing.angle_between(wanted) < 1e-5, "{pointing}");
}

/// The body of the fenced block right below `<!-- snippet: NAME -->` in the
/// README (LF or CRLF line ends).
fn readme_block(name: &str) -> String {
    let marker = format!("<!-- snippet: {name} -->");
    let text = README.replace("\r\n", "\n");
    let after = text
        .split_once(&marker)
        .unwrap_or_else(|| panic!("README: no snippet marker '{name}'"))
        .1;
    let after = after
        .strip_prefix('\n')
        .expect("a line end after the marker");
    let body = after.strip_prefix("```rust\n").unwrap_or_else(|| {
        panic!("README: snippet '{name}' is not a rust block right below its marker")
    });
    let end = body
        .find("\n```")
        .unwrap_or_else(|| panic!("README: snippet '{name}' not closed"));
    body[..=end].to_string()
}

/// The lines of this file between `// snippet: NAME` and `// end of snippet`,
/// their function-body indentation removed.
fn compiled_block(name: &str) -> String {
    let text = THIS_FILE.replace("\r\n", "\n");
    let start = format!("// snippet: {name}\n");
    let at = text
        .find(&start)
        .unwrap_or_else(|| panic!("no compiled snippet '{name}'"))
        + start.len();
    let rest = &text[at..];
    let end = rest
        .find("// end of snippet")
        .expect("the snippet's end line");
    let indent = rest
        .lines()
        .next()
        .map_or(0, |line| line.len() - line.trim_start().len());
    rest[..end]
        .trim_end_matches(' ')
        .lines()
        .map(|line| {
            if line.trim().is_empty() {
                ""
            } else {
                &line[indent..]
            }
        })
        .map(|line| format!("{line}\n"))
        .collect()
}

#[test]
fn the_readme_shows_these_snippets() {
    for name in ["rust_solver", "rust_arm_mode"] {
        assert_eq!(
            readme_block(name),
            compiled_block(name),
            "README snippet '{name}' differs from the code compiled here"
        );
    }
}
