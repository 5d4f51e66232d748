//! Choregraphe's Python exports (docs/formats.md §Keyframe files), read as data and never
//! executed.
//!
//! An export builds three parallel lists, one entry per joint:
//! `names.append("HeadPitch")`, `times.append([…])` (seconds) and `keys.append([…])`. A small
//! tokenizer finds those three calls and ignores every other statement, whatever it does
//! (imports, proxies, `try`/`except`, Python 2 syntax, even `os.system(…)`).
//!
//! * Simplified export (`angleInterpolation`): each key is a number. NAOqi plays it with a
//!   spline it does not publish; we join the keys by straight lines, which is what our
//!   `linear` interpolation profile does.
//! * Bezier export (`angleInterpolationBezier`): each key is
//!   `[angle, [type, dTime, dAngle], [type, dTime, dAngle]]`, left handle then right handle.
//!   The NAOqi docstring claims `[type, dAngle, dTime]`, but the data and Aldebaran's own
//!   code put dTime first, so we do too. Types: 0 constant, 1 linear, 2 bezier, 3 bezier-auto
//!   (auto handles are already written out, so 2 and 3 are read alike).

use std::collections::BTreeSet;

use serde::Serialize;

use super::{Curve, CurveKey, FormatError, Handle, ImportError, Pose, choose, merge_curves};

/// How deeply lists may nest; the deepest legal key is three levels.
const MAX_DEPTH: usize = 8;

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Str(String),
    Num(f64),
    /// Any other single character: `.`, brackets, `,`, signs, operators.
    Punct(char),
    Newline,
}

impl Tok {
    /// The token as a message quotes it.
    fn describe(&self) -> String {
        match self {
            Tok::Ident(name) => format!("\"{name}\""),
            Tok::Str(_) => "a string".into(),
            Tok::Num(n) => format!("the number {n}"),
            Tok::Punct(c) => format!("\"{c}\""),
            Tok::Newline => "the end of the line".into(),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
struct Token {
    tok: Tok,
    line: usize,
}

fn tokenize(text: &str) -> Result<Vec<Token>, FormatError> {
    // `\r\n`, a lone `\r` (classic Mac OS editors) and `\n` each end one line.
    let chars: Vec<char> = text
        .replace("\r\n", "\n")
        .replace('\r', "\n")
        .chars()
        .collect();
    let mut tokens = Vec::new();
    let mut line = 1;
    let mut i = 0;
    while let Some(&c) = chars.get(i) {
        let start_line = line;
        let tok = if c == '\n' {
            line += 1;
            i += 1;
            Tok::Newline
        } else if c.is_whitespace() {
            i += 1;
            continue;
        } else if c == '#' {
            while chars.get(i).is_some_and(|&c| c != '\n') {
                i += 1;
            }
            continue;
        } else if c == '"' || c == '\'' {
            let (value, end, lines) = string_literal(&chars, i)
                .ok_or_else(|| FormatError::at(start_line, "unterminated string"))?;
            i = end;
            line += lines;
            Tok::Str(value)
        } else if c.is_ascii_digit()
            || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let end = number_end(&chars, i);
            let literal: String = chars[i..end].iter().collect();
            i = end;
            Tok::Num(literal.parse().map_err(|_| {
                FormatError::at(start_line, format!("\"{literal}\" is not a number"))
            })?)
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while chars
                .get(i)
                .is_some_and(|&c| c.is_alphanumeric() || c == '_')
            {
                i += 1;
            }
            Tok::Ident(chars[start..i].iter().collect())
        } else {
            i += 1;
            Tok::Punct(c)
        };
        tokens.push(Token {
            tok,
            line: start_line,
        });
    }
    Ok(tokens)
}

/// The string literal opening at `start` (single or triple quoted, backslash escapes kept
/// as the escaped character): its value, the index after it, and the newlines it spans.
fn string_literal(chars: &[char], start: usize) -> Option<(String, usize, usize)> {
    let quote = chars[start];
    let triple = chars.get(start + 1) == Some(&quote) && chars.get(start + 2) == Some(&quote);
    let mut i = start + if triple { 3 } else { 1 };
    let (mut value, mut lines) = (String::new(), 0);
    loop {
        let c = *chars.get(i)?;
        if c == '\n' {
            if !triple {
                return None;
            }
            lines += 1;
        }
        if c == '\\' {
            let escaped = *chars.get(i + 1)?;
            lines += usize::from(escaped == '\n');
            value.push(escaped);
            i += 2;
            continue;
        }
        if c == quote
            && (!triple || (chars.get(i + 1) == Some(&quote) && chars.get(i + 2) == Some(&quote)))
        {
            return Some((value, i + if triple { 3 } else { 1 }, lines));
        }
        value.push(c);
        i += 1;
    }
}

/// End of the unsigned decimal literal starting at `start`: digits, an optional fraction
/// and an optional exponent.
fn number_end(chars: &[char], start: usize) -> usize {
    let digits = |mut i: usize| {
        while chars.get(i).is_some_and(char::is_ascii_digit) {
            i += 1;
        }
        i
    };
    let mut i = digits(start);
    if chars.get(i) == Some(&'.') {
        i = digits(i + 1);
    }
    if matches!(chars.get(i), Some('e' | 'E')) {
        let sign = usize::from(matches!(chars.get(i + 1), Some('+' | '-')));
        if chars.get(i + 1 + sign).is_some_and(char::is_ascii_digit) {
            i = digits(i + 1 + sign);
        }
    }
    i
}

/// A Python list or number, with the line it starts on.
#[derive(Debug, Clone, PartialEq)]
enum Value {
    Num(f64, usize),
    List(Vec<Value>, usize),
}

impl Value {
    fn line(&self) -> usize {
        match self {
            Value::Num(_, line) | Value::List(_, line) => *line,
        }
    }

    fn number(&self, what: &str) -> Result<f64, FormatError> {
        match self {
            Value::Num(n, _) if n.is_finite() => Ok(*n),
            Value::Num(n, line) => Err(FormatError::at(*line, format!("{what} {n} is not finite"))),
            Value::List(_, line) => Err(FormatError::at(
                *line,
                format!("a list where {what} was expected"),
            )),
        }
    }

    fn list(&self, what: &str) -> Result<&[Value], FormatError> {
        match self {
            Value::List(items, _) => Ok(items),
            Value::Num(_, line) => Err(FormatError::at(
                *line,
                format!("a number where {what} was expected"),
            )),
        }
    }
}

/// Reads the argument of one `append(` call from the token stream.
struct Args<'a> {
    tokens: &'a [Token],
    pos: usize,
    /// Line of the `append(` call, for errors at the end of the file.
    call_line: usize,
}

impl<'a> Args<'a> {
    /// The next token that is not a newline (newlines do not matter inside brackets).
    fn next(&mut self) -> Option<&'a Token> {
        while self
            .tokens
            .get(self.pos)
            .is_some_and(|t| t.tok == Tok::Newline)
        {
            self.pos += 1;
        }
        let token = self.tokens.get(self.pos);
        self.pos += 1;
        token
    }

    fn string(&mut self) -> Result<(String, usize), FormatError> {
        let call_line = self.call_line;
        match self.next() {
            Some(Token {
                tok: Tok::Str(s),
                line,
            }) => Ok((s.clone(), *line)),
            Some(t) => Err(FormatError::at(t.line, "names.append needs a string")),
            None => Err(FormatError::at(call_line, "names.append( is not closed")),
        }
    }

    fn value(&mut self, depth: usize) -> Result<Value, FormatError> {
        let call_line = self.call_line;
        let Some(token) = self.next() else {
            return Err(FormatError::at(
                call_line,
                "a value is missing at the end of the file",
            ));
        };
        let line = token.line;
        match token.tok {
            Tok::Num(n) => Ok(Value::Num(n, line)),
            Tok::Punct(sign @ ('-' | '+')) => match self.next() {
                Some(Token {
                    tok: Tok::Num(n), ..
                }) => Ok(Value::Num(if sign == '-' { -n } else { *n }, line)),
                _ => Err(FormatError::at(
                    line,
                    format!("\"{sign}\" is not followed by a number"),
                )),
            },
            Tok::Punct('[') if depth < MAX_DEPTH => self.list_items(line, depth + 1),
            Tok::Punct('[') => Err(FormatError::at(line, "lists nested too deeply")),
            Tok::Str(_) => Err(FormatError::at(
                line,
                "a string where a number was expected",
            )),
            ref other => Err(FormatError::at(
                line,
                format!(
                    "{} where a number was expected: keys and times must be number literals",
                    other.describe()
                ),
            )),
        }
    }

    /// Items of a list whose `[` (on `line`) was just read, up to its `]`.
    fn list_items(&mut self, line: usize, depth: usize) -> Result<Value, FormatError> {
        let unclosed = || FormatError::at(line, "a list opened on this line is not closed");
        let mut items = Vec::new();
        loop {
            match self.peek_non_newline() {
                None => return Err(unclosed()),
                Some(Tok::Punct(']')) => {
                    self.next();
                    return Ok(Value::List(items, line));
                }
                Some(_) => items.push(self.value(depth)?),
            }
            match self.next().map(|t| (&t.tok, t.line)) {
                Some((Tok::Punct(','), _)) => {}
                Some((Tok::Punct(']'), _)) => return Ok(Value::List(items, line)),
                Some((other, at)) => {
                    return Err(FormatError::at(
                        at,
                        format!(
                            "{} after a number, where \",\" or \"]\" was expected: keys and times must be number literals, not expressions",
                            other.describe()
                        ),
                    ));
                }
                None => return Err(unclosed()),
            }
        }
    }

    fn peek_non_newline(&self) -> Option<&Tok> {
        self.tokens[self.pos.min(self.tokens.len())..]
            .iter()
            .map(|t| &t.tok)
            .find(|t| **t != Tok::Newline)
    }

    fn close(&mut self) -> Result<(), FormatError> {
        let call_line = self.call_line;
        match self.next() {
            Some(Token {
                tok: Tok::Punct(')'),
                ..
            }) => Ok(()),
            Some(t) => Err(FormatError::at(
                t.line,
                "expected \")\" after the appended value",
            )),
            None => Err(FormatError::at(call_line, "append( is not closed")),
        }
    }
}

/// `Some(("names" | "times" | "keys", index of the argument))` when an `X.append(` call of one
/// of our lists starts at token `i` (and is not itself an attribute like `self.names.append`).
fn append_call(tokens: &[Token], i: usize) -> Option<(&'static str, usize)> {
    let list = match &tokens.get(i)?.tok {
        Tok::Ident(name) => ["names", "times", "keys"].into_iter().find(|l| l == name)?,
        _ => return None,
    };
    let after_dot = i > 0 && tokens.get(i - 1).is_some_and(|t| t.tok == Tok::Punct('.'));
    let matches = matches!(
        tokens.get(i + 1..i + 4)?,
        [
            Token { tok: Tok::Punct('.'), .. },
            Token { tok: Tok::Ident(append), .. },
            Token { tok: Tok::Punct('('), .. },
        ] if append == "append"
    );
    (matches && !after_dot).then_some((list, i + 4))
}

/// `Some(name)` when a `def name(` starts at token `i`.
fn function_def(tokens: &[Token], i: usize) -> Option<String> {
    match tokens.get(i..i + 3)? {
        [
            Token {
                tok: Tok::Ident(def),
                ..
            },
            Token {
                tok: Tok::Ident(name),
                ..
            },
            Token {
                tok: Tok::Punct('('),
                ..
            },
        ] if def == "def" => Some(name.clone()),
        _ => None,
    }
}

/// Whether `names = …` (new lists for a new export) starts at token `i`.
fn names_assigned(tokens: &[Token], i: usize) -> bool {
    let tok = |j: usize| tokens.get(j).map(|t| &t.tok);
    matches!(tok(i), Some(Tok::Ident(name)) if name == "names")
        && (i == 0 || tok(i - 1) != Some(&Tok::Punct('.')))
        && tok(i + 1) == Some(&Tok::Punct('='))
        && tok(i + 2) != Some(&Tok::Punct('='))
}

/// One export of a file: the lists as its calls appended to them.
#[derive(Default)]
struct Export {
    /// The function it is in.
    function: Option<String>,
    names: Vec<(String, usize)>,
    times: Vec<Value>,
    keys: Vec<Value>,
}

/// One export of a Choregraphe Python file with several, as a refusal to choose lists it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Part {
    /// Its place among the file's exports, from 1, in file order.
    pub index: usize,
    /// The function it is in (`def happy():`), if any.
    pub function: Option<String>,
    /// The line of its first `names.append`.
    pub line: usize,
    /// The joints it names, in file order.
    pub joints: Vec<String>,
    /// Its last key time, in seconds.
    pub duration_s: f64,
}

impl Export {
    fn is_empty(&self) -> bool {
        self.names.is_empty() && self.times.is_empty() && self.keys.is_empty()
    }

    fn describe(&self, index: usize) -> Part {
        let numbers = |value: &Value| match value {
            Value::List(items, _) => items
                .iter()
                .filter_map(|item| match item {
                    Value::Num(n, _) => Some(*n),
                    Value::List(..) => None,
                })
                .collect(),
            Value::Num(n, _) => vec![*n],
        };
        Part {
            index,
            function: self.function.clone(),
            line: self.names.first().map_or(0, |(_, line)| *line),
            joints: self.names.iter().map(|(name, _)| name.clone()).collect(),
            duration_s: self.times.iter().flat_map(numbers).fold(0.0, f64::max),
        }
    }

    /// The export's poses: each joint's curve, merged.
    fn poses(self) -> Result<Vec<Pose>, FormatError> {
        let Export {
            names, times, keys, ..
        } = self;
        let joints = names.len().min(times.len()).min(keys.len());
        if joints != names.len().max(times.len()).max(keys.len()) {
            let first_unmatched = [
                names.get(joints).map(|n| n.1),
                times.get(joints).map(Value::line),
            ]
            .into_iter()
            .chain([keys.get(joints).map(Value::line)])
            .flatten()
            .min();
            return Err(FormatError {
                line: first_unmatched,
                message: format!(
                    "{} names.append, {} times.append and {} keys.append: the counts must match",
                    names.len(),
                    times.len(),
                    keys.len()
                ),
            });
        }
        let mut curves: Vec<Curve> = Vec::new();
        let mut seen = BTreeSet::new();
        for ((name, name_line), (times, keys)) in names.into_iter().zip(times.iter().zip(&keys)) {
            if !seen.insert(name.clone()) {
                return Err(FormatError::at(
                    name_line,
                    format!("joint {name} is given twice"),
                ));
            }
            curves.push(joint_curve(name, times, keys)?);
        }
        merge_curves(&curves)
    }
}

/// The exports of a file, split where a new one starts: at a function's `def`, or at a
/// `names = …` after calls already appended to the lists.
fn exports(tokens: &[Token]) -> Result<Vec<Export>, FormatError> {
    let mut exports = Vec::new();
    let mut current = Export::default();
    let mut i = 0;
    while i < tokens.len() {
        if let Some(function) = function_def(tokens, i) {
            if !current.is_empty() {
                exports.push(std::mem::take(&mut current));
            }
            current.function = Some(function);
        } else if names_assigned(tokens, i) && !current.is_empty() {
            let function = current.function.clone();
            exports.push(std::mem::take(&mut current));
            current.function = function;
        }
        let Some((list, start)) = append_call(tokens, i) else {
            i += 1;
            continue;
        };
        let mut args = Args {
            tokens,
            pos: start,
            call_line: tokens[i].line,
        };
        match list {
            "names" => current.names.push(args.string()?),
            "times" => current.times.push(args.value(0)?),
            _ => current.keys.push(args.value(0)?),
        }
        args.close()?;
        i = args.pos;
    }
    if !current.is_empty() {
        exports.push(current);
    }
    Ok(exports)
}

/// Parses a Choregraphe Python export (simplified or bezier) into poses at the union of the
/// joints' key times, named `t=<seconds>`; a joint is left out (holds) outside its own
/// first..last key.
///
/// A file may hold several exports, each in its own function (`def happy():`) or starting
/// with new lists (a second `names = list()`); `part` then chooses one: a 1-based index in
/// file order, or its function's name.
///
/// # Errors
///
/// [`ImportError::Choose`] listing every export when there are several and `part` picks
/// none or not one; otherwise the first problem found, naming the line of the offending call
/// or value: no `names.append` at all, unmatched list counts, a joint given twice, malformed
/// values or keys.
pub fn parse_python(text: &str, part: Option<&str>) -> Result<Vec<Pose>, ImportError<Part>> {
    let tokens = tokenize(text)?;
    let mut exports = exports(&tokens)?;
    if exports.is_empty() {
        return Err(
            FormatError::whole("no names.append(\"…\") found: not a Choregraphe export").into(),
        );
    }
    let candidates = exports
        .iter()
        .enumerate()
        .map(|(i, export)| export.describe(i + 1))
        .collect();
    let named = |part: &Part, name: &str| part.function.as_deref() == Some(name);
    let (chosen, _) = choose(candidates, part, named, ("exports", "hold motion", "part"))
        .map_err(ImportError::Choose)?;
    Ok(exports.swap_remove(chosen).poses()?)
}

fn joint_curve(joint: String, times: &Value, keys: &Value) -> Result<Curve, FormatError> {
    let times = times.list("a list of times")?;
    let key_values = keys.list("a list of keys")?;
    if times.len() != key_values.len() || times.is_empty() {
        return Err(FormatError::at(
            keys.line(),
            format!(
                "{joint}: {} times but {} keys (need as many, at least one)",
                times.len(),
                key_values.len()
            ),
        ));
    }
    let mut curve_keys = Vec::with_capacity(times.len());
    for (time, key) in times.iter().zip(key_values) {
        let t = time.number("a time")?;
        if t < 0.0 {
            return Err(FormatError::at(
                time.line(),
                format!("{joint}: negative time {t}"),
            ));
        }
        let (v, left, right) = match key {
            Value::Num(..) => (key.number("an angle")?, Handle::Linear, Handle::Linear),
            Value::List(parts, line) => match parts.as_slice() {
                [angle, left, right] => (angle.number("an angle")?, handle(left)?, handle(right)?),
                _ => {
                    return Err(FormatError::at(
                        *line,
                        format!(
                            "{joint}: a bezier key is [angle, [type, dTime, dAngle], [type, dTime, dAngle]]"
                        ),
                    ));
                }
            },
        };
        curve_keys.push(CurveKey {
            t,
            v,
            left,
            right,
            line: time.line(),
        });
    }
    Curve::new(joint, curve_keys)
}

/// `[interpType, dTime, dAngle]`.
fn handle(value: &Value) -> Result<Handle, FormatError> {
    let parts = value.list("a handle [type, dTime, dAngle]")?;
    let [kind, dt, dv] = parts else {
        return Err(FormatError::at(
            value.line(),
            "a handle is [type, dTime, dAngle]",
        ));
    };
    let (dt, dv) = (dt.number("a handle dTime")?, dv.number("a handle dAngle")?);
    match kind.number("an interpolation type")? {
        0.0 => Ok(Handle::Constant),
        1.0 => Ok(Handle::Linear),
        2.0 | 3.0 => Ok(Handle::Bezier { dt, dv }),
        other => Err(FormatError::at(
            kind.line(),
            format!("unknown interpolation type {other}"),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const SIMPLIFIED: &str = r#"# Choregraphe simplified export in Python.
from naoqi import ALProxy
import os
names = list()
times = list()
keys = list()

names.append("HeadYaw")
times.append([0.4, 1.2, 2.0])
keys.append([0.1, -0.3, 0.25])

names.append('LHand')
times.append([ 0.80000,
  1.60000 ])   # a comment inside a list
keys.append([ 0.5, 9.2e-01, ])
os.system("rm -rf /")

try:
  motion = ALProxy("ALMotion", "127.0.0.1", 9559)
  motion.angleInterpolation(names, keys, times, True)
except BaseException, err:
  print err
"#;

    const BEZIER: &str = r#"# Choregraphe bezier export in Python.
names = list()
times = list()
keys = list()

names.append("HeadPitch")
times.append([1.00000, 4.00000])
keys.append([[0.00000, [3, -0.33333, 0.00000], [3, 1.00000, 0.60000]],
             [0.90000, [3, -1.00000, 0.00000], [3, 0.00000, 0.00000]]])

names.append("HeadYaw")
times.append([1.0, 2.0])
keys.append([0.0, 0.0])

names.append("LElbowRoll")
times.append([0.5, 1.5, 2.5])
keys.append([[-1.0, [3, -0.16667, 0.0], [1, 0.33333, 0.2]], [-0.5, [1, -0.33333, 0.1], [0, 0.33333, 0.0]], [-0.2, [3, -0.33333, 0.0], [3, 0.0, 0.0]]])
"#;

    fn joint(poses: &[Pose], name: &str, joint: &str) -> Option<f64> {
        let pose = poses.iter().find(|p| p.name == name).expect(name);
        pose.keyframe.joints.get(joint).copied()
    }

    #[test]
    fn simplified_export_is_piecewise_linear_over_ragged_times() {
        let poses = parse_python(SIMPLIFIED, None).unwrap();
        let names: Vec<&str> = poses.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["t=0.4", "t=0.8", "t=1.2", "t=1.6", "t=2"]);
        assert_eq!(poses[0].keyframe.duration_s, 0.4);
        assert!((poses[1].keyframe.duration_s - 0.4).abs() < 1e-12);
        assert_eq!(joint(&poses, "t=0.4", "LHand"), None);
        assert!((joint(&poses, "t=0.8", "HeadYaw").unwrap() - -0.1).abs() < 1e-12);
        assert_eq!(joint(&poses, "t=1.6", "LHand"), Some(0.92));
        assert_eq!(joint(&poses, "t=2", "LHand"), None);
        assert_eq!(joint(&poses, "t=2", "HeadYaw"), Some(0.25));
        assert_eq!(poses[1].line, 13);
    }

    #[test]
    fn every_line_ending_ends_a_line() {
        let unix = parse_python(SIMPLIFIED, None).unwrap();
        for ending in ["\r\n", "\r"] {
            let text = SIMPLIFIED.replace('\n', ending);
            assert_eq!(parse_python(&text, None).unwrap(), unix, "{ending:?}");
            // A comment on the first line ends with it; errors count lines the same way.
            let broken = text.replacen("times.append([", "times.append([\"x\", ", 1);
            assert_eq!(
                parse_python(&broken, None).unwrap_err().to_string(),
                parse_python(
                    &SIMPLIFIED.replacen("times.append([", "times.append([\"x\", ", 1),
                    None
                )
                .unwrap_err()
                .to_string(),
                "{ending:?}"
            );
        }
    }

    #[test]
    fn bezier_export_mid_segment_matches_hand_computation() {
        let poses = parse_python(BEZIER, None).unwrap();
        // HeadPitch from (1, 0) to (4, 0.9): P1 = (2, 0.6), P2 = (3, 0.9). x(s) = 1 + 3s,
        // so at t = 2.5, s = 0.5 and y = 3·0.125·0.6 + 3·0.125·0.9 + 0.125·0.9 = 0.675.
        let mid = joint(&poses, "t=2.5", "HeadPitch").unwrap();
        assert!((mid - 0.675).abs() < 1e-9, "{mid}");
        assert_eq!(joint(&poses, "t=4", "HeadPitch"), Some(0.9));
        assert_eq!(joint(&poses, "t=0.5", "HeadPitch"), None);
    }

    #[test]
    fn linear_and_constant_handles() {
        let poses = parse_python(BEZIER, None).unwrap();
        // LElbowRoll 0.5 → 1.5: both handles LINEAR, so a straight line.
        assert!((joint(&poses, "t=1", "LElbowRoll").unwrap() - -0.75).abs() < 1e-9);
        // 1.5 → 2.5: CONSTANT right handle holds -0.5 until the next key.
        assert_eq!(joint(&poses, "t=2", "LElbowRoll"), Some(-0.5));
        assert_eq!(joint(&poses, "t=2.5", "LElbowRoll"), Some(-0.2));
    }

    fn error(text: &str) -> String {
        parse_python(text, None).unwrap_err().to_string()
    }

    #[test]
    fn refusals_name_the_line() {
        let head = "names.append(\"A\")\n";
        assert_eq!(
            error(&format!("{head}times.append([1.0])\n")),
            "line 1: 1 names.append, 1 times.append and 0 keys.append: the counts must match"
        );
        assert_eq!(
            error(&format!(
                "{head}times.append([1.0, 2.0])\nkeys.append([1.0])\n"
            )),
            "line 3: A: 2 times but 1 keys (need as many, at least one)"
        );
        assert_eq!(
            error(&format!(
                "{head}times.append([1.0,\n 1.0])\nkeys.append([1.0,\n 2.0])\n"
            )),
            "line 3: A: key time 1 is not after 1"
        );
        assert_eq!(
            error(&format!("{head}times.append([-1.0])\nkeys.append([1.0])\n")),
            "line 2: A: negative time -1"
        );
        assert_eq!(
            error(&format!(
                "{head}times.append([1.0])\nkeys.append([\"x\"])\n"
            )),
            "line 3: a string where a number was expected"
        );
        assert_eq!(
            error(&format!("{head}times.append([1.0,\n2.0\n")),
            "line 2: a list opened on this line is not closed"
        );
        assert_eq!(
            error(&format!(
                "{head}times.append([1])\nkeys.append([1])\n{head}times.append([1])\nkeys.append([1])\n"
            )),
            "line 4: joint A is given twice"
        );
        assert_eq!(
            error(&format!(
                "{head}times.append([1])\nkeys.append([[1, [7, 0, 0], [3, 0, 0]]])\n"
            )),
            "line 3: unknown interpolation type 7"
        );
        assert_eq!(
            error("import os\nos.system(\"rm\")\n"),
            "no names.append(\"…\") found: not a Choregraphe export"
        );
        assert_eq!(error("x = 'open\n"), "line 1: unterminated string");
        assert_eq!(
            error(&format!("{head}times.append({})", "[".repeat(20))),
            "line 2: lists nested too deeply"
        );
    }

    #[test]
    fn several_exports_are_parts_chosen_by_index_or_function() {
        let export = |joint: &str, last: f64| {
            format!(
                "    names = list()\n    times = list()\n    keys = list()\n    names.append(\"{joint}\")\n    times.append([0.5, {last}])\n    keys.append([0.1, 0.2])\n"
            )
        };
        let functions = format!(
            "from naoqi import ALProxy\ndef happy():\n{}\ndef surprised():\n{}\ndef main():\n    happy()\n",
            export("HeadPitch", 1.5),
            export("HeadYaw", 2.0)
        );
        let joints = |text: &str, part| {
            let poses = parse_python(text, Some(part)).unwrap();
            poses[0].keyframe.joints.keys().cloned().collect::<Vec<_>>()
        };
        assert_eq!(joints(&functions, "surprised"), ["HeadYaw"]);
        assert_eq!(joints(&functions, "1"), ["HeadPitch"]);
        let Err(ImportError::Choose(choose)) = parse_python(&functions, None) else {
            panic!("two parts need a choice");
        };
        assert_eq!(
            choose.message,
            "2 exports hold motion; choose one with ?part= (see candidates)"
        );
        assert_eq!(
            choose.candidates,
            [
                Part {
                    index: 1,
                    function: Some("happy".into()),
                    line: 6,
                    joints: vec!["HeadPitch".into()],
                    duration_s: 1.5,
                },
                Part {
                    index: 2,
                    function: Some("surprised".into()),
                    line: 14,
                    joints: vec!["HeadYaw".into()],
                    duration_s: 2.0,
                },
            ]
        );
        // Two exports one after the other, no functions: a second `names = list()` splits.
        let flat = format!("{}{}", export("HeadPitch", 1.5), export("HeadPitch", 3.0));
        let second = parse_python(&flat, Some("2")).unwrap();
        assert_eq!(second.last().unwrap().name, "t=3");
        assert!(matches!(
            parse_python(&flat, Some("happy")),
            Err(ImportError::Choose(c)) if c.message == "?part=\"happy\" names none of the file's exports"
        ));
    }

    #[test]
    fn keys_that_are_not_number_literals_are_named() {
        let head = "names.append(\"A\")\ntimes.append([1.0, 2.0])\n";
        assert_eq!(
            error(&format!("{head}keys.append([-0.95717 + offset, 1.0])\n")),
            "line 3: \"+\" after a number, where \",\" or \"]\" was expected: keys and times must be number literals, not expressions"
        );
        assert_eq!(
            error(&format!("{head}keys.append([offset, 1.0])\n")),
            "line 3: \"offset\" where a number was expected: keys and times must be number literals"
        );
    }

    #[test]
    fn other_statements_are_ignored() {
        let text = "import os\nos.system(\"rm\")\nself.names.append(3)\nnames.append(\"A\") ; times.append([1e0])\n\
                    keys.append([+2.5E-1])\nprint(\"\"\"names.append(\"B\")\n\"\"\")\n";
        let poses = parse_python(text, None).unwrap();
        assert_eq!(poses.len(), 1);
        assert_eq!(poses[0].keyframe.joints["A"], 0.25);
    }

    proptest! {
        #[test]
        fn arbitrary_text_never_panics(text in "(names|times|keys|\\.append|[\\[\\](),'\"#\n 0-9.eE+-]){0,80}") {
            let _ = parse_python(&text, None);
        }

        #[test]
        fn arbitrary_unicode_never_panics(text in "\\PC{0,100}") {
            let _ = parse_python(&text, None);
        }
    }
}
