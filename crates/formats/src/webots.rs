//! Webots `.motion` files (docs/formats.md §Keyframe files, §Export to Webots): a
//! `#WEBOTS_MOTION,V1.0,<joints…>` header, then one `time,name,values…` line per pose.
//!
//! Webots reads these with `strtok` and `sscanf`, which silently accept empty fields, blanks
//! and trailing garbage after numbers; this parser refuses all of those so that a typo is
//! reported instead of turning into a wrong pose. It keeps Webots' other rules: CRLF is fine,
//! the first empty line ends the file, `*` means "no value for this joint in this pose".
//!
//! Webots' NAO has no `LHand`/`RHand` motor but eight finger motors per hand,
//! `LPhalanx1..8`/`RPhalanx1..8`; [`parse`] folds them into `LHand`/`RHand` and [`write()`]
//! spreads a hand value over its eight phalanx columns.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

use super::{FormatError, Pose};
use profeasm_core::domain::Keyframe;

/// Our hand joints and the prefix of the Webots phalanx motors that stand for each.
const HANDS: [(&str, &str); 2] = [("LHand", "LPhalanx"), ("RHand", "RPhalanx")];
/// Webots' NAO has `LPhalanx1..8` and `RPhalanx1..8`.
const PHALANGES_PER_HAND: usize = 8;

/// What a value column of the file feeds.
enum Column {
    /// A joint of ours, by name.
    Joint(String),
    /// A phalanx of hand `HANDS[i]`.
    Phalanx(usize),
}

/// Parses a Webots motion file into poses (one per line; durations are the differences of the
/// line times, the first pose lasting its own time).
///
/// A hand's value is the mean of its non-`*` phalanx values in that pose (all `*`: the hand
/// is left out of the keyframe). A file with both `LHand` and `LPhalanx…` columns is refused.
///
/// # Errors
///
/// The first problem found, with its line: a bad header, time, name or value, a wrong number
/// of values, times that do not increase, or no pose at all.
pub fn parse(text: &str) -> Result<Vec<Pose>, FormatError> {
    let mut lines = text
        .split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .zip(1..);
    let columns = match lines.next() {
        Some((header, _)) if !header.is_empty() => {
            parse_header(header).map_err(|error| names_on_the_next_line(error, text))?
        }
        _ => return Err(FormatError::at(1, "the file is empty")),
    };
    let mut poses: Vec<Pose> = Vec::new();
    let mut previous: Option<(u64, &str)> = None;
    for (text, line) in lines.take_while(|(l, _)| !l.is_empty()) {
        let fields: Vec<&str> = text.split(',').collect();
        let time_text = fields[0];
        let time_ms = parse_time(time_text).ok_or_else(|| {
            FormatError::at(
                line,
                format!("\"{time_text}\" is not a time (MS, S:MS or M:S:MS, digits only)"),
            )
        })?;
        if let Some((before_ms, before_text)) = previous
            && time_ms <= before_ms
        {
            return Err(FormatError::at(
                line,
                format!("time {time_text} is not after {before_text}"),
            ));
        }
        let name = match fields.get(1) {
            Some(name) if !name.is_empty() => name.to_string(),
            _ => return Err(FormatError::at(line, "the pose has no name")),
        };
        let values = &fields[2..];
        if values.len() != columns.len() {
            return Err(FormatError::at(
                line,
                format!("{} values for {} joints", values.len(), columns.len()),
            ));
        }
        let joints = pose_joints(&columns, values, line)?;
        let elapsed_ms = previous.map_or(time_ms, |(before_ms, _)| time_ms - before_ms);
        poses.push(Pose {
            name,
            line,
            keyframe: Keyframe {
                duration_s: elapsed_ms as f64 / 1000.0,
                joints,
            },
        });
        previous = Some((time_ms, time_text));
    }
    if poses.is_empty() {
        return Err(FormatError::at(2, "the file has a header but no pose"));
    }
    Ok(poses)
}

/// A header without joints whose next line holds names rather than a time: the names
/// belong on the first line.
fn names_on_the_next_line(error: FormatError, text: &str) -> FormatError {
    let second = text.lines().nth(1).unwrap_or("");
    let first_cell = second.split(',').next().unwrap_or("").trim();
    if error.message == NO_JOINT && parse_time(first_cell).is_none() && !first_cell.is_empty() {
        FormatError::at(
            2,
            format!(
                "the joint names must be on the first line, after #WEBOTS_MOTION,V1.0, (\"{first_cell}\" on line 2 is not a time)"
            ),
        )
    } else {
        error
    }
}

/// What [`parse_header`] says of a header without joints.
const NO_JOINT: &str = "the header names no joint";

/// The value columns a header names, checked: `#WEBOTS_MOTION,V1.0` first, no empty or
/// repeated name, and not both a hand and its phalanges.
fn parse_header(header: &str) -> Result<Vec<Column>, FormatError> {
    let mut tokens = header.split(',');
    if tokens.next() != Some("#WEBOTS_MOTION") {
        return Err(FormatError::at(
            1,
            "the header does not start with #WEBOTS_MOTION",
        ));
    }
    match tokens.next() {
        Some("V1.0") => {}
        other => {
            return Err(FormatError::at(
                1,
                format!(
                    "unsupported version \"{}\" (only V1.0)",
                    other.unwrap_or("")
                ),
            ));
        }
    }
    let mut seen = BTreeSet::new();
    let mut columns = Vec::new();
    for name in tokens {
        if name.is_empty() {
            return Err(FormatError::at(1, "empty joint name in the header"));
        }
        if !seen.insert(name) {
            return Err(FormatError::at(
                1,
                format!("joint {name} appears twice in the header"),
            ));
        }
        columns.push(match phalanx_hand(name) {
            Some(hand) => Column::Phalanx(hand),
            None => Column::Joint(name.to_string()),
        });
    }
    if columns.is_empty() {
        return Err(FormatError::at(1, NO_JOINT));
    }
    for (hand, (hand_name, prefix)) in HANDS.iter().enumerate() {
        let has_phalanx = columns
            .iter()
            .any(|c| matches!(c, Column::Phalanx(h) if *h == hand));
        if has_phalanx && seen.contains(hand_name) {
            return Err(FormatError::at(
                1,
                format!("the header has both {hand_name} and {prefix}… columns"),
            ));
        }
    }
    Ok(columns)
}

/// `Some(i)` when `name` is one of hand `HANDS[i]`'s phalanx motors.
fn phalanx_hand(name: &str) -> Option<usize> {
    HANDS.iter().position(|(_, prefix)| {
        name.strip_prefix(prefix)
            .is_some_and(|n| matches!(n.as_bytes(), [b'1'..=b'8']))
    })
}

/// `MS`, `S:MS` or `M:S:MS` (digits only) as integer milliseconds; the last field may exceed 999.
fn parse_time(text: &str) -> Option<u64> {
    let fields: Vec<&str> = text.split(':').collect();
    if fields.len() > 3
        || fields
            .iter()
            .any(|f| f.is_empty() || !f.bytes().all(|b| b.is_ascii_digit()))
    {
        return None;
    }
    fields
        .iter()
        .rev()
        .zip([1, 1000, 60_000])
        .try_fold(0u64, |total, (field, weight)| {
            total.checked_add(field.parse::<u64>().ok()?.checked_mul(weight)?)
        })
}

/// The joints one pose line sets, phalanges folded into their hand.
fn pose_joints(
    columns: &[Column],
    values: &[&str],
    line: usize,
) -> Result<BTreeMap<String, f64>, FormatError> {
    let mut joints = BTreeMap::new();
    // Running mean and count of each hand's phalanges; a running mean gives back a value
    // written to all eight columns exactly.
    let mut hands = [(0.0, 0u32); 2];
    for (column, text) in columns.iter().zip(values) {
        if *text == "*" {
            continue;
        }
        let value = text
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                let joint = match column {
                    Column::Joint(name) => name.clone(),
                    Column::Phalanx(hand) => format!("a {} column", HANDS[*hand].1),
                };
                FormatError::at(line, format!("\"{text}\" is not a number for {joint}"))
            })?;
        match column {
            Column::Joint(name) => {
                joints.insert(name.clone(), value);
            }
            Column::Phalanx(hand) => {
                let (mean, count) = &mut hands[*hand];
                *count += 1;
                *mean += (value - *mean) / f64::from(*count);
            }
        }
    }
    for ((mean, count), (hand_name, _)) in hands.into_iter().zip(HANDS) {
        if count > 0 {
            joints.insert(hand_name.to_string(), mean);
        }
    }
    Ok(joints)
}

/// Writes keyframes as a Webots motion file.
///
/// Columns are the sorted union of the keyframes' joint names, `LHand`/`RHand` becoming their
/// eight phalanx columns with the same value; a joint missing from a keyframe, or with a
/// non-finite value, is written `*`. Poses are named `Pose1…`. A pose's time is the running
/// sum of durations rounded to whole ms (negative totals become 0); Webots needs strictly
/// increasing times, so a rounded time that is not after the previous one is written as the
/// previous time + 1 ms. Times are `MM:SS:mmm` with unbounded minutes; values use Rust's
/// shortest round-trip formatting. Joint names must not contain `,` or line breaks, and at
/// least one keyframe with one joint is needed for [`parse`] to read the result back.
pub fn write(keyframes: &[Keyframe]) -> String {
    let names: BTreeSet<&str> = keyframes
        .iter()
        .flat_map(|k| k.joints.keys().map(String::as_str))
        .collect();
    let phalanges = |name: &str| {
        HANDS
            .iter()
            .find(|(hand, _)| *hand == name)
            .map(|(_, prefix)| *prefix)
    };
    let mut out = String::from("#WEBOTS_MOTION,V1.0");
    for name in &names {
        match phalanges(name) {
            Some(prefix) => (1..=PHALANGES_PER_HAND).for_each(|i| {
                let _ = write!(out, ",{prefix}{i}");
            }),
            None => {
                let _ = write!(out, ",{name}");
            }
        }
    }
    out.push('\n');
    let mut total_s = 0.0;
    let mut previous_ms: Option<u64> = None;
    for (index, keyframe) in keyframes.iter().enumerate() {
        total_s += keyframe.duration_s;
        // `as` saturates: NaN and negative totals become 0.
        let mut ms = (total_s * 1000.0).round() as u64;
        if let Some(before) = previous_ms
            && ms <= before
        {
            ms = before.saturating_add(1);
        }
        previous_ms = Some(ms);
        let _ = write!(
            out,
            "{:02}:{:02}:{:03},Pose{}",
            ms / 60_000,
            ms / 1000 % 60,
            ms % 1000,
            index + 1
        );
        for name in &names {
            let cell = match keyframe.joints.get(*name) {
                Some(value) if value.is_finite() => value.to_string(),
                _ => "*".to_string(),
            };
            let repeat = if phalanges(name).is_some() {
                PHALANGES_PER_HAND
            } else {
                1
            };
            for _ in 0..repeat {
                out.push(',');
                out.push_str(&cell);
            }
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn fixture(name: &str) -> String {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/webots/");
        std::fs::read_to_string(format!("{dir}{name}")).unwrap()
    }

    const FIXTURES: [&str; 6] = [
        "HandWave.motion",
        "Shoot.motion",
        "SideStepLeftLoop.motion",
        "Stand.motion",
        "TaiChi.motion",
        "TurnRight40.motion",
    ];

    fn keyframes(poses: Vec<Pose>) -> Vec<Keyframe> {
        poses.into_iter().map(|p| p.keyframe).collect()
    }

    fn error(text: &str) -> String {
        parse(text).unwrap_err().to_string()
    }

    #[test]
    fn hand_wave_has_holds() {
        let poses = parse(&fixture("HandWave.motion")).unwrap();
        assert_eq!(poses.len(), 37);
        assert_eq!(poses[0].keyframe.joints.len(), 3);
        assert_eq!(poses[0].keyframe.joints["LShoulderPitch"], 1.5);
        assert!(
            poses[1..]
                .iter()
                .all(|p| !p.keyframe.joints.contains_key("LShoulderPitch"))
        );
        assert_eq!(poses[1].keyframe.duration_s, 0.04);
        assert_eq!(poses[1].line, 3);
        let total: u64 = poses
            .iter()
            .map(|p| (p.keyframe.duration_s * 1000.0).round() as u64)
            .sum();
        assert_eq!(total, 5000);
    }

    #[test]
    fn turn_right_accepts_ms_fields_past_999() {
        let poses = parse(&fixture("TurnRight40.motion")).unwrap();
        assert_eq!(poses.len(), 72);
        let total: u64 = poses
            .iter()
            .map(|p| (p.keyframe.duration_s * 1000.0).round() as u64)
            .sum();
        assert_eq!(total, 2272);
        assert!(poses.iter().skip(1).all(|p| p.keyframe.duration_s == 0.032));
    }

    #[test]
    fn side_step_without_final_newline() {
        let text = fixture("SideStepLeftLoop.motion");
        assert!(!text.ends_with('\n'));
        let poses = parse(&text).unwrap();
        assert_eq!(poses.len(), 49);
        assert_eq!(poses[48].keyframe.joints.len(), 20);
    }

    #[test]
    fn stand_is_one_pose_at_one_second() {
        let poses = parse(&fixture("Stand.motion")).unwrap();
        assert_eq!(poses.len(), 1);
        assert_eq!(poses[0].keyframe.duration_s, 1.0);
        assert_eq!(poses[0].keyframe.joints.len(), 12);
    }

    #[test]
    fn tai_chi_starts_at_three_seconds_with_hands() {
        let poses = parse(&fixture("TaiChi.motion")).unwrap();
        assert_eq!(poses.len(), 25);
        assert_eq!(poses[0].keyframe.duration_s, 3.0);
        let joints = &poses[0].keyframe.joints;
        assert!(joints.contains_key("LHand") && joints.contains_key("RHand"));
        assert!(!joints.keys().any(|j| j.contains("Phalanx")));
        assert_eq!(joints.len(), 40 - 2 * 7);
    }

    #[test]
    fn fixtures_survive_write_and_parse() {
        for name in FIXTURES {
            let first = keyframes(parse(&fixture(name)).unwrap());
            let again = keyframes(parse(&write(&first)).unwrap());
            assert_eq!(first, again, "{name}");
        }
    }

    #[test]
    fn hand_is_the_mean_of_given_phalanges() {
        let text = "#WEBOTS_MOTION,V1.0,HeadYaw,LPhalanx1,LPhalanx2,RPhalanx1\n\
                    0,a,0,0.2,0.4,*\n";
        let joints = &parse(text).unwrap()[0].keyframe.joints;
        assert!((joints["LHand"] - 0.3).abs() < 1e-12);
        assert!(!joints.contains_key("RHand"));
        assert_eq!(
            error("#WEBOTS_MOTION,V1.0,LHand,LPhalanx1\n0,a,1,1\n"),
            "line 1: the header has both LHand and LPhalanx… columns"
        );
    }

    #[test]
    fn time_forms_crlf_and_blank_line_end() {
        let text = "#WEBOTS_MOTION,V1.0,A\r\n5,p,1\r\n1:000,p,2\r\n1:1:1,p,3\r\n\r\ngarbage\n";
        let poses = parse(text).unwrap();
        let durations: Vec<f64> = poses.iter().map(|p| p.keyframe.duration_s).collect();
        assert_eq!(durations, [0.005, 0.995, 60.001]);
    }

    #[test]
    fn broken_files_are_refused_with_their_line() {
        let h = "#WEBOTS_MOTION,V1.0,A,B,LHipRoll\n";
        assert_eq!(error(""), "line 1: the file is empty");
        assert_eq!(
            error("#WEBOTS,V1.0,A\n0,p,1\n"),
            "line 1: the header does not start with #WEBOTS_MOTION"
        );
        assert_eq!(
            error("#WEBOTS_MOTION,V2.0,A\n0,p,1\n"),
            "line 1: unsupported version \"V2.0\" (only V1.0)"
        );
        assert_eq!(
            error("#WEBOTS_MOTION,V1.0\n0,p\n"),
            "line 1: the header names no joint"
        );
        assert_eq!(
            error("#WEBOTS_MOTION,V1.0\nHeadYaw,HeadPitch\n0,p,1,2\n"),
            "line 2: the joint names must be on the first line, after #WEBOTS_MOTION,V1.0, (\"HeadYaw\" on line 2 is not a time)"
        );
        assert_eq!(
            error("#WEBOTS_MOTION,V1.0,A,A\n"),
            "line 1: joint A appears twice in the header"
        );
        assert_eq!(error(h), "line 2: the file has a header but no pose");
        let cases = [
            ("0,p,1,2\n", "line 2: 2 values for 3 joints"),
            ("0,p,1,2,3,4\n", "line 2: 4 values for 3 joints"),
            ("0,p,1,,3\n", "line 2: \"\" is not a number for B"),
            (
                "0,p,1,2,abc\n",
                "line 2: \"abc\" is not a number for LHipRoll",
            ),
            (
                "0,p,1,2,3x\n",
                "line 2: \"3x\" is not a number for LHipRoll",
            ),
            (
                "0,p,1,2,inf\n",
                "line 2: \"inf\" is not a number for LHipRoll",
            ),
            (
                "00:00:080,p,1,2,3\n00:00:040,p,1,2,3\n",
                "line 3: time 00:00:040 is not after 00:00:080",
            ),
            ("0,p,1,2,3\n0,q,1,2,3\n", "line 3: time 0 is not after 0"),
            (
                "0,p,1,2,3\n# comment\n",
                "line 3: \"# comment\" is not a time (MS, S:MS or M:S:MS, digits only)",
            ),
            ("0,,1,2,3\n", "line 2: the pose has no name"),
            ("0\n", "line 2: the pose has no name"),
        ];
        for (body, expected) in cases {
            assert_eq!(error(&format!("{h}{body}")), expected);
        }
        for bad in ["0 0", "0.5", "1:2:3:4", "-1", ":5", ""] {
            assert!(
                error(&format!("{h}{bad},p,1,2,3\n")).starts_with("line 2: \""),
                "{bad}"
            );
        }
    }

    #[test]
    fn write_rounds_and_keeps_times_increasing() {
        let kf = |d: f64, v: Option<f64>| Keyframe {
            duration_s: d,
            joints: v.into_iter().map(|v| ("RHand".to_string(), v)).collect(),
        };
        let text = write(&[
            kf(0.0004, Some(0.5)),
            kf(0.0002, None),
            kf(61.5, Some(f64::NAN)),
        ]);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "#WEBOTS_MOTION,V1.0,RPhalanx1,RPhalanx2,RPhalanx3,RPhalanx4,RPhalanx5,RPhalanx6,RPhalanx7,RPhalanx8"
        );
        assert_eq!(lines[1], "00:00:000,Pose1,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5");
        assert_eq!(lines[2], "00:00:001,Pose2,*,*,*,*,*,*,*,*");
        assert_eq!(lines[3], "01:01:501,Pose3,*,*,*,*,*,*,*,*");
        assert!(text.ends_with('\n'));
    }

    fn keyframes_in_whole_ms() -> impl Strategy<Value = Vec<Keyframe>> {
        let joint = prop::sample::select(vec![
            "HeadYaw",
            "LHand",
            "RHand",
            "LKneePitch",
            "RAnkleRoll",
        ]);
        let joints = prop::collection::btree_map(joint.prop_map(String::from), -3.0..3.0f64, 0..5);
        let ms = (
            0u64..5000,
            prop::collection::vec((1u64..200_000, joints.clone()), 0..20),
        );
        (ms, joints.prop_filter("a joint", |j| !j.is_empty())).prop_map(
            |((first_ms, rest), first)| {
                std::iter::once((first_ms, first))
                    .chain(rest)
                    .map(|(ms, joints)| Keyframe {
                        duration_s: ms as f64 / 1000.0,
                        joints,
                    })
                    .collect()
            },
        )
    }

    proptest! {
        #[test]
        fn write_then_parse_gives_the_keyframes_back(keyframes in keyframes_in_whole_ms()) {
            prop_assert_eq!(self::keyframes(parse(&write(&keyframes)).unwrap()), keyframes);
        }

        #[test]
        fn arbitrary_text_never_panics(text in "(#WEBOTS_MOTION,V1.0,)?[A-Za-z0-9:,.*#\r\n -]{0,200}") {
            let _ = parse(&text);
        }

        #[test]
        fn arbitrary_unicode_never_panics(text in "\\PC{0,100}") {
            let _ = parse(&text);
        }
    }
}
