//! Elitist survival shared by the algorithms: whole non-dominated fronts in order, the front
//! that does not fit ranked by crowding distance (NSGA-II) or handed to the caller (NSGA-III's
//! niching), and gamultiobj's cap on the first front.

use crate::pareto::{crowding_distance, non_dominated_sort, Individual};

/// The members of `front` ordered by crowding distance, largest first (ties by evaluation
/// order, so the result does not depend on the population's order).
pub fn by_crowding(pop: &[Individual], front: &[usize]) -> Vec<usize> {
    let cd = crowding_distance(pop, front);
    let mut order: Vec<usize> = (0..front.len()).collect();
    order.sort_by(|&a, &b| {
        cd[b]
            .total_cmp(&cd[a])
            .then(pop[front[a]].id.cmp(&pop[front[b]].id))
    });
    order.into_iter().map(|k| front[k]).collect()
}

/// The fronts of `pop` that fit into `n` places whole, and the first front that does not.
pub fn whole_fronts(pop: &[Individual], n: usize) -> (Vec<usize>, Option<Vec<usize>>) {
    let mut chosen = Vec::with_capacity(n);
    for front in non_dominated_sort(pop) {
        if chosen.len() + front.len() <= n {
            chosen.extend(front);
        } else {
            return (chosen, Some(front));
        }
    }
    (chosen, None)
}

/// Moves the members at `chosen` out of `pop`, in that order.
pub fn take(pop: Vec<Individual>, chosen: Vec<usize>) -> Vec<Individual> {
    let mut slots: Vec<Option<Individual>> = pop.into_iter().map(Some).collect();
    chosen
        .into_iter()
        .map(|i| slots[i].take().expect("chosen once"))
        .collect()
}

/// Truncates `combined` to `n` members. Without a cap: NSGA-II's survival (whole fronts,
/// the last one by crowding distance). With `first_front_cap`: controlled elitism as in
/// MATLAB's gamultiobj, where the first front takes at most that many places (its most
/// spread members), the later fronts fill the rest by crowding, and the first front tops the
/// population up when there are too few dominated designs.
///
/// ```
/// use orca_optimiser::algorithm::survival::truncate;
/// use orca_optimiser::pareto::Individual;
/// let ind = |id: u64, f: [f64; 2]| Individual {
///     x: vec![], f: f.to_vec(), raw: vec![], violation: 0.0, failure: None, id,
/// };
/// let pop = vec![ind(0, [0.0, 1.0]), ind(1, [1.0, 0.0]), ind(2, [0.5, 0.5]), ind(3, [2.0, 2.0])];
/// let kept: Vec<u64> = truncate(pop.clone(), 3, None).iter().map(|i| i.id).collect();
/// assert_eq!(kept, [0, 1, 2]);
/// let capped: Vec<u64> = truncate(pop, 3, Some(2)).iter().map(|i| i.id).collect();
/// assert_eq!(capped, [0, 1, 3]);
/// ```
pub fn truncate(
    combined: Vec<Individual>,
    n: usize,
    first_front_cap: Option<usize>,
) -> Vec<Individual> {
    if combined.len() <= n {
        return combined;
    }
    let chosen = match first_front_cap {
        None => {
            let (mut chosen, last) = whole_fronts(&combined, n);
            if let Some(front) = last {
                let room = n - chosen.len();
                chosen.extend(by_crowding(&combined, &front).into_iter().take(room));
            }
            chosen
        }
        Some(limit) => {
            let fronts = non_dominated_sort(&combined);
            let first = by_crowding(&combined, &fronts[0]);
            let mut chosen: Vec<usize> = first.iter().copied().take(limit.max(1)).collect();
            for front in fronts.iter().skip(1) {
                if chosen.len() >= n {
                    break;
                }
                let room = n - chosen.len();
                chosen.extend(by_crowding(&combined, front).into_iter().take(room));
            }
            for &i in first.iter().skip(limit.max(1)) {
                if chosen.len() >= n {
                    break;
                }
                chosen.push(i);
            }
            chosen
        }
    };
    take(combined, chosen)
}
