//! Rauch–Tung–Striebel smoothing of the aided filter over a whole record, in the
//! modified Bryson–Frazier form (Bierman, "Fixed interval smoothing with discrete
//! measurements", Int. J. Control 18, 1973; the error-state setting of gaitmap's
//! RtsKalman), with covariance checkpointing.
//!
//! An adjoint λ (15 error states) runs backwards through the filter's steps, from
//! λ = 0 after the last sample, whose smoothed state is the filtered one. At sample k,
//! with λ⁺ₖ after its updates, the smoothed error relative to the filtered nominal
//! state x⁺ₖ is δsₖ = −P⁺ₖ λ⁺ₖ. Each scalar update of the sample (component i,
//! innovation ν, its variance s, gain k), last first, takes λ ← λ − eᵢ (ν/s + kᵀλ); the
//! interval before it takes λ ← Φₖᵀ λ. For the covariance, Pˢₖ = P⁺ₖ − P⁺ₖ Λ⁺ₖ P⁺ₖ
//! with Λ ← (I − eᵢkᵀ) Λ (I − keᵢᵀ) + eᵢeᵢᵀ/s per update and Λ ← ΦᵀΛΦ per interval.
//! This is the textbook RTS, δsₖ = P⁺ₖ Φᵀ (P⁻ₖ₊₁)⁻¹ (δsₖ₊₁ + Δₖ₊₁) with Δ the
//! injected correction (Särkkä, "Bayesian Filtering and Smoothing", 2013, §8.2),
//! rearranged so that no covariance is ever inverted: a scalar s per update is all it
//! divides by, so it has nothing to fail on and costs O(15²) a sample, not O(15³).
//!
//! Instead of keeping P⁺ for every sample (1.3 GB for an hour at 200 Hz), the forward
//! pass keeps the filter at the start of each block of samples (√N of them for
//! [`smooth`], whatever [`Smoother::push`] is given); the backward pass re-runs one
//! block at a time from its checkpoint. The re-run repeats the same operations, so the
//! smoothed states are the ones full storage gives, bit for bit.

use std::ops::Range;
use std::sync::mpsc::{Receiver, Sender, channel};

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use super::eskf::{Mat15, N, Nominal, ScalarUpdate, Transition, Vec15, idx, times_vector};
use super::strapdown::State;
use super::zupt::{GivenAttitude, Sample, Tracker};

/// A smoothed sample: attitude, velocity and position and, when asked for, the
/// standard deviations of its position (m) and velocity (m/s) errors. (The smoothed
/// biases are not kept: they would double the memory a record takes.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Smoothed {
    /// The smoothed navigation state.
    pub nav: State,
    /// σ of px, py, pz, vx, vy, vz from the smoothed covariance (only when requested).
    pub sd: Option<[f64; 6]>,
}

/// σ of position and velocity from an error covariance.
pub fn position_velocity_sd(cov: &Mat15) -> [f64; 6] {
    std::array::from_fn(|i| cov[(i, i)].max(0.0).sqrt())
}

/// One re-run sample of a block.
struct Record {
    transition: Option<Transition>,
    /// Its scalar updates, in the block's update log.
    updates: Range<usize>,
    x: Nominal,
}

/// Error-state rows the smoothed output reads: position, velocity and attitude (the
/// biases' corrections are not kept, see [`Smoothed`]).
const KEPT_ROWS: usize = idx::BA;

/// The rows p, v and θ of a filtered covariance P⁺, column-major (`KEPT_ROWS` × 15):
/// all the backward pass reads of it, 1080 bytes a sample where the whole matrix took
/// 1800. Writing the whole one and reading it back took about a fifth of the
/// backward pass: with these rows an hour of a walk smooths 4–5 % faster (5–8 %
/// with `--sd`), the same bits out.
/// The filter keeps P⁺ exactly symmetric (its products form the upper triangle and
/// mirror it), so row i of these is also column i of P⁺, to the bit.
#[derive(Clone, Copy)]
struct KeptRows<'a>(&'a [[f64; KEPT_ROWS]]);

impl KeptRows<'_> {
    /// Appends the first `KEPT_ROWS` rows of each of `cov`'s columns to `kept`,
    /// straight from the filter's matrix (building them first and pushing the whole
    /// was a second copy).
    #[inline]
    fn append(kept: &mut Vec<[f64; KEPT_ROWS]>, cov: &Mat15) {
        kept.extend(cov.as_slice().chunks_exact(N).map(|column| {
            <[f64; KEPT_ROWS]>::try_from(&column[..KEPT_ROWS]).expect("a column's first rows")
        }));
    }

    /// −P⁺λ in the kept rows, the rest (the biases' corrections, which the output does
    /// not keep) 0: the sum of the columns weighted by λ, each
    /// element taking its terms in the order [`times_vector`] takes them, so the same
    /// bits as −P⁺λ there.
    #[inline(always)]
    fn minus_times(&self, lambda: &Vec15) -> Vec15 {
        let mut sum = [0.0; KEPT_ROWS];
        for (column, &w) in self.0.iter().zip(lambda.as_slice()) {
            for (o, c) in sum.iter_mut().zip(column) {
                *o += w * c;
            }
        }
        let mut error = Vec15::zeros();
        for (e, s) in error.iter_mut().zip(sum) {
            *e = -s;
        }
        error
    }

    /// Column `i` of P⁺ (i < `KEPT_ROWS`), read as its row `i`.
    #[inline(always)]
    fn column(&self, i: usize) -> Vec15 {
        Vec15::from_fn(|j, _| self.0[j][i])
    }

    /// P⁺\[i, i\] (i < `KEPT_ROWS`).
    #[inline(always)]
    fn diagonal(&self, i: usize) -> f64 {
        self.0[i][i]
    }
}

/// A block of samples re-run from its checkpoint: what the backward pass needs.
#[derive(Default)]
struct Rerun {
    records: Vec<Record>,
    /// Each record's filtered covariance P⁺, the rows kept: `N` pieces a record.
    covs: Vec<[f64; KEPT_ROWS]>,
    log: Vec<ScalarUpdate>,
}

impl Rerun {
    /// Re-runs `block` from its checkpoint into `self`, reusing its buffers.
    fn fill(&mut self, block: &Block) {
        self.records.clear();
        self.covs.clear();
        self.log.clear();
        let mut t = block.checkpoint.clone();
        for k in 0..block.slots.len() {
            let s = block.sample(k);
            let from = self.log.len();
            let step = t.step_logged(&s, Some(&mut self.log));
            self.records.push(Record {
                transition: step.transition,
                updates: from..self.log.len(),
                x: *t.state(),
            });
            KeptRows::append(&mut self.covs, t.covariance());
        }
    }
}

/// The adjoint of the backward pass: λ, and Λ when the covariance is smoothed.
struct Adjoint {
    lambda: Vec15,
    big: Option<Mat15>,
}

impl Adjoint {
    /// Back through one scalar update (H = eᵢᵀ).
    fn undo_update(&mut self, u: &ScalarUpdate) {
        super::wide::avx2(
            #[inline(always)]
            || self.undo_update_kernel(u),
        );
    }

    #[inline(always)]
    fn undo_update_kernel(&mut self, u: &ScalarUpdate) {
        let i = u.index;
        self.lambda[i] -= u.innovation / u.s + u.gain.dot(&self.lambda);
        if let Some(l) = &mut self.big {
            // (I − eᵢkᵀ) Λ (I − keᵢᵀ) = Λ − eᵢuᵀ − ueᵢᵀ + (kᵀu) eᵢeᵢᵀ with u = Λk.
            let v = times_vector(l, &u.gain);
            let c = u.gain.dot(&v);
            for j in 0..N {
                l[(i, j)] -= v[j];
                l[(j, i)] -= v[j];
            }
            l[(i, i)] += c + 1.0 / u.s;
        }
    }

    /// Back through one interval.
    fn undo_transition(&mut self, tr: &Transition) {
        self.lambda = tr.transpose_times(&self.lambda);
        if let Some(l) = &mut self.big {
            tr.propagate_transposed_in_place(l);
        }
    }

    /// The smoothed error at a sample with filtered covariance `cov`, and the σ of its
    /// position and velocity when Λ is kept.
    fn smoothed(&self, cov: KeptRows) -> (Vec15, Option<[f64; 6]>) {
        super::wide::avx2(
            #[inline(always)]
            || self.smoothed_kernel(cov),
        )
    }

    #[inline(always)]
    fn smoothed_kernel(&self, cov: KeptRows) -> (Vec15, Option<[f64; 6]>) {
        let error = cov.minus_times(&self.lambda);
        // No closure here: it would not be compiled for the kernel's lanes.
        let mut sd = None;
        if let Some(l) = &self.big {
            // diag(P − PΛP) over p and v: P[:,i]ᵀ Λ P[:,i] for i < 6.
            let mut diag = [0.0; 6];
            for (i, d) in diag.iter_mut().enumerate() {
                let p = cov.column(i);
                *d = (cov.diagonal(i) - p.dot(&times_vector(l, &p)))
                    .max(0.0)
                    .sqrt();
            }
            sd = Some(diag);
        }
        (error, sd)
    }
}

/// Runs `tracker` over `samples` and smooths; `covariance` also smooths P (for the
/// σ). Memory: the output, √N checkpoints and one block.
pub fn smooth(tracker: Tracker, samples: &[Sample], covariance: bool) -> Vec<Smoothed> {
    let block = ((samples.len() as f64).sqrt().ceil() as usize).max(1);
    smooth_in_blocks(tracker, samples, covariance, block)
}

/// [`smooth`] with checkpoints every `block` samples.
fn smooth_in_blocks(
    tracker: Tracker,
    samples: &[Sample],
    covariance: bool,
    block: usize,
) -> Vec<Smoothed> {
    let mut smoother = Smoother::new(tracker);
    for chunk in samples.chunks(block) {
        smoother.push(chunk.to_vec());
    }
    smoother.finish(covariance).into_vec()
}

/// A block of the record with the filter as it was at the block's first sample.
struct Block {
    checkpoint: Tracker,
    /// The samples; once re-run, the smoothed states.
    slots: Vec<Slot>,
    /// Each sample's attitude when one of them has one; else empty.
    attitudes: Vec<Option<GivenAttitude>>,
}

/// One sample of a block as pushed (t, f, w and still as 1 or 0: 64 bytes of its 80,
/// without the 56 of room for an attitude that few records have), and once the
/// block is re-run, its smoothed state (q, v, p) instead. The output takes the
/// samples' memory, not its own beside them (the lane threads' allocator arenas took
/// little of the samples' freed blocks): an hour at 200 Hz peaks at 94 MB, not 110.
/// Both are stored and read back to the bit.
#[derive(Debug, Clone, Copy)]
struct Slot([f64; 10]);

impl Slot {
    fn sample(s: &Sample) -> Slot {
        let (f, w) = (&s.f, &s.w);
        let still = if s.still { 1.0 } else { 0.0 };
        Slot([s.t, f[0], f[1], f[2], w[0], w[1], w[2], still, 0.0, 0.0])
    }

    /// The sample, given its attitude.
    fn to_sample(self, attitude: Option<GivenAttitude>) -> Sample {
        let [t, fx, fy, fz, wx, wy, wz, still, ..] = self.0;
        Sample {
            t,
            f: Vector3::new(fx, fy, fz),
            w: Vector3::new(wx, wy, wz),
            still: still == 1.0,
            attitude,
        }
    }

    fn state(x: &State) -> Slot {
        let (q, v, p) = (&x.q.coords, &x.v, &x.p);
        Slot([q[0], q[1], q[2], q[3], v[0], v[1], v[2], p[0], p[1], p[2]])
    }

    fn to_state(self) -> State {
        let [qi, qj, qk, qw, vx, vy, vz, px, py, pz] = self.0;
        State {
            q: UnitQuaternion::new_unchecked(Quaternion::new(qw, qi, qj, qk)),
            v: Vector3::new(vx, vy, vz),
            p: Vector3::new(px, py, pz),
        }
    }
}

impl Block {
    fn new(checkpoint: Tracker, samples: &[Sample]) -> Block {
        let attitudes = if samples.iter().any(|s| s.attitude.is_some()) {
            samples.iter().map(|s| s.attitude).collect()
        } else {
            Vec::new()
        };
        Block {
            checkpoint,
            slots: samples.iter().map(Slot::sample).collect(),
            attitudes,
        }
    }

    /// Sample `k` as it was pushed (before the block is swept).
    fn sample(&self, k: usize) -> Sample {
        self.slots[k].to_sample(self.attitudes.get(k).copied().flatten())
    }
}

/// The smoother fed the record a block at a time: each block runs the filter forward
/// as it comes (so the forward pass can overlap the reading of the next), and
/// [`Smoother::finish`] runs the backward pass. Memory: the samples, one checkpoint
/// per block, and while finishing two blocks' re-runs (about 1.5 kB a sample); blocks of
/// about √N samples, or of a thousand when N is not known ahead, keep that small.
pub struct Smoother {
    tracker: Tracker,
    blocks: Vec<Block>,
    samples: usize,
}

impl Smoother {
    /// A smoother whose filter starts as `tracker`.
    pub fn new(tracker: Tracker) -> Smoother {
        Smoother {
            tracker,
            blocks: Vec::new(),
            samples: 0,
        }
    }

    /// The next block of samples, through the filter.
    pub fn push(&mut self, samples: Vec<Sample>) {
        if samples.is_empty() {
            return;
        }
        let checkpoint = self.tracker.clone();
        for s in &samples {
            self.tracker.step(s);
        }
        self.samples += samples.len();
        self.blocks.push(Block::new(checkpoint, &samples));
    }

    /// Samples pushed so far.
    pub fn len(&self) -> usize {
        self.samples
    }

    /// True before any sample.
    pub fn is_empty(&self) -> bool {
        self.samples == 0
    }

    /// The backward pass: the smoothed record; `covariance` also smooths P (for the σ).
    /// Each block's smoothed states take the place of its samples once it is re-run,
    /// instead of adding to them.
    ///
    /// With a second core the blocks alternate between two threads: each re-runs its
    /// next block while the other sweeps, then sweeps it itself (its records still in
    /// its cache) once the adjoint comes back from the block after it.
    pub fn finish(self, covariance: bool) -> SmoothedRecord {
        let adjoint = Adjoint {
            lambda: Vec15::zeros(),
            big: covariance.then(Mat15::zeros),
        };
        let n = self.blocks.len();
        let mut lanes: [Vec<(usize, Block)>; 2] = [Vec::new(), Vec::new()];
        // Lane 0 takes the last block and every second one before it.
        for (i, b) in self.blocks.into_iter().enumerate() {
            lanes[(n - 1 - i) % 2].push((i, b));
        }
        let [mut first, mut second] = lanes;
        let (to_first, first_inbox) = channel::<Adjoint>();
        let (to_second, second_inbox) = channel::<Adjoint>();
        // Sending on a channel whose receiver is here cannot fail.
        let _ = to_first.send(adjoint);
        let mut results = Vec::with_capacity(n);
        let threaded = crate::threads::second_core()
            && !second.is_empty()
            && std::thread::scope(|scope| {
                let second = &mut second;
                let back = to_first.clone();
                // Should the thread not start, its closure lets go of its blocks and
                // channel ends, and everything runs on this thread below.
                let started = std::thread::Builder::new()
                    .name("imukit-smooth".into())
                    .spawn_scoped(scope, move || lane(second, &second_inbox, &back));
                let Ok(worker) = started else { return false };
                results = lane(&mut first, &first_inbox, &to_second);
                // A panic there is a bug: pass it on.
                results.extend(
                    worker
                        .join()
                        .unwrap_or_else(|p| std::panic::resume_unwind(p)),
                );
                true
            });
        if !threaded {
            // One lane, handing the adjoint to itself.
            let mut all: Vec<(usize, Block)> = first.into_iter().chain(second).collect();
            all.sort_by_key(|(i, _)| *i);
            results = lane(&mut all, &first_inbox, &to_first);
        }
        results.sort_by_key(|(i, _)| *i);
        SmoothedRecord {
            blocks: results.into_iter().map(|(_, out)| out).collect(),
        }
    }
}

/// One thread's share of the backward pass: its blocks (in record order; taken from
/// the end), each re-run and then swept with the adjoint received from `inbox`, which
/// goes on to `outbox`. Returns each block's index and smoothed samples.
fn lane(
    blocks: &mut Vec<(usize, Block)>,
    inbox: &Receiver<Adjoint>,
    outbox: &Sender<Adjoint>,
) -> Vec<(usize, SmoothedBlock)> {
    let mut run = Rerun::default();
    let mut done = Vec::new();
    while let Some((i, b)) = blocks.pop() {
        run.fill(&b);
        let Block { slots, .. } = b;
        // The sender keeps its end until it has passed the adjoint on.
        let Ok(mut adjoint) = inbox.recv() else { break };
        done.push((i, sweep(&run, &mut adjoint, slots)));
        // The other lane may be done: then nobody needs the adjoint.
        let _ = outbox.send(adjoint);
    }
    done
}

/// Smooths one re-run block backwards from `adjoint` (the state after the block),
/// leaving in it the state before the block. The block's smoothed states go over its
/// samples in `slots` (the re-run has read them all).
fn sweep(run: &Rerun, adjoint: &mut Adjoint, mut slots: Vec<Slot>) -> SmoothedBlock {
    let n = run.records.len();
    let mut sd_out = vec![[0.0; 6]; if adjoint.big.is_some() { n } else { 0 }];
    for (k, r) in run.records.iter().enumerate().rev() {
        let (error, sd) = adjoint.smoothed(KeptRows(&run.covs[k * N..(k + 1) * N]));
        let mut x = r.x;
        x.inject(&error);
        slots[k] = Slot::state(&x.nav);
        if let Some(sd) = sd {
            sd_out[k] = sd;
        }
        for u in run.log[r.updates.clone()].iter().rev() {
            adjoint.undo_update(u);
        }
        if let Some(tr) = &r.transition {
            adjoint.undo_transition(tr);
        }
    }
    SmoothedBlock {
        states: slots,
        sd: sd_out,
    }
}

/// One block's smoothed states, and their σ when the covariance was smoothed.
#[derive(Debug, Clone, Default)]
struct SmoothedBlock {
    /// The states, as [`Slot::state`] keeps them.
    states: Vec<Slot>,
    /// Empty without the covariance.
    sd: Vec<[f64; 6]>,
}

impl SmoothedBlock {
    fn iter(&self) -> impl Iterator<Item = Smoothed> + '_ {
        let sd = self.sd.iter().copied().map(Some);
        let none = std::iter::repeat_n(None, self.states.len() - self.sd.len());
        self.states
            .iter()
            .zip(sd.chain(none))
            .map(|(slot, sd)| Smoothed {
                nav: slot.to_state(),
                sd,
            })
    }
}

/// The smoothed record, as the blocks it was smoothed in: 80 bytes a sample, 128 with
/// the σ.
#[derive(Debug, Clone, Default)]
pub struct SmoothedRecord {
    blocks: Vec<SmoothedBlock>,
}

impl SmoothedRecord {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.blocks.iter().map(|b| b.states.len()).sum()
    }

    /// True without samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The samples in order.
    pub fn iter(&self) -> impl Iterator<Item = Smoothed> + '_ {
        self.blocks.iter().flat_map(SmoothedBlock::iter)
    }

    /// The samples as one vector.
    pub fn into_vec(self) -> Vec<Smoothed> {
        self.iter().collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nav::eskf::{Filter, ProcessNoise};
    use crate::nav::strapdown::State;
    use crate::nav::zupt::Aiding;
    use nalgebra::UnitQuaternion;

    fn tracker() -> Tracker {
        let x = Nominal {
            nav: State::at_rest(UnitQuaternion::identity()),
            ba: Vector3::zeros(),
            bg: Vector3::zeros(),
        };
        let mut p0 = Mat15::identity() * 1e-8;
        for k in 9..12 {
            p0[(k, k)] = 1e-4;
        }
        let noise = ProcessNoise {
            accel: 0.003,
            gyro: 2e-4,
            accel_bias: 1e-4,
            gyro_bias: 1e-5,
        };
        let aiding = Aiding {
            zupt_sd: 0.01,
            zaru_sd: Some(1e-3),
            level_sd: Some(0.003),
        };
        Tracker::new(Filter::new(x, p0, noise, 9.8), aiding)
    }

    fn samples(n: usize) -> Vec<Sample> {
        (0..n)
            .map(|k| {
                let t = k as f64 * 0.005;
                let phase = (t * 3.0).sin();
                Sample {
                    t,
                    f: Vector3::new(0.3 * phase, 0.01, 9.8 + 0.2 * phase),
                    w: Vector3::new(0.0, 0.5 * phase, 0.01),
                    still: (k / 40) % 3 == 0,
                    attitude: None,
                }
            })
            .collect()
    }

    #[test]
    fn the_rows_kept_give_what_the_whole_covariance_gives_to_the_bit() {
        // The backward pass keeps rows p, v and θ of P⁺ and reads column i as row i,
        // which holds because the filter keeps P⁺ exactly symmetric, through
        // predictions and the still samples' updates alike.
        let mut t = tracker();
        for (k, s) in samples(3000).iter().enumerate() {
            t.step(s);
            let p = t.covariance();
            assert!(
                *p == p.transpose(),
                "P⁺ not exactly symmetric at sample {k}"
            );
            let mut rows = Vec::new();
            KeptRows::append(&mut rows, p);
            let kept = KeptRows(&rows);
            let lambda = Vec15::from_fn(|i, _| ((k * 31 + i * 7) % 13) as f64 - 6.1);
            let whole = -times_vector(p, &lambda);
            let error = kept.minus_times(&lambda);
            for i in 0..N {
                let want = if i < KEPT_ROWS { whole[i].to_bits() } else { 0 };
                assert_eq!(error[i].to_bits(), want, "sample {k}, row {i}");
            }
            for i in 0..KEPT_ROWS {
                assert_eq!(kept.column(i), crate::nav::eskf::column_of(p, i));
                assert_eq!(kept.diagonal(i).to_bits(), p[(i, i)].to_bits());
            }
        }
    }

    /// The textbook RTS smoother with every P⁺, P⁻ and Φ stored, on dense matrices,
    /// inverting P⁻: the smoothed states and covariances.
    fn stored(tracker: Tracker, samples: &[Sample]) -> Vec<(Nominal, Mat15)> {
        let mut t = tracker;
        let mut recs = Vec::new();
        for s in samples {
            let mut log = Vec::new();
            let step = t.step_logged(s, Some(&mut log));
            // P⁻ from P⁺ by undoing the rank-one downdates of the updates.
            let mut prior = *t.covariance();
            for u in &log {
                prior += u.gain * u.gain.transpose() * u.s;
            }
            recs.push((step, prior, *t.state(), *t.covariance()));
        }
        let last = recs.last().unwrap();
        let mut out = vec![(last.2, last.3); samples.len()];
        let mut error = Vec15::zeros();
        let mut cov = last.3;
        for k in (0..samples.len() - 1).rev() {
            let (next, prior, _, _) = &recs[k + 1];
            let phi = next.transition.unwrap().matrix();
            let a = recs[k].3 * phi.transpose() * prior.try_inverse().unwrap();
            error = a * (error + next.correction);
            cov = recs[k].3 + a * (cov - prior) * a.transpose();
            let mut x = recs[k].2;
            x.inject(&error);
            out[k] = (x, cov);
        }
        out
    }

    #[test]
    fn the_adjoint_form_gives_the_textbook_smoother_to_rounding() {
        let s = samples(500);
        let full = stored(tracker(), &s);
        let ours = smooth(tracker(), &s, true);
        for (a, b) in full.iter().zip(&ours) {
            assert!((a.0.nav.p - b.nav.p).norm() < 1e-9);
            assert!((a.0.nav.v - b.nav.v).norm() < 1e-9);
            let sd = position_velocity_sd(&a.1);
            for (x, y) in sd.iter().zip(&b.sd.unwrap()) {
                assert!((x - y).abs() <= 1e-6 * x + 1e-9, "σ {x} against {y}");
            }
        }
    }

    #[test]
    fn a_block_gives_back_its_samples_with_and_without_attitudes() {
        let plain = samples(50);
        let mut given = plain.clone();
        given[7].attitude = Some(crate::nav::zupt::GivenAttitude {
            q: UnitQuaternion::from_euler_angles(0.1, -0.2, 0.3),
            tilt_sd: 0.01,
            heading_sd: 0.05,
        });
        for pushed in [plain, given] {
            let block = Block::new(tracker(), &pushed);
            let back: Vec<Sample> = (0..pushed.len()).map(|k| block.sample(k)).collect();
            assert_eq!(back, pushed);
        }
        assert_eq!(std::mem::size_of::<Slot>(), 80);
    }

    #[test]
    fn a_slot_gives_back_its_state_to_the_bit() {
        let bits = |x: &State| {
            let (q, v, p) = (x.q.coords, x.v, x.p);
            q.iter()
                .chain(&v)
                .chain(&p)
                .map(|c| c.to_bits())
                .collect::<Vec<_>>()
        };
        for k in 0..100 {
            let a = k as f64 * 0.37;
            let x = State {
                q: UnitQuaternion::from_euler_angles(a.sin(), -0.2 * a, a.cos() * 3.0),
                v: Vector3::new(-0.0, 1e-300 * a, -a / 7.0),
                p: Vector3::new(a.exp(), f64::MIN_POSITIVE, -1e10 / (a + 1.0)),
            };
            assert_eq!(bits(&Slot::state(&x).to_state()), bits(&x), "{k}");
        }
    }

    #[test]
    fn checkpointing_gives_the_one_block_smoother_bit_for_bit() {
        let s = samples(500);
        let whole = smooth_in_blocks(tracker(), &s, true, s.len());
        let blocks = smooth_in_blocks(tracker(), &s, true, 23);
        for (a, b) in whole.iter().zip(&blocks) {
            assert_eq!(a, b);
        }
    }

    #[test]
    fn the_states_do_not_depend_on_smoothing_the_covariance() {
        let s = samples(700);
        let with = smooth_in_blocks(tracker(), &s, true, 97);
        let without = smooth_in_blocks(tracker(), &s, false, 97);
        assert_eq!(with.len(), s.len());
        for (a, b) in with.iter().zip(&without) {
            assert_eq!(a.nav, b.nav);
            assert!(a.sd.is_some() && b.sd.is_none());
        }
    }

    #[test]
    fn the_last_smoothed_state_is_the_filtered_one() {
        let s = samples(300);
        let mut t = tracker();
        let mut filtered = Vec::new();
        for x in &s {
            t.step(x);
            filtered.push(*t.covariance());
        }
        let ours = smooth(tracker(), &s, true);
        let last = ours.last().unwrap();
        assert_eq!(last.nav, t.state().nav);
        assert_eq!(last.sd.unwrap(), position_velocity_sd(t.covariance()));
        // Smoothing never increases a σ, and does decrease the position's between rests.
        let mut decreased = 0;
        for (o, f) in ours.iter().zip(&filtered) {
            let (s, f) = (o.sd.unwrap(), position_velocity_sd(f));
            for i in 0..6 {
                assert!(s[i] <= f[i] * (1.0 + 1e-9) + 1e-12, "state {i}");
            }
            decreased += usize::from(s[0] < 0.95 * f[0]);
        }
        assert!(decreased > 50, "{decreased}");
    }
}
