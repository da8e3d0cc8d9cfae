//! The content key of a scene, for the result cache: SHA-256 of the renderer's version and
//! the scene's canonical JSON. Canonical because it is the typed description written back
//! out: key order, spacing, `1` against `1.0` and omitted defaults do not change it, while
//! any value that can change a pixel does.

use super::desc::SceneDesc;
use sha2::{Digest, Sha256};

/// What a cached result depends on besides the scene: the renderer that drew it.
pub const RENDERER_VERSION: &str = concat!("raytree ", env!("CARGO_PKG_VERSION"));

/// A scene's content key.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ContentKey(pub [u8; 32]);

impl ContentKey {
    pub fn hex(&self) -> String {
        self.0.iter().map(|b| format!("{b:02x}")).collect()
    }

    /// The key of this scene in the result cache of `owner` (an API key's name): a cache of
    /// its own, so no key learns what another rendered. A server without keys (None) has one
    /// cache, the key itself.
    pub fn for_owner(self, owner: Option<&str>) -> ContentKey {
        let Some(owner) = owner else { return self };
        let mut h = Sha256::new();
        h.update(self.0);
        h.update(b"\0owner\0");
        h.update(owner.as_bytes());
        ContentKey(h.finalize().into())
    }
}

struct HashWriter(Sha256);

impl std::io::Write for HashWriter {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.update(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl SceneDesc {
    /// Streams the canonical JSON through the hash: nothing the size of the scene is built.
    pub fn content_key(&self) -> ContentKey {
        let mut w = HashWriter(Sha256::new());
        w.0.update(RENDERER_VERSION.as_bytes());
        w.0.update(b"\n");
        // Serializing plain data to a writer that never fails cannot fail.
        let _ = serde_json::to_writer(&mut w, self);
        ContentKey(w.0.finalize().into())
    }
}

#[cfg(test)]
mod tests {
    use crate::Scene;

    fn key(json: &str) -> String {
        Scene::parse(json).unwrap().content_key().hex()
    }

    const A: &str = r#"{"camera": {"eye": [0, 0, -3], "width": 4, "height": 3},
        "materials": {"m": {"diffuse": 0.5}}, "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]}"#;

    #[test]
    fn the_same_scene_written_differently_has_one_key() {
        let b = r#"{"objects": [{"material": "m", "radius": 1.0, "center": [0.0, 0, 0], "type": "sphere"}],
            "materials": {"m": {"diffuse": 0.50}}, "camera": {"height": 3, "width": 4, "eye": [0, 0, -3.0]},
            "render": {"samples": 1}}"#;
        assert_eq!(key(A), key(b));
    }

    #[test]
    fn any_change_that_can_move_a_pixel_changes_the_key() {
        let base = key(A);
        for changed in [
            A.replace("\"diffuse\": 0.5", "\"diffuse\": 0.5000000000000001"),
            A.replace("\"width\": 4", "\"width\": 5"),
            A.replace("\"radius\": 1", "\"radius\": 1, \"name\": \"ball\""),
            A.replace("\"materials\"", "\"render\": {\"seed\": 1}, \"materials\""),
        ] {
            assert_ne!(key(&changed), base, "{changed}");
        }
    }
}
