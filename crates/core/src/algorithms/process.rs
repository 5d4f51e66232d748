//! Algorithm 2 (Process).

/// Algorithm 2: the index of the iteration closest (in L1 distance) to the per-step
/// median of all iterations, so that a real recording represents them rather than a
/// synthetic median. Ties go to the earliest iteration; `None` if there are none.
///
/// The paper assumes equally long iterations; recordings of one motion can differ by a
/// sample or so, so medians and distances are taken over the common prefix (the
/// shortest length). The caller still uses the whole chosen iteration. With an even
/// number of iterations the median is the mean of the two middle values.
#[must_use]
pub fn process(iterations: &[&[f64]]) -> Option<usize> {
    if iterations.len() <= 1 {
        return (!iterations.is_empty()).then_some(0);
    }
    let steps = iterations.iter().map(|it| it.len()).min().unwrap_or(0);
    let mut distances = vec![0.0; iterations.len()];
    let mut column = Vec::with_capacity(iterations.len());
    for i in 0..steps {
        column.clear();
        column.extend(iterations.iter().map(|it| it[i]));
        let median = median(&mut column);
        for (distance, it) in distances.iter_mut().zip(iterations) {
            *distance += (it[i] - median).abs();
        }
    }
    // `min_by` would keep the last of equal elements; a strict `<` keeps the earliest.
    let mut best = 0;
    for (j, &d) in distances.iter().enumerate().skip(1) {
        if d < distances[best] {
            best = j;
        }
    }
    Some(best)
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_unstable_by(f64::total_cmp);
    let mid = values.len() / 2;
    if values.len() % 2 == 1 {
        values[mid]
    } else {
        f64::midpoint(values[mid - 1], values[mid])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_iterations() {
        assert_eq!(process(&[]), None);
    }

    #[test]
    fn one_iteration_is_itself() {
        assert_eq!(process(&[&[3.0, 1.0]]), Some(0));
        assert_eq!(process(&[&[]]), Some(0));
    }

    #[test]
    fn odd_count() {
        // medians (2, 3, 4) = iteration 1 exactly
        assert_eq!(
            process(&[&[1.0, 2.0, 3.0], &[2.0, 3.0, 4.0], &[10.0, 10.0, 10.0]]),
            Some(1)
        );
    }

    #[test]
    fn even_count_uses_mean_of_middle_values() {
        // m = 2: the median is the midpoint, equidistant from both → tie → 0. A lower
        // median (the minimum per step) would pick 1 in the first case (distances 10
        // vs 1), an upper one (the maximum) would pick 1 in the second.
        assert_eq!(process(&[&[0.0, 10.0], &[1.0, 0.0]]), Some(0));
        assert_eq!(process(&[&[1.0, 0.0], &[0.0, 10.0]]), Some(0));
        // m = 4, medians (1.5, 3.5): distances 7, 4, 2, 4
        let its: [&[f64]; 4] = [&[1.0, 10.0], &[2.0, 0.0], &[0.0, 3.0], &[5.0, 4.0]];
        assert_eq!(process(&its), Some(2));
    }

    #[test]
    fn ties_go_to_the_earliest() {
        // medians 2: distances 4, 2, 2, 16
        let its: [&[f64]; 4] = [&[0.0, 0.0], &[1.0, 1.0], &[3.0, 3.0], &[10.0, 10.0]];
        assert_eq!(process(&its), Some(1));
        assert_eq!(process(&[&[5.0], &[5.0], &[5.0]]), Some(0));
    }

    #[test]
    fn unequal_lengths_use_the_common_prefix() {
        // over the first two steps medians are (1, 1): distances 0, 2, 4. Iteration 0's
        // tail (50, 50) beyond the prefix is ignored.
        let its: [&[f64]; 3] = [&[1.0, 1.0, 50.0, 50.0], &[0.0, 0.0], &[3.0, 3.0, 0.0]];
        assert_eq!(process(&its), Some(0));
        // an empty iteration makes every distance 0
        assert_eq!(process(&[&[9.0], &[], &[1.0]]), Some(0));
    }
}
