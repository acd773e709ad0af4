//! The second-order Butterworth low-pass that VQF filters accelerations, rotation
//! matrices and rest statistics with (Laidig & Seel 2023, section 3.1), started from
//! the mean of its first τ seconds so that its output does not depend on one sample.

/// Coefficients b₀..b₂ and a₁, a₂ (a₀ = 1) of a second-order Butterworth low-pass whose
/// non-oscillating step response has time constant `tau` (s), sampled every `ts` s:
/// cutoff f_c = √2/(2πτ), bilinear transform with C = tan(π f_c T_s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coeffs {
    /// Numerator.
    pub b: [f64; 3],
    /// Denominator without a₀.
    pub a: [f64; 2],
}

impl Coeffs {
    /// The filter of time constant `tau` (s) at sample interval `ts` (s), both positive.
    pub fn new(tau: f64, ts: f64) -> Coeffs {
        let fc = std::f64::consts::SQRT_2 / (2.0 * std::f64::consts::PI * tau);
        let c = (std::f64::consts::PI * fc * ts).tan();
        let d = c * c + std::f64::consts::SQRT_2 * c + 1.0;
        let b0 = c * c / d;
        Coeffs {
            b: [b0, 2.0 * b0, b0],
            a: [
                2.0 * (c * c - 1.0) / d,
                (1.0 - std::f64::consts::SQRT_2 * c + c * c) / d,
            ],
        }
    }
}

/// The gain k = 1 − exp(−T_s/τ) of a first-order low-pass of time constant `tau` (s) at
/// interval `ts` (s): 1 for τ = 0 (no filtering), 0 for τ < 0 (no update).
pub fn first_order_gain(tau: f64, ts: f64) -> f64 {
    if tau < 0.0 {
        0.0
    } else if tau == 0.0 {
        1.0
    } else {
        1.0 - (-ts / tau).exp()
    }
}

/// A low-pass over `N` channels: the running mean for its first τ seconds, then the
/// Butterworth filter started in the steady state of that mean (direct form II
/// transposed, as `scipy.signal.lfilter`).
#[derive(Debug, Clone)]
pub struct LowPass<const N: usize> {
    coeffs: Coeffs,
    /// Samples averaged before the filter starts: ⌈τ/T_s⌉.
    warmup: usize,
    count: usize,
    sum: [f64; N],
    /// The two delay states of direct form II transposed, each channel's at its index
    /// (fewer instructions a step than pairs per channel).
    s0: [f64; N],
    s1: [f64; N],
    last: [f64; N],
}

impl<const N: usize> LowPass<N> {
    /// A filter of time constant `tau` (s) at sample interval `ts` (s).
    pub fn new(tau: f64, ts: f64) -> Self {
        LowPass {
            coeffs: Coeffs::new(tau, ts),
            warmup: (tau / ts - 1e-9).ceil().max(1.0) as usize,
            count: 0,
            sum: [0.0; N],
            s0: [0.0; N],
            s1: [0.0; N],
            last: [0.0; N],
        }
    }

    /// Filters one sample; returns the output.
    #[inline(always)]
    pub fn step(&mut self, x: [f64; N]) -> [f64; N] {
        let Coeffs { b, a } = self.coeffs;
        if self.count < self.warmup {
            self.count += 1;
            for ((sum, last), &x) in self.sum.iter_mut().zip(&mut self.last).zip(&x) {
                *sum += x;
                *last = *sum / self.count as f64;
            }
            if self.count == self.warmup {
                // The steady state of a constant input equal to the mean.
                let mean = self.last;
                self.settle(mean);
            }
            return self.last;
        }
        for i in 0..N {
            let (x, y) = (x[i], b[0] * x[i] + self.s0[i]);
            self.s0[i] = b[1] * x - a[0] * y + self.s1[i];
            self.s1[i] = b[2] * x - a[1] * y;
            self.last[i] = y;
        }
        self.last
    }

    /// Puts the filter in the steady state of a constant input `x` (its warm-up done):
    /// how a backward pass starts from the last sample.
    pub fn settle(&mut self, x: [f64; N]) {
        let Coeffs { b, a } = self.coeffs;
        self.count = self.warmup;
        self.s0 = x.map(|x| x * (1.0 - b[0]));
        self.s1 = x.map(|x| x * (b[2] - a[1]));
        self.last = x;
    }

    /// True once the warm-up mean has handed over to the filter.
    pub fn settled(&self) -> bool {
        self.count >= self.warmup
    }

    /// The last output.
    pub fn last(&self) -> [f64; N] {
        self.last
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn averages_then_filters_with_unit_gain() {
        let mut f = LowPass::<1>::new(0.5, 0.01);
        // The first τ: the running mean.
        assert_eq!(f.step([1.0]), [1.0]);
        assert_eq!(f.step([3.0]), [2.0]);
        for _ in 0..48 {
            f.step([2.0]);
        }
        // A constant input stays where the mean put it (unit DC gain, no jump).
        for _ in 0..200 {
            let y = f.step([2.0])[0];
            assert!((y - 2.0).abs() < 1e-12, "{y}");
        }
        // A step settles to the new value.
        for _ in 0..2000 {
            f.step([5.0]);
        }
        assert!((f.last()[0] - 5.0).abs() < 1e-9);
        let c = Coeffs::new(3.0, 1.0 / 285.714);
        assert!((c.b.iter().sum::<f64>() / (1.0 + c.a[0] + c.a[1]) - 1.0).abs() < 1e-9);
        assert!((first_order_gain(9.0, 0.01) - (1.0 - (-0.01f64 / 9.0).exp())).abs() < 1e-15);
    }
}
