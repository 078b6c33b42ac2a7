// SPDX-License-Identifier: MIT OR Apache-2.0
//! The table format: custom tables that must work, malformed ones that must be
//! rejected with the right error and line, and arbitrary bytes that must never panic.

use shoulder_ik::{angle_between, EMBEDDED_TABLE};
use shoulder_ik::{
    Error, EulerSequence, Interpolation, Joint, MotionTable, Options, Solver, TableError,
    TableErrorKind,
};

const HEADER: &str = "shoulder-ik-table,1
unit,deg
joint,SC,Y-X'-Z'',sc1,sc2,sc3
joint,AC,Y-X'-Z'',ac1,ac2,ac3
joint,GH,X-Z'-Y'',gh1,gh2,gh3
columns,plane_deg,elevation_deg,sc1,sc2,sc3,ac1,ac2,ac3,gh1,gh2,gh3
";

/// A small valid table: 2 planes (0, 70) and 3 uneven elevations (20, 50, 60).
fn small_table() -> String {
    let mut text = HEADER.to_string();
    for plane in [0, 70] {
        for elevation in [20, 50, 60] {
            let s = (plane + elevation) as f64 / 10.0;
            text.push_str(&format!(
                "{plane},{elevation},{},{},{},{},{},{},{},{},{}\n",
                -30.0 + s,
                -10.0 - s,
                s,
                60.0,
                -5.0 - s,
                2.0,
                -s * 4.0,
                plane as f64 / 5.0,
                -50.0
            ));
        }
    }
    text
}

/// `small_table` with line `line` (1-based) replaced by `replacement` (None removes it).
fn with_line(line: usize, replacement: Option<&str>) -> String {
    let mut lines: Vec<String> = small_table().lines().map(str::to_string).collect();
    match replacement {
        Some(text) => lines[line - 1] = text.to_string(),
        None => {
            lines.remove(line - 1);
        }
    }
    lines.join("\n") + "\n"
}

#[test]
fn small_uneven_table_works() {
    let table = MotionTable::parse(&small_table()).unwrap();
    assert_eq!(table.planes_deg(), &[0.0, 70.0]);
    assert_eq!(table.elevations_deg(), &[20.0, 50.0, 60.0]);
    for method in Interpolation::ALL {
        let solver = Solver::from_table_text(
            &small_table(),
            Options {
                interpolation: method,
                ..Options::default()
            },
        )
        .unwrap();
        for (plane_index, &plane) in table.planes_deg().iter().enumerate() {
            for (elevation_index, &elevation) in table.elevations_deg().iter().enumerate() {
                let pose = solver.evaluate_f64(elevation, plane).unwrap();
                for joint in Joint::ALL {
                    let expected = table.rotation(plane_index, elevation_index, joint);
                    assert!(angle_between(pose.joint(joint), expected) <= 1e-5);
                }
            }
        }
        // Weights follow the real spacing: 35 is half way through the 20-50 cell.
        let (cell, _) = solver.locate(35.0, 0.0).unwrap();
        assert_eq!((cell.index, cell.t), (0, 0.5));
        assert!(solver.evaluate(55.0, 35.0).is_ok());
    }
}

#[test]
fn layout_variations_read_the_same_table() {
    let reference = MotionTable::parse(&small_table()).unwrap();
    // Windows line endings, a byte-order mark, comments, blank lines, spaces.
    let decorated = format!(
        "\u{feff}# a comment\r\n\r\n{}",
        small_table()
            .lines()
            .map(|l| format!("  {}  \r\n# between\r\n", l.replace(',', " , ")))
            .collect::<String>()
    );
    assert_eq!(MotionTable::parse(&decorated).unwrap(), reference);

    // Columns in another order and an extra column that no joint uses.
    let mut reordered = HEADER.replace(
        "columns,plane_deg,elevation_deg,sc1,sc2,sc3,ac1,ac2,ac3,gh1,gh2,gh3",
        "columns,gh1,gh2,gh3,extra,elevation_deg,ac1,ac2,ac3,plane_deg,sc1,sc2,sc3",
    );
    for line in small_table().lines().skip(6) {
        let f: Vec<&str> = line.split(',').collect();
        reordered.push_str(&format!(
            "{},{},{},99,{},{},{},{},{},{},{},{}\n",
            f[8], f[9], f[10], f[1], f[5], f[6], f[7], f[0], f[2], f[3], f[4]
        ));
    }
    assert_eq!(MotionTable::parse(&reordered).unwrap(), reference);

    // The same angles in radians.
    let mut radians = HEADER.replace("unit,deg", "unit,rad");
    for line in small_table().lines().skip(6) {
        let f: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        let angles: Vec<String> = f[2..]
            .iter()
            .map(|v| format!("{:.17}", v.to_radians()))
            .collect();
        radians.push_str(&format!("{},{},{}\n", f[0], f[1], angles.join(",")));
    }
    let radians = MotionTable::parse(&radians).unwrap();
    for joint in Joint::ALL {
        assert!(
            angle_between(
                radians.rotation(1, 2, joint),
                reference.rotation(1, 2, joint)
            ) < 1e-12
        );
    }
}

#[test]
fn another_sequence_is_honoured() {
    // The same GH rotations written in Y-X'-Y'' instead of X-Z'-Y''.
    let reference = MotionTable::parse(&small_table()).unwrap();
    let mut text = HEADER.replace("joint,GH,X-Z'-Y''", "joint,GH,Y-X'-Y''");
    for (line_index, line) in small_table().lines().skip(6).enumerate() {
        let mut f: Vec<String> = line.split(',').map(str::to_string).collect();
        let (plane_index, elevation_index) = (line_index / 3, line_index % 3);
        let gh = reference.rotation(plane_index, elevation_index, Joint::Gh);
        let angles = EulerSequence::YXY.from_quat(gh);
        for (slot, angle) in f[8..11].iter_mut().zip(angles) {
            *slot = format!("{:.15}", angle.to_degrees());
        }
        text.push_str(&(f.join(",") + "\n"));
    }
    let table = MotionTable::parse(&text).unwrap();
    assert_eq!(table.sequence(Joint::Gh), EulerSequence::YXY);
    for plane_index in 0..2 {
        for elevation_index in 0..3 {
            let a = table.rotation(plane_index, elevation_index, Joint::Gh);
            let b = reference.rotation(plane_index, elevation_index, Joint::Gh);
            assert!(angle_between(a, b) < 1e-12);
        }
    }
}

fn rejection(text: &str) -> TableError {
    match MotionTable::parse(text) {
        Err(error) => error,
        Ok(_) => panic!("accepted:\n{text}"),
    }
}

#[test]
fn malformed_tables_name_the_line_column_and_problem() {
    use TableErrorKind::*;
    // Lines of small_table(): 1 magic, 2 unit, 3-5 joints, 6 columns, 7-9 plane 0, 10-12 plane 70.
    let row = |plane: &str, elevation: &str| format!("{plane},{elevation},1,2,3,4,5,6,7,8,9");
    let cases: Vec<(&str, String, usize, Option<usize>, TableErrorKind)> = vec![
        ("empty file", String::new(), 1, None, Empty),
        (
            "only comments",
            "# nothing\n\n# here\n".into(),
            3,
            None,
            Empty,
        ),
        (
            "not a table",
            "plane,elevation\n0,30\n".into(),
            1,
            Some(1),
            NotATable,
        ),
        (
            "future version",
            with_line(1, Some("shoulder-ik-table,2")),
            1,
            Some(2),
            UnsupportedVersion("2".into()),
        ),
        ("header only", HEADER.into(), 6, None, NoData),
        (
            "header cut before columns",
            HEADER.lines().take(5).collect::<Vec<_>>().join("\n"),
            5,
            None,
            MissingDirective("columns"),
        ),
        (
            "no unit",
            with_line(2, None),
            5,
            None,
            MissingDirective("unit"),
        ),
        (
            "unknown unit",
            with_line(2, Some("unit,grad")),
            2,
            Some(2),
            UnknownUnit("grad".into()),
        ),
        (
            "duplicate unit",
            with_line(3, Some("unit,deg")),
            3,
            Some(1),
            DuplicateDirective("unit".into()),
        ),
        (
            "missing joint",
            with_line(4, None),
            5,
            None,
            MissingDirective("joint AC"),
        ),
        (
            "unknown joint",
            with_line(4, Some("joint,XX,Y-X'-Z'',ac1,ac2,ac3")),
            4,
            Some(2),
            UnknownJoint("XX".into()),
        ),
        (
            "bad sequence",
            with_line(5, Some("joint,GH,X-X'-Y'',gh1,gh2,gh3")),
            5,
            Some(3),
            InvalidSequence("X-X'-Y''".into()),
        ),
        (
            "joint line too short",
            with_line(3, Some("joint,SC,Y-X'-Z'',sc1,sc2")),
            3,
            None,
            WrongFieldCount {
                expected: 6,
                found: 5,
            },
        ),
        (
            "unknown header line",
            with_line(2, Some("units,deg")),
            2,
            Some(1),
            UnknownDirective("units".into()),
        ),
        (
            "missing column",
            with_line(
                6,
                Some("columns,plane_deg,elevation_deg,sc1,sc2,sc3,ac1,ac2,ac3,gh1,gh2"),
            ),
            6,
            None,
            MissingColumn("gh3".into()),
        ),
        (
            "no elevation column",
            with_line(
                6,
                Some("columns,plane_deg,elev,sc1,sc2,sc3,ac1,ac2,ac3,gh1,gh2,gh3"),
            ),
            6,
            None,
            MissingColumn("elevation_deg".into()),
        ),
        (
            "repeated column name",
            with_line(
                6,
                Some("columns,plane_deg,elevation_deg,sc1,sc2,sc3,ac1,ac2,ac3,gh1,gh2,gh3,sc2"),
            ),
            6,
            Some(13),
            InvalidColumnName("sc2".into()),
        ),
        (
            "ragged row",
            with_line(8, Some("0,50,1,2,3,4,5,6,7,8")),
            8,
            None,
            WrongFieldCount {
                expected: 11,
                found: 10,
            },
        ),
        (
            "text in a number",
            with_line(9, Some("0,60,1,2,3,4,five,6,7,8,9")),
            9,
            Some(7),
            NotANumber("five".into()),
        ),
        (
            "empty field",
            with_line(9, Some("0,60,1,2,3,4,5,6,,8,9")),
            9,
            Some(9),
            NotANumber(String::new()),
        ),
        (
            "NaN",
            with_line(10, Some(&row("70", "NaN"))),
            10,
            Some(2),
            NotFinite("NaN".into()),
        ),
        (
            "infinite angle",
            with_line(11, Some("70,50,1,2,3,4,5,6,7,8,inf")),
            11,
            Some(11),
            NotFinite("inf".into()),
        ),
        (
            "an angle that underflows to zero",
            with_line(11, Some("70,50,1,2,3,4,5,6,7,8,1e-400")),
            11,
            Some(11),
            Underflow("1e-400".into()),
        ),
        (
            "a negative one, upper-case exponent",
            with_line(10, Some("70,20,-2.5E-999,2,3,4,5,6,7,8,9")),
            10,
            Some(3),
            Underflow("-2.5E-999".into()),
        ),
        (
            "duplicate elevation",
            with_line(8, Some(&row("0", "20"))),
            8,
            Some(2),
            DuplicateKnot { value: 20.0 },
        ),
        (
            "descending elevations",
            with_line(9, Some(&row("0", "40"))),
            9,
            Some(2),
            DescendingKnot {
                previous: 50.0,
                value: 40.0,
            },
        ),
        (
            "descending planes",
            small_table() + &row("30", "20") + "\n",
            13,
            Some(1),
            DescendingKnot {
                previous: 70.0,
                value: 30.0,
            },
        ),
        (
            "duplicate row in the second plane",
            with_line(11, Some(&row("70", "20"))),
            11,
            Some(2),
            DuplicateKnot { value: 20.0 },
        ),
        (
            "other elevations in a plane",
            with_line(11, Some(&row("70", "55"))),
            11,
            Some(2),
            ElevationMismatch {
                plane: 70.0,
                expected: 50.0,
                found: 55.0,
            },
        ),
        (
            "missing rows at the end",
            with_line(12, None),
            11,
            None,
            IncompleteGrid {
                plane: 70.0,
                expected: 3,
                found: 2,
            },
        ),
        (
            "missing plane rows before the next plane",
            with_line(12, None) + &row("80", "20") + "\n",
            12,
            None,
            IncompleteGrid {
                plane: 70.0,
                expected: 3,
                found: 2,
            },
        ),
        (
            "extra row in a plane",
            small_table() + &row("70", "65") + "\n",
            13,
            None,
            IncompleteGrid {
                plane: 70.0,
                expected: 3,
                found: 4,
            },
        ),
        (
            "one plane",
            small_table().lines().take(9).collect::<Vec<_>>().join("\n"),
            9,
            None,
            TooFewPlanes { found: 1 },
        ),
        (
            "elevation above 180",
            with_line(9, Some(&row("0", "190"))),
            9,
            Some(2),
            ElevationOutOfRange { value: 190.0 },
        ),
        (
            "negative elevation",
            with_line(7, Some(&row("0", "-5"))),
            7,
            Some(2),
            ElevationOutOfRange { value: -5.0 },
        ),
        (
            "planes around the whole body",
            small_table() + &row("360", "20") + "\n",
            13,
            Some(1),
            PlaneSpanTooLarge { span: 360.0 },
        ),
        (
            "planes around the whole body from a negative first plane",
            format!(
                "{HEADER}{}\n{}\n{}\n{}\n",
                row("-20", "20"),
                row("-20", "50"),
                row("-20", "60"),
                row("345", "20")
            ),
            10,
            Some(1),
            PlaneSpanTooLarge { span: 365.0 },
        ),
        (
            "one elevation",
            HEADER.to_string() + &row("0", "30") + "\n" + &row("40", "30") + "\n",
            8,
            None,
            TooFewElevations { found: 1 },
        ),
    ];
    assert!(cases.len() >= 12);
    for (name, text, line, column, kind) in &cases {
        let error = rejection(text);
        assert_eq!(
            (&error.kind, error.line, error.column),
            (kind, *line, *column),
            "{name}: got `{error}`"
        );
        let message = error.to_string();
        assert!(
            message.starts_with(&format!("line {line}")),
            "{name}: {message}"
        );
        // The solver reports the same error.
        match Solver::from_table_text(text, Options::default()) {
            Err(Error::InvalidTable(solver_error)) => assert_eq!(&solver_error, &error),
            other => panic!("{name}: {other:?}"),
        }
    }
    println!("{} malformed tables rejected as expected", cases.len());
}

#[test]
fn invalid_utf8_names_its_line() {
    let mut bytes = small_table().into_bytes();
    let offset = small_table()
        .lines()
        .take(7)
        .map(|l| l.len() + 1)
        .sum::<usize>()
        + 3;
    bytes[offset] = 0xff;
    let error = MotionTable::parse_bytes(&bytes).unwrap_err();
    assert_eq!((error.kind, error.line), (TableErrorKind::NotUtf8, 8));
}

/// A tiny deterministic generator, so that failures reproduce.
struct XorShift(u64);
impl XorShift {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, bound: usize) -> usize {
        (self.next() % bound as u64) as usize
    }
}

#[test]
fn arbitrary_bytes_never_panic() {
    let mut random = XorShift(0x9e37_79b9_7f4a_7c15);
    let seeds = [
        EMBEDDED_TABLE.as_bytes().to_vec(),
        small_table().into_bytes(),
    ];
    let alphabet = b",\n\r#-.0123456789eEnaifNI' XYZ\xff\xfe";
    let (mut accepted, mut rejected) = (0, 0);
    for round in 0..4000 {
        let mut bytes = seeds[round % 2].clone();
        for _ in 0..1 + random.below(6) {
            if bytes.is_empty() {
                break;
            }
            let at = random.below(bytes.len());
            match random.below(4) {
                0 => bytes[at] = alphabet[random.below(alphabet.len())],
                1 => {
                    bytes.remove(at);
                }
                2 => bytes.insert(at, alphabet[random.below(alphabet.len())]),
                _ => bytes.truncate(at),
            }
        }
        match MotionTable::parse_bytes(&bytes) {
            Ok(table) => {
                accepted += 1;
                // Accepted tables must make working solvers; building one fits
                // the fast path (milliseconds), so check the first 40.
                if accepted <= 40 {
                    let solver = Solver::from_table(table, Options::default());
                    let pose = solver.evaluate(75.0, 45.0).unwrap();
                    assert!(pose.sc.is_finite() && pose.ac.is_finite() && pose.gh.is_finite());
                }
            }
            Err(error) => {
                rejected += 1;
                assert!(error.line >= 1 && !error.to_string().is_empty());
            }
        }
    }
    for length in 0..64 {
        let bytes: Vec<u8> = (0..length).map(|_| random.next() as u8).collect();
        assert!(MotionTable::parse_bytes(&bytes).is_err());
    }
    println!("mutated tables: {accepted} accepted, {rejected} rejected");
    assert!(rejected > 1000 && accepted > 100);
}

/// A `columns` line of 160,000 names (1.2 MB: 15 s with the quadratic
/// duplicate check this replaced): a repeated name is found at its field,
/// and a table with that many information columns reads.
#[test]
fn long_columns_lines_are_read_in_one_pass() {
    let names: Vec<String> = (0..160_000).map(|i| format!("st{i}")).collect();
    let header = HEADER.trim_end().to_string() + "," + &names.join(",") + "\n";
    let fields = ",0.5".repeat(names.len());
    let mut text = header.clone();
    for plane in [0, 70] {
        for elevation in [20, 50] {
            text.push_str(&format!("{plane},{elevation},1,2,3,4,5,6,7,8,9{fields}\n"));
        }
    }
    let table = MotionTable::parse(&text).unwrap();
    assert_eq!(table.planes_deg(), [0.0, 70.0]);
    let repeated = header.replacen("st159999", "st3", 1);
    let error = MotionTable::parse(&repeated).unwrap_err();
    assert_eq!(error.kind, TableErrorKind::InvalidColumnName("st3".into()));
    // The header's own columns come first: 1 `columns` + 11, then st0..
    assert_eq!(error.column, Some(1 + 11 + 159_999 + 1));
}

/// More nodes than the limit: refused while reading, before any building.
#[test]
fn tables_beyond_the_node_limit_are_refused() {
    use shoulder_ik::MAX_TABLE_NODES;
    let mut text = HEADER.to_string();
    let per_plane = MAX_TABLE_NODES / 2 + 1;
    for plane in [0, 70] {
        for row in 0..per_plane {
            let elevation = 180.0 * row as f64 / per_plane as f64;
            text.push_str(&format!("{plane},{elevation},1,2,3,4,5,6,7,8,9\n"));
        }
    }
    let error = MotionTable::parse(&text).unwrap_err();
    assert_eq!(
        error.kind,
        TableErrorKind::TooManyNodes {
            limit: MAX_TABLE_NODES
        }
    );
    // Just at the limit the table reads.
    let mut text = HEADER.to_string();
    for plane in [0, 70] {
        for row in 0..MAX_TABLE_NODES / 2 {
            let elevation = 180.0 * row as f64 / (MAX_TABLE_NODES / 2) as f64;
            text.push_str(&format!("{plane},{elevation},1,2,3,4,5,6,7,8,9\n"));
        }
    }
    assert!(MotionTable::parse(&text).is_ok());
}

#[test]
fn tables_beyond_the_size_limit_are_refused_at_once() {
    use shoulder_ik::MAX_TABLE_BYTES;
    // 64 MiB of a plausible-looking table: refused before it is read.
    let mut huge = small_table().into_bytes();
    let row = b"70,60,1,2,3,4,5,6,7,8,9\n";
    while huge.len() <= 64 << 20 {
        huge.extend_from_slice(row);
    }
    let error = MotionTable::parse_bytes(&huge).unwrap_err();
    assert_eq!(error.kind, TableErrorKind::TooLarge { bytes: huge.len() });
    assert_eq!(error.line, 1);
    // Just at the limit the size is not the problem (the rows are).
    huge.truncate(MAX_TABLE_BYTES);
    let error = MotionTable::parse_bytes(&huge).unwrap_err();
    assert!(
        !matches!(error.kind, TableErrorKind::TooLarge { .. }),
        "{error}"
    );
}

/// Zeros written with exponents are zeros, not underflows: only a number
/// with a non-zero digit before its exponent that reads as 0 is refused.
#[test]
fn zeros_with_exponents_are_zeros() {
    let plain = MotionTable::parse(&with_line(11, Some("70,50,1,2,3,4,5,6,0,8,0"))).unwrap();
    for zeros in [
        ("0e5", "-0.000E-400"),
        ("0.0e-400", "-0E12"),
        ("000", ".0e-999"),
    ] {
        let line = format!("70,50,1,2,3,4,5,6,{},8,{}", zeros.0, zeros.1);
        let table = MotionTable::parse(&with_line(11, Some(&line)))
            .unwrap_or_else(|error| panic!("{zeros:?}: {error}"));
        assert_eq!(table, plain, "{zeros:?}");
    }
}
