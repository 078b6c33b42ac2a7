//! The table's text format read and validated: the header, then the data
//! rows into a complete grid.

use super::{
    AngleUnit, Joint, MotionTable, TableError, TableErrorKind, ELEVATION_COLUMN, FORMAT_VERSION,
    MAGIC, MAX_TABLE_BYTES, MAX_TABLE_NODES, PLANE_COLUMN, QUOTE_CHARS,
};
use crate::rotation::EulerSequence;
use std::collections::HashMap;

impl MotionTable {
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
