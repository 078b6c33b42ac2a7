// SPDX-License-Identifier: MIT OR Apache-2.0
//! Criterion benchmarks of the Rust API: paper mode (single, batch), arm mode
//! and rig mode beside it, building a solver, parsing.
//! `cargo bench --bench evaluate`; the README's Performance table quotes them.

use criterion::measurement::WallTime;
use criterion::{
    black_box, criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput,
};
use glam::{Quat, Vec3};
use shoulder_ik::axes::Axes;
use shoulder_ik::rig::{Bone, Rig, RigDescription, RigInput};
use shoulder_ik::{Interpolation, Options, Solver};

/// Inputs spread over the table (and a little outside), fixed for repeatability.
fn inputs(count: usize) -> Vec<(f32, f32)> {
    let mut state = 0x2545_f491u32;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        state as f32 / u32::MAX as f32
    };
    (0..count)
        .map(|_| (25.0 + 100.0 * next(), -5.0 + 100.0 * next()))
        .collect()
}

/// Paper mode's single calls and batch over `points`, as `{prefix}single`
/// and `{prefix}batch` in `group`: the paper group's rows, and the arm
/// group's yardstick in the same run.
fn paper_single_and_batch(
    group: &mut BenchmarkGroup<'_, WallTime>,
    solver: &Solver,
    points: &[(f32, f32)],
    prefix: &str,
) {
    group.bench_function(format!("{prefix}single"), |b| {
        b.iter(|| {
            for &(elevation, plane) in points {
                black_box(
                    solver
                        .evaluate(black_box(elevation as f64), plane as f64)
                        .unwrap(),
                );
            }
        })
    });
    let elevations: Vec<f32> = points.iter().map(|p| p.0).collect();
    let planes: Vec<f32> = points.iter().map(|p| p.1).collect();
    let mut out = vec![solver.evaluate(60.0, 30.0).unwrap(); points.len()];
    group.bench_function(format!("{prefix}batch"), |b| {
        b.iter(|| {
            solver
                .evaluate_batch(black_box(&elevations), black_box(&planes), &mut out)
                .unwrap();
        })
    });
}

fn paper(c: &mut Criterion) {
    let points = inputs(1024);
    for (name, interpolation) in [
        ("seed_squad", Interpolation::SeedSquad),
        ("slerp", Interpolation::Slerp),
        ("c1_squad", Interpolation::C1Squad),
    ] {
        let solver = Solver::new(Options {
            interpolation,
            ..Options::default()
        })
        .unwrap();
        let mut group = c.benchmark_group(format!("paper_{name}"));
        group.throughput(Throughput::Elements(points.len() as u64));
        paper_single_and_batch(&mut group, &solver, &points, "");
        group.bench_function("exact_f64", |b| {
            b.iter(|| {
                for &(elevation, plane) in &points {
                    black_box(
                        solver
                            .evaluate_f64(black_box(elevation as f64), plane as f64)
                            .unwrap(),
                    );
                }
            })
        });
        group.finish();
    }
}

/// Arm mode beside paper mode in one run, on four sets of 1,024 humeri: the
/// data chain's own (inside the table), every direction (a Fibonacci sphere
/// with a spread of axial rotations, mostly in the extension), hanging arms
/// (elevation 5–25°, every plane: the commonest pose in animation) and
/// overhead arms (elevation 125–175°); then rig mode on the same humeri.
fn arm(c: &mut Criterion) {
    let solver = Solver::new(Options::default()).unwrap();
    let points = inputs(1024);
    let data_chain: Vec<Quat> = points
        .iter()
        .map(|&(e, p)| {
            let pose = solver
                .evaluate_f64(
                    f64::from(e).clamp(30.0, 120.0),
                    f64::from(p).clamp(0.0, 90.0),
                )
                .unwrap();
            pose.humerus_in_thorax().as_quat()
        })
        .collect();
    let golden = std::f32::consts::PI * (3.0 - 5f32.sqrt());
    let directions: Vec<Vec3> = (0..1024)
        .map(|i| {
            let y = 1.0 - 2.0 * (i as f32 + 0.5) / 1024.0;
            let radius = (1.0 - y * y).sqrt();
            let angle = golden * i as f32;
            Vec3::new(radius * angle.cos(), y, radius * angle.sin())
        })
        .collect();
    let sphere: Vec<Quat> = directions
        .iter()
        .enumerate()
        .map(|(i, d)| {
            Quat::from_rotation_arc(Vec3::NEG_Y, *d) * Quat::from_rotation_y((i as f32 * 2.4).sin())
        })
        .collect();
    let band = |low: f32, high: f32| -> Vec<Quat> {
        points
            .iter()
            .map(|&(e, p)| {
                let (e, p) = (
                    (low + (e - 25.0) / 100.0 * (high - low)).to_radians(),
                    (p * 3.6).to_radians(),
                );
                let d = Vec3::new(e.sin() * p.sin(), -e.cos(), e.sin() * p.cos());
                Quat::from_rotation_arc(Vec3::NEG_Y, d)
            })
            .collect()
    };
    let hanging = band(5.0, 25.0);
    let overhead = band(125.0, 175.0);
    let mut group = c.benchmark_group("arm");
    group.throughput(Throughput::Elements(1024));
    paper_single_and_batch(&mut group, &solver, &points, "paper_");
    let mut out = vec![solver.evaluate(60.0, 30.0).unwrap(); points.len()];
    let sets = [
        ("data_chain", &data_chain),
        ("sphere", &sphere),
        ("hanging", &hanging),
        ("overhead", &overhead),
    ];
    for (name, humeri) in sets {
        group.bench_function(format!("evaluate_arm_{name}"), |b| {
            b.iter(|| {
                for &h in humeri {
                    black_box(solver.evaluate_arm(black_box(h)).unwrap());
                }
            })
        });
        group.bench_function(format!("evaluate_arm_batch_{name}"), |b| {
            b.iter(|| {
                solver
                    .evaluate_arm_batch(black_box(humeri), &mut out)
                    .unwrap()
            })
        });
    }
    group.bench_function("evaluate_direction_sphere", |b| {
        b.iter(|| {
            for &d in &directions {
                black_box(solver.evaluate_direction(black_box(d)).unwrap());
            }
        })
    });
    group.bench_function("evaluate_direction_batch_sphere", |b| {
        b.iter(|| {
            solver
                .evaluate_direction_batch(black_box(&directions), &mut out)
                .unwrap()
        })
    });
    // Rig mode: an ISB-axes rig whose upper arm bone is the humerus frame,
    // so the same humeri drive it; weight 1 and a blend.
    let bone = |position: Vec3| Bone {
        rotation: Quat::IDENTITY,
        position,
    };
    let rig = Rig::new(
        &solver,
        &RigDescription {
            axes: Axes::Isb,
            up: None,
            forward: None,
            thorax: bone(Vec3::ZERO),
            clavicle: bone(Vec3::new(0.02, 0.0, 0.025)),
            scapula: None,
            upper_arm: bone(Vec3::new(-0.02, 0.01, 0.19)),
            elbow: Vec3::new(-0.02, -0.28, 0.19),
        },
    )
    .unwrap();
    for (name, humeri) in sets {
        for weight in [1.0, 0.5] {
            let frames: Vec<RigInput> = humeri
                .iter()
                .map(|&upper_arm| RigInput {
                    thorax: Quat::IDENTITY,
                    upper_arm,
                    clavicle_local: Quat::IDENTITY,
                    weight,
                })
                .collect();
            group.bench_function(format!("rig_weight_{weight}_{name}"), |b| {
                b.iter(|| {
                    for frame in &frames {
                        black_box(rig.evaluate(black_box(frame)).unwrap());
                    }
                })
            });
        }
    }
    group.finish();
}

#[path = "synthetic_table.rs"]
mod synthetic_table;

fn build(c: &mut Criterion) {
    // At the node limit (22 x 22 = 484 of 512 nodes), smooth and rough.
    let mut group = c.benchmark_group("solver_new_at_the_node_limit");
    group.sample_size(10);
    for rough in [false, true] {
        let text = synthetic_table::table(22, 22, rough);
        group.bench_function(if rough { "rough" } else { "smooth" }, |b| {
            b.iter(|| Solver::from_table_text(black_box(&text), Options::default()).unwrap())
        });
    }
    group.finish();
    c.bench_function("solver_new", |b| {
        b.iter(|| black_box(Solver::new(Options::default()).unwrap()))
    });
}

/// A valid table of 2 planes and `rows_per_plane` elevations, each row with
/// `extra` columns besides the eleven the solver reads (information columns
/// such as ST angles, which make a table long without more nodes).
fn table_text(rows_per_plane: usize, extra: usize) -> String {
    let mut text = String::from(
        "shoulder-ik-table,1\nunit,deg\njoint,SC,Y-X'-Z'',a,b,c\njoint,AC,Y-X'-Z'',d,e,f\n\
         joint,GH,X-Z'-Y'',g,h,i\ncolumns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i",
    );
    for column in 0..extra {
        text.push_str(&format!(",extra{column}"));
    }
    text.push('\n');
    let extra_fields = ",12.25".repeat(extra);
    for plane in [0, 90] {
        for row in 0..rows_per_plane {
            let elevation = 180.0 * row as f64 / rows_per_plane as f64;
            text.push_str(&format!(
                "{plane},{elevation:.6},-30.5,-15.2,8.1,60.3,-12.4,4.4,-40.2,10.5,-55.1{extra_fields}\n"
            ));
        }
    }
    text
}

/// Parsing is linear in the text: long tables (many rows with information
/// columns, up to the node limit's 512 rows) and long `columns` lines (many
/// names, whose duplicate check is one hash-map pass; up to 14 MB, within
/// `MAX_TABLE_BYTES`). Every text here must parse: the test command runs
/// each benchmark once.
fn parse(c: &mut Criterion) {
    let mut group = c.benchmark_group("parse");
    for (rows, extra) in [(64, 20), (256, 20), (256, 200)] {
        let text = table_text(rows, extra);
        group.throughput(Throughput::Bytes(text.len() as u64));
        group.bench_function(format!("{}_rows_{extra}_extra_columns", 2 * rows), |b| {
            b.iter(|| black_box(shoulder_ik::MotionTable::parse(black_box(&text)).unwrap()))
        });
    }
    for names in [10_000, 100_000, 400_000] {
        let text = table_text(2, names);
        group.throughput(Throughput::Bytes(text.len() as u64));
        group.bench_function(format!("columns_line_{names}_names"), |b| {
            b.iter(|| black_box(shoulder_ik::MotionTable::parse(black_box(&text)).unwrap()))
        });
    }
    group.finish();
}

criterion_group!(benches, paper, arm, build, parse);
criterion_main!(benches);
