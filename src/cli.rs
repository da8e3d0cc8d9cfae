//! The command-line layer: read a scene file, call the library, write the result.

use crate::film::{BitDepth, encode_png};
use crate::render::{RenderControl, render, trace_pixel_limited};
use crate::scene::{Scene, SceneError};
use std::io::{IsTerminal, Write};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{file}: {source}")]
    Scene { file: String, source: SceneError },
    #[error("{file}: {source}")]
    Nff {
        file: String,
        source: crate::formats::nff::NffError,
    },
    #[error("{0}")]
    Usage(String),
    /// Scenes that `validate` found invalid (their errors already printed).
    #[error("{0}")]
    Invalid(String),
    #[error("{0}")]
    Other(String),
}

impl CliError {
    /// 2 for input the user must fix, 1 for everything else.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Scene { .. }
            | CliError::Nff { .. }
            | CliError::Usage(_)
            | CliError::Invalid(_) => 2,
            _ => 1,
        }
    }
}

pub fn load_scene(path: &Path) -> Result<Scene, CliError> {
    load_scene_with(path, &Overrides::default())
}

/// The scene of a file with `o` written into it. An NFF file is read straight into its
/// description (no JSON text in between: a large SPD scene loads in a fraction of the time).
pub fn load_scene_with(path: &Path, o: &Overrides) -> Result<Scene, CliError> {
    if !is_nff(path) {
        let text = read_scene_text(path, o)?;
        return compile(path, &text);
    }
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| CliError::Io {
        path: file.clone(),
        source,
    })?;
    let crate::formats::nff::NffScene { mut desc, lines } = crate::formats::nff::read_scene(&text)
        .map_err(|e| CliError::Nff {
            file: file.clone(),
            source: e,
        })?;
    drop(text);
    if let Some(w) = o.width {
        desc.camera.width = w;
    }
    if let Some(h) = o.height {
        desc.camera.height = h;
    }
    if let Some(n) = o.samples {
        desc.render.samples = n;
    }
    Scene::from_desc(desc, &crate::scene::Limits::default()).map_err(|source| CliError::Scene {
        file,
        source: crate::formats::nff::explain(source, &lines),
    })
}

/// The scene of `text` (from `path`), its errors at their JSON path, and for an NFF file
/// also at the line of the object they concern.
fn compile(path: &Path, text: &str) -> Result<Scene, CliError> {
    let limits = crate::scene::Limits::default();
    let assets = crate::formats::assets::Assets::beside(path);
    let read = || {
        let mut desc = Scene::parse(text)?;
        crate::formats::assets::resolve(&mut desc, &assets, limits.max_triangles)?;
        Scene::from_desc(desc, &limits)
    };
    read().map_err(|source| {
        let source = match nff_lines(path) {
            Some(lines) => crate::formats::nff::explain(source, &lines),
            None => source,
        };
        CliError::Scene {
            file: path.display().to_string(),
            source,
        }
    })
}

fn is_nff(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("nff"))
}

/// The NFF line of each object of an NFF file (read again: only on an error).
fn nff_lines(path: &Path) -> Option<Vec<usize>> {
    if !is_nff(path) {
        return None;
    }
    let text = std::fs::read_to_string(path).ok()?;
    crate::formats::nff::read(&text).ok().map(|c| c.lines)
}

/// A scene file as scene v1 JSON text: JSON as it is, NFF (`.nff`) converted.
fn scene_json(path: &Path) -> Result<String, CliError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| CliError::Io {
        path: file.clone(),
        source,
    })?;
    if !is_nff(path) {
        return Ok(text);
    }
    crate::formats::nff::read(&text)
        .map(|c| c.scene.to_string())
        .map_err(|e| CliError::Nff { file, source: e })
}

/// `raytree convert IN.nff -o OUT.json`: the NFF scene written as scene v1.
pub fn convert_command(input: &Path, out: &Path) -> Result<(), CliError> {
    let file = input.display().to_string();
    let text = std::fs::read_to_string(input).map_err(|source| CliError::Io {
        path: file.clone(),
        source,
    })?;
    let converted =
        crate::formats::nff::read(&text).map_err(|e| CliError::Nff { file, source: e })?;
    // Checked as a render would check it, so a file that converts also renders.
    let json = serde_json::to_string_pretty(&converted.scene)
        .map_err(|e| CliError::Other(e.to_string()))?;
    Scene::from_json(&json).map_err(|source| CliError::Scene {
        file: input.display().to_string(),
        source: crate::formats::nff::explain(source, &converted.lines),
    })?;
    write_output(out, json.as_bytes())?;
    eprintln!(
        "{} objects, {} materials -> {}",
        converted.lines.len(),
        converted.scene["materials"]
            .as_object()
            .map_or(0, |m| m.len()),
        out.display()
    );
    Ok(())
}

/// What `render` changes in the scene file before reading it (`--width`, ...).
#[derive(Clone, Debug, Default)]
pub struct Overrides {
    pub width: Option<u32>,
    pub height: Option<u32>,
    pub samples: Option<u32>,
}

/// The scene file's text, with `o` written into it: a bad value is then refused like one in
/// the file, at its JSON path (`camera.width: ...`).
pub fn read_scene_text(path: &Path, o: &Overrides) -> Result<String, CliError> {
    let file = path.display().to_string();
    let text = scene_json(path)?;
    if o.width.is_none() && o.height.is_none() && o.samples.is_none() {
        return Ok(text);
    }
    let mut v = Scene::read_json(&text).map_err(|source| CliError::Scene {
        file: file.clone(),
        source,
    })?;
    let Some(top) = v.as_object_mut() else {
        return Ok(text);
    };
    let mut set = |section: &str, key: &str, value: u32| {
        let entry = top
            .entry(section)
            .or_insert_with(|| serde_json::Value::Object(Default::default()));
        if let Some(obj) = entry.as_object_mut() {
            obj.insert(key.to_owned(), value.into());
        }
    };
    if let Some(w) = o.width {
        set("camera", "width", w);
    }
    if let Some(h) = o.height {
        set("camera", "height", h);
    }
    if let Some(n) = o.samples {
        set("render", "samples", n);
    }
    Ok(v.to_string())
}

/// Where `render` writes: a file, or standard output for `-o -`.
fn write_output(out: &Path, bytes: &[u8]) -> Result<(), CliError> {
    if out == Path::new("-") {
        let mut stdout = std::io::stdout().lock();
        return stdout
            .write_all(bytes)
            .and_then(|()| stdout.flush())
            .map_err(|source| CliError::Io {
                path: "standard output".into(),
                source,
            });
    }
    std::fs::write(out, bytes).map_err(|source| CliError::Io {
        path: out.display().to_string(),
        source,
    })
}

/// A progress bar with the time left, on a terminal, for renders longer than half a second.
fn progress_bar() -> Option<indicatif::ProgressBar> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    // Hidden until the render has run half a second.
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(1000),
        indicatif::ProgressDrawTarget::hidden(),
    );
    let style = indicatif::ProgressStyle::with_template(
        "rendering {bar:40.cyan/blue} {percent:>3}% {elapsed_precise} elapsed, ETA {eta}",
    )
    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
    bar.set_style(style);
    Some(bar)
}

/// `raytree render SCENE -o OUT.png` (`-o -` for standard output): a progress bar on
/// stderr (when it is a terminal), then one summary line with size, time and rays cast.
pub fn render_command(
    scene: &Path,
    out: &Path,
    depth: BitDepth,
    overrides: &Overrides,
) -> Result<(), CliError> {
    let scene = load_scene_with(scene, overrides)?;
    let w = &scene.world;
    let start = Instant::now();
    let bar = progress_bar();
    let shown = AtomicU64::new(0);
    let progress = |f: f64| {
        if let Some(bar) = &bar {
            // Shown once the render has taken half a second: short ones print nothing.
            if start.elapsed().as_secs_f64() > 0.5 && shown.swap(1, Ordering::Relaxed) == 0 {
                bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            }
            bar.set_position((f * 1000.0) as u64);
        }
    };
    let img = render(
        w,
        RenderControl {
            progress: Some(&progress),
            ..Default::default()
        },
    )
    .map_err(|e| CliError::Other(e.to_string()))?;
    let secs = start.elapsed().as_secs_f64();
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let png = encode_png(&img.pixels, img.width, img.height, depth)
        .map_err(|e| CliError::Other(e.to_string()))?;
    write_output(out, &png)?;
    let r = img.stats.rays;
    let t = img.stats.terminated;
    let to = if out == Path::new("-") {
        "standard output".to_owned()
    } else {
        out.display().to_string()
    };
    eprintln!(
        "rendered {}x{} in {:.3} s: {} rays ({} primary, {} shadow, {} reflection, {} refraction; {:.2} M rays/s); \
         branches ended by miss {}, max_depth {}, min_weight {}, total internal reflection {} -> {to}",
        img.width,
        img.height,
        secs,
        r.total(),
        r.primary,
        r.shadow,
        r.reflection,
        r.refraction,
        r.total() as f64 / secs / 1e6,
        t.miss,
        t.max_depth,
        t.min_weight,
        t.total_internal_reflection,
    );
    let p = img.stats.pixels;
    if p.smooth + p.checked + p.refined > 0 {
        eprintln!(
            "adaptive sampling: {} pixels smooth, {} checked, {} refined",
            p.smooth, p.checked, p.refined
        );
    }
    Ok(())
}

/// `raytree validate SCENE...`: each file checked as the server would; the error of each
/// invalid one printed with its JSON path. Exit code 2 when any is invalid.
pub fn validate_command(scenes: &[std::path::PathBuf]) -> Result<(), CliError> {
    let mut bad = 0;
    for path in scenes {
        match load_scene(path) {
            Ok(s) => {
                let w = &s.world;
                println!(
                    "{}: valid, {}x{}, at most {:.3e} rays",
                    path.display(),
                    w.camera.width,
                    w.camera.height,
                    crate::render::cost::max_rays(w)
                );
            }
            Err(e) => {
                bad += 1;
                match &e {
                    CliError::Scene { file, source } if !source.path.is_empty() => {
                        println!("{file}: invalid at {}: {}", source.path, source.message)
                    }
                    other => println!("{other}"),
                }
            }
        }
    }
    match bad {
        0 => Ok(()),
        n => Err(CliError::Invalid(format!(
            "{n} of {} scene{} invalid",
            scenes.len(),
            if scenes.len() == 1 { " is" } else { "s are" }
        ))),
    }
}

/// `raytree trace SCENE --pixel X,Y`: the pixel's ray tree as JSON on stdout, refused past
/// `max_nodes` nodes.
pub fn trace_command(scene: &Path, pixel: &str, max_nodes: usize) -> Result<(), CliError> {
    let (x, y) = parse_pixel(pixel)?;
    let scene = load_scene(scene)?;
    let cam = &scene.world.camera;
    if x >= cam.width || y >= cam.height {
        return Err(CliError::Usage(format!(
            "--pixel {x},{y} is outside the {}x{} image",
            cam.width, cam.height
        )));
    }
    let tree = trace_pixel_limited(&scene.world, x, y, max_nodes)
        .map_err(|e| CliError::Usage(format!("{e} (or pass a larger --max-nodes)")))?;
    let mut out = std::io::stdout().lock();
    serde_json::to_writer_pretty(&mut out, &tree).map_err(|e| CliError::Other(e.to_string()))?;
    writeln!(out).map_err(|source| CliError::Io {
        path: "stdout".into(),
        source,
    })?;
    Ok(())
}

pub fn parse_pixel(s: &str) -> Result<(u32, u32), CliError> {
    let bad = || {
        CliError::Usage(format!(
            "--pixel must be X,Y with non-negative integers (got {s:?})"
        ))
    };
    let (a, b) = s.split_once(',').ok_or_else(bad)?;
    Ok((
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    ))
}

/// `raytree stress`: the numerical stress table; fails when any count is non-zero.
pub fn stress_command(mesh_rays: u64) -> Result<(), CliError> {
    let start = Instant::now();
    let rows = crate::stress::run_all(mesh_rays);
    print!("{}", crate::stress::table(&rows));
    let failures: u64 = rows.iter().map(|r| r.failures()).sum();
    eprintln!(
        "stress suite: {} cases in {:.1} s, {failures} failures",
        rows.len(),
        start.elapsed().as_secs_f64()
    );
    if failures > 0 {
        return Err(CliError::Other(format!("{failures} stress failures")));
    }
    Ok(())
}

/// `raytree bench`: the benchmark tables on stdout.
pub fn bench_command(quick: bool, repeat: u32) -> Result<(), CliError> {
    let opts = crate::bench::BenchOptions {
        quick,
        repeat: if quick { 1 } else { repeat },
    };
    print!("{}", crate::bench::run(&opts));
    Ok(())
}

/// `raytree bench-rays`: ray throughput on a million-triangle mesh, or (`export`) the mesh and
/// ray sets written to a folder for another ray tracer.
pub fn bench_rays_command(
    mesh: crate::bench::rays::BenchMesh,
    repeat: u32,
    every: usize,
    export: Option<&Path>,
) -> Result<(), CliError> {
    match export {
        Some(dir) => crate::bench::rays::export(mesh, dir).map_err(|source| CliError::Io {
            path: dir.display().to_string(),
            source,
        }),
        None => {
            print!("{}", crate::bench::rays::run(mesh, repeat, every));
            Ok(())
        }
    }
}

/// `raytree api-key NAME`: a new key, and the line of the keys file that accepts it.
pub fn api_key_command(name: &str) -> Result<(), CliError> {
    if name.is_empty() || name.chars().any(char::is_whitespace) {
        return Err(CliError::Usage(
            "the key's name must be one word (no spaces)".into(),
        ));
    }
    let key = crate::server::new_key();
    println!("key: {key}");
    println!(
        "line for the --api-keys file: {name} {}",
        crate::server::hash_hex(&key)
    );
    Ok(())
}

/// `raytree generate`: an SPD scene as JSON, and optionally as NFF and for POV-Ray.
pub fn generate_command(
    name: &str,
    level: Option<u32>,
    width: u32,
    height: u32,
    out: &Path,
    pov: Option<&Path>,
    nff: Option<&Path>,
) -> Result<(), CliError> {
    let Some(&(_, default)) = crate::bench::SPD_SCENES.iter().find(|s| s.0 == name) else {
        return Err(CliError::Usage(format!(
            "--scene: no SPD scene named {name:?}"
        )));
    };
    let size = level.unwrap_or(default);
    let max = crate::bench::spd::max_size(name);
    if size > max {
        return Err(CliError::Usage(format!(
            "--level must be <= {max} for {name} (got {size})"
        )));
    }
    let Some(scene) = crate::bench::spd(name, size, width, height) else {
        return Err(CliError::Usage(format!(
            "--scene: no SPD scene named {name:?}"
        )));
    };
    let write = |p: &Path, text: String| {
        std::fs::write(p, text).map_err(|source| CliError::Io {
            path: p.display().to_string(),
            source,
        })
    };
    write(
        out,
        serde_json::to_string(&scene).map_err(|e| CliError::Other(e.to_string()))? + "\n",
    )?;
    if let Some(p) = pov {
        write(p, crate::bench::to_pov(&scene).map_err(CliError::Other)?)?;
    }
    if let Some(p) = nff {
        // The SPD's scenes stand on a square floor of side 24 (their objects within ~10).
        write(
            p,
            crate::formats::nff::write(&scene, 12.0).map_err(CliError::Other)?,
        )?;
    }
    Ok(())
}

/// `raytree pov SCENE -o OUT.pov`: the scene for POV-Ray (after validating it).
pub fn pov_command(scene: &Path, out: &Path) -> Result<(), CliError> {
    load_scene(scene)?;
    let text = std::fs::read_to_string(scene).map_err(|source| CliError::Io {
        path: scene.display().to_string(),
        source,
    })?;
    let v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| CliError::Other(e.to_string()))?;
    let pov = crate::bench::to_pov(&v).map_err(CliError::Other)?;
    std::fs::write(out, pov).map_err(|source| CliError::Io {
        path: out.display().to_string(),
        source,
    })
}

/// `raytree bench-error`: the error-against-time tables, CSV and plot.
pub fn bench_error_command(
    mut opts: crate::bench::error::ErrorOptions,
    quick: bool,
    out_dir: &Path,
) -> Result<(), CliError> {
    use crate::bench::error;
    if quick {
        (opts.width, opts.height, opts.reference_samples) = (64, 48, 16);
    }
    let start = Instant::now();
    let runs = error::run(&opts);
    let io = |p: std::path::PathBuf| {
        move |source| CliError::Io {
            path: p.display().to_string(),
            source,
        }
    };
    std::fs::create_dir_all(out_dir).map_err(io(out_dir.to_path_buf()))?;
    let csv = out_dir.join("error.csv");
    std::fs::write(&csv, error::csv(&runs)).map_err(io(csv.clone()))?;
    let svg = out_dir.join("error.svg");
    error::plot(&runs, &svg).map_err(CliError::Other)?;
    println!(
        "Reference: uniform {} samples per pixel (stratified), min_weight 0, max_depth >= 10; images {}x{}.\n\
         The spectral scene: the same 4 samples per pixel as each run, {} wavelengths.\n",
        opts.reference_samples,
        opts.width,
        opts.height,
        error::REFERENCE_WAVELENGTHS
    );
    println!("{}", error::adaptive_verdict(&runs));
    println!("{}", error::table(&runs));
    eprintln!(
        "{} runs in {:.1} s -> {} and {}",
        runs.len(),
        start.elapsed().as_secs_f64(),
        csv.display(),
        svg.display()
    );
    Ok(())
}

/// `raytree render --redis URL`: the scene queued as tiles on Redis, rendered by whichever
/// workers run (`raytree worker`), assembled here into the PNG the local render would write.
pub fn render_distributed_command(
    scene: &Path,
    out: &Path,
    redis_url: &str,
    tile: u32,
    timeout: std::time::Duration,
    overrides: &Overrides,
) -> Result<(), CliError> {
    use crate::jobs::redis as distributed;
    let file = scene.display().to_string();
    let text = read_scene_text(scene, overrides)?;
    let dist = |e: distributed::DistError| match e {
        distributed::DistError::Scene(source) => CliError::Scene {
            file: file.clone(),
            source,
        },
        e => CliError::Other(e.to_string()),
    };
    let client = redis::Client::open(redis_url).map_err(|e| CliError::Usage(e.to_string()))?;
    let mut con = client
        .get_connection()
        .map_err(|e| CliError::Other(format!("redis at {redis_url}: {e}")))?;
    let start = Instant::now();
    // Kept a day: long enough to fetch the result again by its id.
    let ttl = std::time::Duration::from_secs(24 * 3600);
    let id =
        distributed::submit(&mut con, &text, &crate::Limits::default(), tile, ttl).map_err(dist)?;
    loop {
        let job = distributed::job(&mut con, &id).map_err(dist)?;
        match job.status.as_str() {
            "done" => break,
            "failed" | "cancelled" => {
                return Err(CliError::Other(format!(
                    "job {id} {}: {}",
                    job.status,
                    job.error.unwrap_or_default()
                )));
            }
            _ if start.elapsed() > timeout => {
                let _ = distributed::cancel(&mut con, &id);
                return Err(CliError::Other(format!(
                    "job {id}: {} of {} tiles after {} s (are workers running?); cancelled",
                    job.done,
                    job.tiles,
                    timeout.as_secs()
                )));
            }
            _ => std::thread::sleep(std::time::Duration::from_millis(20)),
        }
    }
    let png = distributed::assemble_png(&mut con, &id).map_err(dist)?;
    write_output(out, &png)?;
    eprintln!(
        "rendered by workers in {:.3} s (job {id}) -> {}",
        start.elapsed().as_secs_f64(),
        out.display()
    );
    Ok(())
}

/// `raytree worker`: renders tiles from Redis until interrupted (Ctrl-C, SIGTERM), then
/// prints what it did.
pub fn worker_command(
    config: crate::jobs::redis::worker::WorkerConfig,
    metrics_addr: Option<&str>,
) -> Result<(), CliError> {
    use crate::jobs::redis::worker::{WorkerStats, run};
    let stats = std::sync::Arc::new(WorkerStats::default());
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    // Bound here, so that a taken address is an error at once.
    let listener = match metrics_addr {
        Some(addr) => {
            let l = std::net::TcpListener::bind(addr)
                .map_err(|e| CliError::Usage(format!("--metrics-addr {addr}: {e}")))?;
            l.set_nonblocking(true)
                .map_err(|e| CliError::Other(e.to_string()))?;
            Some(l)
        }
        None => None,
    };
    // Ctrl-C or SIGTERM: finish the tile in hand, then stop (its tile is acknowledged).
    let flag = stop.clone();
    let shown = stats.clone();
    std::thread::spawn(move || {
        let Ok(rt) = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
        else {
            return;
        };
        rt.block_on(async {
            if let Some(l) = listener
                && let Ok(l) = tokio::net::TcpListener::from_std(l)
            {
                let app = axum::Router::new().route(
                    "/metrics",
                    axum::routing::get(move || {
                        let text = shown.prometheus();
                        async move { text }
                    }),
                );
                tokio::spawn(async move { axum::serve(l, app).await });
            }
            #[cfg(unix)]
            {
                use tokio::signal::unix::{SignalKind, signal};
                if let Ok(mut term) = signal(SignalKind::terminate()) {
                    tokio::select! {
                        _ = tokio::signal::ctrl_c() => {}
                        _ = term.recv() => {}
                    }
                    return;
                }
            }
            let _ = tokio::signal::ctrl_c().await;
        });
        flag.store(true, Ordering::Relaxed);
    });
    eprintln!(
        "worker {} on {} ({} threads)",
        config.consumer,
        config.redis_url,
        rayon::current_num_threads()
    );
    // Redis may be restarting: try again after a pause rather than exit.
    while !stop.load(Ordering::Relaxed) {
        match run(&config, &stats, &stop) {
            Ok(()) => break,
            Err(e) => {
                eprintln!("worker: {e}; retrying in 1 s");
                std::thread::sleep(std::time::Duration::from_secs(1));
            }
        }
    }
    let n = stats.tiles_done.load(Ordering::Relaxed);
    eprintln!(
        "tiles done {n}, duplicates {}, skipped {}, reclaimed {}",
        stats.tiles_duplicate.load(Ordering::Relaxed),
        stats.tiles_skipped.load(Ordering::Relaxed),
        stats.tiles_reclaimed.load(Ordering::Relaxed)
    );
    Ok(())
}
