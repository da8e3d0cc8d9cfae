use crate::server::AppState;
use axum::extract::State;
use axum::http::header;
use axum::response::IntoResponse;
use std::fmt::Write;

/// Prometheus text exposition format.
pub async fn metrics_get(
    State(state): State<AppState>,
) -> Result<impl IntoResponse, crate::server::ApiError> {
    let m = state.jobs.metrics().await?;
    let mut s = String::new();
    let mut metric = |name: &str, kind: &str, help: &str, lines: &[(String, String)]| {
        let _ = writeln!(s, "# HELP {name} {help}\n# TYPE {name} {kind}");
        for (labels, value) in lines {
            let _ = writeln!(s, "{name}{labels} {value}");
        }
    };
    metric(
        "raytree_queue_depth",
        "gauge",
        "Jobs waiting to start.",
        &[(String::new(), m.queue_depth.to_string())],
    );
    let by_state: Vec<(String, String)> = m
        .jobs_by_state
        .iter()
        .map(|(st, n)| (format!("{{state=\"{}\"}}", st.as_str()), n.to_string()))
        .collect();
    metric(
        "raytree_jobs",
        "gauge",
        "Jobs known to the server, by state.",
        &by_state,
    );
    metric(
        "raytree_jobs_submitted_total",
        "counter",
        "Jobs accepted.",
        &[(String::new(), m.submitted.to_string())],
    );
    let ended = [
        ("done", m.completed),
        ("failed", m.failed),
        ("cancelled", m.cancelled),
    ];
    let ended: Vec<(String, String)> = ended
        .iter()
        .map(|(k, v)| (format!("{{state=\"{k}\"}}"), v.to_string()))
        .collect();
    metric(
        "raytree_jobs_finished_total",
        "counter",
        "Jobs that ended, by final state.",
        &ended,
    );
    metric(
        "raytree_jobs_evicted_total",
        "counter",
        "Finished jobs dropped by TTL or the memory bound.",
        &[(String::new(), m.evicted.to_string())],
    );
    metric(
        "raytree_cache_hits_total",
        "counter",
        "Submits answered from the result cache (the same scene, by content key).",
        &[(String::new(), m.cache_hits.to_string())],
    );
    metric(
        "raytree_cache_misses_total",
        "counter",
        "Submits that looked in the result cache, found nothing and rendered.",
        &[(String::new(), m.cache_misses.to_string())],
    );
    metric(
        "raytree_render_seconds_total",
        "counter",
        "Wall time spent rendering finished jobs.",
        &[(String::new(), format!("{:.6}", m.render_seconds))],
    );
    let r = m.stats.rays;
    let rays = [
        ("primary", r.primary),
        ("shadow", r.shadow),
        ("reflection", r.reflection),
        ("refraction", r.refraction),
    ];
    let rays: Vec<(String, String)> = rays
        .iter()
        .map(|(k, v)| (format!("{{kind=\"{k}\"}}"), v.to_string()))
        .collect();
    metric(
        "raytree_rays_total",
        "counter",
        "Rays cast by finished jobs, by kind.",
        &rays,
    );
    let t = m.stats.terminated;
    let term = [
        ("miss", t.miss),
        ("max_depth", t.max_depth),
        ("min_weight", t.min_weight),
        ("total_internal_reflection", t.total_internal_reflection),
    ];
    let term: Vec<(String, String)> = term
        .iter()
        .map(|(k, v)| (format!("{{reason=\"{k}\"}}"), v.to_string()))
        .collect();
    metric(
        "raytree_branches_terminated_total",
        "counter",
        "Ray-tree branches ended, by reason.",
        &term,
    );
    let p = m.stats.pixels;
    let pixels: Vec<(String, String)> = [
        ("smooth", p.smooth),
        ("checked", p.checked),
        ("refined", p.refined),
    ]
    .iter()
    .map(|(k, v)| (format!("{{treatment=\"{k}\"}}"), v.to_string()))
    .collect();
    metric(
        "raytree_adaptive_pixels_total",
        "counter",
        "Pixels of finished adaptive renders, by what adaptive sampling did with them.",
        &pixels,
    );
    metric(
        "raytree_rays_per_second",
        "gauge",
        "Rays per second of the last finished render.",
        &[(String::new(), format!("{:.1}", m.last_rays_per_second))],
    );
    metric(
        "raytree_stored_bytes",
        "gauge",
        "Bytes held by finished jobs.",
        &[(String::new(), m.stored_bytes.to_string())],
    );
    metric(
        "raytree_pending_bytes",
        "gauge",
        "Bytes held by the scenes of queued and running jobs.",
        &[(String::new(), m.pending_bytes.to_string())],
    );
    let c = &state.connections;
    let load = |a: &std::sync::atomic::AtomicU64| a.load(std::sync::atomic::Ordering::Relaxed);
    metric(
        "raytree_connections_open",
        "gauge",
        "Client connections open.",
        &[(String::new(), load(&c.open).to_string())],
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
        metric(
            name,
            "counter",
            help,
            &[(String::new(), load(v).to_string())],
        );
    }
    Ok(([(header::CONTENT_TYPE, "text/plain; version=0.0.4")], s))
}
