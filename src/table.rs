// SPDX-License-Identifier: MIT OR Apache-2.0
//! The motion table: measured joint angles on a grid of (plane of elevation,
//! humerothoracic elevation), its text format, and the validator that reads it.
//!
//! The format is described for users in `data/README.md`. In short: UTF-8
//! text, comma-separated fields, `#` comment lines and blank lines ignored; a
//! header of `shoulder-ik-table,1`, `unit,deg|rad`, one `joint,NAME,SEQUENCE,c1,c2,c3`
//! line for each of SC, AC and GH, and a `columns,...` line naming every field
//! of the data rows; then one row per (plane, elevation), grouped by plane in
//! ascending order, elevations ascending within each plane, the same
//! elevations in every plane.
//!
//! Parsing never panics: every problem is a [`TableError`] naming the line,
//! the column (1-based field number) when there is one, and what is wrong.

use crate::rotation::EulerSequence;
use glam::DQuat;
use std::collections::HashMap;
use std::fmt;

/// The table shipped with the library (Ludewig et al. 2009), embedded at compile time.
pub const EMBEDDED_TABLE: &str = include_str!("../data/ludewig2009.csv");

/// The first line of every table, with the format version this library reads.
const MAGIC: &str = "shoulder-ik-table";
const FORMAT_VERSION: &str = "1";
const PLANE_COLUMN: &str = "plane_deg";
/// The largest table text accepted, in bytes (16 MiB: about 100,000 rows,
/// far more than any measured table). Larger inputs are rejected before they
/// are read, so a wrong length or a stray file cannot make the parser work
/// for long or hold much memory.
pub const MAX_TABLE_BYTES: usize = 16 << 20;
const ELEVATION_COLUMN: &str = "elevation_deg";
/// The most nodes (planes × elevations) a table may have. A solver's build
/// time and memory grow with the number of nodes (README, "Limits": arm
/// mode bakes a fit per table cell); this keeps building any accepted table
/// within about a second and a few MiB. The shipped table has 57.
pub const MAX_TABLE_NODES: usize = 512;
/// Quoted input in error messages is cut to this many characters.
const QUOTE_CHARS: usize = 80;

/// The three joints of the shoulder chain, in chain order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Joint {
    /// Sternoclavicular: clavicle in thorax.
    Sc,
    /// Acromioclavicular: scapula in clavicle.
    Ac,
    /// Glenohumeral: humerus in scapula.
    Gh,
}

impl Joint {
    /// SC, AC, GH: the order of the chain and of every per-joint array.
    pub const ALL: [Joint; 3] = [Joint::Sc, Joint::Ac, Joint::Gh];

    /// Position in [`Joint::ALL`].
    pub fn index(self) -> usize {
        match self {
            Joint::Sc => 0,
            Joint::Ac => 1,
            Joint::Gh => 2,
        }
    }

    /// The name used in table files: `SC`, `AC` or `GH`.
    pub fn name(self) -> &'static str {
        match self {
            Joint::Sc => "SC",
            Joint::Ac => "AC",
            Joint::Gh => "GH",
        }
    }

    fn from_name(name: &str) -> Option<Joint> {
        Joint::ALL.into_iter().find(|joint| joint.name() == name)
    }
}

/// Unit of the joint angles in a table (the knots are always degrees).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum AngleUnit {
    Degrees,
    Radians,
}

impl AngleUnit {
    fn to_radians(self, value: f64) -> f64 {
        match self {
            AngleUnit::Degrees => value.to_radians(),
            AngleUnit::Radians => value,
        }
    }
}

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
    /// More nodes (planes × elevations) than [`MAX_TABLE_NODES`]: building a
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

/// A validated table: a complete grid of joint angles over strictly
/// ascending planes (at least 2) and elevations (at least 2).
#[derive(Clone, Debug, PartialEq)]
pub struct MotionTable {
    planes_deg: Vec<f64>,
    elevations_deg: Vec<f64>,
    sequences: [EulerSequence; 3],
    /// Joint angles in radians, plane-major: `[plane * elevations + elevation][joint][angle]`.
    angles_rad: Vec<[[f64; 3]; 3]>,
}

impl MotionTable {
    /// The shipped table (Ludewig et al. 2009): planes 0, 40, 90; elevations 30..=120 by 5.
    pub fn embedded() -> Result<MotionTable, TableError> {
        MotionTable::parse(EMBEDDED_TABLE)
    }

    /// Reads a table from bytes that should be UTF-8 text.
    pub fn parse_bytes(bytes: &[u8]) -> Result<MotionTable, TableError> {
        check_size(bytes.len())?;
        match std::str::from_utf8(bytes) {
            Ok(text) => MotionTable::parse(text),
            Err(error) => Err(TableError {
                line: 1 + bytes[..error.valid_up_to()]
                    .iter()
                    .filter(|&&b| b == b'\n')
                    .count(),
                column: None,
                kind: TableErrorKind::NotUtf8,
            }),
        }
    }

    /// Reads and validates a table in the shoulder-ik format.
    pub fn parse(text: &str) -> Result<MotionTable, TableError> {
        check_size(text.len())?;
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(index, line)| (index + 1, line.trim()))
            .filter(|(_, line)| !line.is_empty() && !line.starts_with('#'));
        let last_line = text.lines().count().max(1);
        let header = Header::parse(&mut lines, last_line)?;
        let mut grid = GridBuilder::default();
        for (line, content) in lines {
            let fields: Vec<&str> = content.split(',').map(str::trim).collect();
            if fields.len() != header.column_count {
                return Err(TableError {
                    line,
                    column: None,
                    kind: TableErrorKind::WrongFieldCount {
                        expected: header.column_count,
                        found: fields.len(),
                    },
                });
            }
            // Every field must be a number, also the columns that no joint uses
            // (extra information such as ST angles), so that a shifted column
            // cannot go unnoticed.
            let values = fields
                .iter()
                .enumerate()
                .map(|(column, field)| parse_number(field, line, column + 1))
                .collect::<Result<Vec<f64>, TableError>>()?;
            let plane = values[header.plane_column];
            let elevation = values[header.elevation_column];
            let angles = header
                .joint_columns
                .map(|columns| columns.map(|column| header.unit.to_radians(values[column])));
            grid.push(line, &header, plane, elevation, angles)?;
        }
        grid.finish(last_line, header)
    }

    /// Heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        (self.planes_deg.capacity() + self.elevations_deg.capacity()) * 8
            + self.angles_rad.capacity() * std::mem::size_of::<[[f64; 3]; 3]>()
    }

    /// The plane-of-elevation knots in degrees, strictly ascending.
    pub fn planes_deg(&self) -> &[f64] {
        &self.planes_deg
    }

    /// The humerothoracic elevation knots in degrees, strictly ascending.
    pub fn elevations_deg(&self) -> &[f64] {
        &self.elevations_deg
    }

    /// The intrinsic Euler sequence in which the table gives `joint`'s angles.
    pub fn sequence(&self, joint: Joint) -> EulerSequence {
        self.sequences[joint.index()]
    }

    /// The three angles (radians, in the table's sequence) of `joint` at a node.
    pub fn angles_rad(&self, plane_index: usize, elevation_index: usize, joint: Joint) -> [f64; 3] {
        self.angles_rad[plane_index * self.elevations_deg.len() + elevation_index][joint.index()]
    }

    /// The rotation of `joint` at a node, converted in f64 from the stored angles.
    pub fn rotation(&self, plane_index: usize, elevation_index: usize, joint: Joint) -> DQuat {
        self.sequence(joint)
            .to_quat(self.angles_rad(plane_index, elevation_index, joint))
    }
}

fn check_size(bytes: usize) -> Result<(), TableError> {
    if bytes > MAX_TABLE_BYTES {
        return Err(TableError {
            line: 1,
            column: None,
            kind: TableErrorKind::TooLarge { bytes },
        });
    }
    Ok(())
}

fn parse_number(field: &str, line: usize, column: usize) -> Result<f64, TableError> {
    let error = |kind| TableError {
        line,
        column: Some(column),
        kind,
    };
    match field.parse::<f64>() {
        Ok(value) if value == 0.0 && mantissa_is_nonzero(field) => {
            Err(error(TableErrorKind::Underflow(quote(field))))
        }
        Ok(value) if value.is_finite() => Ok(value),
        Ok(_) => Err(error(TableErrorKind::NotFinite(quote(field)))),
        Err(_) => Err(error(TableErrorKind::NotANumber(quote(field)))),
    }
}

/// Whether a number's digits before any exponent include a non-zero one
/// (so that a value of 0 means it underflowed).
fn mantissa_is_nonzero(field: &str) -> bool {
    field
        .split(['e', 'E'])
        .next()
        .is_some_and(|mantissa| mantissa.bytes().any(|b| (b'1'..=b'9').contains(&b)))
}

/// Input quoted in a message, cut to [`QUOTE_CHARS`] characters.
fn quote(text: &str) -> String {
    match text.char_indices().nth(QUOTE_CHARS) {
        Some((end, _)) => format!("{}…", &text[..end]),
        None => text.to_string(),
    }
}

/// What the header says about the data rows.
struct Header {
    unit: AngleUnit,
    sequences: [EulerSequence; 3],
    column_count: usize,
    plane_column: usize,
    elevation_column: usize,
    /// For each joint, the field index of each of its three angles.
    joint_columns: [[usize; 3]; 3],
}

impl Header {
    /// Reads the header lines up to and including `columns`.
    fn parse<'a>(
        lines: &mut impl Iterator<Item = (usize, &'a str)>,
        last_line: usize,
    ) -> Result<Header, TableError> {
        let error = |line, column, kind| TableError { line, column, kind };
        let Some((line, first)) = lines.next() else {
            return Err(error(last_line, None, TableErrorKind::Empty));
        };
        let fields: Vec<&str> = first.split(',').map(str::trim).collect();
        if fields[0] != MAGIC {
            return Err(error(line, Some(1), TableErrorKind::NotATable));
        }
        if fields.len() != 2 {
            return Err(error(
                line,
                None,
                TableErrorKind::WrongFieldCount {
                    expected: 2,
                    found: fields.len(),
                },
            ));
        }
        if fields[1] != FORMAT_VERSION {
            return Err(error(
                line,
                Some(2),
                TableErrorKind::UnsupportedVersion(quote(fields[1])),
            ));
        }

        let mut unit = None;
        let mut joints: [Option<(EulerSequence, [String; 3])>; 3] = [None, None, None];
        for (line, content) in lines.by_ref() {
            let fields: Vec<&str> = content.split(',').map(str::trim).collect();
            let expect_fields = |expected: usize| {
                if fields.len() == expected {
                    Ok(())
                } else {
                    Err(error(
                        line,
                        None,
                        TableErrorKind::WrongFieldCount {
                            expected,
                            found: fields.len(),
                        },
                    ))
                }
            };
            match fields[0] {
                "unit" => {
                    expect_fields(2)?;
                    if unit.is_some() {
                        return Err(error(
                            line,
                            Some(1),
                            TableErrorKind::DuplicateDirective("unit".into()),
                        ));
                    }
                    unit = Some(match fields[1] {
                        "deg" => AngleUnit::Degrees,
                        "rad" => AngleUnit::Radians,
                        other => {
                            return Err(error(
                                line,
                                Some(2),
                                TableErrorKind::UnknownUnit(quote(other)),
                            ))
                        }
                    });
                }
                "joint" => {
                    expect_fields(6)?;
                    let joint = Joint::from_name(fields[1]).ok_or_else(|| {
                        error(
                            line,
                            Some(2),
                            TableErrorKind::UnknownJoint(quote(fields[1])),
                        )
                    })?;
                    let sequence = EulerSequence::parse(fields[2]).ok_or_else(|| {
                        error(
                            line,
                            Some(3),
                            TableErrorKind::InvalidSequence(quote(fields[2])),
                        )
                    })?;
                    let slot = &mut joints[joint.index()];
                    if slot.is_some() {
                        return Err(error(
                            line,
                            Some(2),
                            TableErrorKind::DuplicateDirective(format!("joint {}", joint.name())),
                        ));
                    }
                    let names = [fields[3], fields[4], fields[5]].map(str::to_string);
                    *slot = Some((sequence, names));
                }
                "columns" => {
                    let unit =
                        unit.ok_or(error(line, None, TableErrorKind::MissingDirective("unit")))?;
                    let mut sequences = [EulerSequence::YXZ; 3];
                    let mut joint_names: [[String; 3]; 3] = Default::default();
                    for joint in Joint::ALL {
                        let (sequence, names) = joints[joint.index()].take().ok_or(error(
                            line,
                            None,
                            TableErrorKind::MissingDirective(match joint {
                                Joint::Sc => "joint SC",
                                Joint::Ac => "joint AC",
                                Joint::Gh => "joint GH",
                            }),
                        ))?;
                        sequences[joint.index()] = sequence;
                        joint_names[joint.index()] = names;
                    }
                    let names = &fields[1..];
                    // One pass with a hash map: linear in the number of names.
                    let mut positions = HashMap::with_capacity(names.len());
                    for (index, name) in names.iter().enumerate() {
                        if name.is_empty() || positions.insert(*name, index).is_some() {
                            return Err(error(
                                line,
                                Some(index + 2),
                                TableErrorKind::InvalidColumnName(quote(name)),
                            ));
                        }
                    }
                    let find = |name: &str| {
                        positions.get(name).copied().ok_or_else(|| {
                            error(line, None, TableErrorKind::MissingColumn(quote(name)))
                        })
                    };
                    let mut joint_columns = [[0; 3]; 3];
                    for (columns, names) in joint_columns.iter_mut().zip(&joint_names) {
                        for (column, name) in columns.iter_mut().zip(names) {
                            *column = find(name)?;
                        }
                    }
                    return Ok(Header {
                        unit,
                        sequences,
                        column_count: names.len(),
                        plane_column: find(PLANE_COLUMN)?,
                        elevation_column: find(ELEVATION_COLUMN)?,
                        joint_columns,
                    });
                }
                other => {
                    return Err(error(
                        line,
                        Some(1),
                        TableErrorKind::UnknownDirective(quote(other)),
                    ))
                }
            }
        }
        Err(error(
            last_line,
            None,
            TableErrorKind::MissingDirective("columns"),
        ))
    }
}

/// Collects data rows into a complete grid, checking order as they come.
#[derive(Default)]
struct GridBuilder {
    planes_deg: Vec<f64>,
    /// The first plane's elevations: every later plane must repeat them.
    elevations_deg: Vec<f64>,
    /// Rows seen so far in the current (last) plane.
    rows_in_plane: usize,
    angles_rad: Vec<[[f64; 3]; 3]>,
}

impl GridBuilder {
    fn push(
        &mut self,
        line: usize,
        header: &Header,
        plane: f64,
        elevation: f64,
        angles: [[f64; 3]; 3],
    ) -> Result<(), TableError> {
        let plane_column = Some(header.plane_column + 1);
        let elevation_column = Some(header.elevation_column + 1);
        let error = |column, kind| TableError { line, column, kind };
        if !(0.0..=180.0).contains(&elevation) {
            return Err(error(
                elevation_column,
                TableErrorKind::ElevationOutOfRange { value: elevation },
            ));
        }
        if let Some(&first) = self.planes_deg.first() {
            if plane - first >= 360.0 {
                return Err(error(
                    plane_column,
                    TableErrorKind::PlaneSpanTooLarge {
                        span: plane - first,
                    },
                ));
            }
        }
        match self.planes_deg.last().copied() {
            Some(current) if plane == current => {}
            Some(current) if plane < current => {
                return Err(error(
                    plane_column,
                    TableErrorKind::DescendingKnot {
                        previous: current,
                        value: plane,
                    },
                ))
            }
            previous => {
                if let Some(current) = previous {
                    self.check_plane_complete(line, current)?;
                }
                self.planes_deg.push(plane);
                self.rows_in_plane = 0;
            }
        }
        // Rows matched so far repeat the first plane's elevations, so the
        // previous row's elevation is at the same position in that list.
        if self.rows_in_plane > 0 {
            let previous = self.elevations_deg[self.rows_in_plane - 1];
            if elevation == previous {
                return Err(error(
                    elevation_column,
                    TableErrorKind::DuplicateKnot { value: elevation },
                ));
            }
            if elevation < previous {
                return Err(error(
                    elevation_column,
                    TableErrorKind::DescendingKnot {
                        previous,
                        value: elevation,
                    },
                ));
            }
        }
        if self.planes_deg.len() == 1 {
            self.elevations_deg.push(elevation);
        } else {
            let expected_count = self.elevations_deg.len();
            if self.rows_in_plane >= expected_count {
                return Err(error(
                    None,
                    TableErrorKind::IncompleteGrid {
                        plane,
                        expected: expected_count,
                        found: self.rows_in_plane + 1,
                    },
                ));
            }
            let expected = self.elevations_deg[self.rows_in_plane];
            if elevation != expected {
                return Err(error(
                    elevation_column,
                    TableErrorKind::ElevationMismatch {
                        plane,
                        expected,
                        found: elevation,
                    },
                ));
            }
        }
        if self.angles_rad.len() >= MAX_TABLE_NODES {
            return Err(error(
                None,
                TableErrorKind::TooManyNodes {
                    limit: MAX_TABLE_NODES,
                },
            ));
        }
        self.rows_in_plane += 1;
        self.angles_rad.push(angles);
        Ok(())
    }

    /// A plane that ends (at `line`, the next plane's first row or the end) must have all rows.
    fn check_plane_complete(&self, line: usize, plane: f64) -> Result<(), TableError> {
        if self.planes_deg.len() > 1 && self.rows_in_plane < self.elevations_deg.len() {
            return Err(TableError {
                line,
                column: None,
                kind: TableErrorKind::IncompleteGrid {
                    plane,
                    expected: self.elevations_deg.len(),
                    found: self.rows_in_plane,
                },
            });
        }
        Ok(())
    }

    fn finish(self, last_line: usize, header: Header) -> Result<MotionTable, TableError> {
        let error = |kind| TableError {
            line: last_line,
            column: None,
            kind,
        };
        let Some(&current) = self.planes_deg.last() else {
            return Err(error(TableErrorKind::NoData));
        };
        self.check_plane_complete(last_line, current)?;
        if self.elevations_deg.len() < 2 {
            return Err(error(TableErrorKind::TooFewElevations {
                found: self.elevations_deg.len(),
            }));
        }
        if self.planes_deg.len() < 2 {
            return Err(error(TableErrorKind::TooFewPlanes {
                found: self.planes_deg.len(),
            }));
        }
        Ok(MotionTable {
            planes_deg: self.planes_deg,
            elevations_deg: self.elevations_deg,
            sequences: header.sequences,
            angles_rad: self.angles_rad,
        })
    }
}
