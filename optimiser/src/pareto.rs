//! Pareto bookkeeping shared by the algorithms and reports: constrained dominance
//! (feasibility first), fast non-dominated sorting, crowding distance, the archive of
//! non-dominated designs, exact hypervolume (2-D sweep, WFG for more objectives) and IGD.

use serde::{Deserialize, Serialize};

/// One evaluated design.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Individual {
    pub x: Vec<f64>,
    /// Objectives to minimise (infinite for failed evaluations).
    pub f: Vec<f64>,
    /// Raw values reported next to the objectives (e.g. un-normalised FMU outputs).
    pub raw: Vec<f64>,
    /// Total constraint violation; 0 when feasible.
    pub violation: f64,
    /// Why the evaluation failed, if it did (a failed design is infeasible).
    pub failure: Option<String>,
    /// Sequence number of the evaluation (0-based), for reports.
    pub id: u64,
}

impl Individual {
    pub fn feasible(&self) -> bool {
        self.violation <= 0.0 && self.failure.is_none()
    }
}

/// Pareto dominance of objective vectors (minimisation).
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    let mut better = false;
    for (x, y) in a.iter().zip(b) {
        if x > y {
            return false;
        }
        if x < y {
            better = true;
        }
    }
    better
}

/// Deb's constrained dominance: feasible beats infeasible, lower violation beats higher,
/// and among feasible designs ordinary dominance decides.
pub fn constrained_dominates(a: &Individual, b: &Individual) -> bool {
    match (a.feasible(), b.feasible()) {
        (true, false) => true,
        (false, true) => false,
        (false, false) => violation_key(a) < violation_key(b),
        (true, true) => dominates(&a.f, &b.f),
    }
}

fn violation_key(a: &Individual) -> f64 {
    if a.failure.is_some() {
        f64::INFINITY
    } else {
        a.violation
    }
}

/// Fast non-dominated sort; returns fronts of indices, best first.
pub fn non_dominated_sort(pop: &[Individual]) -> Vec<Vec<usize>> {
    let n = pop.len();
    let mut dominated_by: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut count = vec![0usize; n];
    let mut fronts: Vec<Vec<usize>> = vec![Vec::new()];
    for p in 0..n {
        for q in 0..n {
            if p == q {
                continue;
            }
            if constrained_dominates(&pop[p], &pop[q]) {
                dominated_by[p].push(q);
            } else if constrained_dominates(&pop[q], &pop[p]) {
                count[p] += 1;
            }
        }
        if count[p] == 0 {
            fronts[0].push(p);
        }
    }
    let mut k = 0;
    while !fronts[k].is_empty() {
        let mut next = Vec::new();
        for &p in &fronts[k] {
            for &q in &dominated_by[p] {
                count[q] -= 1;
                if count[q] == 0 {
                    next.push(q);
                }
            }
        }
        k += 1;
        fronts.push(next);
    }
    fronts.pop();
    fronts
}

/// Crowding distance of the members of one front (infinite at the extremes).
pub fn crowding_distance(pop: &[Individual], front: &[usize]) -> Vec<f64> {
    let m = front.len();
    let mut dist = vec![0.0; m];
    if m <= 2 {
        return vec![f64::INFINITY; m];
    }
    let n_obj = pop[front[0]].f.len();
    for o in 0..n_obj {
        let mut order: Vec<usize> = (0..m).collect();
        order.sort_by(|&a, &b| {
            pop[front[a]].f[o]
                .total_cmp(&pop[front[b]].f[o])
                .then(a.cmp(&b))
        });
        let lo = pop[front[order[0]]].f[o];
        let hi = pop[front[order[m - 1]]].f[o];
        dist[order[0]] = f64::INFINITY;
        dist[order[m - 1]] = f64::INFINITY;
        let span = hi - lo;
        if !(span > 0.0) || !span.is_finite() {
            continue;
        }
        for k in 1..m - 1 {
            dist[order[k]] +=
                (pop[front[order[k + 1]]].f[o] - pop[front[order[k - 1]]].f[o]) / span;
        }
    }
    dist
}

/// Every feasible non-dominated design seen so far.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Archive {
    pub members: Vec<Individual>,
}

impl Archive {
    pub fn insert(&mut self, ind: &Individual) {
        if !ind.feasible() || ind.f.iter().any(|v| !v.is_finite()) {
            return;
        }
        if self
            .members
            .iter()
            .any(|m| dominates(&m.f, &ind.f) || m.f == ind.f)
        {
            return;
        }
        self.members.retain(|m| !dominates(&ind.f, &m.f));
        self.members.push(ind.clone());
    }

    /// Members sorted by the first objective (then the second).
    pub fn sorted(&self) -> Vec<Individual> {
        let mut v = self.members.clone();
        v.sort_by(|a, b| {
            a.f[0]
                .total_cmp(&b.f[0])
                .then(
                    a.f.get(1)
                        .unwrap_or(&0.0)
                        .total_cmp(b.f.get(1).unwrap_or(&0.0)),
                )
                .then(a.id.cmp(&b.id))
        });
        v
    }
}

/// Hypervolume of a set of 2-objective points with respect to `reference` (minimisation).
pub fn hypervolume_2d(points: &[[f64; 2]], reference: [f64; 2]) -> f64 {
    let mut pts: Vec<[f64; 2]> = points
        .iter()
        .copied()
        .filter(|p| p[0] < reference[0] && p[1] < reference[1])
        .collect();
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut hv = 0.0;
    let mut best_f2 = reference[1];
    for p in pts {
        if p[1] < best_f2 {
            hv += (reference[0] - p[0]) * (best_f2 - p[1]);
            best_f2 = p[1];
        }
    }
    hv
}

/// Exact hypervolume of points with any number of objectives with respect to `reference`
/// (minimisation): the measure of the region they dominate inside the reference box. This is
/// the WFG algorithm (While, Bradstreet & Barone, IEEE TEVC 16(1), 2012): the volume is the
/// sum of each point's exclusive contribution, computed as its box less the hypervolume of
/// the "limit set" of the points after it, with the 2-D case swept directly. Points outside
/// the reference box and dominated or duplicate points do not count.
///
/// ```
/// use orca_optimiser::pareto::hypervolume;
/// let pts = vec![vec![0.0, 0.5, 0.5], vec![0.5, 0.0, 0.5], vec![0.5, 0.5, 0.0]];
/// // Three boxes of 1 x 0.5 x 0.5 (0.25 each), overlapping pairwise in 0.125, all in 0.125.
/// assert!((hypervolume(&pts, &[1.0, 1.0, 1.0]) - (0.75 - 0.375 + 0.125)).abs() < 1e-12);
/// ```
pub fn hypervolume(points: &[Vec<f64>], reference: &[f64]) -> f64 {
    let d = reference.len();
    let inside: Vec<Vec<f64>> = points
        .iter()
        .filter(|p| p.len() == d && p.iter().zip(reference).all(|(a, r)| a < r))
        .cloned()
        .collect();
    match d {
        0 => 0.0,
        1 => inside
            .iter()
            .map(|p| reference[0] - p[0])
            .fold(0.0, f64::max),
        _ => wfg(non_dominated_points(inside), reference),
    }
}

/// The non-dominated, distinct points of a set, sorted by the last objective descending
/// (WFG's order: the limit sets of early points are then small).
fn non_dominated_points(mut pts: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    let d = pts.first().map_or(0, Vec::len);
    pts.sort_by(|a, b| {
        for k in (0..d).rev() {
            match b[k].total_cmp(&a[k]) {
                std::cmp::Ordering::Equal => continue,
                o => return o,
            }
        }
        std::cmp::Ordering::Equal
    });
    pts.dedup();
    let keep: Vec<bool> = (0..pts.len())
        .map(|i| !pts.iter().any(|q| dominates(q, &pts[i])))
        .collect();
    pts.into_iter()
        .zip(keep)
        .filter_map(|(p, k)| k.then_some(p))
        .collect()
}

fn wfg(pts: Vec<Vec<f64>>, reference: &[f64]) -> f64 {
    if reference.len() == 2 {
        let flat: Vec<[f64; 2]> = pts.iter().map(|p| [p[0], p[1]]).collect();
        return hypervolume_2d(&flat, [reference[0], reference[1]]);
    }
    if reference.len() == 3 {
        return hypervolume_3d(&pts, reference);
    }
    let mut hv = 0.0;
    for k in 0..pts.len() {
        hv += exclusive(&pts, k, reference);
    }
    hv
}

/// 3-D hypervolume by sweeping the third objective upwards: between two consecutive
/// values the dominated region is a prism over the 2-D staircase of the points seen so far.
/// O(n^2), which for fronts of a few thousand points takes milliseconds.
fn hypervolume_3d(pts: &[Vec<f64>], r: &[f64]) -> f64 {
    let mut order: Vec<&Vec<f64>> = pts.iter().collect();
    order.sort_by(|a, b| a[2].total_cmp(&b[2]));
    // The 2-D staircase: non-dominated (x, y), x ascending and so y descending.
    let mut stair: Vec<(f64, f64)> = Vec::new();
    let mut volume = 0.0;
    for (k, p) in order.iter().enumerate() {
        let (x, y) = (p[0], p[1]);
        if !stair.iter().any(|&(a, b)| a <= x && b <= y) {
            stair.retain(|&(a, b)| !(x <= a && y <= b));
            let at = stair.partition_point(|&(a, _)| a < x);
            stair.insert(at, (x, y));
        }
        let z_next = order.get(k + 1).map_or(r[2], |q| q[2]);
        if z_next > p[2] {
            let mut area = 0.0;
            let mut top = r[1];
            for &(a, b) in &stair {
                area += (r[0] - a) * (top - b);
                top = b;
            }
            volume += area * (z_next - p[2]);
        }
    }
    volume
}

fn exclusive(pts: &[Vec<f64>], k: usize, reference: &[f64]) -> f64 {
    let p = &pts[k];
    let own: f64 = p.iter().zip(reference).map(|(a, r)| r - a).product();
    if k + 1 == pts.len() {
        return own;
    }
    let limit: Vec<Vec<f64>> = pts[k + 1..]
        .iter()
        .map(|q| q.iter().zip(p).map(|(a, b)| a.max(*b)).collect())
        .collect();
    own - wfg(non_dominated_points(limit), reference)
}

/// Inverted generational distance with any number of objectives: the mean, over a sampled
/// true front, of the distance to the nearest of `points`.
pub fn igd_n(points: &[Vec<f64>], true_front: &[Vec<f64>]) -> f64 {
    if points.is_empty() {
        return f64::INFINITY;
    }
    let sum: f64 = true_front
        .iter()
        .map(|t| {
            points
                .iter()
                .map(|p| {
                    p.iter()
                        .zip(t)
                        .map(|(a, b)| (a - b).powi(2))
                        .sum::<f64>()
                        .sqrt()
                })
                .fold(f64::INFINITY, f64::min)
        })
        .sum();
    sum / true_front.len() as f64
}

/// Inverted generational distance of `points` to a sampled true front (two objectives;
/// [`igd_n`] for any number).
pub fn igd(points: &[[f64; 2]], true_front: &[[f64; 2]]) -> f64 {
    let to_vecs = |p: &[[f64; 2]]| p.iter().map(|q| q.to_vec()).collect::<Vec<_>>();
    igd_n(&to_vecs(points), &to_vecs(true_front))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ind(f: [f64; 2], violation: f64) -> Individual {
        Individual {
            x: vec![],
            f: f.to_vec(),
            raw: vec![],
            violation,
            failure: None,
            id: 0,
        }
    }

    #[test]
    fn sorting_and_crowding() {
        let pop = vec![
            ind([1.0, 4.0], 0.0),
            ind([2.0, 2.0], 0.0),
            ind([4.0, 1.0], 0.0),
            ind([3.0, 3.0], 0.0),
            ind([0.5, 0.5], 1.0),
        ];
        let fronts = non_dominated_sort(&pop);
        assert_eq!(fronts[0], vec![0, 1, 2]);
        assert_eq!(fronts[1], vec![3]);
        assert_eq!(
            fronts[2],
            vec![4],
            "infeasible comes last despite better objectives"
        );
        let cd = crowding_distance(&pop, &fronts[0]);
        assert!(cd[0].is_infinite() && cd[2].is_infinite());
        assert!((cd[1] - (3.0 / 3.0 + 3.0 / 3.0)).abs() < 1e-12);
    }

    #[test]
    fn hypervolume_of_known_sets() {
        assert!((hypervolume_2d(&[[0.0, 0.0]], [1.0, 1.0]) - 1.0).abs() < 1e-12);
        let hv = hypervolume_2d(&[[0.0, 0.5], [0.5, 0.0], [0.6, 0.6]], [1.0, 1.0]);
        assert!((hv - 0.75).abs() < 1e-12);
        // ZDT1's exact front has hypervolume 2/3 + 0.21 - ... w.r.t. (1.1, 1.1): 1.21 - 1/3.
        let front: Vec<[f64; 2]> = (0..=20000)
            .map(|k| {
                let f1 = k as f64 / 20000.0;
                [f1, 1.0 - f1.sqrt()]
            })
            .collect();
        assert!((hypervolume_2d(&front, [1.1, 1.1]) - (1.21 - 1.0 / 3.0)).abs() < 1e-4);
        assert!(igd(&front, &front) == 0.0);
    }

    /// Points on the unit sphere's positive orthant (DTLZ2's front), a grid in angles.
    fn sphere_front(dims: usize, per_angle: usize) -> Vec<Vec<f64>> {
        let mut out = Vec::new();
        let angles = dims - 1;
        let total = per_angle.pow(angles as u32);
        for k in 0..total {
            let mut idx = k;
            let theta: Vec<f64> = (0..angles)
                .map(|_| {
                    let i = idx % per_angle;
                    idx /= per_angle;
                    (i as f64 + 0.5) / per_angle as f64 * std::f64::consts::FRAC_PI_2
                })
                .collect();
            let mut f = vec![1.0; dims];
            for (m, fm) in f.iter_mut().enumerate() {
                for t in theta.iter().take(dims - 1 - m) {
                    *fm *= t.cos();
                }
                if m > 0 {
                    *fm *= theta[dims - 1 - m].sin();
                }
            }
            out.push(f);
        }
        out
    }

    #[test]
    fn hypervolume_agrees_with_the_2d_sweep_and_with_boxes() {
        let pts = [[0.1, 0.8], [0.4, 0.3], [0.7, 0.2], [0.5, 0.5], [1.2, 0.0]];
        let v: Vec<Vec<f64>> = pts.iter().map(|p| p.to_vec()).collect();
        assert_eq!(
            hypervolume(&v, &[1.1, 1.1]),
            hypervolume_2d(&pts, [1.1, 1.1])
        );
        // One point: its box. Two nested points: the better one's box.
        assert!((hypervolume(&[vec![0.5; 4]], &[1.0; 4]) - 0.0625).abs() < 1e-15);
        let nested = vec![
            vec![0.2, 0.2, 0.2],
            vec![0.5, 0.5, 0.5],
            vec![0.2, 0.2, 0.2],
        ];
        assert!((hypervolume(&nested, &[1.0; 3]) - 0.512).abs() < 1e-12);
        // Two boxes in 3-D by inclusion-exclusion.
        let two = vec![vec![0.0, 0.6, 0.2], vec![0.6, 0.0, 0.4]];
        let (a, b) = (1.0 * 0.4 * 0.8, 0.4 * 1.0 * 0.6);
        let both = 0.4 * 0.4 * 0.6;
        assert!((hypervolume(&two, &[1.0; 3]) - (a + b - both)).abs() < 1e-12);
        assert_eq!(hypervolume(&[vec![1.5, 0.0, 0.0]], &[1.0; 3]), 0.0);
    }

    #[test]
    fn hypervolume_agrees_with_inclusion_exclusion_in_3_and_4_dimensions() {
        // Random sets, against the union volume by inclusion-exclusion over all subsets: an
        // independent computation of the same measure (the 3-D sweep and WFG in 4-D).
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12345);
        let mut next = || rng.random::<f64>();
        for dims in [3, 4] {
            for n in [1, 2, 5, 9, 12] {
                let pts: Vec<Vec<f64>> = (0..n)
                    .map(|_| (0..dims).map(|_| next()).collect())
                    .collect();
                let r = vec![1.0; dims];
                let fast = hypervolume(&pts, &r);
                let exact = inclusion_exclusion(&pts, &r);
                assert!(
                    (fast - exact).abs() < 1e-12,
                    "M = {dims}, n = {n}: {fast} vs {exact}"
                );
            }
        }
    }

    /// Hypervolume by inclusion-exclusion over all subsets (exponential; small sets only).
    fn inclusion_exclusion(pts: &[Vec<f64>], r: &[f64]) -> f64 {
        let n = pts.len();
        assert!(n <= 16);
        let mut total = 0.0;
        for mask in 1u32..(1 << n) {
            let corner: Vec<f64> = (0..r.len())
                .map(|k| {
                    (0..n)
                        .filter(|i| mask & (1 << i) != 0)
                        .map(|i| pts[i][k])
                        .fold(f64::NEG_INFINITY, f64::max)
                })
                .collect();
            let vol: f64 = corner
                .iter()
                .zip(r)
                .map(|(c, b)| (b - c).max(0.0))
                .product();
            total += if mask.count_ones() % 2 == 1 {
                vol
            } else {
                -vol
            };
        }
        total
    }

    #[test]
    fn hypervolume_of_sphere_fronts_approaches_the_analytic_value() {
        // DTLZ2's front is the unit sphere's positive orthant: the region it dominates in the
        // box [0, r]^M is the box less the ball's orthant, r^M - pi/6 (M = 3), r^M - pi^2/32
        // (M = 4). A sample covers slightly less; the gap shrinks as the sample grows.
        let r = 1.1f64;
        for (dims, exact, grids) in [
            (3, r.powi(3) - std::f64::consts::PI / 6.0, [8usize, 16, 32]),
            (
                4,
                r.powi(4) - std::f64::consts::PI.powi(2) / 32.0,
                [4, 6, 8],
            ),
        ] {
            let mut last_gap = f64::INFINITY;
            let mut hvs = Vec::new();
            for n in grids {
                let hv = hypervolume(&sphere_front(dims, n), &vec![r; dims]);
                let gap = exact - hv;
                assert!(
                    gap > 0.0 && gap < last_gap,
                    "M = {dims}, grid {n}: {hv} vs {exact}"
                );
                last_gap = gap;
                hvs.push(hv);
            }
            // The gap of an angle grid falls as a/n + b/n^2: fitting hv(n) = E - a/n - b/n^2
            // to the three grids extrapolates to E, which must be the analytic value.
            let rows: Vec<[f64; 4]> = grids
                .iter()
                .zip(&hvs)
                .map(|(&n, &h)| [1.0, -1.0 / n as f64, -1.0 / (n * n) as f64, h])
                .collect();
            let extrapolated = solve3(rows);
            println!("M = {dims}: {hvs:?}, extrapolated {extrapolated}, exact {exact}");
            let tol = if dims == 3 { 1e-3 } else { 5e-3 };
            assert!(
                (extrapolated - exact).abs() < tol * exact,
                "M = {dims}: extrapolated {extrapolated} vs {exact}"
            );
        }
    }

    /// The first unknown of a 3 x 3 linear system (augmented rows), by elimination.
    fn solve3(mut m: Vec<[f64; 4]>) -> f64 {
        for c in 0..3 {
            let p = (c..3)
                .max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))
                .unwrap();
            m.swap(c, p);
            for r in 0..3 {
                if r != c {
                    let f = m[r][c] / m[c][c];
                    for k in c..4 {
                        m[r][k] -= f * m[c][k];
                    }
                }
            }
        }
        m[0][3] / m[0][0]
    }

    #[test]
    fn igd_of_a_known_pair() {
        // The mean, over the true front's points, of the distance to the nearest point found:
        // (3, 4) is 5 from (0, 0); (0, 1) is 1 from (0, 0) and sqrt(2) from (1, 2).
        assert_eq!(igd(&[[0.0, 0.0]], &[[3.0, 4.0], [0.0, 1.0]]), 3.0);
        let two = igd(&[[0.0, 0.0], [3.0, 3.0]], &[[3.0, 4.0], [0.0, 1.0]]);
        assert!((two - 1.0).abs() < 1e-15, "{two}");
        // Not symmetric: IGD measures from the true front.
        assert_eq!(igd(&[[3.0, 4.0], [0.0, 1.0]], &[[0.0, 0.0]]), 1.0);
        assert!(igd(&[], &[[0.0, 0.0]]).is_infinite());
    }

    #[test]
    fn archive_keeps_only_non_dominated() {
        let mut a = Archive::default();
        a.insert(&ind([2.0, 2.0], 0.0));
        a.insert(&ind([1.0, 3.0], 0.0));
        a.insert(&ind([1.5, 1.5], 0.0));
        a.insert(&ind([3.0, 3.0], 0.0));
        a.insert(&ind([0.1, 0.1], 2.0));
        let f: Vec<Vec<f64>> = a.sorted().iter().map(|i| i.f.clone()).collect();
        assert_eq!(f, vec![vec![1.0, 3.0], vec![1.5, 1.5]]);
    }
}
