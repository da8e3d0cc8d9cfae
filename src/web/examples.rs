//! The example scenes of `scenes/`, compiled in (a test checks the list is the folder).

pub struct Example {
    pub name: &'static str,
    pub title: &'static str,
    pub text: &'static str,
}

pub const EXAMPLES: &[Example] = &[
    Example {
        name: "first",
        title: "A first scene: glass and gold over a checkered floor (the README's)",
        text: include_str!("../../scenes/first.json"),
    },
    Example {
        name: "whitted",
        title: "Whitted's scene: a glass and a mirror sphere over a checkered floor",
        text: include_str!("../../scenes/whitted.json"),
    },
    Example {
        name: "dispersion",
        title: "Dispersion: prisms and spheres with one index of refraction per channel",
        text: include_str!("../../scenes/dispersion.json"),
    },
    Example {
        name: "spectral",
        title: "Spectral dispersion: Cauchy and Sellmeier glass sampled by wavelength",
        text: include_str!("../../scenes/spectral.json"),
    },
    Example {
        name: "polyhedra",
        title: "Convex polyhedra and boxes",
        text: include_str!("../../scenes/polyhedra.json"),
    },
    Example {
        name: "quadrics",
        title: "General quadrics clipped to their bounds",
        text: include_str!("../../scenes/quadrics.json"),
    },
    Example {
        name: "mesh",
        title: "A smooth-shaded triangle mesh",
        text: include_str!("../../scenes/mesh.json"),
    },
    Example {
        name: "obj",
        title: "An OBJ gem (inline, two materials), a placed ellipsoid and cylinders",
        text: include_str!("../../scenes/obj.json"),
    },
    Example {
        name: "ply",
        title: "A PLY torus knot and two instances of it",
        text: include_str!("../../scenes/ply.json"),
    },
    Example {
        name: "placed",
        title: "Placed objects: a checkered knot under a non-uniform scale and two instances of it",
        text: include_str!("../../scenes/placed.json"),
    },
];

/// The model files the examples read, which every scene sent to a server may name too.
pub const MODELS: &[(&str, &[u8])] = &[(
    "models/knot.ply",
    include_bytes!("../../scenes/models/knot.ply"),
)];

pub fn example(name: &str) -> Option<&'static Example> {
    EXAMPLES.iter().find(|e| e.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_scene_file_is_an_example_and_every_example_a_scene_that_compiles() {
        let mut files: Vec<String> =
            std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes"))
                .unwrap()
                .filter_map(|e| {
                    let name = e.ok()?.file_name().into_string().ok()?;
                    Some(name.strip_suffix(".json")?.to_owned())
                })
                .collect();
        files.sort();
        let mut listed: Vec<String> = EXAMPLES.iter().map(|e| e.name.to_owned()).collect();
        listed.sort();
        assert_eq!(files, listed);
        let assets = crate::formats::assets::Assets::none().with_builtin(MODELS);
        let limits = crate::scene::Limits::default();
        for e in EXAMPLES {
            use crate::formats::load::{Source, load};
            load(Source::Json(e.text), &assets, &limits, &Default::default())
                .map_err(|err| err.to_string())
                .and_then(|l| l.compile(&limits).map_err(|err| err.to_string()))
                .unwrap_or_else(|err| panic!("{}: {err}", e.name));
        }
    }
}
