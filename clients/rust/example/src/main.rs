//! Render a scene on a raytree server and explain one pixel:
//! `cargo run -- http://127.0.0.1:8080 ../../../scenes/whitted.json out.png`.
use raytree::client::Client;
use raytree::scene::desc::SceneDesc;
use std::time::Duration;

#[tokio::main(flavor = "current_thread")]
async fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let [_, server, scene, out] = &args[..] else {
        return Err("usage: raytree-client-example SERVER SCENE.json OUT.png".into());
    };
    let mut scene: SceneDesc = serde_json::from_str(&std::fs::read_to_string(scene)?)?;
    (scene.camera.width, scene.camera.height) = (160, 120);
    let rt = Client::new(server.as_str());
    let checked = rt.validate_scene(&scene).await?;
    let job = rt.submit_scene(&scene).await?;
    let done = rt.wait(job.id, Duration::from_secs(120)).await?;
    std::fs::write(out, rt.image(done.id).await?)?;
    let tree = rt.trace(done.id, 80, 60).await?;
    let children = tree.samples.first().map_or(0, |s| s.ray.children.len());
    println!(
        "{} rays at most, {} cast",
        checked.estimated_max_rays,
        done.stats.rays.total()
    );
    println!(
        "pixel (80, 60): colour {:?}, {} child rays",
        tree.color, children
    );
    Ok(())
}
