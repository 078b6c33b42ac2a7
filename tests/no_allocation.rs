// SPDX-License-Identifier: MIT OR Apache-2.0
//! No evaluation allocates: a counting global allocator watches this thread
//! while every evaluate call of the Rust API runs (paper, arm, direction,
//! batches), for every interpolation and both sides. One test in this file,
//! so no other test thread allocates meanwhile.

use glam::{Quat, Vec3};
use shoulder_ik::axes::Axes;
use shoulder_ik::rig::{Bone, Rig, RigDescription, RigInput};
use shoulder_ik::{Interpolation, Options, OutOfRange, ShoulderPose, Side, Solver};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|count| count.set(count.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|count| count.set(count.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|count| count.get())
}

#[test]
fn evaluate_never_allocates() {
    let mut calls = 0;
    for interpolation in Interpolation::ALL {
        for side in [Side::Right, Side::Left] {
            for out_of_range in [OutOfRange::Clamp, OutOfRange::Reject] {
                let solver = Solver::new(Options {
                    interpolation,
                    side,
                    out_of_range,
                })
                .unwrap();
                let elevations: Vec<f32> = (0..64).map(|i| 30.0 + i as f32 * 1.4).collect();
                let planes: Vec<f32> = (0..64).map(|i| i as f32 * 1.4).collect();
                let humeri: Vec<Quat> = (0..64)
                    .map(|i| {
                        solver
                            .evaluate(elevations[i] as f64, planes[i] as f64)
                            .unwrap()
                    })
                    .map(|p| p.sc * p.ac * p.gh)
                    .collect();
                let mut out = vec![
                    ShoulderPose {
                        sc: Quat::IDENTITY,
                        ac: Quat::IDENTITY,
                        gh: Quat::IDENTITY
                    };
                    64
                ];
                let directions: Vec<Vec3> = humeri.iter().map(|h| *h * Vec3::NEG_Y).collect();
                let before = allocations();
                for i in 0..64 {
                    let e = elevations[i] as f64;
                    let p = planes[i] as f64;
                    std::hint::black_box(solver.evaluate(e, p).unwrap());
                    std::hint::black_box(solver.evaluate_f64(e, p).unwrap());
                    std::hint::black_box(solver.evaluate_arm(humeri[i]).unwrap());
                    let d = humeri[i] * Vec3::NEG_Y;
                    std::hint::black_box(solver.evaluate_direction(d).unwrap());
                    calls += 4;
                }
                solver
                    .evaluate_batch(&elevations, &planes, &mut out)
                    .unwrap();
                solver.evaluate_arm_batch(&humeri, &mut out).unwrap();
                solver
                    .evaluate_direction_batch(&directions, &mut out)
                    .unwrap();
                calls += 3;
                let during = allocations() - before;
                assert_eq!(
                    during, 0,
                    "{interpolation:?} {side:?} {out_of_range:?}: {during} allocations"
                );
                // Rig mode on a bind pose in ISB axes (the rig is built
                // before counting; its evaluations are counted).
                let z = if side == Side::Right { 1.0 } else { -1.0 };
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
                        clavicle: bone(Vec3::new(0.0, 0.0, 0.02 * z)),
                        scapula: None,
                        upper_arm: Bone {
                            rotation: humeri[0],
                            position: Vec3::new(-0.02, 0.01, 0.19 * z),
                        },
                        // The bind arm along a data-chain humerus, which a
                        // rejecting solver accepts too.
                        elbow: Vec3::new(-0.02, 0.01, 0.19 * z) + humeri[0] * Vec3::NEG_Y * 0.28,
                    },
                )
                .unwrap();
                let inputs: Vec<RigInput> = humeri
                    .iter()
                    .map(|&upper_arm| RigInput {
                        thorax: Quat::IDENTITY,
                        upper_arm,
                        clavicle_local: Quat::IDENTITY,
                        weight: 0.8,
                    })
                    .collect();
                let mut rig_out = vec![rig.bind_locals(); inputs.len()];
                let before_rig = allocations();
                for input in &inputs {
                    std::hint::black_box(rig.evaluate(input).unwrap());
                }
                let singles = allocations() - before_rig;
                rig.evaluate_batch(&inputs, &mut rig_out).unwrap();
                calls += inputs.len() + 1;
                assert_eq!(
                    allocations() - before_rig,
                    0,
                    "rig {interpolation:?} {side:?}: {singles} in single calls"
                );
            }
        }
    }
    println!("{calls} evaluate calls, 0 allocations");
}
