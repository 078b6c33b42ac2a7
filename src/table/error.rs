//! What can be wrong with a table, and where.

use super::{FORMAT_VERSION, MAGIC, MAX_TABLE_BYTES};
use std::fmt;

/// What is wrong with a table.
#[derive(Clone, Debug, PartialEq)]
pub enum TableErrorKind {
    /// The text is longer than [`MAX_TABLE_BYTES`].
    TooLarge {
        /// The length of the text.
        bytes: usize,
    },
    /// The text is not UTF-8.
    NotUtf8,
    /// Nothing but blank and comment lines.
    Empty,
    /// The first line is not `shoulder-ik-table,1`.
    NotATable,
    /// A format version this library does not read.
    UnsupportedVersion(String),
    /// A header line whose first field is not `unit`, `joint` or `columns`.
    UnknownDirective(String),
    /// The same header line twice (`unit`, `columns`, or a joint).
    DuplicateDirective(String),
    /// A required header line is missing before the `columns` line or the end.
    MissingDirective(&'static str),
    /// A unit other than `deg` or `rad`.
    UnknownUnit(String),
    /// A joint other than SC, AC, GH.
    UnknownJoint(String),
    /// Not an intrinsic sequence such as `Y-X'-Z''`.
    InvalidSequence(String),
    /// A line with the wrong number of fields (a ragged row, an incomplete header line).
    WrongFieldCount {
        /// The number of fields the line must have.
        expected: usize,
        /// The number it has.
        found: usize,
    },
    /// An empty column name, or the same name twice.
    InvalidColumnName(String),
    /// A column that a joint line or the format requires is absent from the `columns` line.
    MissingColumn(String),
    /// The header is complete but there are no data rows.
    NoData,
    /// A field that is not a number.
    NotANumber(String),
    /// A number that is NaN or infinite.
    NotFinite(String),
    /// A non-zero number too small for an f64 (it would silently become 0).
    Underflow(String),
    /// The same knot value twice.
    DuplicateKnot {
        /// The repeated knot (degrees).
        value: f64,
    },
    /// A knot smaller than the one before it.
    DescendingKnot {
        /// The knot before it (degrees).
        previous: f64,
        /// The smaller knot (degrees).
        value: f64,
    },
    /// A plane whose elevation differs from the first plane's at the same position.
    ElevationMismatch {
        /// The plane (degrees).
        plane: f64,
        /// The first plane's elevation at that position (degrees).
        expected: f64,
        /// This plane's (degrees).
        found: f64,
    },
    /// A plane with fewer or more rows than the first plane.
    IncompleteGrid {
        /// The plane (degrees).
        plane: f64,
        /// The first plane's number of rows.
        expected: usize,
        /// This plane's.
        found: usize,
    },
    /// Fewer than two planes of elevation.
    TooFewPlanes {
        /// The number of planes.
        found: usize,
    },
    /// An elevation outside [0, 180] degrees.
    ElevationOutOfRange {
        /// The elevation (degrees).
        value: f64,
    },
    /// Planes spanning 360 degrees or more (planes are directions around the body).
    PlaneSpanTooLarge {
        /// The span from the first plane to this one (degrees).
        span: f64,
    },
    /// Fewer than two elevations.
    TooFewElevations {
        /// The number of elevations per plane.
        found: usize,
    },
    /// More nodes (planes × elevations) than [`MAX_TABLE_NODES`](super::MAX_TABLE_NODES): building a
    /// solver on the table would take too long.
    TooManyNodes {
        /// The limit.
        limit: usize,
    },
}

impl fmt::Display for TableErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use TableErrorKind::*;
        match self {
            TooLarge { bytes } => write!(
                f,
                "the table is {bytes} bytes; at most {MAX_TABLE_BYTES} are accepted"
            ),
            NotUtf8 => write!(f, "the text is not valid UTF-8"),
            Empty => write!(f, "the table is empty"),
            NotATable => write!(f, "expected the first line `{MAGIC},{FORMAT_VERSION}`"),
            UnsupportedVersion(v) => write!(
                f,
                "format version `{v}` is not supported (this library reads version {FORMAT_VERSION})"
            ),
            UnknownDirective(d) => write!(
                f,
                "unknown header line `{d}` (expected `unit`, `joint` or `columns`)"
            ),
            DuplicateDirective(d) => write!(f, "`{d}` is declared twice"),
            MissingDirective(d) => write!(f, "missing header line `{d}`"),
            UnknownUnit(u) => write!(f, "unknown unit `{u}` (expected `deg` or `rad`)"),
            UnknownJoint(j) => write!(f, "unknown joint `{j}` (expected SC, AC or GH)"),
            InvalidSequence(s) => write!(
                f,
                "`{s}` is not an intrinsic Euler sequence such as Y-X'-Z''"
            ),
            WrongFieldCount { expected, found } => {
                write!(f, "expected {expected} fields, found {found}")
            }
            InvalidColumnName(name) => write!(f, "column name `{name}` is empty or repeated"),
            MissingColumn(name) => write!(f, "column `{name}` is missing from the `columns` line"),
            NoData => write!(f, "the table has a header but no data rows"),
            NotANumber(text) => write!(f, "`{text}` is not a number"),
            NotFinite(text) => write!(f, "`{text}` is not a finite number"),
            Underflow(text) => write!(
                f,
                "`{text}` is too small for a 64-bit float and would read as 0; write 0 if 0 is meant"
            ),
            DuplicateKnot { value } => write!(f, "knot {value} appears twice"),
            DescendingKnot { previous, value } => write!(
                f,
                "knot {value} follows {previous}: knots must ascend strictly"
            ),
            ElevationMismatch {
                plane,
                expected,
                found,
            } => write!(
                f,
                "plane {plane} has elevation {found} where the first plane has {expected}"
            ),
            IncompleteGrid {
                plane,
                expected,
                found,
            } => write!(
                f,
                "plane {plane} has {found} elevation rows, the first plane has {expected}"
            ),
            TooFewPlanes { found } => {
                write!(f, "{found} plane(s) of elevation; at least 2 are needed")
            }
            ElevationOutOfRange { value } => {
                write!(f, "elevation {value} is outside 0..=180 degrees")
            }
            PlaneSpanTooLarge { span } => write!(
                f,
                "the planes span {span} degrees; they must span less than 360"
            ),
            TooFewElevations { found } => {
                write!(f, "{found} elevation(s) per plane; at least 2 are needed")
            }
            TooManyNodes { limit } => write!(
                f,
                "the table has more than {limit} nodes (planes x elevations), the most a solver is built on"
            ),
        }
    }
}

/// A rejected table: where (1-based line, and 1-based field when there is one) and what.
#[derive(Clone, Debug, PartialEq)]
pub struct TableError {
    /// The line (1-based), counting every line of the text.
    pub line: usize,
    /// The field (1-based, counted on that line), when the problem has one.
    pub column: Option<usize>,
    /// What is wrong.
    pub kind: TableErrorKind,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.column {
            Some(column) => write!(f, "line {}, column {}: {}", self.line, column, self.kind),
            None => write!(f, "line {}: {}", self.line, self.kind),
        }
    }
}

impl std::error::Error for TableError {}
