//! A robot's library as batches read it: every iteration of each recording key per axis with
//! Process's (Algorithm 2) choice among them, and the segment tables of each ensemble lane
//! and parameter set, kept across requests so that a
//! prediction reads from the database only the recordings this process has not seen yet.
//!
//! Every write to a robot's primitives or recordings bumps its `library_version` (a trigger,
//! on either backend), so a write by any process of the fleet retires what every process
//! cached of that robot. Entries are keyed by primitive index, which is stable while the
//! version is. Memory is bounded: past the capacity, the least recently used robots go.

use super::App;
use super::error::Result;
use super::sequences::{load_keys, missing_recordings};
use crate::storage::{self, Connection, primitives::Primitive, robots::Robot};
use profeasm_core::algorithms::{Params, SegmentTables, TableMap};
use profeasm_core::batch::{AxisTables, Processed};
use profeasm_core::domain::{Axis, RecordingKey};
use profeasm_core::ensemble::{AxisRuns, Ensemble, Iterations, MAX_MEMBERS, Recorded, members_for};
use std::collections::{BTreeSet, HashMap};
use std::sync::{Arc, Mutex};

/// [`LibraryCache`]'s capacity by default (`--library-cache-mb`).
pub const DEFAULT_CAPACITY_BYTES: usize = 256 << 20;
/// The table sets (an axis, an ensemble lane and a parameter set) one robot keeps at most,
/// the least recently used going first: a planner sweeping parameters does not push out the
/// robot's traces. Eight parameter sets of a whole ensemble.
const TABLE_SETS_PER_ROBOT: usize = 8 * (MAX_MEMBERS + 1);
/// What a cached trace or table costs beyond its samples (map entry, reference counts).
const ENTRY_OVERHEAD_BYTES: usize = 64;

type Key = RecordingKey<usize>;
/// A parameter set as a map key: its four numbers' bits.
type ParamsBits = [u64; 4];

/// Recorded iterations and segment tables of recently used robots, bounded in bytes.
#[derive(Debug)]
pub struct LibraryCache {
    capacity_bytes: usize,
    state: Mutex<State>,
}

#[derive(Debug, Default)]
struct State {
    /// Counts uses, for least-recently-used order.
    clock: u64,
    bytes: usize,
    robots: HashMap<i64, RobotLibrary>,
    served_keys: u64,
    loaded_keys: u64,
}

/// One robot's cached library, valid for one library version.
#[derive(Debug)]
struct RobotLibrary {
    version: i64,
    last_used: u64,
    bytes: usize,
    /// Every iteration per key, angle X's then angle Y's.
    traces: [AxisRuns; 2],
    /// Per axis (0 for X, 1 for Y), ensemble lane and parameter set.
    tables: HashMap<(usize, usize, ParamsBits), TableSet>,
    /// The ensemble's members, once a batch has counted them.
    members: Option<usize>,
}

impl State {
    /// A new use's clock, and the robot's library if it is cached at `version`.
    fn current(&mut self, robot_id: i64, version: Option<i64>) -> (u64, Option<&mut RobotLibrary>) {
        self.clock += 1;
        let library = version.and_then(|version| {
            self.robots
                .get_mut(&robot_id)
                .filter(|library| library.version == version)
        });
        (self.clock, library)
    }
}

impl RobotLibrary {
    fn empty(version: i64, clock: u64) -> Self {
        RobotLibrary {
            version,
            last_used: clock,
            bytes: 0,
            traces: Default::default(),
            tables: HashMap::new(),
            members: None,
        }
    }
}

#[derive(Debug)]
struct TableSet {
    last_used: u64,
    bytes: usize,
    tables: Arc<TableMap>,
}

/// What the cache holds and has served, for the metrics.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CacheStats {
    /// Bytes held, estimated from the samples and tables.
    pub bytes: usize,
    /// Robots with something cached.
    pub robots: usize,
    /// Recording keys batches needed whose iterations the cache had.
    pub served_keys: u64,
    /// Recording keys batches needed that were read from the database.
    pub loaded_keys: u64,
}

/// The axes `axis` watches, as indices into [`RobotLibrary::traces`].
fn watched(axis: Axis) -> impl Iterator<Item = usize> {
    (0..2).filter(move |&i| axis.watches()[i])
}

fn params_bits(params: &Params) -> ParamsBits {
    [
        params.inertial_multiplier.to_bits(),
        params.fallen_threshold.to_bits(),
        params.acc_threshold.to_bits(),
        params.step_multiplier_dec.to_bits(),
    ]
}

impl LibraryCache {
    /// An empty cache holding at most about `capacity_bytes` (0: nothing is kept).
    pub fn new(capacity_bytes: usize) -> Self {
        Self {
            capacity_bytes,
            state: Mutex::default(),
        }
    }

    fn state(&self) -> std::sync::MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// What the cache holds and has served.
    pub fn stats(&self) -> CacheStats {
        let state = self.state();
        CacheStats {
            bytes: state.bytes,
            robots: state.robots.len(),
            served_keys: state.served_keys,
            loaded_keys: state.loaded_keys,
        }
    }

    /// Drops what is cached of a robot (it was deleted).
    pub fn forget(&self, robot_id: i64) {
        let mut state = self.state();
        if let Some(library) = state.robots.remove(&robot_id) {
            state.bytes -= library.bytes;
        }
    }

    /// The cached iterations of the `needed` keys on the axes `axis` watches, at `version`
    /// (none without one), and the keys lacking on some watched axis.
    fn recorded(
        &self,
        robot_id: i64,
        version: Option<i64>,
        needed: BTreeSet<Key>,
        axis: Axis,
    ) -> (Recorded, BTreeSet<Key>) {
        let mut axes: [Option<AxisRuns>; 2] = axis.watches().map(|w| w.then(AxisRuns::new));
        let mut state = self.state();
        let (clock, library) = state.current(robot_id, version);
        let uncached: BTreeSet<Key> = match library {
            Some(library) => {
                library.last_used = clock;
                needed
                    .into_iter()
                    .filter(|key| {
                        let cached = watched(axis).all(|i| library.traces[i].contains_key(key));
                        if cached {
                            for i in watched(axis) {
                                let trace = library.traces[i][key].clone();
                                axes[i].as_mut().expect("watched").insert(*key, trace);
                            }
                        }
                        !cached
                    })
                    .collect()
            }
            None => needed,
        };
        let served = axes.iter().flatten().map(AxisRuns::len).max().unwrap_or(0);
        state.served_keys += served as u64;
        state.loaded_keys += uncached.len() as u64;
        let [x, y] = axes;
        (Recorded { x, y }, uncached)
    }

    /// The ensemble's members at `version`, if a batch counted them (none without a version).
    fn members(&self, robot_id: i64, version: Option<i64>) -> Option<usize> {
        let mut state = self.state();
        state.current(robot_id, version).1?.members
    }

    /// Keeps the ensemble's members counted at `version`, for the robot's library cached at
    /// that version.
    fn keep_members(&self, robot_id: i64, version: i64, members: usize) {
        let mut state = self.state();
        if let (_, Some(library)) = state.current(robot_id, Some(version)) {
            library.members = Some(members);
        }
    }

    /// The tables for `params` of the first `lanes` ensemble lanes on the axes `axis` watches:
    /// those cached at `version`, none without one.
    fn tables(
        &self,
        robot_id: i64,
        version: Option<i64>,
        axis: Axis,
        params: Params,
        lanes: usize,
    ) -> Vec<AxisTables> {
        let bits = params_bits(&params);
        let mut state = self.state();
        let (clock, mut library) = state.current(robot_id, version);
        (0..lanes)
            .map(|lane| {
                let [x, y] = [0, 1].map(|i| {
                    if !axis.watches()[i] {
                        return None;
                    }
                    let shared = library
                        .as_mut()
                        .and_then(|library| library.tables.get_mut(&(i, lane, bits)))
                        .map(|set| {
                            set.last_used = clock;
                            set.tables.clone()
                        })
                        .unwrap_or_default();
                    Some(SegmentTables::with_shared(params, shared))
                });
                AxisTables { x, y }
            })
            .collect()
    }

    /// Keeps what a batch at `version` read and tabulated (per ensemble lane) that the cache
    /// lacks, then evicts down to the capacity.
    fn keep(
        &self,
        robot_id: i64,
        version: i64,
        recorded: Option<&Recorded>,
        tables: Vec<AxisTables>,
    ) {
        if self.capacity_bytes == 0 {
            return;
        }
        let mut state = self.state();
        state.clock += 1;
        let clock = state.clock;
        let State { robots, bytes, .. } = &mut *state;
        let library = robots
            .entry(robot_id)
            .or_insert_with(|| RobotLibrary::empty(version, clock));
        if library.version > version {
            // A newer batch has seen a write this one's data may predate.
            return;
        }
        if library.version < version {
            *bytes -= library.bytes;
            *library = RobotLibrary::empty(version, clock);
        }
        library.last_used = clock;
        // One robot's library (a large search's tables, say) may fill at most half the
        // cache, so it never flushes every other robot; what does not fit is not kept.
        let room = self.capacity_bytes / 2;
        let before = library.bytes;
        let traces = recorded.map_or([None, None], |r| [r.x.as_ref(), r.y.as_ref()]);
        for (i, traces) in traces.into_iter().enumerate() {
            for (key, runs) in traces.into_iter().flatten() {
                let size = runs.samples() * size_of::<f64>() + ENTRY_OVERHEAD_BYTES;
                if library.bytes + size <= room && !library.traces[i].contains_key(key) {
                    library.traces[i].insert(*key, runs.clone());
                    library.bytes += size;
                }
            }
        }
        let sets = tables
            .into_iter()
            .enumerate()
            .flat_map(|(lane, t)| [(0, lane, t.x), (1, lane, t.y)]);
        for (i, lane, set) in sets {
            let Some(set) = set.filter(|set| !set.added().is_empty()) else {
                continue;
            };
            let bits = params_bits(set.params());
            // Without its reference to the shared tables, this set's map is extended in
            // place unless another batch still reads it.
            let added = set.into_added();
            let entry = library
                .tables
                .entry((i, lane, bits))
                .or_insert_with(|| TableSet {
                    last_used: clock,
                    bytes: 0,
                    tables: Arc::default(),
                });
            entry.last_used = clock;
            let map = Arc::make_mut(&mut entry.tables);
            for (segment, table) in added {
                let size = table.heap_bytes() + ENTRY_OVERHEAD_BYTES;
                if library.bytes + size <= room && !map.contains_key(&segment) {
                    map.insert(segment, table);
                    entry.bytes += size;
                    library.bytes += size;
                }
            }
        }
        *bytes += library.bytes - before;
        while library.tables.len() > TABLE_SETS_PER_ROBOT {
            let oldest = *library
                .tables
                .iter()
                .min_by_key(|(_, set)| set.last_used)
                .map(|(key, _)| key)
                .expect("more than the limit");
            let set = library.tables.remove(&oldest).expect("just found");
            library.bytes -= set.bytes;
            *bytes -= set.bytes;
        }
        while *bytes > self.capacity_bytes {
            let Some(oldest) = robots
                .iter()
                .min_by_key(|(_, library)| library.last_used)
                .map(|(&id, _)| id)
            else {
                break;
            };
            let library = robots.remove(&oldest).expect("just found");
            *bytes -= library.bytes;
        }
    }
}

/// The recordings a batch needs, read at one library version: iterations from the cache, those
/// of the other keys from the database, and the keys nobody recorded.
pub struct Loaded {
    cache: Arc<LibraryCache>,
    robot_id: i64,
    /// `None` when a write came between reading the robot and its recordings: nothing read is
    /// then kept.
    version: Option<i64>,
    axis: Axis,
    cached: Recorded,
    fresh: Iterations,
    missing: Vec<Key>,
    /// The ensemble's members, sized from the whole library.
    members: usize,
}

/// Loads what a batch over `robot`'s `primitives` (listed after `robot` was read) needs of
/// the `needed` keys, on the axes `axis` watches.
pub(super) async fn load(
    app: &App,
    conn: &mut Connection,
    robot: &Robot,
    primitives: &[Primitive],
    needed: BTreeSet<Key>,
    axis: Axis,
) -> Result<Loaded> {
    let unchanged = |now: Option<i64>| now == Some(robot.library_version);
    // The cache may serve this batch only if `primitives` are the version's (their indices
    // are its keys) ...
    let listed = storage::robots::library_version(conn, robot.id).await?;
    let version = unchanged(listed).then_some(robot.library_version);
    let cache = &app.library;
    let (cached, uncached) = cache.recorded(robot.id, version, needed, axis);
    let (fresh, missing) = load_keys(conn, robot.id, primitives, uncached, axis).await?;
    // ... and keep what it read only if the recordings are the version's too.
    // Counting every key's iterations reads the whole library: once per version.
    let counted = cache.members(robot.id, version);
    let members = match counted {
        Some(members) => members,
        None => {
            let most = storage::recordings::most_iterations(conn, robot.id).await?;
            members_for(usize::try_from(most).unwrap_or(usize::MAX))
        }
    };
    let read = storage::robots::library_version(conn, robot.id).await?;
    let version = version.filter(|_| unchanged(read));
    Ok(Loaded {
        cache: cache.clone(),
        robot_id: robot.id,
        version,
        axis,
        cached,
        fresh,
        missing,
        members,
    })
}

impl Loaded {
    /// The needed keys that have no recording.
    pub fn missing(&self) -> &[Key] {
        &self.missing
    }

    /// These recordings, for callers that cannot use a batch with missing ones:
    /// [`Error::MissingRecordings`](super::error::Error::MissingRecordings) listing all of them.
    pub fn complete(self, primitives: &[Primitive]) -> Result<Self> {
        if self.missing.is_empty() {
            Ok(self)
        } else {
            Err(missing_recordings(&self.missing, primitives))
        }
    }

    /// Process (Algorithm 2) of the keys read from the database, with the cached ones: every
    /// key the batch needs, which the cache then keeps. CPU work.
    pub fn process(self) -> BatchTraces {
        let mut recorded = self.cached;
        recorded.extend(self.fresh.recorded(self.axis));
        if let Some(version) = self.version {
            self.cache
                .keep(self.robot_id, version, Some(&recorded), Vec::new());
            self.cache
                .keep_members(self.robot_id, version, self.members);
        }
        BatchTraces {
            cache: self.cache,
            robot_id: self.robot_id,
            version: self.version,
            axis: self.axis,
            members: self.members,
            processed: recorded.processed(),
            recorded,
        }
    }
}

/// Every recording a batch needs.
pub struct BatchTraces {
    cache: Arc<LibraryCache>,
    robot_id: i64,
    version: Option<i64>,
    axis: Axis,
    members: usize,
    /// Every iteration, per watched axis.
    pub recorded: Recorded,
    /// Process's choice (lane 0 of the ensemble), per watched axis.
    pub processed: Processed,
}

impl BatchTraces {
    /// The ensemble's lanes over these recordings, as many members as the robot's library
    /// calls for whatever keys were read; only lane 0 (Process's choice) without `members`.
    pub fn ensemble(&self, members: bool) -> Ensemble {
        if members {
            self.recorded.ensemble_of(self.members)
        } else {
            Ensemble {
                lanes: vec![self.processed.clone()],
            }
        }
    }

    /// The segment tables for `params` that the cache holds, for the first `lanes` lanes of
    /// the ensemble (1: Process's choice alone) on the watched axes.
    pub fn tables(&self, params: Params, lanes: usize) -> Vec<AxisTables> {
        self.cache
            .tables(self.robot_id, self.version, self.axis, params, lanes)
    }

    /// Gives the cache what it lacks of the `tables` (per lane) tabulated over these traces.
    pub fn keep_tables(&self, tables: Vec<AxisTables>) {
        if let Some(version) = self.version {
            self.cache.keep(self.robot_id, version, None, tables);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use profeasm_core::ensemble::KeyRuns;

    fn processed(keys: &[(Key, usize)]) -> Recorded {
        let runs = keys
            .iter()
            .map(|&(key, samples)| (key, KeyRuns::processed(vec![Arc::from(vec![0.5; samples])])))
            .collect();
        Recorded {
            x: None,
            y: Some(runs),
        }
    }

    const A: Key = RecordingKey::Single { primitive: 0 };
    const B: Key = RecordingKey::Single { primitive: 1 };

    #[test]
    fn a_newer_version_retires_what_an_older_one_cached() {
        let cache = LibraryCache::new(1 << 20);
        cache.keep(1, 3, Some(&processed(&[(A, 10)])), Vec::new());
        let (hit, uncached) = cache.recorded(1, Some(3), [A, B].into(), Axis::Y);
        assert_eq!(uncached, [B].into());
        assert_eq!(*hit.y.unwrap()[&A].runs[0], [0.5; 10]);
        // A batch that read version 4 finds nothing, and keeps its own.
        assert_eq!(
            cache.recorded(1, Some(4), [A].into(), Axis::Y).1,
            [A].into()
        );
        cache.keep(1, 4, Some(&processed(&[(B, 10)])), Vec::new());
        assert_eq!(
            cache.recorded(1, Some(4), [A, B].into(), Axis::Y).1,
            [A].into()
        );
        // A late batch of version 3 keeps nothing over version 4's.
        cache.keep(1, 3, Some(&processed(&[(A, 10)])), Vec::new());
        assert_eq!(
            cache.recorded(1, Some(4), [A].into(), Axis::Y).1,
            [A].into()
        );
        // Angle X was never cached.
        assert_eq!(
            cache.recorded(1, Some(4), [B].into(), Axis::Both).1,
            [B].into()
        );
        // Without a version nothing is served, but both watched axes are there to fill.
        let (empty, uncached) = cache.recorded(1, None, [B].into(), Axis::Both);
        assert_eq!(uncached, [B].into());
        assert!(
            [empty.x, empty.y]
                .iter()
                .all(|t| t.as_ref().unwrap().is_empty())
        );
    }

    #[test]
    fn one_robot_keeps_at_most_half_the_cache() {
        let per_key = 100 * size_of::<f64>() + ENTRY_OVERHEAD_BYTES;
        let cache = LibraryCache::new(4 * per_key);
        cache.keep(1, 0, Some(&processed(&[(A, 100)])), Vec::new());
        let c = RecordingKey::StartSingle { primitive: 0 };
        cache.keep(
            2,
            0,
            Some(&processed(&[(A, 100), (B, 100), (c, 100)])),
            Vec::new(),
        );
        assert!(cache.recorded(1, Some(0), [A].into(), Axis::Y).1.is_empty());
        let (_, uncached) = cache.recorded(2, Some(0), [A, B, c].into(), Axis::Y);
        assert_eq!(uncached.len(), 1, "two of the three fit in half the cache");
        assert_eq!(cache.stats().bytes, 3 * per_key);
    }

    #[test]
    fn past_the_capacity_the_least_recently_used_robot_goes() {
        let per_robot = 100 * size_of::<f64>() + ENTRY_OVERHEAD_BYTES;
        let cache = LibraryCache::new(2 * per_robot);
        for robot in [1, 2] {
            cache.keep(robot, 0, Some(&processed(&[(A, 100)])), Vec::new());
        }
        // Robot 1 is used, so robot 2 is the least recent when robot 3 comes.
        let _ = cache.recorded(1, Some(0), [A].into(), Axis::Y);
        cache.keep(3, 0, Some(&processed(&[(A, 100)])), Vec::new());
        let cached = |robot| {
            cache
                .recorded(robot, Some(0), [A].into(), Axis::Y)
                .1
                .is_empty()
        };
        assert!(cached(1) && !cached(2) && cached(3));
        assert_eq!(cache.stats().bytes, 2 * per_robot);
        assert_eq!(cache.stats().robots, 2);
        cache.forget(1);
        assert_eq!(cache.stats().bytes, per_robot);
    }

    #[test]
    fn a_cache_of_no_capacity_keeps_nothing() {
        let cache = LibraryCache::new(0);
        cache.keep(1, 0, Some(&processed(&[(A, 1)])), Vec::new());
        assert_eq!(cache.stats().bytes, 0);
        assert_eq!(
            cache.recorded(1, Some(0), [A].into(), Axis::Y).1,
            [A].into()
        );
    }
}
