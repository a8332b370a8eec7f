//! Independent work items on all cores natively (a shared queue, items taken in order, so the
//! longest should come first), one after the other in wasm, where the page has one thread. The
//! results do not depend on the number of threads: each item is computed alone.

/// Applies `work` to every item: on `std::thread::scope` workers, one per core the platform
/// reports; where it reports none (wasm32 in the page, which has one thread: the standard
/// library's `available_parallelism` is unsupported there) in order on the calling thread, so no
/// thread is ever spawned where threads cannot be.
pub fn for_each_mut<T: Send>(items: &mut [T], work: impl Fn(&mut T) + Sync) {
    let workers = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(items.len());
    if workers <= 1 {
        items.iter_mut().for_each(work);
        return;
    }
    let queue = std::sync::Mutex::new(items.iter_mut().rev().collect::<Vec<_>>());
    let work = &work;
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| {
                loop {
                    // a poisoned queue (a worker panicked) ends the others' work too
                    let next = match queue.lock() {
                        Ok(mut q) => q.pop(),
                        Err(_) => None,
                    };
                    let Some(item) = next else { break };
                    work(item);
                }
            });
        }
    });
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_item_is_worked_on_once() {
        let mut items: Vec<(u64, u64)> = (0..37).map(|i| (i, 0)).collect();
        super::for_each_mut(&mut items, |(i, out)| *out += *i * *i);
        assert!(items.iter().all(|(i, out)| *out == i * i));
    }
}
