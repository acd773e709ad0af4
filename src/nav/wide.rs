//! Runs a kernel compiled for AVX2 where the processor has it, for the 15×15 products
//! of the navigation filter and smoother: four lanes instead of SSE2's two, the same
//! operations in the same order (Rust never fuses a multiply and an add), so the
//! numbers are identical on either path.

/// Calls `kernel`, compiled for AVX2 when the CPU reports it (checked once, then a load).
#[inline(always)]
pub fn avx2<R>(kernel: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            #[target_feature(enable = "avx2")]
            fn run<R>(kernel: impl FnOnce() -> R) -> R {
                kernel()
            }
            // SAFETY: the CPU has AVX2, the one feature `run` is compiled for.
            return unsafe { run(kernel) };
        }
    }
    kernel()
}
