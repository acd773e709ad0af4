//! Rauch–Tung–Striebel smoothing of the aided filter over a whole record, in the
//! error-state form (gaitmap's RtsKalman; Särkkä, "Bayesian Filtering and Smoothing",
//! 2013, §8.2), with covariance checkpointing.
//!
//! Backwards from the last sample, whose smoothed state is the filtered one, the
//! smoothed error relative to the filtered nominal state x⁺ₖ is
//! δsₖ = P⁺ₖ Φₖ₊₁ᵀ (P⁻ₖ₊₁)⁻¹ (δsₖ₊₁ + Δₖ₊₁), where Δₖ₊₁ is the correction the
//! update at k+1 injected (so δsₖ₊₁ + Δₖ₊₁ is the smoothed error relative to the
//! predicted state), and Pˢₖ = P⁺ₖ + Aₖ (Pˢₖ₊₁ − P⁻ₖ₊₁) Aₖᵀ with
//! Aₖ = P⁺ₖ Φₖ₊₁ᵀ (P⁻ₖ₊₁)⁻¹.
//!
//! Instead of keeping P⁺, P⁻ and Φ for every sample (3.9 GB for an hour at 200 Hz),
//! the forward pass keeps the filter every √N samples; the backward pass re-runs one
//! block at a time from its checkpoint. The re-run repeats the same operations, so the
//! smoothed states are the ones full storage gives, bit for bit.

use nalgebra::Cholesky;

use super::eskf::{Mat15, Nominal, Transition, Vec15};
use super::zupt::{Sample, Tracker};

/// A smoothed sample: nominal state and, when asked for, the standard deviations of
/// its position (m) and velocity (m/s) errors.
#[derive(Debug, Clone, Copy)]
pub struct Smoothed {
    /// The smoothed nominal state.
    pub x: Nominal,
    /// σ of px, py, pz, vx, vy, vz from the smoothed covariance (only when requested).
    pub sd: Option<[f64; 6]>,
}

/// σ of position and velocity from an error covariance.
pub fn position_velocity_sd(cov: &Mat15) -> [f64; 6] {
    std::array::from_fn(|i| cov[(i, i)].max(0.0).sqrt())
}

/// What the backward pass needs from sample k+1 to step to k.
struct Later {
    transition: Transition,
    prior: Mat15,
    correction: Vec15,
    error: Vec15,
    cov: Option<Mat15>,
}

/// One re-run sample of a block.
struct Record {
    transition: Option<Transition>,
    prior: Mat15,
    correction: Vec15,
    x: Nominal,
    cov: Mat15,
}

/// (P⁻)⁻¹ applied to `v`, by Cholesky, or by LU when rounding has made P⁻ indefinite;
/// `None` when P⁻ is singular.
fn solve(
    prior: &Mat15,
    chol: Option<&Cholesky<f64, nalgebra::Const<15>>>,
    v: &Vec15,
) -> Option<Vec15> {
    match chol {
        Some(c) => Some(c.solve(v)),
        None => prior.lu().solve(v),
    }
}

/// The smoothed record, and where the smoother had to fall back to the filter.
#[derive(Debug, Clone)]
pub struct Smoothing {
    /// Per sample, the smoothed state.
    pub states: Vec<Smoothed>,
    /// Samples at which the predicted covariance could not be inverted: there the
    /// filter's estimate is kept (no smoothing correction crosses them).
    pub fallbacks: usize,
}

/// Runs `tracker` over `samples` and smooths; `covariance` also smooths P (three
/// 15×15 products per sample more). Memory: the output, √N checkpoints and one block.
pub fn smooth(tracker: Tracker, samples: &[Sample], covariance: bool) -> Smoothing {
    let block = ((samples.len() as f64).sqrt().ceil() as usize).max(1);
    smooth_in_blocks(tracker, samples, covariance, block)
}

/// [`smooth`] with checkpoints every `block` samples.
fn smooth_in_blocks(
    tracker: Tracker,
    samples: &[Sample],
    covariance: bool,
    block: usize,
) -> Smoothing {
    let n = samples.len();
    let mut fallbacks = 0;
    if n == 0 {
        return Smoothing {
            states: Vec::new(),
            fallbacks,
        };
    }
    let mut checkpoints = Vec::with_capacity(n.div_ceil(block));
    let mut t = tracker;
    for (k, s) in samples.iter().enumerate() {
        if k % block == 0 {
            checkpoints.push(t.clone());
        }
        t.step(s);
    }
    let blank = Smoothed {
        x: *t.state(),
        sd: None,
    };
    let mut out = vec![blank; n];
    let mut later: Option<Later> = None;
    let mut records: Vec<Record> = Vec::with_capacity(block);
    for (b, checkpoint) in checkpoints.into_iter().enumerate().rev() {
        let start = b * block;
        let end = (start + block).min(n);
        let mut t = checkpoint;
        records.clear();
        for s in &samples[start..end] {
            let step = t.step(s);
            records.push(Record {
                transition: step.transition,
                prior: step.prior,
                correction: step.correction,
                x: *t.state(),
                cov: *t.covariance(),
            });
        }
        for (k, r) in records.iter().enumerate().rev() {
            let (error, cov) = match &later {
                None => (Vec15::zeros(), covariance.then_some(r.cov)),
                Some(l) => back_step(r, l, covariance).unwrap_or_else(|| {
                    fallbacks += 1;
                    (Vec15::zeros(), covariance.then_some(r.cov))
                }),
            };
            let mut x = r.x;
            x.inject(&error);
            out[start + k] = Smoothed {
                x,
                sd: cov.as_ref().map(position_velocity_sd),
            };
            later = r.transition.map(|transition| Later {
                transition,
                prior: r.prior,
                correction: r.correction,
                error,
                cov,
            });
        }
    }
    Smoothing {
        states: out,
        fallbacks,
    }
}

/// The smoothed error (and covariance) at sample k from sample k+1's; `None` when the
/// predicted covariance cannot be inverted.
fn back_step(r: &Record, l: &Later, covariance: bool) -> Option<(Vec15, Option<Mat15>)> {
    let chol = Cholesky::new(l.prior);
    let y = solve(&l.prior, chol.as_ref(), &(l.error + l.correction))?;
    let error = r.cov * l.transition.transpose_times(&y);
    let cov = match (covariance, l.cov) {
        (true, Some(next)) => {
            // Aᵀ = (P⁻)⁻¹ Φ P⁺, column by column.
            let phi_p = l.transition.times(&r.cov);
            let mut at = Mat15::zeros();
            for c in 0..15 {
                let col = solve(&l.prior, chol.as_ref(), &phi_p.column(c).into_owned())?;
                at.set_column(c, &col);
            }
            let a = at.transpose();
            let p = r.cov + a * (next - l.prior) * at;
            Some((p + p.transpose()) * 0.5)
        }
        _ => None,
    };
    Some((error, cov))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nav::eskf::{Filter, ProcessNoise};
    use crate::nav::strapdown::State;
    use crate::nav::zupt::Aiding;
    use nalgebra::{UnitQuaternion, Vector3};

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

    /// The textbook smoother with every P⁺, P⁻ and Φ stored, on dense matrices.
    fn stored(tracker: Tracker, samples: &[Sample]) -> Vec<Nominal> {
        let mut t = tracker;
        let mut recs = Vec::new();
        for s in samples {
            let step = t.step(s);
            recs.push((step, *t.state(), *t.covariance()));
        }
        let mut out = vec![recs.last().unwrap().1; samples.len()];
        let mut error = Vec15::zeros();
        for k in (0..samples.len() - 1).rev() {
            let (next, _, _) = &recs[k + 1];
            let phi = next.transition.unwrap().matrix();
            let a = recs[k].2 * phi.transpose() * next.prior.try_inverse().unwrap();
            error = a * (error + next.correction);
            let mut x = recs[k].1;
            x.inject(&error);
            out[k] = x;
        }
        out
    }

    #[test]
    fn checkpointing_gives_the_stored_smoother_to_rounding() {
        let s = samples(500);
        let full = stored(tracker(), &s);
        let ours = smooth(tracker(), &s, false).states;
        for (a, b) in full.iter().zip(&ours) {
            assert!((a.nav.p - b.x.nav.p).norm() < 1e-9);
            assert!((a.nav.v - b.x.nav.v).norm() < 1e-9);
        }
        // Bit for bit what one block (no re-run from a checkpoint) gives.
        let whole = smooth_in_blocks(tracker(), &s, true, s.len()).states;
        let blocks = smooth_in_blocks(tracker(), &s, true, 23).states;
        for (a, b) in whole.iter().zip(&blocks) {
            assert_eq!(a.x, b.x);
            assert_eq!(a.sd, b.sd);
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
        let ours = smooth(tracker(), &s, true).states;
        let last = ours.last().unwrap();
        assert_eq!(last.x, *t.state());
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
