//! Finding a table's separators and line ends in one pass, sixteen bytes at a time.
//!
//! Cutting a line with `memchr` once per field cost more in call overhead than in
//! scanning (fields are a dozen bytes); one pass that reports every separator, LF
//! and CR in order costs a few instructions per sixteen bytes.

/// Calls `f` with the position of every `delimiter`, LF and CR in `text`, in order,
/// until it returns false.
#[inline]
pub fn separators(text: &[u8], delimiter: u8, mut f: impl FnMut(usize) -> bool) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE2 is part of every x86_64 processor.
    let at = match unsafe { sixteen_at_a_time(text, delimiter, &mut f) } {
        Some(at) => at,
        None => return,
    };
    #[cfg(not(target_arch = "x86_64"))]
    let at = 0;
    for (k, &b) in text[at..].iter().enumerate() {
        if (b == delimiter || b == b'\n' || b == b'\r') && !f(at + k) {
            return;
        }
    }
}

/// [`separators`] over the whole sixteen-byte blocks of `text`: where the rest
/// starts, or `None` if `f` stopped.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn sixteen_at_a_time(
    text: &[u8],
    delimiter: u8,
    f: &mut impl FnMut(usize) -> bool,
) -> Option<usize> {
    use std::arch::x86_64::{
        __m128i, _mm_cmpeq_epi8, _mm_loadu_si128, _mm_movemask_epi8, _mm_or_si128, _mm_set1_epi8,
    };
    let d = _mm_set1_epi8(delimiter as i8);
    let lf = _mm_set1_epi8(b'\n' as i8);
    let cr = _mm_set1_epi8(b'\r' as i8);
    let mut at = 0;
    while at + 16 <= text.len() {
        // SAFETY: the sixteen bytes from `at` are inside `text`; the load is unaligned.
        let v = unsafe { _mm_loadu_si128(text.as_ptr().add(at).cast::<__m128i>()) };
        let hits = _mm_or_si128(
            _mm_or_si128(_mm_cmpeq_epi8(v, d), _mm_cmpeq_epi8(v, lf)),
            _mm_cmpeq_epi8(v, cr),
        );
        let mut bits = _mm_movemask_epi8(hits) as u32;
        while bits != 0 {
            if !f(at + bits.trailing_zeros() as usize) {
                return None;
            }
            bits &= bits - 1;
        }
        at += 16;
    }
    Some(at)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn finds_what_a_byte_loop_finds() {
        let alphabet = b"ab,;\n\r\t9";
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for len in 0..200 {
            let text: Vec<u8> = (0..len)
                .map(|_| alphabet[rng.random_range(0..alphabet.len())])
                .collect();
            for delimiter in [b',', b';'] {
                let expected: Vec<usize> = (0..text.len())
                    .filter(|&i| [delimiter, b'\n', b'\r'].contains(&text[i]))
                    .collect();
                let mut found = Vec::new();
                separators(&text, delimiter, |i| {
                    found.push(i);
                    true
                });
                assert_eq!(found, expected);
                // Stopping early stops.
                let mut first = Vec::new();
                separators(&text, delimiter, |i| {
                    first.push(i);
                    false
                });
                assert_eq!(
                    first,
                    expected.first().copied().into_iter().collect::<Vec<_>>()
                );
            }
        }
    }
}
