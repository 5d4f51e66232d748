//! A literal transcription of the paper's Algorithms 2–5 (Tay, Chen & Veloso 2014), loop by
//! loop with 1-based indices, kept apart from the implementation so tests can hold it to the
//! paper. Not optimised, not shared with the service.

pub struct ReferenceParams {
    pub inertial_multiplier: f64,
    pub fallen_threshold: f64,
    pub acc_threshold: f64,
    pub step_multiplier_dec: f64,
}

pub const PAPER_PARAMS: ReferenceParams = ReferenceParams {
    inertial_multiplier: 90.0,
    fallen_threshold: 1.0,
    acc_threshold: 0.005,
    step_multiplier_dec: 0.001,
};

/// Algorithm 2, lines 2–5 without the argmin: each iteration's L1 distance to the per-step
/// median, over the common prefix of the iterations.
pub fn process_distances(ba: &[Vec<f64>]) -> Vec<f64> {
    let m = ba.len();
    let b = ba.iter().map(Vec::len).min().unwrap_or(0);
    let mut median_at_each_step = vec![0.0; b + 1];
    for i in 1..=b {
        let mut column: Vec<f64> = (1..=m).map(|j| ba[j - 1][i - 1]).collect();
        column.sort_by(f64::total_cmp);
        median_at_each_step[i] = if m % 2 == 1 {
            column[m / 2]
        } else {
            (column[m / 2 - 1] + column[m / 2]) / 2.0
        };
    }
    (1..=m)
        .map(|j| {
            (1..=b)
                .map(|i| (ba[j - 1][i - 1] - median_at_each_step[i]).abs())
                .sum()
        })
        .collect()
}

/// Algorithm 2: the index of the first iteration at the least distance (None for no iterations).
pub fn process(ba: &[Vec<f64>]) -> Option<usize> {
    let distances = process_distances(ba);
    (0..distances.len()).find(|&j| distances.iter().all(|&d| distances[j] <= d))
}

/// Algorithm 5.
pub fn multiplier(
    a: f64,
    mut step_multiplier: f64,
    inertial_multiplier: f64,
    p: &ReferenceParams,
) -> f64 {
    if a.abs() < p.acc_threshold {
        step_multiplier -= p.step_multiplier_dec;
    } else {
        step_multiplier += a * inertial_multiplier;
    }
    if step_multiplier < 0.0 {
        step_multiplier = 0.0;
    }
    step_multiplier
}

/// Algorithm 4: `interpolation[l]` and `start_single[l]` are those of primitive l (l ≥ 2; slot 0 and 1 unused).
pub fn stitch(
    single_p1: &[f64],
    interpolation: &[Vec<f64>],
    start_single: &[Vec<f64>],
) -> Vec<f64> {
    let big_l = interpolation.len() - 1;
    let mut data = single_p1.to_vec();
    let mut last_angle = single_p1[single_p1.len() - 1];
    for l in 2..=big_l {
        let interp = &interpolation[l];
        for i in 2..=interp.len() {
            last_angle += interp[i - 1] - interp[i - 2];
            data.push(last_angle);
        }
        let ss = &start_single[l];
        for i in 2..=ss.len() {
            last_angle += ss[i - 1] - ss[i - 2];
            data.push(last_angle);
        }
    }
    data
}

pub struct ReferenceOutcome {
    pub has_fallen: bool,
    pub first_fall_index: Option<usize>,
    pub predict_traj: Vec<f64>,
    pub data: Vec<f64>,
}

/// Algorithm 3 over stitched data.
pub fn feasibility(single_p1: &[f64], data: &[f64], p: &ReferenceParams) -> ReferenceOutcome {
    let n = data.len();
    let mut v = vec![0.0; n + 1];
    let mut a = vec![0.0; n + 1];
    for i in 2..=n {
        v[i] = data[i - 1] - data[i - 2];
    }
    for i in 2..=n {
        a[i] = v[i] - v[i - 1];
    }
    let mut predict_traj = single_p1.to_vec();
    let mut step_multiplier = 0.0;
    #[allow(clippy::needless_range_loop)] // the paper's loop, index for index
    for i in 1..=single_p1.len() {
        step_multiplier = multiplier(a[i], step_multiplier, p.inertial_multiplier, p);
    }
    let mut has_fallen = false;
    let mut first_fall_index = None;
    for i in single_p1.len() + 1..=n {
        let predict_angle = v[i] * step_multiplier.exp() + predict_traj[i - 2];
        step_multiplier = multiplier(a[i], step_multiplier, p.inertial_multiplier, p);
        predict_traj.push(predict_angle);
        if predict_angle.abs() > p.fallen_threshold {
            has_fallen = true;
            first_fall_index.get_or_insert(i - 1);
        }
    }
    ReferenceOutcome {
        has_fallen,
        first_fall_index,
        predict_traj,
        data: data.to_vec(),
    }
}
