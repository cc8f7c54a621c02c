//! The simulation loop allocates nothing per step: with `NoHistory` a run of any length
//! makes the same (zero) number of heap allocations.

use rocking::prelude::*;
use rocking::samples;
use std::alloc::{GlobalAlloc, Layout, System as Heap};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Only the thread that runs the simulation counts: the test harness's own thread
    /// allocates while the test runs.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { Heap.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { Heap.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_of(kind: Kind, duration: f64) -> usize {
    let sys = System::new(
        &Structure::AFrame(samples::paper_model()),
        &Analysis {
            kind,
            ..Analysis::default()
        },
    )
    .unwrap();
    let ground = Harmonic::new(0.2 * 9.81, 3.0, duration, 0.0).unwrap();
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    let s = simulate(&sys, &ground, Initial::AtRest, duration, &mut NoHistory);
    COUNTING.with(|c| c.set(false));
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    let s = s.unwrap();
    assert!(s.impacts > 0 || kind == Kind::Fixed);
    after - before
}

#[test]
fn no_allocation_in_the_stepping_loop() {
    for kind in [Kind::Rigid, Kind::Flexible, Kind::Fixed] {
        assert_eq!(allocations_of(kind, 2.0), 0, "{kind:?}");
        assert_eq!(allocations_of(kind, 20.0), 0, "{kind:?}");
    }
}
