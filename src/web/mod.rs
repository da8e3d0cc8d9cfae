//! The ray-tree explorer: a page, its script and its style, compiled into the binary so
//! that `raytree serve` alone serves it (`server/routes/web.rs`), with the example scenes it
//! offers. Plain modules for the browser, no build step: what is here is what is served. The
//! one library, the editor (`vendor/codemirror.min.js`, CodeMirror 6, MIT), is a bundle
//! committed with its licence and the recipe that rebuilds it (`vendor/editor/`).

pub mod examples;

/// A file of the page.
pub struct Asset {
    pub path: &'static str,
    pub content_type: &'static str,
    pub body: &'static str,
}

pub const INDEX: Asset = Asset {
    path: "index.html",
    content_type: "text/html; charset=utf-8",
    body: include_str!("index.html"),
};

/// The API reference page (`/docs`), laid out from `/openapi.json` by `docs.js`.
pub const DOCS: Asset = Asset {
    path: "docs.html",
    content_type: "text/html; charset=utf-8",
    body: include_str!("docs.html"),
};

/// Served under `/explorer/`.
pub const ASSETS: &[Asset] = &[
    Asset {
        path: "app.js",
        content_type: "text/javascript; charset=utf-8",
        body: include_str!("app.js"),
    },
    Asset {
        path: "tree.js",
        content_type: "text/javascript; charset=utf-8",
        body: include_str!("tree.js"),
    },
    Asset {
        path: "view3d.js",
        content_type: "text/javascript; charset=utf-8",
        body: include_str!("view3d.js"),
    },
    Asset {
        path: "geometry.js",
        content_type: "text/javascript; charset=utf-8",
        body: include_str!("geometry.js"),
    },
    Asset {
        path: "editor.js",
        content_type: "text/javascript; charset=utf-8",
        body: include_str!("editor.js"),
    },
    Asset {
        path: "formats.js",
        content_type: "text/javascript; charset=utf-8",
        body: include_str!("formats.js"),
    },
    Asset {
        path: "codemirror.min.js",
        content_type: "text/javascript; charset=utf-8",
        body: include_str!("vendor/codemirror.min.js"),
    },
    Asset {
        path: "codemirror.LICENSE",
        content_type: "text/plain; charset=utf-8",
        body: include_str!("vendor/codemirror.LICENSE"),
    },
    Asset {
        path: "favicon.svg",
        content_type: "image/svg+xml",
        body: include_str!("favicon.svg"),
    },
    // An SPD scene (NFF) among the examples the page offers.
    Asset {
        path: "balls.nff",
        content_type: "application/x-nff",
        body: include_str!("../../scenes/spd/balls.nff"),
    },
    Asset {
        path: "docs.js",
        content_type: "text/javascript; charset=utf-8",
        body: include_str!("docs.js"),
    },
    Asset {
        path: "docs.css",
        content_type: "text/css; charset=utf-8",
        body: include_str!("docs.css"),
    },
    Asset {
        path: "style.css",
        content_type: "text/css; charset=utf-8",
        body: include_str!("style.css"),
    },
];

pub fn asset(path: &str) -> Option<&'static Asset> {
    ASSETS.iter().find(|a| a.path == path)
}
