//! Whether a tool may put work on a second thread: the machine has a second core and
//! `IMUKIT_THREADS=1` does not ask for one thread (the outputs are the same bytes
//! either way; the variable is there to check that, and for machines shared with
//! other jobs). And the helper thread that cuts and parses the tables read and
//! formats the tables written, beside the tool's own thread.

use std::sync::OnceLock;
use std::sync::mpsc::{Sender, TryRecvError};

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
    let mut refs: Vec<&T> = items.iter().collect();
    map_halves_mut_with(&mut refs, scratch, |s, item| f(s, item))
}

/// [`map_halves_with`] where `f` may change its item (a column smoothed in place, say).
pub fn map_halves_mut_with<T: Send, S, R: Send>(
    items: &mut [T],
    scratch: impl Fn() -> S + Sync,
    f: impl Fn(&mut S, &mut T) -> R + Sync,
) -> Vec<R> {
    let all_here = |items: &mut [T]| {
        let mut s = scratch();
        items
            .iter_mut()
            .map(|item| f(&mut s, item))
            .collect::<Vec<R>>()
    };
    if items.len() < 2 || !second_core() {
        return all_here(items);
    }
    let (first, second) = items.split_at_mut(items.len().div_ceil(2));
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
    // Without the thread nothing was done yet: all of it here.
    done.unwrap_or_else(|| all_here(items))
}

/// Work for the [helper](help) thread. It is told whether the helper sat idle
/// before it came (a reader's cutting jobs take more of the parsing then).
pub(crate) type Job = Box<dyn FnOnce(bool) + Send>;

/// The helper thread's queue: `None` when there is no second core (or
/// `IMUKIT_THREADS=1`) or the thread could not start.
static HELPER: OnceLock<Option<Sender<Job>>> = OnceLock::new();

/// The queue, the helper started on first use.
fn helper() -> Option<&'static Sender<Job>> {
    HELPER
        .get_or_init(|| {
            if !second_core() {
                return None;
            }
            let (queue, jobs) = std::sync::mpsc::channel::<Job>();
            std::thread::Builder::new()
                .name("imukit-help".into())
                .spawn(move || {
                    loop {
                        let (job, idle) = match jobs.try_recv() {
                            Ok(job) => (job, false),
                            Err(TryRecvError::Disconnected) => break,
                            Err(TryRecvError::Empty) => match jobs.recv() {
                                Ok(job) => (job, true),
                                Err(_) => break,
                            },
                        };
                        // A job that panics (a bug) takes nothing else down with it:
                        // the readers' and writers' jobs catch their own panics and
                        // send their blocks back marked, and this keeps the helper
                        // for the jobs after it.
                        let _ =
                            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job(idle)));
                    }
                })
                .ok()?;
            Some(queue)
        })
        .as_ref()
}

/// True when [`help`] has a thread to run jobs on.
pub(crate) fn helper_ready() -> bool {
    helper().is_some()
}

/// Runs `job` on the helper thread, after the jobs handed over before it: one thread
/// for the whole process, which cuts and parses every reader's chunks and formats
/// every writer's blocks, in the order they come, while the tool works on the
/// calling thread. With a thread for reading and one for formatting, a tool with
/// work of its own kept three busy threads on a two-core machine, and the time the
/// kernel spent sharing the cores out between them cost it about a sixth of its run
/// (10⁶ rows of `imu-est --model line`, thirty interleaved runs: median 0.50 s, and
/// 0.42 s with the one helper). A job must not wait for anything a later job does,
/// nor for the thread that handed it over. False,
/// and the job dropped unrun, when there is no helper: ask [`helper_ready`] first.
pub(crate) fn help(job: Job) -> bool {
    helper().is_some_and(|queue| queue.send(job).is_ok())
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
    fn the_helper_runs_jobs_in_order_and_outlives_one_that_panics() {
        if !super::helper_ready() {
            return;
        }
        let (tx, rx) = std::sync::mpsc::channel();
        for i in 0..200 {
            let tx = tx.clone();
            let job = Box::new(move |_idle| {
                assert!(
                    i != 57,
                    "job 57 panics on purpose: the helper must outlive it"
                );
                tx.send(i).unwrap();
            });
            assert!(super::help(job));
        }
        drop(tx);
        let got: Vec<i32> = rx.iter().collect();
        let want: Vec<i32> = (0..200).filter(|&i| i != 57).collect();
        assert_eq!(got, want);
    }

    #[test]
    fn the_halves_come_back_in_order() {
        for n in 0..9 {
            let items: Vec<usize> = (0..n).collect();
            let squares = super::map_halves(&items, |x| x * x);
            assert_eq!(squares, items.iter().map(|x| x * x).collect::<Vec<_>>());
        }
    }

    #[test]
    fn each_half_changes_its_own_items() {
        for n in 0..9 {
            let mut items: Vec<Vec<usize>> = (0..n).map(|k| vec![k; 1000]).collect();
            let sums = super::map_halves_mut_with(
                &mut items,
                || 0,
                |calls, v| {
                    *calls += 1;
                    v.iter_mut().for_each(|x| *x *= 3);
                    v.iter().sum::<usize>()
                },
            );
            assert_eq!(sums, (0..n).map(|k| 3000 * k).collect::<Vec<_>>());
            for (k, v) in items.iter().enumerate() {
                assert!(v.iter().all(|&x| x == 3 * k), "{n} {k}");
            }
        }
    }
}
