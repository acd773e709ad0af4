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
    if items.len() < 2 || !second_core() {
        return items.iter().map(f).collect();
    }
    let (first, second) = items.split_at(items.len().div_ceil(2));
    let f = &f;
    let done = std::thread::scope(|scope| {
        let worker = std::thread::Builder::new()
            .name("imukit-half".into())
            .spawn_scoped(scope, move || second.iter().map(f).collect::<Vec<R>>())
            .ok()?;
        let mut out: Vec<R> = first.iter().map(f).collect();
        // A panic there is a bug: pass it on.
        out.extend(
            worker
                .join()
                .unwrap_or_else(|p| std::panic::resume_unwind(p)),
        );
        Some(out)
    });
    done.unwrap_or_else(|| items.iter().map(f).collect())
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_halves_come_back_in_order() {
        for n in 0..9 {
            let items: Vec<usize> = (0..n).collect();
            let squares = super::map_halves(&items, |x| x * x);
            assert_eq!(squares, items.iter().map(|x| x * x).collect::<Vec<_>>());
        }
    }
}
