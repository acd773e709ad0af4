//! The thesis's linear-model estimators, streaming: point-wise (3.3.1), block-wise
//! constant, linear and quadratic over n samples (3.3.2–3.3.4), and the centred
//! Savitzky–Golay window, each column with its own n.
//!
//! Blocks start at the first row; the fitted polynomial is evaluated at each row's own
//! time; the short last block is fitted with what it has (its degree reduced below
//! degree + 1 samples). Rows come out in order as soon as every column has its estimate:
//! at the end of their block, or half a window later for Savitzky–Golay.
//!
//! ```
//! use imukit::est::block::{BlockEstimator, Column, LinearModel};
//!
//! // A quadratic over blocks of 5 recovers a quadratic signal exactly.
//! let mut est = BlockEstimator::new(LinearModel::Quad, &[Column { n: 5, sigma: Some(0.1) }]);
//! let mut out = Vec::new();
//! for k in 0..12 {
//!     let t = k as f64 * 0.01;
//!     est.push(t, &[1.0 + 2.0 * t - 3.0 * t * t], k);
//!     est.drain(|row, value, _sd| out.push((row, value[0])));
//! }
//! est.finish();
//! est.drain(|row, value, _sd| out.push((row, value[0])));
//! assert_eq!(out.len(), 12);
//! for (k, v) in out {
//!     let t = k as f64 * 0.01;
//!     assert!((v - (1.0 + 2.0 * t - 3.0 * t * t)).abs() < 1e-9);
//! }
//! ```

use super::held::HeldRows;
use super::poly::{Coeffs, Design, DesignCache, MAX_COEFFS, first_of_neighbours};

/// The linear models.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinearModel {
    /// Per sample: the value itself (after calibration, θ̂ = S(x − O), thesis 3.3.1).
    Point,
    /// Constant over blocks of n samples (thesis 3.3.2).
    Const,
    /// Line At + B over blocks of n samples (thesis 3.3.3).
    Line,
    /// Quadratic At² + Bt + C over blocks of n samples (thesis 3.3.4).
    Quad,
    /// Savitzky–Golay: a centred sliding fit of this degree over n samples.
    Sg(usize),
}

impl LinearModel {
    /// The polynomial degree fitted (0 for the point estimator).
    pub fn degree(self) -> usize {
        match self {
            LinearModel::Point | LinearModel::Const => 0,
            LinearModel::Line => 1,
            LinearModel::Quad => 2,
            LinearModel::Sg(d) => d,
        }
    }

    /// The smallest n the model can fit (degree + 1; 1 for the point estimator).
    pub fn min_samples(self) -> usize {
        match self {
            LinearModel::Point => 1,
            m => m.degree() + 1,
        }
    }

    /// The highest Savitzky–Golay degree supported.
    pub const MAX_DEGREE: usize = MAX_COEFFS - 1;
}

/// One estimated column: its block or window size and its white-noise σ (units),
/// which gives the estimate's standard deviation (the CRLB of the fitted value).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Column {
    /// Samples per block or window.
    pub n: usize,
    /// Measurement σ per sample, when known.
    pub sigma: Option<f64>,
}

/// The streaming estimator of several columns under one linear model.
pub struct BlockEstimator<P> {
    model: LinearModel,
    columns: Vec<Column>,
    /// The rows not yet handed out, and the window's rows before them.
    held: HeldRows<P>,
    /// Absolute index of the first held row.
    base: usize,
    /// Rows pushed so far.
    read: usize,
    /// Next row to hand out.
    next: usize,
    /// Rows before this one have every column's estimate.
    fitted: usize,
    /// Per column, the first row without its estimate (Savitzky–Golay column by
    /// column).
    sg_next: Vec<usize>,
    /// The block models' columns by their n, each group with its open block.
    groups: Vec<Group>,
    /// The fitted coefficients of a group's columns (the block being fitted).
    coeffs: Vec<Coeffs>,
    /// Per column, the point estimator's σ (NaN when unknown).
    point_sd: Vec<f64>,
    /// Designs of recent windows, shared by the columns that use the same rows.
    designs: std::collections::VecDeque<(usize, usize, Design)>,
    /// Designs by the pattern of their times.
    cache: DesignCache,
    /// Per column, the fitted value being summed (Savitzky–Golay rows).
    sums: Vec<f64>,
    eof: bool,
}

/// The columns of one block size, fitted together block by block.
struct Group {
    n: usize,
    columns: Vec<usize>,
    /// The first of the columns when they are neighbours (all of them, mostly).
    neighbours: Option<usize>,
    /// The first row of the open block.
    start: usize,
}

impl Group {
    /// The columns grouped by their n, in order of first appearance.
    fn of(columns: &[Column]) -> Vec<Group> {
        let mut groups: Vec<Group> = Vec::new();
        for (k, c) in columns.iter().enumerate() {
            match groups.iter_mut().find(|g| g.n == c.n) {
                Some(g) => g.columns.push(k),
                None => groups.push(Group {
                    n: c.n,
                    columns: vec![k],
                    neighbours: None,
                    start: 0,
                }),
            }
        }
        for g in &mut groups {
            g.neighbours = first_of_neighbours(&g.columns);
        }
        groups
    }
}

impl<P> super::Estimator<P> for BlockEstimator<P> {
    fn push(&mut self, t: f64, values: &[f64], payload: P) {
        BlockEstimator::push(self, t, values, payload)
    }

    fn finish(&mut self) {
        BlockEstimator::finish(self)
    }

    fn drain(&mut self, f: impl FnMut(P, &[f64], &[f64])) {
        BlockEstimator::drain(self, f)
    }
}

impl<P> BlockEstimator<P> {
    /// An estimator of `columns` (n at least the model's [`min_samples`](LinearModel::min_samples);
    /// smaller n are raised to it).
    pub fn new(model: LinearModel, columns: &[Column]) -> BlockEstimator<P> {
        let columns: Vec<Column> = columns
            .iter()
            .map(|c| Column {
                n: c.n.max(model.min_samples()),
                sigma: c.sigma,
            })
            .collect();
        BlockEstimator {
            model,
            groups: Group::of(&columns),
            coeffs: Vec::new(),
            point_sd: columns
                .iter()
                .map(|c| c.sigma.unwrap_or(f64::NAN))
                .collect(),
            sums: vec![0.0; columns.len()],
            held: HeldRows::new(columns.len(), columns.iter().any(|c| c.sigma.is_some())),
            sg_next: vec![0; columns.len()],
            columns,
            base: 0,
            read: 0,
            next: 0,
            fitted: 0,
            designs: std::collections::VecDeque::new(),
            cache: DesignCache::default(),
            eof: false,
        }
    }

    /// Takes the next row: its time (s, increasing), one value per column, and the
    /// caller's payload.
    pub fn push(&mut self, t: f64, values: &[f64], payload: P) {
        self.held.push(t, values, payload);
        self.read += 1;
        self.process();
    }

    /// Ends the input: the last blocks and windows are fitted with what they have.
    pub fn finish(&mut self) {
        self.eof = true;
        self.process();
    }

    /// Hands out every finished row in order: its payload, the estimates and their
    /// standard deviations (NaN without σ), one per column.
    pub fn drain(&mut self, mut f: impl FnMut(P, &[f64], &[f64])) {
        let keep = match self.model {
            LinearModel::Sg(_) => self.columns.iter().map(|c| c.n).max().unwrap_or(1),
            _ => 0,
        };
        while self.next < self.fitted {
            let (payload, est, sd) = self.held.take(self.next - self.base);
            f(payload, est, sd);
            self.next += 1;
            while self.base + keep < self.next {
                self.held.pop_front();
                self.base += 1;
            }
        }
    }

    /// Computes every estimate that the rows pushed so far (all of them at the end) allow.
    fn process(&mut self) {
        match self.model {
            LinearModel::Point => {
                for i in self.fitted..self.read {
                    self.held.settle_as_values(i - self.base, &self.point_sd);
                }
                self.fitted = self.read;
            }
            LinearModel::Const | LinearModel::Line | LinearModel::Quad => {
                for g in 0..self.groups.len() {
                    self.process_blocks(g);
                }
                self.fitted = self
                    .groups
                    .iter()
                    .map(|g| g.start)
                    .min()
                    .unwrap_or(self.read);
            }
            LinearModel::Sg(_) => match self.columns.first() {
                Some(first) if self.columns.iter().all(|c| c.n == first.n) => {
                    self.process_sg_rows(first.n)
                }
                _ => {
                    for k in 0..self.columns.len() {
                        self.process_sg_column(k);
                    }
                    self.fitted = self.sg_next.iter().copied().min().unwrap_or(self.read);
                }
            },
        }
    }

    /// Fits every block of group `g` that the rows pushed so far complete (the short
    /// last one at the end): one design and one pass over the block's rows for all
    /// the group's columns, each column's sums as its own fit would make them.
    fn process_blocks(&mut self, g: usize) {
        loop {
            let (n, a) = (self.groups[g].n, self.groups[g].start);
            if self.read - a < n && !(self.eof && a < self.read) {
                return;
            }
            let b = (a + n).min(self.read);
            let design = self.design_of(a, b);
            let (held, base, columns) = (&mut self.held, self.base, &self.columns);
            let group = &mut self.groups[g];
            let coeffs = &mut self.coeffs;
            coeffs.resize(group.columns.len(), [0.0; MAX_COEFFS]);
            let window = held.values_of(a - base, b - base);
            design.fit_columns(window, columns.len(), &group.columns, coeffs);
            let with_sd = group.columns.iter().any(|&k| columns[k].sigma.is_some());
            for r in a - base..b - base {
                let t = held.t(r);
                let tau = design.scaled(t);
                let (est, sd) = held.row_mut(r);
                match group.neighbours {
                    Some(first) => {
                        let est = &mut est[first..first + coeffs.len()];
                        design.eval_scaled_all(coeffs, tau, est);
                    }
                    None => {
                        for (&k, c) in group.columns.iter().zip(coeffs.iter()) {
                            est[k] = design.eval_scaled(c, tau);
                        }
                    }
                }
                if with_sd {
                    // σ²·q with q = h(t)ᵀ(HᵀH)⁻¹h(t) shared by the columns: the same
                    // product as `value_variance`, once a row. Without σ it stays NaN.
                    let q = design.unit_value_variance(t);
                    for &k in &group.columns {
                        if let Some(s) = columns[k].sigma {
                            sd[k] = (s * s * q).sqrt();
                        }
                    }
                }
            }
            group.start = b;
        }
    }

    /// Savitzky–Golay for column `k` alone (the columns' n differ): each row whose
    /// window the rows pushed so far complete.
    fn process_sg_column(&mut self, k: usize) {
        let n = self.columns[k].n;
        for i in self.sg_next[k]..self.read {
            let Some((start, end)) = self.sg_window(i, n) else {
                break;
            };
            self.fit_window_row(k, start, end, i);
            self.sg_next[k] = i + 1;
        }
    }

    /// The design of rows `[a, b)`: one of the recent windows', or made (from the cache).
    fn design_index(&mut self, a: usize, b: usize) -> usize {
        match self
            .designs
            .iter()
            .position(|(da, db, _)| *da == a && *db == b)
        {
            Some(d) => d,
            None => {
                let design = self.design_of(a, b);
                if self.designs.len() >= 8 {
                    self.designs.pop_front();
                }
                self.designs.push_back((a, b, design));
                self.designs.len() - 1
            }
        }
    }

    /// The design of rows `[a, b)` from the pattern cache.
    fn design_of(&mut self, a: usize, b: usize) -> Design {
        let times = self.held.times(a - self.base, b - self.base);
        self.cache.design(times, self.model.degree())
    }

    /// The rows `[start, end)` of row `i`'s Savitzky–Golay window of `n`: centred on i,
    /// shifted inward at the ends; `None` while the rows it needs are still to come.
    fn sg_window(&self, i: usize, n: usize) -> Option<(usize, usize)> {
        let left = (n - 1) / 2;
        let right = n - 1 - left;
        // The window needs n rows: at the start more than i + right.
        if (i + right + 1).max(n) > self.read && !self.eof {
            return None;
        }
        let start = i.saturating_sub(left).min(self.read.saturating_sub(n));
        Some((start, (start + n).min(self.read)))
    }

    /// Savitzky–Golay when every column has the same n: each row's window is fitted
    /// once for all columns (one design lookup, one pass over the window's rows), the
    /// same sums in the same order as column by column.
    fn process_sg_rows(&mut self, n: usize) {
        for i in self.fitted..self.read {
            let Some((start, end)) = self.sg_window(i, n) else {
                break;
            };
            // Each row's window is new (it moves by one row), so the recent windows'
            // list would only miss: straight to the pattern cache.
            let design = self.design_of(start, end);
            let base = self.base;
            let (held, sums) = (&mut self.held, &mut self.sums);
            let window = held.values_of(start - base, end - base);
            weighted_sums(design.smoothing_row(i - start), window, sums);
            let r = i - base;
            let t = held.t(r);
            let (est, sd) = held.row_mut(r);
            est.copy_from_slice(sums);
            if self.columns.iter().any(|c| c.sigma.is_some()) {
                // σ²·q with q = h(t)ᵀ(HᵀH)⁻¹h(t) shared by the columns: the same
                // product as `value_variance`, once a row. Without σ it stays NaN.
                let q = design.unit_value_variance(t);
                for (sd, col) in sd.iter_mut().zip(&self.columns) {
                    if let Some(s) = col.sigma {
                        *sd = (s * s * q).sqrt();
                    }
                }
            }
            self.fitted = i + 1;
        }
    }

    /// Column `k`'s fit over rows `[a, b)` at row `i` (one row of a window: its row
    /// of the smoothing matrix), with its σ.
    fn fit_window_row(&mut self, k: usize, a: usize, b: usize, i: usize) {
        let d = self.design_index(a, b);
        let design = &self.designs[d].2;
        let sigma = self.columns[k].sigma;
        let base = self.base;
        let held = &mut self.held;
        let value = design.fitted_at(i - a, (a..b).map(|j| held.value(j - base, k)));
        let r = i - base;
        let sd = sigma.map_or(f64::NAN, |s| design.value_variance(held.t(r), s).sqrt());
        held.set(r, k, value, sd);
    }
}

/// Σⱼ wⱼ·xⱼₖ for every column k of `window` (its rows of `sums.len()` values, one
/// weight each), each sum from −0.0 in row order as `.sum()` makes it: eight columns
/// at a time in eight lanes, then the rest in one pass (a record's six columns in
/// one pass over the window, not a pass of four and one of two).
fn weighted_sums(weights: &[f64], window: &[f64], sums: &mut [f64]) {
    let width = sums.len();
    let rows = weights.len().min(window.len() / width.max(1));
    let (window, weights) = (&window[..rows * width], &weights[..rows]);
    let mut k = 0;
    while k + 8 <= width {
        lanes::<8>(weights, window, width, k, sums);
        k += 8;
    }
    match width - k {
        0 => {}
        1 => lanes::<1>(weights, window, width, k, sums),
        2 => lanes::<2>(weights, window, width, k, sums),
        3 => lanes::<3>(weights, window, width, k, sums),
        4 => lanes::<4>(weights, window, width, k, sums),
        5 => lanes::<5>(weights, window, width, k, sums),
        6 => lanes::<6>(weights, window, width, k, sums),
        _ => lanes::<7>(weights, window, width, k, sums),
    }
}

/// [`weighted_sums`] of columns `k..k + L`, in L lanes.
#[inline(always)]
fn lanes<const L: usize>(
    weights: &[f64],
    window: &[f64],
    width: usize,
    k: usize,
    sums: &mut [f64],
) {
    let mut acc = [-0.0f64; L];
    for (row, &w) in window.chunks_exact(width).zip(weights) {
        let x: &[f64; L] = row[k..k + L].try_into().expect("L columns");
        for (a, x) in acc.iter_mut().zip(x) {
            *a += w * x;
        }
    }
    sums[k..k + L].copy_from_slice(&acc);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every row's estimates, pushing `values(k)` at jittered times.
    fn run(columns: &[Column], rows: usize) -> Vec<Vec<f64>> {
        let mut est = BlockEstimator::new(LinearModel::Sg(2), columns);
        let mut out = Vec::new();
        let mut t = 0.0;
        for k in 0..rows {
            t += 0.005 + 0.001 * ((k * 7919) % 3) as f64;
            let x = k as f64;
            let values: Vec<f64> = (0..columns.len())
                .map(|c| (x * 0.1 + c as f64).sin() + 0.01 * ((k * 104729 + c) % 17) as f64)
                .collect();
            est.push(t, &values, ());
            est.drain(|_, e, _| out.push(e.to_vec()));
        }
        est.finish();
        est.drain(|_, e, _| out.push(e.to_vec()));
        out
    }

    #[test]
    fn the_lanes_sum_each_column_as_a_plain_sum_does() {
        for width in 1..20 {
            let rows = 9;
            let window: Vec<f64> = (0..rows * width)
                .map(|i| ((i * 7919) % 101) as f64 / 7.0 - 6.0)
                .collect();
            let weights: Vec<f64> = (0..rows).map(|j| (j as f64 * 0.37).cos()).collect();
            let mut sums = vec![0.0; width];
            weighted_sums(&weights, &window, &mut sums);
            for (k, s) in sums.iter().enumerate() {
                let plain: f64 = (0..rows).map(|j| weights[j] * window[j * width + k]).sum();
                assert_eq!(s.to_bits(), plain.to_bits(), "width {width}, column {k}");
            }
        }
    }

    #[test]
    fn one_window_for_all_columns_gives_the_column_by_column_numbers() {
        let c = |n| Column {
            n,
            sigma: Some(0.1),
        };
        // Equal n: the rows path; a third column of another n: column by column.
        let together = run(&[c(7), c(7)], 300);
        let apart = run(&[c(7), c(7), c(5)], 300);
        assert_eq!(together.len(), 300);
        for (a, b) in together.iter().zip(&apart) {
            assert_eq!(a[..], b[..2]);
        }
    }
}
