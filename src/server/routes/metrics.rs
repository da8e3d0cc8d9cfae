use crate::prometheus::{CONTENT_TYPE, Exposition, Kind};
use crate::server::AppState;
use axum::extract::State;
use axum::http::header;
use axum::response::IntoResponse;
use std::sync::atomic::{AtomicU64, Ordering};

/// `/metrics`: the jobs' totals and the connections', in Prometheus text format.
///
/// Long as the list of metrics it writes, one call each.
pub async fn metrics_get(
    State(state): State<AppState>,
) -> Result<impl IntoResponse, crate::server::ApiError> {
    let m = state.jobs.metrics().await?;
    let mut e = Exposition::new();
    use Kind::{Counter, Gauge};
    e.one(
        "raytree_queue_depth",
        Gauge,
        "Jobs waiting to start.",
        m.queue_depth,
    )
    .by(
        "raytree_traversal_isa",
        Gauge,
        "1 for the instruction set this server's traversal runs in (avx2 or portable).",
        "isa",
        [(crate::accel::isa_name(), 1)],
    )
    .by(
        "raytree_jobs",
        Gauge,
        "Jobs known to the server, by state.",
        "state",
        m.jobs_by_state.iter().map(|(st, n)| (st.as_str(), n)),
    )
    .one(
        "raytree_jobs_submitted_total",
        Counter,
        "Jobs accepted.",
        m.submitted,
    )
    .by(
        "raytree_jobs_finished_total",
        Counter,
        "Jobs that ended, by final state.",
        "state",
        [
            ("done", m.completed),
            ("failed", m.failed),
            ("cancelled", m.cancelled),
        ],
    )
    .one(
        "raytree_jobs_evicted_total",
        Counter,
        "Finished jobs dropped by TTL or the memory bound.",
        m.evicted,
    )
    .one(
        "raytree_cache_hits_total",
        Counter,
        "Submits answered from the result cache (the same scene, by content key).",
        m.cache_hits,
    )
    .one(
        "raytree_cache_misses_total",
        Counter,
        "Submits that looked in the result cache, found nothing and rendered.",
        m.cache_misses,
    )
    .one(
        "raytree_render_seconds_total",
        Counter,
        "Wall time spent rendering finished jobs.",
        format!("{:.6}", m.render_seconds),
    );
    let (r, t, p) = (m.stats.rays, m.stats.terminated, m.stats.pixels);
    e.by(
        "raytree_rays_total",
        Counter,
        "Rays cast by finished jobs, by kind.",
        "kind",
        [
            ("primary", r.primary),
            ("shadow", r.shadow),
            ("reflection", r.reflection),
            ("refraction", r.refraction),
        ],
    )
    .by(
        "raytree_branches_terminated_total",
        Counter,
        "Ray-tree branches ended, by reason.",
        "reason",
        [
            ("miss", t.miss),
            ("max_depth", t.max_depth),
            ("min_weight", t.min_weight),
            ("total_internal_reflection", t.total_internal_reflection),
        ],
    )
    .by(
        "raytree_adaptive_pixels_total",
        Counter,
        "Pixels of finished adaptive renders, by what adaptive sampling did with them.",
        "treatment",
        [
            ("smooth", p.smooth),
            ("checked", p.checked),
            ("refined", p.refined),
        ],
    )
    .one(
        "raytree_rays_per_second",
        Gauge,
        "Rays per second of the last finished render.",
        format!("{:.1}", m.last_rays_per_second),
    )
    .one(
        "raytree_stored_bytes",
        Gauge,
        "Bytes held by finished jobs.",
        m.stored_bytes,
    )
    .one(
        "raytree_pending_bytes",
        Gauge,
        "Bytes held by the scenes of queued and running jobs.",
        m.pending_bytes,
    );
    let c = &state.connections;
    let load = |a: &AtomicU64| a.load(Ordering::Relaxed);
    e.one(
        "raytree_connections_open",
        Gauge,
        "Client connections open.",
        load(&c.open),
    );
    for (name, help, v) in [
        (
            "raytree_connections_accepted_total",
            "Connections accepted.",
            &c.accepted,
        ),
        (
            "raytree_connections_refused_total",
            "Connections refused (503) past --max-connections.",
            &c.refused,
        ),
        (
            "raytree_connections_timed_out_total",
            "Connections closed for not sending a request head in time.",
            &c.timed_out,
        ),
        (
            "raytree_bad_request_heads_total",
            "Connections whose first request head was malformed or too large.",
            &c.bad_heads,
        ),
    ] {
        e.one(name, Counter, help, load(v));
    }
    Ok(([(header::CONTENT_TYPE, CONTENT_TYPE)], e.finish()))
}
