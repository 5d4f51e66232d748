//! Choregraphe timelines: `behavior.xar` (and `box.xar`) and the libqicore `.anim` file
//! (docs/formats.md §Keyframe files).
//!
//! The motion is the one `Timeline` (or `.anim` root `Animation`) whose `ActuatorList` has
//! unmuted `ActuatorCurve`s with `Key`s; nested flow-diagram timelines have none and are
//! skipped. Elements are matched by local name, since the namespace changed between
//! Choregraphe versions. Keys become Bézier curves exactly as Choregraphe sends them to
//! `angleInterpolationBezier`, then are merged like the Python exports.

use std::collections::BTreeSet;

use roxmltree::{Document, Node};

use serde::Serialize;

use super::{Curve, CurveKey, FormatError, Handle, ImportError, Pose, choose, merge_curves};

/// One degree in radians, for curves in degrees.
const DEGREE: f64 = std::f64::consts::PI / 180.0;

/// A timeline of a `.xar` that holds motion, as a refusal to choose lists it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Timeline {
    /// Its place among the file's timelines that hold motion, from 1, in document order.
    pub index: usize,
    /// The names of the `Box` elements around it, outermost first, joined by `/`.
    pub box_path: String,
    /// Its frames a second, as given (25 by default).
    pub fps: Option<f64>,
    /// The first and last key frame of its unmuted curves.
    pub first_frame: Option<i64>,
    /// See `first_frame`.
    pub last_frame: Option<i64>,
    /// The joints its unmuted curves move, in file order.
    pub joints: Vec<String>,
    /// Its line.
    pub line: usize,
}

/// Parses a `.xar` or `.anim` document into poses at the union of its curves' key times.
///
/// The motion is the one timeline with unmuted curve keys; where there are several,
/// `timeline` chooses: a 1-based index in document order, or the name of its box, or a path
/// of box names (`Parent/Child`) ending at it.
///
/// Time = (frame − start_frame) / fps (defaults 25 fps, start_frame 0); keys before
/// start_frame are dropped. Values are scaled by the curve unit: `0` degrees, `1` as-is,
/// `-1`/`None`/absent degrees except for LHand/RHand (as-is). A key without tangents gets
/// Choregraphe's bezier-auto handles (slope from its neighbours when it lies between them,
/// else flat; limited so no control point passes a neighbour's value; each handle a third of
/// the neighbouring interval); a key with a left and a right `Tangent` uses them (abscissa in
/// frames, ordinate in the curve unit).
///
/// # Errors
///
/// [`ImportError::Choose`] listing every timeline when several hold motion and `timeline`
/// picks none or not one; otherwise the first problem found, with its line where there is
/// one: XML that is not well-formed or nests too deep, no timeline with motion, bad numbers,
/// units or tangents.
pub fn parse(text: &str, timeline: Option<&str>) -> Result<Vec<Pose>, ImportError<Timeline>> {
    if nesting_depth(text.as_bytes()) > MAX_NESTING {
        return Err(FormatError::whole(format!(
            "elements nest more than {MAX_NESTING} deep: not a Choregraphe file"
        ))
        .into());
    }
    let doc = Document::parse(text)
        .map_err(|e| FormatError::at(e.pos().row as usize, format!("not well-formed XML: {e}")))?;
    // roxmltree's `text_pos_at` counts the lines from the start of the text at every call,
    // which made a file of many keys quadratic: the line breaks are found once instead, and a
    // node's line is the breaks before it (roxmltree's rows, which count `\n` alone).
    let breaks: Vec<usize> = text.match_indices('\n').map(|(at, _)| at).collect();
    let line = |node: Node<'_, '_>| breaks.partition_point(|&at| at < node.range().start) + 1;
    let root = doc.root_element();
    let motions: Vec<Node<'_, '_>> = doc
        .descendants()
        .filter(|n| n.has_tag_name("Timeline") || (*n == root && n.has_tag_name("Animation")))
        .filter(|n| active_curves(*n).next().is_some())
        .collect();
    if motions.is_empty() {
        return Err(FormatError::whole(
            "no Timeline with unmuted ActuatorCurve keys: the file holds no motion",
        )
        .into());
    }
    let candidates: Vec<Timeline> = motions
        .iter()
        .enumerate()
        .map(|(i, &node)| describe(node, i + 1, line(node)))
        .collect();
    let named = |candidate: &Timeline, path: &str| {
        candidate.box_path == path || candidate.box_path.ends_with(&format!("/{path}"))
    };
    let (chosen, _) = choose(
        candidates,
        timeline,
        named,
        ("timelines", "hold motion", "timeline"),
    )
    .map_err(ImportError::Choose)?;
    Ok(curves_of(motions[chosen], &line)?)
}

/// What a refusal to choose says of a timeline with motion.
fn describe(timeline: Node<'_, '_>, index: usize, line: usize) -> Timeline {
    let boxes: Vec<&str> = timeline
        .ancestors()
        .filter(|n| n.has_tag_name("Box"))
        .map(|n| n.attribute("name").unwrap_or(""))
        .collect();
    let frames: Vec<i64> = active_curves(timeline)
        .flat_map(|curve| children(curve, "Key"))
        .filter_map(|key| key.attribute("frame")?.parse().ok())
        .collect();
    Timeline {
        index,
        box_path: boxes.into_iter().rev().collect::<Vec<_>>().join("/"),
        fps: timeline.attribute("fps").and_then(|f| f.parse().ok()),
        first_frame: frames.iter().min().copied(),
        last_frame: frames.iter().max().copied(),
        joints: active_curves(timeline)
            .filter_map(|curve| curve.attribute("actuator").map(str::to_owned))
            .collect(),
        line,
    }
}

/// The poses of one timeline with motion.
fn curves_of(
    timeline: Node<'_, '_>,
    line: &dyn Fn(Node<'_, '_>) -> usize,
) -> Result<Vec<Pose>, FormatError> {
    let fps = match timeline.attribute("fps") {
        None => 25.0,
        Some(text) => text
            .parse::<f64>()
            .ok()
            .filter(|f| f.is_finite() && *f > 0.0)
            .ok_or_else(|| {
                FormatError::at(
                    line(timeline),
                    format!("fps \"{text}\" is not a positive number"),
                )
            })?,
    };
    let start_frame = match timeline.attribute("start_frame") {
        None => 0,
        Some(text) => integer(text, "start_frame", line(timeline))?,
    };
    let mut curves: Vec<Curve> = Vec::new();
    let mut seen = BTreeSet::new();
    for curve in active_curves(timeline) {
        let at = line(curve);
        let joint = curve
            .attribute("actuator")
            .ok_or_else(|| FormatError::at(at, "ActuatorCurve without actuator"))?;
        if !seen.insert(joint) {
            return Err(FormatError::at(
                at,
                format!("joint {joint} has two unmuted curves"),
            ));
        }
        let is_hand = joint == "LHand" || joint == "RHand";
        let scale = match curve.attribute("unit") {
            Some("0") => DEGREE,
            Some("1") => 1.0,
            None | Some("-1" | "None") if is_hand => 1.0,
            None | Some("-1" | "None") => DEGREE,
            Some(other) => return Err(FormatError::at(at, format!("unknown unit \"{other}\""))),
        };
        let units = Units {
            fps,
            start_frame,
            scale,
        };
        if let Some(curve) = joint_curve(joint, curve, units, line)? {
            curves.push(curve);
        }
    }
    if curves.is_empty() {
        return Err(FormatError::at(
            line(timeline),
            "every key is before start_frame",
        ));
    }
    merge_curves(&curves)
}

/// roxmltree parses nested elements recursively, so hostile nesting would overflow the stack
/// (already at a few hundred levels in a debug build); Choregraphe files nest a few dozen.
const MAX_NESTING: usize = 128;

/// The deepest element nesting in `xml`, found by a scan that skips comments, CDATA,
/// processing instructions, declarations and quoted attribute values. It only has to be
/// good enough to bound the depth before roxmltree sees the text; roxmltree checks the rest.
fn nesting_depth(xml: &[u8]) -> usize {
    let after = |from: usize, end: &[u8]| {
        xml.get(from..)
            .and_then(|rest| rest.windows(end.len()).position(|w| w == end))
            .map_or(xml.len(), |at| from + at + end.len())
    };
    let (mut i, mut depth, mut deepest) = (0, 0usize, 0);
    while let Some(at) = xml
        .get(i..)
        .and_then(|rest| rest.iter().position(|&c| c == b'<'))
    {
        i += at;
        let rest = &xml[i..];
        i = if rest.starts_with(b"<!--") {
            after(i, b"-->")
        } else if rest.starts_with(b"<![CDATA[") {
            after(i, b"]]>")
        } else if rest.starts_with(b"<?") {
            after(i, b"?>")
        } else if rest.starts_with(b"<!") {
            after(i, b">")
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            after(i, b">")
        } else {
            let mut quote = None;
            let mut end = i + 1;
            while let Some(&c) = xml.get(end) {
                match quote {
                    None if c == b'>' => break,
                    None if c == b'"' || c == b'\'' => quote = Some(c),
                    Some(q) if c == q => quote = None,
                    _ => {}
                }
                end += 1;
            }
            if xml.get(end.wrapping_sub(1)) != Some(&b'/') {
                depth += 1;
                deepest = deepest.max(depth);
            }
            end + 1
        };
    }
    deepest
}

/// Children of `parent` with local name `name`.
fn children<'a, 'i>(
    parent: Node<'a, 'i>,
    name: &'static str,
) -> impl Iterator<Item = Node<'a, 'i>> {
    parent.children().filter(move |n| n.has_tag_name(name))
}

/// The unmuted curves with at least one key of a timeline's actuator lists.
fn active_curves<'a, 'i>(timeline: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    children(timeline, "ActuatorList")
        .flat_map(|list| children(list, "ActuatorCurve"))
        .filter(|c| !matches!(c.attribute("mute"), Some("1" | "true")))
        .filter(|c| children(*c, "Key").next().is_some())
}

/// How a curve's frames and values become seconds and the joint's unit.
#[derive(Clone, Copy)]
struct Units {
    fps: f64,
    start_frame: i64,
    scale: f64,
}

fn integer(text: &str, what: &str, line: usize) -> Result<i64, FormatError> {
    text.parse()
        .map_err(|_| FormatError::at(line, format!("{what} \"{text}\" is not a whole number")))
}

fn number(node: Node<'_, '_>, attribute: &str, line: usize) -> Result<f64, FormatError> {
    let text = node.attribute(attribute).ok_or_else(|| {
        FormatError::at(
            line,
            format!("{} without {attribute}", node.tag_name().name()),
        )
    })?;
    text.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| FormatError::at(line, format!("{attribute} \"{text}\" is not a number")))
}

/// The curve of one `ActuatorCurve`, or `None` when all its keys are before start_frame.
fn joint_curve(
    joint: &str,
    curve: Node<'_, '_>,
    units: Units,
    line: &dyn Fn(Node<'_, '_>) -> usize,
) -> Result<Option<Curve>, FormatError> {
    let mut keys = Vec::new();
    let mut auto = Vec::new();
    for key in children(curve, "Key") {
        let at = line(key);
        let frame = integer(key.attribute("frame").unwrap_or(""), "frame", at)?;
        let t = frame.saturating_sub(units.start_frame) as f64 / units.fps;
        let v = number(key, "value", at)? * units.scale;
        let tangents: Vec<Node<'_, '_>> = children(key, "Tangent").collect();
        let (left, right) = match tangents.as_slice() {
            [] => (Handle::Linear, Handle::Linear),
            [a, b] => match (a.attribute("side"), b.attribute("side")) {
                (Some("left"), Some("right")) => (tangent(*a, units, at)?, tangent(*b, units, at)?),
                (Some("right"), Some("left")) => (tangent(*b, units, at)?, tangent(*a, units, at)?),
                _ => {
                    return Err(FormatError::at(
                        at,
                        "a Key's two Tangents must be left and right",
                    ));
                }
            },
            _ => {
                return Err(FormatError::at(
                    at,
                    format!("a Key has 0 or 2 Tangents, not {}", tangents.len()),
                ));
            }
        };
        auto.push(tangents.is_empty());
        keys.push(CurveKey {
            t,
            v,
            left,
            right,
            line: at,
        });
    }
    let mut curve = Curve::new(joint.to_string(), keys)?;
    let frame_zero = -(units.start_frame as f64) / units.fps;
    let resolved: Vec<CurveKey> = curve
        .keys
        .iter()
        .enumerate()
        .map(|(i, key)| {
            if !auto[i] {
                return key.clone();
            }
            let before = i.checked_sub(1).and_then(|j| curve.keys.get(j));
            let (left, right) = auto_handles(before, key, curve.keys.get(i + 1), frame_zero);
            CurveKey {
                left,
                right,
                ..key.clone()
            }
        })
        .filter(|key| key.t >= 0.0)
        .collect();
    curve.keys = resolved;
    Ok((!curve.keys.is_empty()).then_some(curve))
}

fn tangent(node: Node<'_, '_>, units: Units, line: usize) -> Result<Handle, FormatError> {
    match node.attribute("interpType") {
        Some("linear") => Ok(Handle::Linear),
        Some("constant") => Ok(Handle::Constant),
        Some("bezier") => Ok(Handle::Bezier {
            dt: number(node, "abscissaParam", line)? / units.fps,
            dv: number(node, "ordinateParam", line)? * units.scale,
        }),
        other => Err(FormatError::at(
            line,
            format!("unknown Tangent interpType \"{}\"", other.unwrap_or("")),
        )),
    }
}

/// Choregraphe's bezier-auto handles for `key` between its neighbours, as Choregraphe computes
/// them when it sends a timeline to `angleInterpolationBezier`.
///
/// The slope β is (v₊ − v₋)/(t₊ − t₋) when the key's value lies strictly between its
/// neighbours' values, else 0 (flat at extrema and at the first and last key). β is then
/// limited so that neither control point passes the neighbouring key's value (first against
/// the right neighbour, then the left, as Choregraphe does). Each handle spans a third of the
/// neighbouring interval. The first key's left neighbour time is the timeline's frame 0
/// (`frame_zero`, in seconds relative to start_frame); the last key's right handle is (0, 0).
/// A first key's left handle never shapes a segment, so frame_zero only fills it in.
fn auto_handles(
    before: Option<&CurveKey>,
    key: &CurveKey,
    after: Option<&CurveKey>,
    frame_zero: f64,
) -> (Handle, Handle) {
    let beta = match (before, after) {
        (Some(b), Some(a)) if (b.v < key.v && key.v < a.v) || (a.v < key.v && key.v < b.v) => {
            let slope = (a.v - b.v) / (a.t - b.t);
            let right_limit = 3.0 * (a.v - key.v).abs() / (a.t - key.t);
            let left_limit = 3.0 * (key.v - b.v).abs() / (key.t - b.t);
            slope
                .max(-right_limit)
                .min(right_limit)
                .max(-left_limit)
                .min(left_limit)
        }
        _ => 0.0,
    };
    let left_dt = (before.map_or(frame_zero, |b| b.t) - key.t).min(0.0) / 3.0;
    let right_dt = after.map_or(0.0, |a| (a.t - key.t) / 3.0);
    (
        Handle::Bezier {
            dt: left_dt,
            dv: left_dt * beta,
        },
        Handle::Bezier {
            dt: right_dt,
            dv: right_dt * beta,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn wrap(timeline: &str) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8" ?>
<ChoregrapheProject xmlns="http://www.aldebaran-robotics.com/schema/choregraphe/project.xsd" xar_version="3">
  <Box name="root" id="-1">
    {timeline}
  </Box>
</ChoregrapheProject>
"#
        )
    }

    fn joint(poses: &[Pose], name: &str, joint: &str) -> Option<f64> {
        let pose = poses.iter().find(|p| p.name == name).expect(name);
        pose.keyframe.joints.get(joint).copied()
    }

    const TIMELINE: &str = r#"<Timeline enable="1" fps="10" start_frame="2" size="100">
      <BehaviorLayer name="behavior_layer1">
        <BehaviorKeyframe name="keyframe1" index="1">
          <Diagram>
            <Box name="Leds" id="2">
              <Timeline enable="0" fps="25" start_frame="0" />
            </Box>
          </Diagram>
        </BehaviorKeyframe>
      </BehaviorLayer>
      <ActuatorList model="Nao">
        <ActuatorCurve name="value" actuator="HeadYaw" mute="0" unit="0">
          <Key frame="1" value="90" />
          <Key frame="12" value="0" />
          <Key frame="22" value="-90" />
        </ActuatorCurve>
        <ActuatorCurve name="value" actuator="LHand" mute="0" unit="1">
          <Key frame="7" value="0.2">
            <Tangent side="right" interpType="linear" abscissaParam="3" ordinateParam="0" />
            <Tangent side="left" interpType="linear" abscissaParam="-3" ordinateParam="0" />
          </Key>
          <Key frame="17" value="0.8" />
        </ActuatorCurve>
        <ActuatorCurve name="value" actuator="RHand" mute="0" unit="-1">
          <Key frame="12" value="0.4">
            <Tangent side="left" interpType="bezier" abscissaParam="-3" ordinateParam="0" />
            <Tangent side="right" interpType="constant" abscissaParam="3" ordinateParam="0" />
          </Key>
          <Key frame="22" value="1" />
        </ActuatorCurve>
        <ActuatorCurve name="value" actuator="HeadPitch" mute="1" unit="0">
          <Key frame="12" value="10" />
        </ActuatorCurve>
        <!-- <ActuatorCurve name="value" actuator="LKneePitch" mute="0" unit="0">
          <Key frame="12" value="10" />
        </ActuatorCurve> -->
        <ActuatorCurve name="value" actuator="LAnklePitch" mute="0" unit="0" />
      </ActuatorList>
    </Timeline>"#;

    #[test]
    fn timeline_keys_become_poses() {
        let poses = parse(&wrap(TIMELINE), None).unwrap();
        let names: Vec<&str> = poses.iter().map(|p| p.name.as_str()).collect();
        // frame 1 is before start_frame 2 and dropped.
        assert_eq!(names, ["t=0.5", "t=1", "t=1.5", "t=2"]);
        assert_eq!(poses[0].keyframe.duration_s, 0.5);
        assert_eq!(poses[0].line, 21);
        let joints: Vec<&String> = poses
            .iter()
            .flat_map(|p| p.keyframe.joints.keys())
            .collect();
        assert!(
            !joints
                .iter()
                .any(|j| *j == "HeadPitch" || *j == "LKneePitch" || *j == "LAnklePitch")
        );
        // HeadYaw in degrees; frame 12 = 1 s is a key.
        assert_eq!(joint(&poses, "t=1", "HeadYaw"), Some(0.0));
        assert_eq!(joint(&poses, "t=2", "HeadYaw"), Some(-90.0 * DEGREE));
        // LHand unit 1, linear tangents on its first key and auto flat on the last one.
        assert_eq!(joint(&poses, "t=0.5", "LHand"), Some(0.2));
        assert_eq!(joint(&poses, "t=1.5", "LHand"), Some(0.8));
        assert_eq!(joint(&poses, "t=2", "LHand"), None);
        // RHand unit -1 (a hand: as-is), constant right tangent holds 0.4 until frame 22.
        assert_eq!(joint(&poses, "t=1.5", "RHand"), Some(0.4));
        assert_eq!(joint(&poses, "t=2", "RHand"), Some(1.0));
    }

    #[test]
    fn auto_tangents_follow_choregraphe() {
        let key = |t, v| CurveKey {
            t,
            v,
            left: Handle::Linear,
            right: Handle::Linear,
            line: 1,
        };
        // Middle key strictly between its neighbours: β = (3 − 0)/(3 − 0) = 1, unclamped.
        let (l, r) = auto_handles(
            Some(&key(0.0, 0.0)),
            &key(1.5, 1.5),
            Some(&key(3.0, 3.0)),
            0.0,
        );
        assert_eq!(l, Handle::Bezier { dt: -0.5, dv: -0.5 });
        assert_eq!(r, Handle::Bezier { dt: 0.5, dv: 0.5 });
        // Close to the right neighbour: β limited to 3·0.1/1.5 = 0.2 so the right control
        // point lands exactly on the neighbour's value.
        let (_, r) = auto_handles(
            Some(&key(0.0, 0.0)),
            &key(1.5, 2.9),
            Some(&key(3.0, 3.0)),
            0.0,
        );
        let Handle::Bezier { dt, dv } = r else {
            panic!("{r:?}")
        };
        assert!((dt - 0.5).abs() < 1e-12 && (dv - 0.1).abs() < 1e-12);
        // An extremum, and the first and last keys, are flat; the last right handle is empty.
        let (_, r) = auto_handles(
            Some(&key(0.0, 0.0)),
            &key(1.0, 5.0),
            Some(&key(2.0, 0.0)),
            0.0,
        );
        assert_eq!(
            r,
            Handle::Bezier {
                dt: 1.0 / 3.0,
                dv: 0.0
            }
        );
        let (l, _) = auto_handles(None, &key(0.9, 1.0), Some(&key(2.0, 0.0)), -0.06);
        assert!(matches!(l, Handle::Bezier { dt, dv: 0.0 } if (dt - -0.32).abs() < 1e-12));
        assert_eq!(
            auto_handles(Some(&key(0.0, 0.0)), &key(1.0, 1.0), None, 0.0).1,
            Handle::Bezier { dt: 0.0, dv: 0.0 }
        );
    }

    #[test]
    fn auto_tangent_curve_value_mid_segment() {
        // Two keys 0° → 90° over frames 0..30 at 30 fps: both auto handles are flat with a
        // third of the interval, so x(s) = s and y(0.5) = 45° (by symmetry).
        let poses = parse(&wrap(
            r#"<Timeline fps="30"><ActuatorList model="">
              <ActuatorCurve actuator="HeadYaw" unit="0"><Key frame="0" value="0"/><Key frame="30" value="90"/></ActuatorCurve>
              <ActuatorCurve actuator="HeadPitch" unit="0"><Key frame="10" value="0"/></ActuatorCurve>
            </ActuatorList></Timeline>"#,
        ), None)
        .unwrap();
        // At 1/3 s: s = 1/3, y = 90°·(3·(1/3)²·(2/3) + (1/3)³) = 90°·7/27.
        let value = joint(&poses, "t=0.333333", "HeadYaw").unwrap();
        assert!((value - 90.0 * 7.0 / 27.0 * DEGREE).abs() < 1e-9, "{value}");
    }

    #[test]
    fn anim_root_and_explicit_bezier_tangents() {
        let anim = r#"<?xml version="1.0"?>
<Animation xmlns:editor="http://www.ald.softbankrobotics.com/animation/editor" fps="25" start_frame="0" format_version="4">
  <ActuatorList model="nao">
    <ActuatorCurve name="value" actuator="LElbowRoll" mute="0" unit="0">
      <Key frame="0" value="0"><Tangent side="left" interpType="bezier" abscissaParam="0" ordinateParam="0"/>
        <Tangent side="right" interpType="bezier" abscissaParam="25" ordinateParam="60"/></Key>
      <Key frame="75" value="90"><Tangent side="left" interpType="bezier" abscissaParam="-25" ordinateParam="0"/>
        <Tangent side="right" interpType="bezier" abscissaParam="0" ordinateParam="0"/></Key>
    </ActuatorCurve>
    <ActuatorCurve name="value" actuator="HeadYaw" unit="0"><Key frame="37" value="1"/><Key frame="38" value="1"/></ActuatorCurve>
  </ActuatorList>
</Animation>"#;
        let poses = parse(anim, None).unwrap();
        // P0 = (0, 0°), P1 = (1 s, 60°), P2 = (2 s, 90°), P3 = (3 s, 90°): x(s) = 3s, so at
        // frame 37 (1.48 s, an instant thanks to HeadYaw) s = 1.48/3.
        let value = joint(&poses, "t=1.48", "LElbowRoll").unwrap();
        let s = 1.48 / 3.0;
        let y = 3.0 * (1.0 - s) * (1.0 - s) * s * 60.0
            + 3.0 * (1.0 - s) * s * s * 90.0
            + s * s * s * 90.0;
        assert!(
            (value - y * DEGREE).abs() < 1e-9,
            "{value} vs {}",
            y * DEGREE
        );
    }

    fn error(text: &str) -> String {
        parse(text, None).unwrap_err().to_string()
    }

    #[test]
    fn a_timeline_is_chosen_by_index_box_name_or_box_path() {
        let curve = |joint: &str, frames: [u32; 2]| {
            format!(
                r#"<ActuatorList><ActuatorCurve actuator="{joint}" unit="0"><Key frame="{}" value="1"/><Key frame="{}" value="2"/></ActuatorCurve></ActuatorList>"#,
                frames[0], frames[1]
            )
        };
        let boxes = format!(
            "<Box name=\"Wave\"><Timeline fps=\"10\">{}</Timeline></Box>\n\
             <Box name=\"Nod\"><Box name=\"Wave\"><Timeline>{}</Timeline></Box></Box>\n\
             <Box name=\"Idle\"><Timeline /></Box>",
            curve("LShoulderPitch", [1, 20]),
            curve("HeadPitch", [5, 30])
        );
        let text = wrap(&boxes);
        let joints = |selector| {
            let poses = parse(&text, Some(selector)).unwrap();
            poses[0].keyframe.joints.keys().cloned().collect::<Vec<_>>()
        };
        assert_eq!(joints("1"), ["LShoulderPitch"]);
        assert_eq!(joints("2"), ["HeadPitch"]);
        assert_eq!(joints("Nod/Wave"), ["HeadPitch"]);
        assert_eq!(joints("root/Wave"), ["LShoulderPitch"]);
        let refusal = |selector| match parse(&text, selector) {
            Err(ImportError::Choose(choose)) => choose,
            other => panic!("{selector:?}: {other:?}"),
        };
        let without = refusal(None);
        assert_eq!(
            without.message,
            "2 timelines hold motion; choose one with ?timeline= (see candidates)"
        );
        assert_eq!(
            without.candidates,
            [
                Timeline {
                    index: 1,
                    box_path: "root/Wave".into(),
                    fps: Some(10.0),
                    first_frame: Some(1),
                    last_frame: Some(20),
                    joints: vec!["LShoulderPitch".into()],
                    line: 4,
                },
                Timeline {
                    index: 2,
                    box_path: "root/Nod/Wave".into(),
                    fps: None,
                    first_frame: Some(5),
                    last_frame: Some(30),
                    joints: vec!["HeadPitch".into()],
                    line: 5,
                },
            ]
        );
        assert_eq!(
            refusal(Some("Wave")).message,
            "?timeline=\"Wave\" names 2 of the file's timelines; choose by index"
        );
        assert_eq!(
            refusal(Some("Idle")).message,
            "?timeline=\"Idle\" names none of the file's timelines"
        );
        assert_eq!(
            refusal(Some("3")).message,
            "?timeline=3: the file has 2 timelines, numbered from 1"
        );
        // One timeline needs no choice, and any selector that picks it works.
        let one = wrap(&format!(
            "<Timeline>{}</Timeline>",
            curve("HeadYaw", [1, 2])
        ));
        assert!(parse(&one, None).is_ok() && parse(&one, Some("1")).is_ok());
    }

    #[test]
    fn refusals() {
        assert_eq!(
            error(&wrap("<Timeline enable=\"0\" />")),
            "no Timeline with unmuted ActuatorCurve keys: the file holds no motion"
        );
        assert!(
            error("<ChoregrapheProject>\n<Box>\n</ChoregrapheProject>")
                .starts_with("line 3: not well-formed XML")
        );
        let one_tangent = r#"<Timeline><ActuatorList><ActuatorCurve actuator="HeadYaw" unit="0">
            <Key frame="1" value="1"><Tangent side="left" interpType="bezier" abscissaParam="-1" ordinateParam="0"/></Key>
            </ActuatorCurve></ActuatorList></Timeline>"#;
        assert_eq!(
            error(&wrap(one_tangent)),
            "line 5: a Key has 0 or 2 Tangents, not 1"
        );
        let bad = |key: &str| {
            error(&wrap(&format!(
                r#"<Timeline><ActuatorList><ActuatorCurve actuator="HeadYaw" unit="0">{key}</ActuatorCurve></ActuatorList></Timeline>"#
            )))
        };
        assert_eq!(
            bad(r#"<Key frame="x" value="1"/>"#),
            "line 4: frame \"x\" is not a whole number"
        );
        assert_eq!(
            bad(r#"<Key frame="1" value="1e999"/>"#),
            "line 4: value \"1e999\" is not a number"
        );
        assert_eq!(
            bad(r#"<Key frame="2" value="1"/><Key frame="2" value="1"/>"#),
            "line 4: HeadYaw: key time 0.08 is not after 0.08"
        );
    }

    #[test]
    fn hostile_nesting_is_refused_before_parsing() {
        let deep = |n| format!("{}{}", "<a x='>'>".repeat(n), "</a>".repeat(n));
        assert_eq!(nesting_depth(deep(5).as_bytes()), 5);
        assert_eq!(
            nesting_depth(b"<a><!-- <b> --><![CDATA[<c>]]><?p <d>?><e/><f x=\"/>\"></f></a>"),
            2
        );
        assert_eq!(
            error(&deep(100_000)),
            "elements nest more than 128 deep: not a Choregraphe file"
        );
        assert!(error(&deep(100)).starts_with("no Timeline"));
    }

    proptest! {
        #[test]
        fn arbitrary_text_never_panics(text in "\\PC{0,200}") {
            let _ = parse(&text, None);
        }

        #[test]
        fn arbitrary_timelines_never_panic(
            fps in "[0-9.-]{0,4}",
            keys in prop::collection::vec(("-?[0-9]{1,3}", "-?[0-9.e]{1,5}"), 0..6),
        ) {
            let keys: String = keys.iter().map(|(f, v)| format!(r#"<Key frame="{f}" value="{v}"/>"#)).collect();
            let _ = parse(&wrap(&format!(
                r#"<Timeline fps="{fps}" start_frame="3"><ActuatorList><ActuatorCurve actuator="A" unit="1">{keys}</ActuatorCurve></ActuatorList></Timeline>"#
            )), None);
        }
    }
}
