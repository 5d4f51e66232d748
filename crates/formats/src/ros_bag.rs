//! ROS 2 bags in MCAP, rosbag2's default storage (docs/formats.md §ROS 2 bags): the torso
//! inertial unit's `sensor_msgs/msg/Imu` messages read into body angles, and body angles
//! written as such a bag (for Foxglove, and for tests).
//!
//! An Imu message's orientation is the rotation from the IMU's frame to a gravity-aligned,
//! z-up frame (REP 103, REP 145). Aldebaran's naoqi_driver publishes the torso's as the
//! fixed-axis roll-pitch-yaw (AngleX, AngleY, AngleZ). The angles are read back from the
//! rotation's up axis, as the simulator measures them (docs/nao-model.md §Inertial unit), so
//! the yaw is ignored: AngleY > 0 is leaning forward, AngleX > 0 leaning to the right.

use std::collections::BTreeMap;
use std::io::Cursor;

use byteorder::{BigEndian, ByteOrder, LittleEndian};
use mcap::sans_io::LinearReaderOptions;
use serde::{Deserialize, Serialize};

use super::imu::{self, ImuTrace};
use super::{FormatError, ImportError, choose};

/// The message type read, as ROS 2 names it in a bag's schemas.
pub const IMU_SCHEMA: &str = "sensor_msgs/msg/Imu";
/// The same type as ROS 1 names it, so that a ROS 1 bag's topic is recognised and refused
/// with a reason.
const ROS1_IMU_SCHEMA: &str = "sensor_msgs/Imu";
/// The topic body angles are written to, as naoqi_driver names the torso's IMU.
pub const TORSO_TOPIC: &str = "/imu/torso";
/// The frame the written orientation is of: the NAO model's torso link.
const TORSO_FRAME: &str = "torso";
/// The largest record or decompressed chunk read, refused before it is allocated: writers cut
/// chunks near 1 MiB (rosbag2: 768 KiB), so only a corrupt or hostile length is larger.
const RECORD_LIMIT_BYTES: usize = 64 << 20;
/// A quaternion this far from unit length is not an orientation.
const UNIT_TOLERANCE: f64 = 0.01;

/// `std_msgs/msg/Header`.
#[derive(Debug, Serialize, Deserialize)]
struct Header {
    stamp_sec: i32,
    stamp_nanosec: u32,
    frame_id: String,
}

/// `geometry_msgs/msg/Quaternion`, `geometry_msgs/msg/Vector3`: CDR writes the fields in
/// declaration order, aligned, with no names.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
struct Quaternion {
    x: f64,
    y: f64,
    z: f64,
    w: f64,
}

#[derive(Debug, Serialize, Deserialize)]
struct Vector3 {
    x: f64,
    y: f64,
    z: f64,
}

/// `sensor_msgs/msg/Imu`.
#[derive(Debug, Serialize, Deserialize)]
struct Imu {
    header: Header,
    orientation: Quaternion,
    orientation_covariance: [f64; 9],
    angular_velocity: Vector3,
    angular_velocity_covariance: [f64; 9],
    linear_acceleration: Vector3,
    linear_acceleration_covariance: [f64; 9],
}

/// The `ros2msg` schema of [`Imu`]: its definition, then each type it uses.
const IMU_DEFINITION: &str = "\
std_msgs/Header header
geometry_msgs/Quaternion orientation
float64[9] orientation_covariance
geometry_msgs/Vector3 angular_velocity
float64[9] angular_velocity_covariance
geometry_msgs/Vector3 linear_acceleration
float64[9] linear_acceleration_covariance
================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
================================================================================
MSG: geometry_msgs/Quaternion
float64 x 0
float64 y 0
float64 z 0
float64 w 1
================================================================================
MSG: geometry_msgs/Vector3
float64 x
float64 y
float64 z
";

/// The CDR encapsulation headers (representation identifier, options) of plain CDR.
const CDR_BE: [u8; 4] = [0, 0, 0, 0];
const CDR_LE: [u8; 4] = [0, 1, 0, 0];

/// An IMU topic of a bag, for choosing among several.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TopicCandidate {
    /// 1-based, in the order the bag first mentions the topics.
    pub index: usize,
    /// The topic's name, which `?topic=` takes.
    pub topic: String,
    /// How many messages it holds.
    pub messages: usize,
    /// From its first message to its last, by the times the recorder logged them.
    pub duration_s: f64,
    /// How the messages are serialised: `cdr` in ROS 2 bags.
    pub message_encoding: String,
}

/// What the first pass learns of an IMU topic.
struct TopicSummary {
    candidate: TopicCandidate,
    first_log_ns: u64,
    last_log_ns: u64,
}

/// The messages of a bag, in file order, with the reader's limits; an MCAP error becomes a
/// [`FormatError`] about the whole file.
fn messages(bag: &[u8]) -> Result<mcap::io::MessageReader<&[u8]>, FormatError> {
    if bag.starts_with(b"SQLite format 3\0") {
        return Err(FormatError::whole(
            "this is a rosbag2 SQLite (.db3) bag; convert it to MCAP with `ros2 bag convert` \
             (or record with the default storage, mcap)",
        ));
    }
    if bag.starts_with(b"#ROSBAG V") {
        return Err(FormatError::whole(
            "this is a ROS 1 bag; convert it to MCAP with `mcap convert`, then record the IMU \
             under ROS 2 or send its angles as CSV",
        ));
    }
    if !bag.starts_with(mcap::MAGIC) {
        return Err(FormatError::whole(
            "not an MCAP file: it does not start with MCAP's magic bytes",
        ));
    }
    Ok(mcap::io::MessageReader::new_with_options(
        bag,
        LinearReaderOptions::default()
            .with_record_length_limit(RECORD_LIMIT_BYTES)
            .with_validate_chunk_crcs(true),
    ))
}

fn not_mcap(error: mcap::McapError) -> FormatError {
    FormatError::whole(format!("not a valid MCAP file: {error}"))
}

/// Whether a channel's schema is the IMU message, in ROS 2's or ROS 1's name.
fn is_imu(channel: &mcap::Channel<'_>) -> bool {
    channel
        .schema
        .as_ref()
        .is_some_and(|s| s.name == IMU_SCHEMA || s.name == ROS1_IMU_SCHEMA)
}

/// The bag's IMU topics, in the order it first mentions them, and a description of its other
/// topics for the message when it has none.
fn imu_topics(bag: &[u8]) -> Result<(Vec<TopicSummary>, BTreeMap<String, String>), FormatError> {
    let mut topics: Vec<TopicSummary> = Vec::new();
    let mut others = BTreeMap::new();
    for message in messages(bag)? {
        let message = message.map_err(not_mcap)?;
        let channel = &message.channel;
        if !is_imu(channel) {
            if !others.contains_key(&channel.topic) {
                let schema = channel
                    .schema
                    .as_ref()
                    .map_or("no schema", |s| s.name.as_str());
                others.insert(channel.topic.clone(), schema.to_string());
            }
            continue;
        }
        let summary = match topics
            .iter_mut()
            .find(|t| t.candidate.topic == channel.topic)
        {
            Some(summary) => summary,
            None => {
                topics.push(TopicSummary {
                    candidate: TopicCandidate {
                        index: topics.len() + 1,
                        topic: channel.topic.clone(),
                        messages: 0,
                        duration_s: 0.0,
                        message_encoding: channel.message_encoding.clone(),
                    },
                    first_log_ns: message.log_time,
                    last_log_ns: message.log_time,
                });
                topics.last_mut().expect("just pushed")
            }
        };
        summary.candidate.messages += 1;
        summary.first_log_ns = summary.first_log_ns.min(message.log_time);
        summary.last_log_ns = summary.last_log_ns.max(message.log_time);
    }
    for summary in &mut topics {
        summary.candidate.duration_s = (summary.last_log_ns - summary.first_log_ns) as f64 / 1e9;
    }
    Ok((topics, others))
}

/// The refusal of a bag without IMU messages, naming what it does hold.
fn no_imu_topic(others: &BTreeMap<String, String>) -> FormatError {
    if others.is_empty() {
        return FormatError::whole("the bag holds no message");
    }
    const NAMED: usize = 10;
    let mut named: Vec<String> = others
        .iter()
        .take(NAMED)
        .map(|(topic, schema)| format!("{topic} ({schema})"))
        .collect();
    if others.len() > NAMED {
        named.push(format!("{} more", others.len() - NAMED));
    }
    FormatError::whole(format!(
        "the bag has no {IMU_SCHEMA} topic; its topics are {}",
        named.join(", ")
    ))
}

/// One IMU message as the trace needs it.
struct Reading {
    stamp_ns: i64,
    log_ns: u64,
    angles: (f64, f64),
}

/// The message's (AngleX, AngleY), or why it has none.
fn decode(data: &[u8]) -> Result<(Imu, (f64, f64)), String> {
    let (encapsulation, payload) = data
        .split_at_checked(4)
        .ok_or("it is shorter than CDR's header")?;
    let decoded = match <[u8; 4]>::try_from(encapsulation).expect("4 bytes") {
        CDR_LE => cdr_encoding::from_bytes::<Imu, LittleEndian>(payload),
        CDR_BE => cdr_encoding::from_bytes::<Imu, BigEndian>(payload),
        [_, id, ..] => {
            return Err(format!(
                "it is in CDR representation 0x{:04x}; only plain CDR (0x0000, 0x0001) is read",
                u16::from_be_bytes([encapsulation[0], id])
            ));
        }
    };
    let (imu, _) = decoded.map_err(|e| format!("it is not a {IMU_SCHEMA} in CDR: {e}"))?;
    if imu.orientation_covariance[0] == -1.0 {
        return Err("its orientation is not given (orientation_covariance[0] is -1)".into());
    }
    let angles = body_angles(imu.orientation)?;
    Ok((imu, angles))
}

/// (AngleX, AngleY) of an orientation (IMU frame → z-up frame), from the rotation matrix R
/// it makes: AngleX = atan2(R21, R22), AngleY = atan2(−R20, √(R21² + R22²)).
fn body_angles(q: Quaternion) -> Result<(f64, f64), String> {
    let Quaternion { x, y, z, w } = q;
    let norm = (x * x + y * y + z * z + w * w).sqrt();
    if !norm.is_finite() || (norm - 1.0).abs() > UNIT_TOLERANCE {
        return Err(format!(
            "its orientation ({x}, {y}, {z}, {w}) is not a unit quaternion"
        ));
    }
    let (x, y, z, w) = (x / norm, y / norm, z / norm, w / norm);
    let r20 = 2.0 * (x * z - w * y);
    let r21 = 2.0 * (y * z + w * x);
    let r22 = 1.0 - 2.0 * (x * x + y * y);
    Ok((r21.atan2(r22), (-r20).atan2(r21.hypot(r22))))
}

/// The orientation with roll AngleX, pitch AngleY and no yaw (tf2's `setRPY`), which
/// [`body_angles`] reads back.
fn orientation(angle_x: f64, angle_y: f64) -> Quaternion {
    let (sr, cr) = (angle_x / 2.0).sin_cos();
    let (sp, cp) = (angle_y / 2.0).sin_cos();
    Quaternion {
        x: sr * cp,
        y: cr * sp,
        z: -sr * sp,
        w: cr * cp,
    }
}

/// Reads a bag's IMU orientations as body angles at `sample_rate_hz` (1 Hz to 10 kHz).
///
/// The bag is MCAP (zstd, lz4 or uncompressed chunks, or none). Its `sensor_msgs/msg/Imu`
/// topic is read; with several, `topic` chooses one by name or 1-based index. Messages are
/// timed by their header stamps, or by the times the recorder logged them when every stamp is
/// zero; they are sorted by that time and brought to the rate as [`crate::imu`] says.
///
/// # Errors
///
/// Not MCAP (a rosbag2 SQLite or ROS 1 bag is named as such), a damaged file, no IMU topic
/// (the bag's topics are listed), several and none chosen (the candidates are listed), a
/// message that is not plain CDR or not an Imu, an orientation not given (covariance −1) or
/// not a unit quaternion, two messages at the same time, or more than 1,000,000 samples.
pub fn parse(
    bag: &[u8],
    sample_rate_hz: f64,
    topic: Option<&str>,
) -> Result<ImuTrace, ImportError<TopicCandidate>> {
    imu::check_rate(sample_rate_hz)?;
    let (topics, others) = imu_topics(bag)?;
    if topics.is_empty() {
        return Err(no_imu_topic(&others).into());
    }
    let candidates = topics.into_iter().map(|t| t.candidate).collect();
    let (chosen, candidates) = choose(
        candidates,
        topic,
        |candidate, name| candidate.topic == name,
        ("IMU topics", "were recorded", "topic"),
    )
    .map_err(ImportError::Choose)?;
    let chosen = &candidates[chosen];
    if chosen.message_encoding != "cdr" {
        return Err(FormatError::whole(format!(
            "topic {} is in {} encoding; only ROS 2's cdr is read",
            chosen.topic, chosen.message_encoding
        ))
        .into());
    }
    if chosen.messages > imu::MAX_SAMPLES {
        return Err(imu::too_many(chosen.messages).into());
    }
    // A second pass over the bag: the first only counted, so only the chosen topic is decoded
    // and held, and a bad message elsewhere cannot refuse it.
    let mut readings = Vec::with_capacity(chosen.messages);
    for message in messages(bag)? {
        let message = message.map_err(not_mcap)?;
        if message.channel.topic != chosen.topic || !is_imu(&message.channel) {
            continue;
        }
        let (imu, angles) = decode(&message.data).map_err(|why| {
            FormatError::whole(format!(
                "message {} of {}: {why}",
                readings.len() + 1,
                chosen.topic
            ))
        })?;
        readings.push(Reading {
            stamp_ns: i64::from(imu.header.stamp_sec) * 1_000_000_000
                + i64::from(imu.header.stamp_nanosec),
            log_ns: message.log_time,
            angles,
        });
    }
    trace(&chosen.topic, readings, sample_rate_hz).map_err(ImportError::from)
}

/// The readings of `topic` in time order, at the robot's rate.
fn trace(
    topic: &str,
    mut readings: Vec<Reading>,
    sample_rate_hz: f64,
) -> Result<ImuTrace, FormatError> {
    let stamped = readings.iter().any(|r| r.stamp_ns != 0);
    let time = |r: &Reading| {
        if stamped {
            r.stamp_ns
        } else {
            i64::try_from(r.log_ns).unwrap_or(i64::MAX)
        }
    };
    readings.sort_by_key(time);
    if let Some(pair) = readings.windows(2).find(|w| time(&w[0]) == time(&w[1])) {
        return Err(FormatError::whole(format!(
            "two messages of {topic} have the same {} {} ns",
            if stamped { "stamp" } else { "log time" },
            time(&pair[0])
        )));
    }
    let start = time(&readings[0]);
    let times: Vec<f64> = readings
        .iter()
        .map(|r| (time(r) - start) as f64 / 1e9)
        .collect();
    let (angle_x, angle_y) = readings.iter().map(|r| r.angles).unzip();
    imu::at_rate(&times, angle_x, angle_y, sample_rate_hz)
}

/// One topic of a bag to write.
#[derive(Debug, Clone, Copy)]
pub struct ImuTopic<'a> {
    /// The topic's name.
    pub topic: &'a str,
    /// Each message's header stamp (ns, also its log time) and orientation (x, y, z, w).
    pub messages: &'a [(u64, [f64; 4])],
}

/// Body angles sampled at `sample_rate_hz` as a bag with one topic, [`TORSO_TOPIC`]: message
/// k is stamped at k/rate s, its orientation the roll AngleX and pitch AngleY with no yaw.
///
/// # Panics
///
/// If the angles differ in length, or as [`write()`].
pub fn write_body_angles(angle_x: &[f64], angle_y: &[f64], sample_rate_hz: f64) -> Vec<u8> {
    assert_eq!(angle_x.len(), angle_y.len(), "one AngleY per AngleX");
    let messages: Vec<(u64, [f64; 4])> = angle_x
        .iter()
        .zip(angle_y)
        .enumerate()
        .map(|(k, (&x, &y))| {
            let Quaternion { x, y, z, w } = orientation(x, y);
            (
                (k as f64 / sample_rate_hz * 1e9).round() as u64,
                [x, y, z, w],
            )
        })
        .collect();
    write(&[ImuTopic {
        topic: TORSO_TOPIC,
        messages: &messages,
    }])
}

/// `topics` as an MCAP bag of `sensor_msgs/msg/Imu` messages in little-endian CDR, in
/// zstd-compressed chunks, as rosbag2 records them. Angular velocity and linear acceleration
/// are marked as not given (covariance −1, REP 145).
///
/// # Panics
///
/// On a stamp past 2^31 s, or more than 65,535 topics.
pub fn write(topics: &[ImuTopic<'_>]) -> Vec<u8> {
    let mut bag = Vec::new();
    let mut writer = mcap::WriteOptions::new()
        .compression(Some(mcap::Compression::Zstd))
        .compression_threads(0)
        .profile("ros2")
        .create(Cursor::new(&mut bag))
        .expect("an in-memory MCAP writer");
    let schema = writer
        .add_schema(IMU_SCHEMA, "ros2msg", IMU_DEFINITION.as_bytes())
        .expect("a first schema");
    let mut not_given = [0.0; 9];
    not_given[0] = -1.0;
    for topic in topics {
        let channel = writer
            .add_channel(schema, topic.topic, "cdr", &BTreeMap::new())
            .expect("under 65,536 topics");
        for (sequence, &(at_ns, [x, y, z, w])) in topic.messages.iter().enumerate() {
            let imu = Imu {
                header: Header {
                    stamp_sec: i32::try_from(at_ns / 1_000_000_000).expect("under 2^31 s"),
                    stamp_nanosec: (at_ns % 1_000_000_000) as u32,
                    frame_id: TORSO_FRAME.into(),
                },
                orientation: Quaternion { x, y, z, w },
                orientation_covariance: [0.0; 9],
                angular_velocity: Vector3 {
                    x: 0.0,
                    y: 0.0,
                    z: 0.0,
                },
                angular_velocity_covariance: not_given,
                linear_acceleration: Vector3 {
                    x: 0.0,
                    y: 0.0,
                    z: 0.0,
                },
                linear_acceleration_covariance: not_given,
            };
            let header = mcap::records::MessageHeader {
                channel_id: channel,
                sequence: sequence as u32,
                log_time: at_ns,
                publish_time: at_ns,
            };
            writer
                .write_to_known_channel(&header, &encode::<LittleEndian>(&imu))
                .expect("writing to memory");
        }
    }
    writer.finish().expect("finishing in memory");
    drop(writer);
    bag
}

/// A message as ROS 2 serialises it: the encapsulation header, then CDR in `BO`'s order.
fn encode<BO: ByteOrder>(imu: &Imu) -> Vec<u8> {
    let little = BO::read_u16(&[1, 0]) == 1;
    let mut data = if little { CDR_LE } else { CDR_BE }.to_vec();
    data.extend(cdr_encoding::to_vec::<Imu, BO>(imu).expect("an Imu serialises"));
    data
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const X: [f64; 3] = [1.0, 0.0, 0.0];
    const Y: [f64; 3] = [0.0, 1.0, 0.0];
    const Z: [f64; 3] = [0.0, 0.0, 1.0];

    /// The Hamilton product a·b of quaternions written (x, y, z, w).
    fn product(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        let [ax, ay, az, aw] = a;
        let [bx, by, bz, bw] = b;
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ]
    }

    /// The rotation by `angle` about the unit `axis`.
    fn about(axis: [f64; 3], angle: f64) -> [f64; 4] {
        let (s, c) = (angle / 2.0).sin_cos();
        [axis[0] * s, axis[1] * s, axis[2] * s, c]
    }

    /// A torso turned by `yaw`, then pitched, then rolled about its own axes.
    fn turned(roll: f64, pitch: f64, yaw: f64) -> [f64; 4] {
        product(product(about(Z, yaw), about(Y, pitch)), about(X, roll))
    }

    /// Messages every 10 ms from t = 0.
    fn every_10_ms(orientations: &[[f64; 4]]) -> Vec<(u64, [f64; 4])> {
        (0..)
            .map(|k| k * 10_000_000)
            .zip(orientations.iter().copied())
            .collect()
    }

    fn read(bag: &[u8], topic: Option<&str>) -> Result<ImuTrace, String> {
        parse(bag, 100.0, topic).map_err(|e| e.to_string())
    }

    /// One channel of a hand-made bag: topic, schema name, message encoding, messages as
    /// (log time in ns, serialised message).
    type RawChannel<'a> = (&'a str, &'a str, &'a str, Vec<(u64, Vec<u8>)>);

    /// A bag written record by record, for what [`write`] never writes.
    fn raw_bag(channels: &[RawChannel<'_>], compression: Option<mcap::Compression>) -> Vec<u8> {
        let mut bag = Vec::new();
        let mut writer = mcap::WriteOptions::new()
            .compression(compression)
            .compression_threads(0)
            .create(Cursor::new(&mut bag))
            .unwrap();
        for (topic, schema, encoding, messages) in channels {
            let schema = writer.add_schema(schema, "ros2msg", b"").unwrap();
            let channel = writer
                .add_channel(schema, topic, encoding, &BTreeMap::new())
                .unwrap();
            for (sequence, (log_time, data)) in messages.iter().enumerate() {
                let header = mcap::records::MessageHeader {
                    channel_id: channel,
                    sequence: sequence as u32,
                    log_time: *log_time,
                    publish_time: *log_time,
                };
                writer.write_to_known_channel(&header, data).unwrap();
            }
        }
        writer.finish().unwrap();
        drop(writer);
        bag
    }

    /// An Imu message stamped `stamp_ns` with orientation `q` and the given covariance[0].
    fn imu<BO: ByteOrder>(stamp_ns: u64, q: [f64; 4], covariance: f64) -> Vec<u8> {
        let [x, y, z, w] = q;
        let mut orientation_covariance = [0.0; 9];
        orientation_covariance[0] = covariance;
        encode::<BO>(&Imu {
            header: Header {
                stamp_sec: (stamp_ns / 1_000_000_000) as i32,
                stamp_nanosec: (stamp_ns % 1_000_000_000) as u32,
                frame_id: "base_link".into(),
            },
            orientation: Quaternion { x, y, z, w },
            orientation_covariance,
            angular_velocity: Vector3 {
                x: 0.1,
                y: 0.2,
                z: 0.3,
            },
            angular_velocity_covariance: [0.0; 9],
            linear_acceleration: Vector3 {
                x: 0.0,
                y: 0.0,
                z: 9.81,
            },
            linear_acceleration_covariance: [0.0; 9],
        })
    }

    fn upright() -> [f64; 4] {
        turned(0.0, 0.0, 0.0)
    }

    #[test]
    fn signs_follow_the_inertial_unit() {
        // Pitching about +Y moves the top towards +X: leaning forward, AngleY > 0. Rolling
        // about +X moves the top towards −Y: leaning right, AngleX > 0.
        let bag = write(&[ImuTopic {
            topic: TORSO_TOPIC,
            messages: &every_10_ms(&[about(Y, 0.3), about(X, 0.2)]),
        }]);
        let trace = read(&bag, None).unwrap();
        assert!((trace.angle_y[0] - 0.3).abs() < 1e-12 && trace.angle_x[0].abs() < 1e-12);
        assert!((trace.angle_x[1] - 0.2).abs() < 1e-12 && trace.angle_y[1].abs() < 1e-12);
    }

    proptest! {
        #[test]
        fn angles_are_the_roll_and_pitch_the_bag_was_written_from(
            turns in proptest::collection::vec((-3.1..3.1f64, -1.5..1.5f64, -3.1..3.1f64), 1..40),
        ) {
            let orientations: Vec<[f64; 4]> =
                turns.iter().map(|&(r, p, y)| turned(r, p, y)).collect();
            let bag = write(&[ImuTopic { topic: "/imu", messages: &every_10_ms(&orientations) }]);
            let trace = read(&bag, None).unwrap();
            prop_assert!(!trace.resampled);
            prop_assert_eq!(trace.rows, turns.len());
            for (k, &(roll, pitch, _)) in turns.iter().enumerate() {
                prop_assert!((trace.angle_x[k] - roll).abs() < 1e-9, "{} vs {roll}", trace.angle_x[k]);
                prop_assert!((trace.angle_y[k] - pitch).abs() < 1e-9, "{} vs {pitch}", trace.angle_y[k]);
            }
        }

        #[test]
        fn body_angles_round_trip(
            angles in proptest::collection::vec((-3.1..3.1f64, -1.5..1.5f64), 1..40),
        ) {
            let (x, y): (Vec<f64>, Vec<f64>) = angles.iter().copied().unzip();
            let trace = parse(&write_body_angles(&x, &y, 50.0), 50.0, None).unwrap();
            prop_assert!(!trace.resampled);
            for k in 0..x.len() {
                prop_assert!((trace.angle_x[k] - x[k]).abs() < 1e-9);
                prop_assert!((trace.angle_y[k] - y[k]).abs() < 1e-9);
            }
        }

        #[test]
        fn arbitrary_bytes_after_the_magic_never_panic(
            tail in proptest::collection::vec(any::<u8>(), 0..300),
        ) {
            let mut bag = mcap::MAGIC.to_vec();
            bag.extend(tail);
            let _ = read(&bag, None);
        }
    }

    #[test]
    fn every_chunking_and_both_byte_orders_are_read() {
        let q = turned(0.1, -0.2, 0.3);
        let messages = vec![
            (0, imu::<LittleEndian>(0, q, 0.0)),
            (10_000_000, imu::<BigEndian>(10_000_000, q, 0.0)),
        ];
        for compression in [
            None,
            Some(mcap::Compression::Lz4),
            Some(mcap::Compression::Zstd),
        ] {
            let bag = raw_bag(
                &[("/imu", IMU_SCHEMA, "cdr", messages.clone())],
                compression,
            );
            let trace = read(&bag, None).unwrap();
            assert_eq!(trace.rows, 2);
            for k in 0..2 {
                assert!((trace.angle_x[k] - 0.1).abs() < 1e-12);
                assert!((trace.angle_y[k] + 0.2).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn stamps_time_the_messages_and_log_times_stand_in_for_zero_stamps() {
        // Logged in the order received, stamped when measured: the stamps decide.
        let q = |pitch| turned(0.0, pitch, 0.0);
        let stamped = vec![
            (5, imu::<LittleEndian>(1_000_000_000, q(0.0), 0.0)),
            (6, imu::<LittleEndian>(1_020_000_000, q(0.2), 0.0)),
            (7, imu::<LittleEndian>(1_010_000_000, q(0.1), 0.0)),
        ];
        let trace = read(
            &raw_bag(&[("/imu", IMU_SCHEMA, "cdr", stamped)], None),
            None,
        )
        .unwrap();
        assert!(!trace.resampled);
        assert!((trace.angle_y[1] - 0.1).abs() < 1e-12 && (trace.angle_y[2] - 0.2).abs() < 1e-12);
        // Unstamped messages logged 0, 15 and 20 ms in: resampled at 10 ms by log time.
        let unstamped = vec![
            (100_000_000, imu::<LittleEndian>(0, q(0.0), 0.0)),
            (115_000_000, imu::<LittleEndian>(0, q(0.3), 0.0)),
            (120_000_000, imu::<LittleEndian>(0, q(0.4), 0.0)),
        ];
        let trace = read(
            &raw_bag(&[("/imu", IMU_SCHEMA, "cdr", unstamped)], None),
            None,
        )
        .unwrap();
        assert!(trace.resampled);
        assert_eq!(trace.angle_y.len(), 3);
        assert!((trace.angle_y[1] - 0.2).abs() < 1e-9, "{:?}", trace.angle_y);
        assert!((trace.angle_y[2] - 0.4).abs() < 1e-9);
    }

    #[test]
    fn several_imu_topics_are_chosen_by_name_or_index() {
        let first = every_10_ms(&[about(Y, 0.1); 3]);
        let second = every_10_ms(&[about(Y, 0.2); 2]);
        let bag = write(&[
            ImuTopic {
                topic: "/imu/torso",
                messages: &first,
            },
            ImuTopic {
                topic: "/imu/base",
                messages: &second,
            },
        ]);
        let Err(ImportError::Choose(choice)) = parse(&bag, 100.0, None) else {
            panic!("two topics and none chosen");
        };
        assert_eq!(
            choice.message,
            "2 IMU topics were recorded; choose one with ?topic= (see candidates)"
        );
        assert_eq!(
            choice.candidates,
            [
                TopicCandidate {
                    index: 1,
                    topic: "/imu/torso".into(),
                    messages: 3,
                    duration_s: 0.02,
                    message_encoding: "cdr".into(),
                },
                TopicCandidate {
                    index: 2,
                    topic: "/imu/base".into(),
                    messages: 2,
                    duration_s: 0.01,
                    message_encoding: "cdr".into(),
                },
            ]
        );
        let pitch = |topic| read(&bag, Some(topic)).unwrap().angle_y;
        assert_eq!(pitch("/imu/base").len(), 2);
        assert!((pitch("2")[0] - 0.2).abs() < 1e-12);
        assert!((pitch("/imu/torso")[0] - 0.1).abs() < 1e-12);
        assert_eq!(
            read(&bag, Some("/imu")).unwrap_err(),
            "?topic=\"/imu\" names none of the file's IMU topics"
        );
        assert_eq!(
            read(&bag, Some("3")).unwrap_err(),
            "?topic=3: the file has 2 IMU topics, numbered from 1"
        );
    }

    #[test]
    fn refusals_say_what_the_bag_is_and_holds() {
        let other = |topic| {
            (
                topic,
                "sensor_msgs/msg/JointState",
                "cdr",
                vec![(0, vec![0; 8])],
            )
        };
        let bag = raw_bag(&[other("/joint_states"), other("/odom")], None);
        assert_eq!(
            read(&bag, None).unwrap_err(),
            "the bag has no sensor_msgs/msg/Imu topic; its topics are \
             /joint_states (sensor_msgs/msg/JointState), /odom (sensor_msgs/msg/JointState)"
        );
        assert_eq!(
            read(&raw_bag(&[], None), None).unwrap_err(),
            "the bag holds no message"
        );
        assert_eq!(
            read(b"SQLite format 3\0...", None).unwrap_err(),
            "this is a rosbag2 SQLite (.db3) bag; convert it to MCAP with `ros2 bag convert` \
             (or record with the default storage, mcap)"
        );
        assert!(
            read(b"#ROSBAG V2.0\n", None)
                .unwrap_err()
                .starts_with("this is a ROS 1 bag")
        );
        assert_eq!(
            read(b"t,AngX,AngY\n", None).unwrap_err(),
            "not an MCAP file: it does not start with MCAP's magic bytes"
        );
        let whole = write_body_angles(&[0.0; 50], &[0.0; 50], 100.0);
        assert!(
            read(&whole[..whole.len() / 2], None)
                .unwrap_err()
                .starts_with("not a valid MCAP file: "),
        );
        assert_eq!(
            parse(&whole, 0.5, None).unwrap_err().to_string(),
            "sample rate 0.5 Hz is outside 1..10000 Hz"
        );
    }

    #[test]
    fn messages_without_a_usable_orientation_are_refused_by_number() {
        let refusal = |second: Vec<u8>, encoding| {
            let messages = vec![(0, imu::<LittleEndian>(0, upright(), 0.0)), (1, second)];
            read(
                &raw_bag(&[("/imu", IMU_SCHEMA, encoding, messages)], None),
                None,
            )
            .unwrap_err()
        };
        let mut xcdr2 = imu::<LittleEndian>(1, upright(), 0.0);
        xcdr2[1] = 7;
        assert_eq!(
            refusal(xcdr2, "cdr"),
            "message 2 of /imu: it is in CDR representation 0x0007; only plain CDR \
             (0x0000, 0x0001) is read"
        );
        assert_eq!(
            refusal(imu::<LittleEndian>(1, upright(), -1.0), "cdr"),
            "message 2 of /imu: its orientation is not given (orientation_covariance[0] is -1)"
        );
        assert_eq!(
            refusal(imu::<LittleEndian>(1, [0.0; 4], 0.0), "cdr"),
            "message 2 of /imu: its orientation (0, 0, 0, 0) is not a unit quaternion"
        );
        let short = imu::<LittleEndian>(1, upright(), 0.0)[..60].to_vec();
        assert!(
            refusal(short, "cdr")
                .starts_with("message 2 of /imu: it is not a sensor_msgs/msg/Imu in CDR: "),
        );
        assert_eq!(
            refusal(vec![1, 2], "cdr"),
            "message 2 of /imu: it is shorter than CDR's header"
        );
        assert_eq!(
            refusal(imu::<LittleEndian>(1, upright(), 0.0), "ros1"),
            "topic /imu is in ros1 encoding; only ROS 2's cdr is read"
        );
        let twice = vec![
            (0, imu::<LittleEndian>(5, upright(), 0.0)),
            (1, imu::<LittleEndian>(5, upright(), 0.0)),
        ];
        assert_eq!(
            read(&raw_bag(&[("/imu", IMU_SCHEMA, "cdr", twice)], None), None).unwrap_err(),
            "two messages of /imu have the same stamp 5 ns"
        );
    }
}
