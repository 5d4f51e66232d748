//! Torso-angle recordings from NAO logs as CSV (docs/formats.md §CSV body-angle logs): a
//! header, then one row per sample with a time and the inertial unit's AngleX (roll) and
//! AngleY (pitch) in rad (signs as in docs/nao-model.md §Inertial unit).
//!
//! Headers use several spellings, pandas adds an index column and other sensors ride along;
//! all of that is accepted. The rows are brought to the robot's rate as [`crate::imu`] says.

use std::collections::BTreeSet;

use super::FormatError;
use super::imu::{self, ImuTrace};

/// The quantities we read, in the order of [`Columns`]' slots: time, angle X, angle Y.
const TIME: usize = 0;
const ANGLE_X: usize = 1;
const ANGLE_Y: usize = 2;

/// Which quantity a header name holds, and the factor from its unit to ours (s, rad).
fn quantity(name: &str) -> Option<(usize, f64)> {
    match name {
        "t" | "time" | "Time" | "timestamp" => Some((TIME, 1.0)),
        "t_ms" | "DCM/Time" => Some((TIME, 0.001)),
        "angle_x"
        | "AngleX"
        | "AngX"
        | "Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value" => Some((ANGLE_X, 1.0)),
        "angle_y"
        | "AngleY"
        | "AngY"
        | "Device/SubDeviceList/InertialSensor/AngleY/Sensor/Value" => Some((ANGLE_Y, 1.0)),
        _ => None,
    }
}

/// The separators a log may use; without one given, the header's most frequent one outside
/// quotes is taken (a comma on a tie).
pub const DELIMITERS: [u8; 3] = [b',', b';', b'\t'];

/// The separator of `header` (see [`DELIMITERS`]).
fn sniff(header: &str) -> u8 {
    let mut counts = [0usize; DELIMITERS.len()];
    let mut quoted = false;
    for byte in header.bytes() {
        match byte {
            b'"' => quoted = !quoted,
            _ if quoted => {}
            _ => {
                if let Some(i) = DELIMITERS.iter().position(|&d| d == byte) {
                    counts[i] += 1;
                }
            }
        }
    }
    let most = (0..DELIMITERS.len())
        .rev()
        .max_by_key(|&i| counts[i])
        .filter(|&i| counts[i] > 0)
        .unwrap_or(0);
    DELIMITERS[most]
}

/// The 1-based lines of the records the reader places at byte offsets: the reader's position
/// is just past the previous record's first terminator character, before any further line
/// breaks (a CRLF's `\n`, blank lines), so those are skipped first. `\n`, `\r\n` and a lone
/// `\r` each end a line.
///
/// Records come in file order, so the breaks are counted from where the previous record's
/// were, not from the start of the text: reading every line number costs one pass in all.
struct Lines<'t> {
    bytes: &'t [u8],
    /// Where counting stopped, and the line breaks before it.
    counted: usize,
    breaks: usize,
}

impl<'t> Lines<'t> {
    fn new(text: &'t str) -> Self {
        Lines {
            bytes: text.as_bytes(),
            counted: 0,
            breaks: 0,
        }
    }

    /// The line of the record at `byte`.
    fn at(&mut self, byte: u64) -> usize {
        let bytes = self.bytes;
        let mut start = usize::try_from(byte)
            .unwrap_or(bytes.len())
            .min(bytes.len());
        while bytes.get(start).is_some_and(|b| matches!(b, b'\r' | b'\n')) {
            start += 1;
        }
        if start < self.counted {
            // Not in file order (the reader never does this): count again from the start.
            (self.counted, self.breaks) = (0, 0);
        }
        // A `\r` ends a line unless a `\n` follows; the byte at `start` is neither, so a
        // `\r` just before it counts as the whole text would count it.
        self.breaks += bytes[self.counted..start]
            .iter()
            .enumerate()
            .filter(|&(i, &b)| {
                b == b'\n' || (b == b'\r' && bytes.get(self.counted + i + 1) != Some(&b'\n'))
            })
            .count();
        self.counted = start;
        self.breaks + 1
    }
}

/// A cell as a number: a spreadsheet that separates with `;` or tabs may write decimals with
/// a comma (`0,25`).
fn number(text: &str, delimiter: u8) -> Option<f64> {
    let value = match text.parse::<f64>() {
        Ok(value) => value,
        Err(_) if delimiter != b',' && text.contains(',') => {
            text.replace(',', ".").parse::<f64>().ok()?
        }
        Err(_) => return None,
    };
    value.is_finite().then_some(value)
}

/// Reads a trace and brings it to `sample_rate_hz` (the robot's rate; 1 Hz to 10 kHz).
///
/// The text is CSV as spreadsheets and logging scripts write it: an optional UTF-8
/// byte-order mark, cells separated by `delimiter` (`,`, `;` or a tab; sniffed from the
/// header when `None`), quoted where needed, lines ending in `\n` or `\r\n`, blank lines
/// skipped; with `;` or tabs, decimals may be written with a comma. Columns are found by name
/// (any order; see the module docs for the spellings); other columns, such as a leading pandas
/// index, are ignored. Times are taken relative to the first row, and the rows brought to the
/// rate as [`crate::imu`] says: taken as they are when every step is 1/rate, interpolated
/// otherwise. A median step above 1 s is refused as a time in milliseconds written to a
/// seconds column.
///
/// # Errors
///
/// A rate outside 1..10000 Hz, a header without the three columns (or with one twice), a row
/// with a wrong cell count or a cell that is not a finite number, malformed quoting, times
/// that do not increase, no data row, a median step above 1 s, or more than 1,000,000
/// samples: each naming its line (and column) where there is one.
pub fn parse(
    text: &str,
    sample_rate_hz: f64,
    delimiter: Option<u8>,
) -> Result<ImuTrace, FormatError> {
    imu::check_rate(sample_rate_hz)?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let delimiter = delimiter.unwrap_or_else(|| {
        sniff(
            text.lines()
                .find(|line| !line.trim().is_empty())
                .unwrap_or(""),
        )
    });
    let mut lines = Lines::new(text);
    let mut records = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes())
        .into_records()
        .filter(|record| !record.as_ref().is_ok_and(|r| r.iter().all(str::is_empty)))
        .map(|record| {
            record
                .map(|r| {
                    let line = lines.at(r.position().map_or(0, csv::Position::byte));
                    (r, line)
                })
                .map_err(|e| {
                    let line = lines.at(e.position().map_or(0, csv::Position::byte));
                    FormatError::at(line, format!("not CSV: {e}"))
                })
        });
    let Some(header) = records.next() else {
        return Err(FormatError::whole("the file is empty"));
    };
    let (header, header_line) = header?;
    let columns = Columns::from_header(&header, header_line)?;
    let (mut times, mut angle_x, mut angle_y) = (Vec::new(), Vec::new(), Vec::new());
    for record in records {
        let (cells, line) = record?;
        if cells.len() != columns.count {
            return Err(FormatError::at(
                line,
                format!("{} cells, the header has {}", cells.len(), columns.count),
            ));
        }
        let cell = |column: Column<'_>| {
            let text = cells.get(column.index).unwrap_or("");
            let value = number(text, delimiter).ok_or_else(|| {
                FormatError::at(
                    line,
                    format!("\"{text}\" is not a number in column {}", column.name),
                )
            })?;
            Ok::<_, FormatError>(value * column.scale)
        };
        let t = cell(columns.time)?;
        if let Some(&before) = times.last()
            && t <= before
        {
            return Err(FormatError::at(
                line,
                format!("time {t} s is not after {before} s"),
            ));
        }
        times.push(t);
        angle_x.push(cell(columns.angle_x)?);
        angle_y.push(cell(columns.angle_y)?);
    }
    if times.is_empty() {
        return Err(FormatError::whole("the file has a header but no data row"));
    }
    let start = times[0];
    let times: Vec<f64> = times.iter().map(|t| t - start).collect();
    let mut steps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    if let Some(&median) = steps.get(steps.len() / 2)
        && median > 1.0
    {
        return Err(FormatError::whole(format!(
            "the median time step is {median} s: if column {} is in milliseconds, name it t_ms",
            columns.time.name
        )));
    }
    imu::at_rate(&times, angle_x, angle_y, sample_rate_hz)
}

/// A column we read: where it is, its header name, and its unit factor.
#[derive(Clone, Copy)]
struct Column<'a> {
    index: usize,
    name: &'a str,
    scale: f64,
}

/// The header's cell count and the columns we read.
struct Columns<'a> {
    count: usize,
    time: Column<'a>,
    angle_x: Column<'a>,
    angle_y: Column<'a>,
}

impl<'a> Columns<'a> {
    fn from_header(header: &'a csv::StringRecord, line: usize) -> Result<Self, FormatError> {
        let names: Vec<&str> = header.iter().collect();
        let mut slots: [Option<Column<'_>>; 3] = [None; 3];
        let mut seen = BTreeSet::new();
        for (index, &name) in names.iter().enumerate() {
            if !name.is_empty() && !seen.insert(name) {
                return Err(FormatError::at(
                    line,
                    format!("column {name} appears twice"),
                ));
            }
            let Some((slot, scale)) = quantity(name) else {
                continue;
            };
            if let Some(other) = slots[slot] {
                return Err(FormatError::at(
                    line,
                    format!("columns {} and {name} hold the same quantity", other.name),
                ));
            }
            slots[slot] = Some(Column { index, name, scale });
        }
        let [time, angle_x, angle_y] = slots;
        let missing = |what: &str| FormatError::at(line, format!("no {what} column"));
        Ok(Columns {
            count: names.len(),
            time: time.ok_or_else(|| {
                missing("time (t, time, Time, timestamp in s; t_ms, DCM/Time in ms)")
            })?,
            angle_x: angle_x
                .ok_or_else(|| missing("angle X (angle_x, AngleX, AngX or the NAOqi key)"))?,
            angle_y: angle_y
                .ok_or_else(|| missing("angle Y (angle_y, AngleY, AngY or the NAOqi key)"))?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn close(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
    }

    #[test]
    fn regular_trace_is_taken_as_it_is() {
        let text = "t,angle_x,angle_y\n0,0.1,-0.1\n0.01,0.2,-0.2\r\n\n0.02,0.3,-0.3\n";
        let trace = parse(text, 100.0, None).unwrap();
        assert_eq!(
            trace,
            ImuTrace {
                angle_x: vec![0.1, 0.2, 0.3],
                angle_y: vec![-0.1, -0.2, -0.3],
                rows: 3,
                resampled: false
            }
        );
    }

    #[test]
    fn pandas_file_with_jittery_host_clock_is_resampled() {
        let text = ",Time,AccX,AccY,AccZ,GryRef,GyrX,GyrY,AngX,AngY\n\
                    0,0.0,0.1,0.2,-9.8,0,0,0,0.0,0.0\n\
                    1,0.012,0.1,0.2,-9.8,0,0,0,0.6,-0.6\n\
                    2,0.019,0.1,0.2,-9.8,0,0,0,0.2,-0.2\n\
                    3,0.031,0.1,0.2,-9.8,0,0,0,0.8,-0.8\n\
                    4,0.04,0.1,0.2,-9.8,0,0,0,1.0,-1.0\n";
        let trace = parse(text, 100.0, None).unwrap();
        assert!(trace.resampled);
        assert_eq!(trace.rows, 5);
        // t=0.01: 0.6·(0.01/0.012) = 0.5; t=0.02: 0.2 + 0.6·(1/12) = 0.25;
        // t=0.03: 0.2 + 0.6·(11/12) = 0.75; t=0.04: the last row.
        assert!(
            close(&trace.angle_x, &[0.0, 0.5, 0.25, 0.75, 1.0]),
            "{:?}",
            trace.angle_x
        );
        assert!(close(&trace.angle_y, &[0.0, -0.5, -0.25, -0.75, -1.0]));
    }

    #[test]
    fn naoqi_keys_with_dcm_time_in_ms() {
        let text = "Device/SubDeviceList/InertialSensor/AngleY/Sensor/Value,DCM/Time,\
                    Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value\n\
                    0.5,123450,0.1\n0.6,123460,0.2\n0.7,123470,0.3\n";
        let trace = parse(text, 100.0, None).unwrap();
        assert!(!trace.resampled);
        assert_eq!(trace.angle_x, [0.1, 0.2, 0.3]);
        assert_eq!(trace.angle_y, [0.5, 0.6, 0.7]);
        let resampled = parse(text, 50.0, None).unwrap();
        assert!(resampled.resampled);
        assert!(close(&resampled.angle_x, &[0.1, 0.3]));
    }

    fn error(text: &str) -> String {
        parse(text, 100.0, None).unwrap_err().to_string()
    }

    #[test]
    fn refusals_name_the_line() {
        assert_eq!(
            error("t,angle_x\n0,1\n"),
            "line 1: no angle Y (angle_y, AngleY, AngY or the NAOqi key) column"
        );
        assert_eq!(
            error("t,AngX,AngX,AngY\n"),
            "line 1: column AngX appears twice"
        );
        assert_eq!(
            error("t,time,AngX,AngY\n"),
            "line 1: columns t and time hold the same quantity"
        );
        assert_eq!(
            error("t,AngX,AngY\n0,1,2\n\n0.01,1\n"),
            "line 4: 2 cells, the header has 3"
        );
        assert_eq!(
            error("t,AngX,AngY\n0,1,x\n"),
            "line 2: \"x\" is not a number in column AngY"
        );
        assert_eq!(
            error("t,AngX,AngY\n0,1,NaN\n"),
            "line 2: \"NaN\" is not a number in column AngY"
        );
        assert_eq!(
            error("t,AngX,AngY\n0.02,1,1\n0.01,1,1\n"),
            "line 3: time 0.01 s is not after 0.02 s"
        );
        assert_eq!(
            error("t,AngX,AngY\n0,1,1\n10,1,1\n20,1,1\n"),
            "the median time step is 10 s: if column t is in milliseconds, name it t_ms"
        );
        assert_eq!(
            error("t,AngX,AngY\n"),
            "the file has a header but no data row"
        );
        assert_eq!(error(""), "the file is empty");
        assert_eq!(
            parse("t,AngX,AngY\n0,1,1\n", 0.5, None)
                .unwrap_err()
                .to_string(),
            "sample rate 0.5 Hz is outside 1..10000 Hz"
        );
        assert_eq!(
            parse(
                "t,AngX,AngY\n0,1,1\n0.5,1,1\n1,1,1\n101,1,1\n",
                10_000.0,
                None
            )
            .unwrap_err()
            .to_string(),
            "1010001 samples is more than 1000000"
        );
    }

    #[test]
    fn spreadsheet_csv_is_read_as_spreadsheets_write_it() {
        let expected = |x: [f64; 2], y: [f64; 2]| ImuTrace {
            angle_x: x.to_vec(),
            angle_y: y.to_vec(),
            rows: 2,
            resampled: false,
        };
        // A byte-order mark, quoted headers (one with the separator in it), CRLF.
        let excel = "\u{feff}\"t\",\"AngX\",\"AngY\",\"note, free text\"\r\n0,0.1,0.2,\"a, b\"\r\n0.01,0.3,0.4,\r\n";
        assert_eq!(
            parse(excel, 100.0, None).unwrap(),
            expected([0.1, 0.3], [0.2, 0.4])
        );
        // A European spreadsheet: semicolons, decimal commas.
        let semicolons = "t;AngX;AngY\n0;0,1;-0,2\n0,01;0,3;-0,4\n";
        assert_eq!(
            parse(semicolons, 100.0, None).unwrap(),
            expected([0.1, 0.3], [-0.2, -0.4])
        );
        let tabs = "t\tAngX\tAngY\n0\t0.1\t0.2\n0.01\t0.3\t0.4\n";
        assert_eq!(
            parse(tabs, 100.0, None).unwrap(),
            expected([0.1, 0.3], [0.2, 0.4])
        );
        // A given separator wins over the sniffed one.
        assert_eq!(
            parse("t;AngX;AngY\n0;1;1\n", 100.0, Some(b','))
                .unwrap_err()
                .to_string(),
            "line 1: no time (t, time, Time, timestamp in s; t_ms, DCM/Time in ms) column"
        );
        assert_eq!(
            parse("t;AngX;AngY\r\n0;1;1\r\n0,01;x;1\r\n", 100.0, None)
                .unwrap_err()
                .to_string(),
            "line 3: \"x\" is not a number in column AngX"
        );
        assert_eq!(sniff("\"a;b\",c,d"), b',');
        assert_eq!(sniff("t"), b',');
    }

    #[test]
    fn lines_are_counted_once_in_file_order() {
        // Records at 0, after "a\r\n" (the reader stops past the `\r`), after blank lines and
        // a lone `\r`.
        let text = "a\r\nb\n\n\nc\rd\n";
        let mut lines = Lines::new(text);
        assert_eq!(lines.at(0), 1);
        assert_eq!(lines.at(2), 2);
        assert_eq!(lines.at(6), 5);
        assert_eq!(lines.at(9), 6);
        assert_eq!(lines.at(11), 7);
        // Asked out of order, it counts again from the start.
        assert_eq!(lines.at(2), 2);
    }

    #[test]
    fn single_row_is_one_sample() {
        let trace = parse("index,t,AngX,AngY\n0,5,0.1,0.2\n", 100.0, None).unwrap();
        assert_eq!(
            (trace.angle_x, trace.rows, trace.resampled),
            (vec![0.1], 1, false)
        );
    }

    proptest! {
        #[test]
        fn arbitrary_text_never_panics(text in "(t,AngX,AngY\n)?[0-9.,eE\n -]{0,200}", rate in 0.0..20_000.0f64) {
            let _ = parse(&text, rate, None);
        }

        #[test]
        fn arbitrary_unicode_never_panics(text in "\\PC{0,100}") {
            let _ = parse(&text, 100.0, None);
        }
    }
}
