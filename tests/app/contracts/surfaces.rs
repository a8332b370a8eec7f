//! The boundary surfaces in the app (issue 22): the Fig 4.5 and Fig 5.8 presets' job, stepped here
//! and in a pool of two (the same meshes bit for bit), the operating point's moves that leave the
//! surfaces alone, and a link's absurd surface refused with a notice.

use shimmy::app::pool::WorkerPool;
use shimmy::app::state::explorer_state::ExplorerState;
use shimmy::app::state::presets::{apply_fig_4_5, apply_fig_5_8};
use shimmy::app::surface::surface_job::SurfaceJob;
use shimmy::app::tasks::PoolJob;
use web_time::Duration;

fn run(state: &ExplorerState, pool: &mut WorkerPool) -> SurfaceJob {
    let mut job = SurfaceJob::default();
    job.sync(state);
    let mut frames = 0;
    while job.pending() {
        let reports = pool.poll();
        job.receive(&reports, pool);
        job.advance(Duration::from_millis(8), pool);
        frames += 1;
        assert!(frames < 2_000_000, "the surfaces end");
        if pool.pending() > 0 {
            std::thread::sleep(Duration::from_millis(1));
        }
    }
    job
}

/// Fig 4.5's 41 slices stepped here equal those of a pool of two bit for bit; the updates stream
/// (more than one generation); the Hopf mesh is there.
#[test]
fn fig_4_5_in_a_pool_equals_the_stepped_surfaces() {
    let mut state = ExplorerState::default();
    apply_fig_4_5(&mut state);
    let here = run(&state, &mut WorkerPool::with_workers(0));
    let pooled = run(&state, &mut WorkerPool::with_workers(2));
    assert!(here.tasks.error.is_none(), "{:?}", here.tasks.error);
    let (a, b) = (here.surfaces.unwrap(), pooled.surfaces.unwrap());
    assert_eq!(a.slices.len(), 41);
    assert!(a.done && b.done);
    assert!(
        here.generation > 3,
        "streamed in {} updates",
        here.generation
    );
    for (m, n) in a.meshes.iter().zip(&b.meshes) {
        assert_eq!(m.triangles, n.triangles);
        let bits = |v: &[[f64; 3]]| v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&m.vertices), bits(&n.vertices));
    }
    let hopf = &a.meshes[0];
    assert!(
        hopf.triangles.len() > 500,
        "{} Hopf triangles",
        hopf.triangles.len()
    );
}

/// Moving the operating point (V, L, and ζ itself: the slice plane) keeps the job; a setting of the
/// surfaces or another parameter restarts it.
#[test]
fn the_point_moves_the_slice_not_the_surfaces() {
    let mut state = ExplorerState::default();
    apply_fig_5_8(&mut state);
    let mut job = SurfaceJob::default();
    job.sync(&state);
    let r = job.restarts;
    assert!(job.tasks.error.is_none(), "{:?}", job.tasks.error);
    state.params.v = 3.0;
    state.params.l = 2.5;
    state.params.zeta = 0.07;
    job.sync(&state);
    assert_eq!(job.restarts, r);
    state.surface.slices = 21;
    job.sync(&state);
    assert_eq!(job.restarts, r + 1);
    state.params.b = 100.0;
    job.sync(&state);
    assert_eq!(job.restarts, r + 2);
}

/// A link asking for an absurd surface (10⁶ slices, a parameter the model lacks, an empty range)
/// gets a notice and the defaults; nothing starts that would freeze the page.
#[test]
fn absurd_surfaces_in_a_link_are_refused() {
    use shimmy::app::state::url_state::from_fragment;
    for (link, says) in [
        ("model=brush&surf=1&surfn=1000000", "slices"),
        ("model=brush&surf=1&surfp=K", "no parameter K"),
        ("model=string&surf=1&surffrom=0.1&surfto=0.1", "empty"),
        ("model=rigid&surf=1&surfrig=1", "rig"),
        ("model=brush&surf=1&surfp=nonsense", "surfp"),
    ] {
        let (state, notices) = from_fragment(link, &ExplorerState::default());
        assert!(
            notices.iter().any(|n| n.contains(says)),
            "{link}: {notices:?}"
        );
        assert!(state.surface.check(state.params.kind).is_ok(), "{link}");
        let mut job = SurfaceJob::default();
        job.sync(&state);
        assert!(job.tasks.error.is_none(), "{link}: {:?}", job.tasks.error);
    }
}
