use super::*;

const SCENE: &str = r#"{"camera": {"eye": [0, 0, -3], "look_at": [0, 0, 0], "width": 4, "height": 3},
    "materials": {"m": {}},
    "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]}"#;

fn compile(text: &str) -> Result<(Scene, ContentKey), (ErrorCode, String)> {
    let failed = |e: crate::scene::SceneError| (ErrorCode::RenderFailed, e.to_string());
    let desc = Scene::parse(text).map_err(failed)?;
    let key = desc.content_key();
    Scene::from_desc(desc, &Default::default())
        .map(|s| (s, key))
        .map_err(failed)
}

#[tokio::test]
async fn until_stored_jobs_are_read_back_submits_and_lookups_answer_recovering() {
    let dir = std::env::temp_dir().join(format!("raytree-recover-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let config = JobConfig {
        data_dir: Some(dir.clone()),
        threads: 1,
        ..JobConfig::default()
    };
    let id = {
        let (store, _) = Store::open(&dir, Damaged::Refuse).unwrap();
        let id = Uuid::new_v4();
        let record = JobRecord {
            id,
            owner: None,
            state: JobState::Running,
            submitted_ms: 1,
            started_ms: None,
            finished_ms: None,
            width: 4,
            height: 3,
            error: None,
            error_code: None,
            stats: Stats::default(),
        };
        store
            .submit(record, Arc::from(SCENE))
            .await
            .unwrap()
            .unwrap();
        id
    };
    // The writer lets go of the database once its channel is closed.
    tokio::time::sleep(Duration::from_millis(100)).await;
    let m = JobManager::start(config).unwrap();
    assert!(m.is_recovering());
    let (scene, key) = compile(SCENE).unwrap();
    assert_eq!(
        m.submit(scene, Some(Arc::from(SCENE)), Some(key), None)
            .await
            .err(),
        Some(JobError::Recovering)
    );
    assert_eq!(m.status(id).err(), Some(JobError::Recovering));
    let r = m.clone();
    tokio::task::spawn_blocking(move || r.recover(compile))
        .await
        .unwrap();
    assert!(!m.is_recovering());
    let mut rx = m.subscribe(id).unwrap();
    tokio::time::timeout(Duration::from_secs(30), rx.wait_for(|s| s.is_terminal()))
        .await
        .unwrap()
        .unwrap();
    assert_eq!(m.status(id).unwrap().status, JobState::Done);
    assert!(m.image(id).unwrap().len() > 8);
    let _ = std::fs::remove_dir_all(&dir);
}
