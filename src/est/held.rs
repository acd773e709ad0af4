//! The rows a streaming estimator holds while their estimates are being formed, kept
//! row-major in flat buffers: a row's values, estimates and standard deviations are
//! `width` consecutive entries of one vector each, so a window's rows are one
//! contiguous run and taking a row costs no allocation. Which rows are estimated is
//! the estimator's to know.
//!
//! Rows leave from the front. The space they leave is reclaimed by one move of the
//! rows still held once it is at least as large as they are (and at least
//! [`RECLAIM_AFTER`] rows), so a row's removal costs O(1) amortised and the memory
//! stays within twice the rows held, or that many rows.

/// Rows that have left the front before their space is reclaimed, at the least.
const RECLAIM_AFTER: usize = 1024;

/// The held rows; indices are relative to the first row still held.
pub(super) struct HeldRows<P> {
    width: usize,
    /// Rows before `front` have left.
    front: usize,
    t: Vec<f64>,
    values: Vec<f64>,
    est: Vec<f64>,
    /// Empty when no column has a σ: every row's σ is then `blank_sd`.
    sd: Vec<f64>,
    with_sd: bool,
    payload: Vec<Option<P>>,
    /// A new row's σ (NaN), copied in: cheaper than filling.
    blank_sd: Vec<f64>,
}

impl<P> HeldRows<P> {
    /// No rows, each to carry `width` columns, with a σ per column when `with_sd`
    /// (else every σ reads NaN and is not stored).
    pub(super) fn new(width: usize, with_sd: bool) -> HeldRows<P> {
        HeldRows {
            width,
            front: 0,
            t: Vec::new(),
            values: Vec::new(),
            est: Vec::new(),
            sd: Vec::new(),
            with_sd,
            payload: Vec::new(),
            blank_sd: vec![f64::NAN; width],
        }
    }

    /// Appends a row: its time (s), one value per column and the caller's payload; its
    /// estimates start as its values, their σ at NaN.
    pub(super) fn push(&mut self, t: f64, values: &[f64], payload: P) {
        debug_assert_eq!(values.len(), self.width);
        self.t.push(t);
        self.values.extend_from_slice(values);
        self.est.extend_from_slice(values);
        if self.with_sd {
            self.sd.extend_from_slice(&self.blank_sd);
        }
        self.payload.push(Some(payload));
    }

    /// Lets the first row go.
    pub(super) fn pop_front(&mut self) {
        self.front += 1;
        if self.front >= RECLAIM_AFTER && 2 * self.front >= self.t.len() {
            let (rows, entries) = (self.front, self.front * self.width);
            self.t.drain(..rows);
            self.payload.drain(..rows);
            self.values.drain(..entries);
            self.est.drain(..entries);
            if self.with_sd {
                self.sd.drain(..entries);
            }
            self.front = 0;
        }
    }

    /// Row `r`'s time, s.
    #[inline]
    pub(super) fn t(&self, r: usize) -> f64 {
        self.t[self.front + r]
    }

    /// The times of rows `from..to`, s.
    #[inline]
    pub(super) fn times(&self, from: usize, to: usize) -> &[f64] {
        &self.t[self.front + from..self.front + to]
    }

    /// The values of rows `from..to`, row after row.
    #[inline]
    pub(super) fn values_of(&self, from: usize, to: usize) -> &[f64] {
        &self.values[(self.front + from) * self.width..(self.front + to) * self.width]
    }

    /// Row `r`'s value in column `k`.
    #[inline]
    pub(super) fn value(&self, r: usize, k: usize) -> f64 {
        self.values[(self.front + r) * self.width + k]
    }

    /// Sets row `r`'s estimate in column `k` and its σ (not kept without σ).
    #[inline]
    pub(super) fn set(&mut self, r: usize, k: usize, est: f64, sd: f64) {
        let at = (self.front + r) * self.width + k;
        self.est[at] = est;
        if self.with_sd {
            self.sd[at] = sd;
        }
    }

    /// Row `r`'s estimates are its values, with σ `sd` per column.
    pub(super) fn settle_as_values(&mut self, r: usize, sd: &[f64]) {
        let at = (self.front + r) * self.width;
        let span = at..at + self.width;
        self.est[span.clone()].copy_from_slice(&self.values[span.clone()]);
        if self.with_sd {
            self.sd[span].copy_from_slice(sd);
        }
    }

    /// Row `r`'s estimates and their σ (empty without σ), to set several columns at
    /// once.
    #[inline]
    pub(super) fn row_mut(&mut self, r: usize) -> (&mut [f64], &mut [f64]) {
        let at = (self.front + r) * self.width;
        let span = at..at + self.width;
        let sd = match self.with_sd {
            true => &mut self.sd[span.clone()],
            false => &mut [],
        };
        (&mut self.est[span], sd)
    }

    /// Row `r`'s payload (taken: each row is handed out once), estimates and σ.
    pub(super) fn take(&mut self, r: usize) -> (P, &[f64], &[f64]) {
        let row = self.front + r;
        let payload = self.payload[row]
            .take()
            .expect("each row is handed out once");
        let at = row * self.width;
        let sd = match self.with_sd {
            true => &self.sd[at..at + self.width],
            false => &self.blank_sd,
        };
        (payload, &self.est[at..at + self.width], sd)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_keep_their_numbers_across_the_reclaiming_of_the_front() {
        let mut held = HeldRows::new(2, true);
        let mut first = 0;
        for k in 0..10_000usize {
            held.push(k as f64, &[k as f64, -(k as f64)], k);
            held.set(held_len(k, first) - 1, 1, 2.0 * k as f64, 0.5);
            // Hold about 40 rows, as a window would.
            if k - first >= 40 {
                let (payload, est, sd) = held.take(0);
                assert_eq!(payload, first);
                assert_eq!(
                    (est[0], est[1], sd[1]),
                    (first as f64, 2.0 * first as f64, 0.5)
                );
                assert!(sd[0].is_nan());
                held.pop_front();
                first += 1;
            }
            let r = held_len(k, first) - 1;
            assert_eq!(held.t(r), k as f64);
            assert_eq!(held.values_of(r, r + 1), &[k as f64, -(k as f64)]);
            assert_eq!(held.value(0, 0), first as f64);
        }
        // The space of the rows gone was reclaimed: a few windows' worth is held.
        assert!(held.t.len() < 2 * RECLAIM_AFTER + 41, "{}", held.t.len());
    }

    #[test]
    fn without_sd_every_sigma_reads_nan_and_is_not_stored() {
        let mut held = HeldRows::new(3, false);
        for k in 0..3000usize {
            held.push(k as f64, &[1.0, 2.0, 3.0], k);
            held.set(held_len(k, k.saturating_sub(10)) - 1, 1, 7.0, 0.5);
            let (est, sd) = held.row_mut(0);
            assert!(sd.is_empty());
            est[0] = -1.0;
            if k >= 10 {
                let (payload, est, sd) = held.take(0);
                assert_eq!(payload, k - 10);
                assert_eq!(est, &[-1.0, 7.0, 3.0]);
                assert_eq!(sd.len(), 3);
                assert!(sd.iter().all(|s| s.is_nan()));
                held.pop_front();
            }
        }
        assert!(held.sd.is_empty());
    }

    fn held_len(k: usize, first: usize) -> usize {
        k + 1 - first
    }
}
