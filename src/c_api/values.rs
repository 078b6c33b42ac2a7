// SPDX-License-Identifier: MIT OR Apache-2.0
//! The C values of the API's enumerations, in one place.
//!
//! cbindgen cannot expand macros, so each constant is written out once below
//! for the header; every conversion, check and error message of the boundary
//! reads the tables of this file, never the numbers, and the tests at the end
//! hold the tables to the Rust enums they name.

use crate::axes::Axes;
use crate::interpolation::Interpolation;
use crate::solver::{OutOfRange, Side};

/// Major version of the library. Equal to the major version in Cargo.toml.
pub const SIK_VERSION_MAJOR: u32 = 0;
/// Minor version of the library. Equal to the minor version in Cargo.toml.
pub const SIK_VERSION_MINOR: u32 = 2;
/// Patch version of the library. Equal to the patch version in Cargo.toml.
pub const SIK_VERSION_PATCH: u32 = 1;

/// `SikOptions.interpolation`: Shoemake's squad with the seed paper's controls (the default).
pub const SIK_INTERPOLATION_SEED_SQUAD: u32 = 0;
/// `SikOptions.interpolation`: slerp along elevation and across planes (kinks at the knots).
pub const SIK_INTERPOLATION_SLERP: u32 = 1;
/// `SikOptions.interpolation`: squad with controls from the real knot spacing, C1 on uneven knots.
pub const SIK_INTERPOLATION_C1_SQUAD: u32 = 2;
/// `SikOptions.side`: the right shoulder, as measured (the default).
pub const SIK_SIDE_RIGHT: u32 = 0;
/// `SikOptions.side`: the left shoulder, the mirror image across the sagittal plane.
pub const SIK_SIDE_LEFT: u32 = 1;
/// `SikOptions.out_of_range`: inputs outside the table are clamped to it (the default).
pub const SIK_OUT_OF_RANGE_CLAMP: u32 = 0;
/// `SikOptions.out_of_range`: inputs outside the table fail with `SIK_ERROR_OUT_OF_RANGE`.
pub const SIK_OUT_OF_RANGE_REJECT: u32 = 1;

/// Axes `ISB`: x anterior, y superior, z right (right-handed): the library's own.
pub const SIK_AXES_ISB: u32 = 0;
/// Axes of Unity: x right, y up, z forward (left-handed).
pub const SIK_AXES_UNITY: u32 = 1;
/// Axes of Unreal: x forward, y right, z up (left-handed).
pub const SIK_AXES_UNREAL: u32 = 2;
/// Axes of glTF (and Blender's glTF export): x left, y up, z forward (right-handed).
pub const SIK_AXES_GLTF: u32 = 3;

/// One C value of an enumeration: the number, the Rust value it stands for,
/// and the words that error messages use for it.
pub(crate) struct CValue<T: 'static> {
    pub(crate) value: u32,
    pub(crate) meaning: T,
    pub(crate) words: &'static str,
}

/// The values of one enumeration, in ascending order of their numbers.
pub(crate) type ValueTable<T> = &'static [CValue<T>];

/// `SikOptions.interpolation`.
pub(crate) const INTERPOLATIONS: ValueTable<Interpolation> = &[
    CValue {
        value: SIK_INTERPOLATION_SEED_SQUAD,
        meaning: Interpolation::SeedSquad,
        words: "seed squad",
    },
    CValue {
        value: SIK_INTERPOLATION_SLERP,
        meaning: Interpolation::Slerp,
        words: "slerp",
    },
    CValue {
        value: SIK_INTERPOLATION_C1_SQUAD,
        meaning: Interpolation::C1Squad,
        words: "C1 squad",
    },
];

/// `SikOptions.side`.
pub(crate) const SIDES: ValueTable<Side> = &[
    CValue {
        value: SIK_SIDE_RIGHT,
        meaning: Side::Right,
        words: "right",
    },
    CValue {
        value: SIK_SIDE_LEFT,
        meaning: Side::Left,
        words: "left",
    },
];

/// `SikOptions.out_of_range`.
pub(crate) const OUT_OF_RANGE: ValueTable<OutOfRange> = &[
    CValue {
        value: SIK_OUT_OF_RANGE_CLAMP,
        meaning: OutOfRange::Clamp,
        words: "clamp",
    },
    CValue {
        value: SIK_OUT_OF_RANGE_REJECT,
        meaning: OutOfRange::Reject,
        words: "reject",
    },
];

/// Every `axes` argument and field.
pub(crate) const AXES: ValueTable<Axes> = &[
    CValue {
        value: SIK_AXES_ISB,
        meaning: Axes::Isb,
        words: "ISB",
    },
    CValue {
        value: SIK_AXES_UNITY,
        meaning: Axes::Unity,
        words: "Unity",
    },
    CValue {
        value: SIK_AXES_UNREAL,
        meaning: Axes::Unreal,
        words: "Unreal",
    },
    CValue {
        value: SIK_AXES_GLTF,
        meaning: Axes::Gltf,
        words: "glTF",
    },
];

/// The Rust value of a C value, if the table has it.
pub(crate) fn decode<T: Copy>(table: ValueTable<T>, value: u32) -> Option<T> {
    table
        .iter()
        .find(|entry| entry.value == value)
        .map(|entry| entry.meaning)
}

/// The C value of a Rust value (every Rust value has one: tested).
pub(crate) fn encode<T: Copy + PartialEq>(table: ValueTable<T>, meaning: T) -> u32 {
    table
        .iter()
        .find(|entry| entry.meaning == meaning)
        .map_or(u32::MAX, |entry| entry.value)
}

/// The allowed values for an error message: "0 (clamp), 1 (reject)".
pub(crate) fn allowed<T>(table: ValueTable<T>) -> String {
    table
        .iter()
        .map(|entry| format!("{} ({})", entry.value, entry.words))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Numbers 0, 1, 2, … in order, each Rust value exactly once, every Rust value present.
    fn check<T: Copy + PartialEq + std::fmt::Debug>(table: ValueTable<T>, all: &[T]) {
        assert_eq!(table.len(), all.len());
        for (index, entry) in table.iter().enumerate() {
            assert_eq!(entry.value, index as u32);
            assert_eq!(decode(table, entry.value), Some(entry.meaning));
        }
        for &meaning in all {
            assert_eq!(
                table.iter().filter(|e| e.meaning == meaning).count(),
                1,
                "{meaning:?}"
            );
            assert_eq!(decode(table, encode(table, meaning)), Some(meaning));
        }
        assert_eq!(decode(table, table.len() as u32), None);
    }

    #[test]
    fn every_table_covers_its_enum_once() {
        check(INTERPOLATIONS, &Interpolation::ALL);
        check(SIDES, &[Side::Right, Side::Left]);
        check(OUT_OF_RANGE, &[OutOfRange::Clamp, OutOfRange::Reject]);
        check(AXES, &Axes::ALL);
        assert_eq!(allowed(SIDES), "0 (right), 1 (left)");
    }

    #[test]
    fn version_constants_follow_cargo_toml() {
        assert_eq!(
            SIK_VERSION_MAJOR.to_string(),
            env!("CARGO_PKG_VERSION_MAJOR")
        );
        assert_eq!(
            SIK_VERSION_MINOR.to_string(),
            env!("CARGO_PKG_VERSION_MINOR")
        );
        assert_eq!(
            SIK_VERSION_PATCH.to_string(),
            env!("CARGO_PKG_VERSION_PATCH")
        );
    }
}
