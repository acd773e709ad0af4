//! Whether a tool may put work on a second thread: the machine has a second core and
//! `IMUKIT_THREADS=1` does not ask for one thread (the outputs are the same bytes
//! either way; the variable is there to check that, and for machines shared with
//! other jobs).

/// True when work may go to a second thread.
pub fn second_core() -> bool {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let one = std::env::var("IMUKIT_THREADS").is_ok_and(|v| v.trim() == "1");
    cores >= 2 && !one
}

/// `f` over `items`, in order: the second half on a second thread when
/// [`second_core`] allows and the thread starts, else all here. For independent
/// pieces of work of similar size (the columns of a table, say).
pub fn map_halves<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    map_halves_with(items, || (), |_, item| f(item))
}

/// [`map_halves`] with a scratch value per thread, made by `scratch` and handed to
/// each call of `f` on that thread: buffers reused from one item to the next.
pub fn map_halves_with<T: Sync, S, R: Send>(
    items: &[T],
    scratch: impl Fn() -> S + Sync,
    f: impl Fn(&mut S, &T) -> R + Sync,
) -> Vec<R> {
    let all_here = |items: &[T]| {
        let mut s = scratch();
        items.iter().map(|item| f(&mut s, item)).collect::<Vec<R>>()
    };
    if items.len() < 2 || !second_core() {
        return all_here(items);
    }
    let (first, second) = items.split_at(items.len().div_ceil(2));
    let all_here = &all_here;
    let done = std::thread::scope(|scope| {
        let worker = std::thread::Builder::new()
            .name("imukit-half".into())
            .spawn_scoped(scope, move || all_here(second))
            .ok()?;
        let mut out = all_here(first);
        // A panic there is a bug: pass it on.
        out.extend(
            worker
                .join()
                .unwrap_or_else(|p| std::panic::resume_unwind(p)),
        );
        Some(out)
    });
    done.unwrap_or_else(|| all_here(items))
}

#[cfg(test)]
mod tests {
    #[test]
    fn each_thread_makes_one_scratch_and_keeps_it() {
        use std::sync::atomic::{AtomicUsize, Ordering};
        let made = AtomicUsize::new(0);
        let items: Vec<usize> = (0..7).collect();
        let out = super::map_halves_with(
            &items,
            || {
                made.fetch_add(1, Ordering::SeqCst);
                Vec::new()
            },
            |seen: &mut Vec<usize>, &x| {
                seen.push(x);
                (x * x, seen.len())
            },
        );
        let squares: Vec<usize> = out.iter().map(|o| o.0).collect();
        assert_eq!(squares, items.iter().map(|x| x * x).collect::<Vec<_>>());
        // Each scratch saw its thread's items one after another: 1, 2, 3, ... per half.
        let threads = made.load(Ordering::SeqCst);
        assert!((1..=2).contains(&threads));
        let counts: Vec<usize> = out.iter().map(|o| o.1).collect();
        let want: Vec<usize> = if threads == 2 {
            vec![1, 2, 3, 4, 1, 2, 3]
        } else {
            (1..=7).collect()
        };
        assert_eq!(counts, want);
    }

    #[test]
    fn the_halves_come_back_in_order() {
        for n in 0..9 {
            let items: Vec<usize> = (0..n).collect();
            let squares = super::map_halves(&items, |x| x * x);
            assert_eq!(squares, items.iter().map(|x| x * x).collect::<Vec<_>>());
        }
    }
}
