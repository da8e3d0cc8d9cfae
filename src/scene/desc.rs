//! Serde types mirroring `api/scene.schema.json`: the scene as a user writes it. Plain data;
//! `compile` checks it and builds the tracer's form.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The other fields of a tagged object (a light, an object: all but its `type`), as the
/// reader holds them, to be read as the tag's type. The wire types know no reader: the
/// strict JSON reader (`strict::Json`) is one.
#[cfg(feature = "server")]
pub(crate) trait Fields {
    type Error;
    fn typed<T: serde::de::DeserializeOwned>(&self) -> Result<T, Self::Error>;
}

pub type Vec3 = [f64; 3];
pub type Color = [f64; 3];

/// A scene, generic over the form of its tagged lists so that parsing can first read them as
/// raw JSON (keeping the JSON path of every error inside them) and then type each entry.
#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(
    deny_unknown_fields,
    bound(deserialize = "L: Deserialize<'de>, O: Deserialize<'de>")
)]
#[schemars(title = "raytree scene v1")]
pub struct SceneOf<L, O> {
    pub camera: CameraDesc,
    #[serde(default)]
    pub render: RenderDesc,
    #[serde(default)]
    pub background: Color,
    #[serde(default = "default_ambient")]
    pub ambient: Color,
    #[serde(default)]
    pub lights: Vec<L>,
    #[serde(default)]
    pub materials: BTreeMap<String, MaterialDesc>,
    pub objects: Vec<O>,
    /// Copies of named objects placed by a transform of their own, sharing their geometry.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub instances: Vec<InstanceDesc>,
}

pub type SceneDesc = SceneOf<LightDesc, ObjectDesc>;

fn default_ambient() -> Color {
    [0.1; 3]
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct CameraDesc {
    pub eye: Vec3,
    pub look_at: Vec3,
    pub up: Vec3,
    /// Vertical field of view in degrees, 0 < fov_y < 180.
    pub fov_y: f64,
    pub width: u32,
    pub height: u32,
}

impl Default for CameraDesc {
    fn default() -> Self {
        CameraDesc {
            eye: [0.0, 2.0, -8.0],
            look_at: [0.0, 1.0, 0.0],
            up: [0.0, 1.0, 0.0],
            fov_y: 40.0,
            width: 640,
            height: 480,
        }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct RenderDesc {
    /// Deepest ray-tree level traced (primary ray = depth 0).
    pub max_depth: u32,
    /// A branch whose accumulated weight (largest channel) is below this is not traced.
    pub min_weight: f64,
    /// Samples per pixel: 1 = the pixel centre; n > 1 = stratified jittered. A power of two
    /// takes the first n points of the pixel's scrambled Sobol (0,2)-sequence, stratified in
    /// every box of area 1/n of the pixel (one per cell of a k×k grid, one per row and per
    /// column of n); other squares a jittered k×k grid; other counts n-rooks.
    pub samples: u32,
    /// Supersample only where needed: every pixel corner is traced once (shared by the four
    /// pixels that meet there); a pixel is the mean of its corners unless they differ by more
    /// than a quarter of `threshold`, or a neighbour's by more than `threshold`; then it gets
    /// four more samples, and where its samples then differ by more than `threshold`, or most
    /// neighbours' corners do, the mean of the first `max_samples` points of its scrambled
    /// Sobol sequence (those four are its first). Replaces `samples`.
    pub adaptive: Option<AdaptiveDesc>,
    /// Sampling is deterministic for a given seed.
    pub seed: u64,
    /// Wavelengths per sample where a spectral material (`ior` given as `cauchy` or
    /// `sellmeier`) refracts a ray: the ray splits into this many, one in each equal stratum
    /// of 380–780 nm, jittered per sample. Scenes without a spectral material ignore it.
    pub wavelengths: u32,
    /// Most rays (of every kind) the render may cast; past it the job fails with
    /// `budget_exceeded`. The server's own budget (`--max-rays-per-job`) caps it.
    pub max_rays: Option<u64>,
}

impl Default for RenderDesc {
    fn default() -> Self {
        RenderDesc {
            max_depth: 5,
            min_weight: 0.001,
            samples: 1,
            adaptive: None,
            seed: 0,
            wavelengths: 16,
            max_rays: None,
        }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AdaptiveDesc {
    /// Largest sRGB channel difference between a pixel's samples that still counts as flat.
    #[serde(default = "default_threshold")]
    pub threshold: f64,
    /// Samples of a pixel that needs refinement (its corners are not among them).
    #[serde(default = "default_max_samples")]
    pub max_samples: u32,
}

fn default_threshold() -> f64 {
    0.05
}

fn default_max_samples() -> u32 {
    16
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PointLightDesc {
    pub position: Vec3,
    #[serde(default = "white")]
    pub color: Color,
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DirectionalLightDesc {
    /// Where the light travels.
    pub direction: Vec3,
    #[serde(default = "white")]
    pub color: Color,
    /// Angular radius of the light's disc in degrees, as seen by rays that miss everything.
    #[serde(default)]
    pub angular_radius: f64,
}

/// A light, tagged by `type`.
#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum LightDesc {
    Point(PointLightDesc),
    Directional(DirectionalLightDesc),
}

impl LightDesc {
    pub const TYPES: &'static [&'static str] = &["point", "directional"];

    #[cfg(feature = "server")]
    pub(crate) fn from_tagged<F: Fields>(tag: &str, rest: F) -> Option<Result<Self, F::Error>> {
        Some(match tag {
            "point" => rest.typed().map(LightDesc::Point),
            "directional" => rest.typed().map(LightDesc::Directional),
            _ => return None,
        })
    }
}

fn white() -> Color {
    [1.0; 3]
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct MaterialDesc {
    /// Base colour, multiplies ambient and diffuse.
    pub color: Color,
    /// Ka.
    pub ambient: f64,
    /// Kd.
    pub diffuse: f64,
    /// Ks: weight of the mirror-reflected ray and of the Phong highlight.
    pub specular: f64,
    /// S: Phong exponent of the highlight.
    pub shininess: f64,
    /// Kt: weight of the refracted ray.
    pub transmission: f64,
    /// Index of refraction: a number, one per channel (`[r, g, b]`: the refracted ray splits
    /// in three), or a function of wavelength (`{"cauchy": [A, B]}` or
    /// `{"sellmeier": {"b": [..], "c": [..]}}`: it splits into `render.wavelengths`).
    pub ior: IorDesc,
    /// Exact dielectric Fresnel splits Ks + Kt between reflection and transmission by angle.
    pub fresnel: bool,
    pub texture: Option<TextureDesc>,
}

impl Default for MaterialDesc {
    fn default() -> Self {
        MaterialDesc {
            color: [1.0; 3],
            ambient: 0.1,
            diffuse: 0.7,
            specular: 0.0,
            shininess: 50.0,
            transmission: 0.0,
            ior: IorDesc::Single(1.5),
            fresnel: false,
            texture: None,
        }
    }
}

/// A number, an `[r, g, b]` triple, or a dispersion formula.
#[derive(Clone, Copy, Debug, Serialize, JsonSchema, PartialEq)]
#[serde(untagged)]
pub enum IorDesc {
    Single(f64),
    PerChannel([f64; 3]),
    Spectral(SpectralIorDesc),
}

/// An index of refraction as a function of wavelength λ (in µm), for spectral dispersion.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum SpectralIorDesc {
    /// `[A, B]`: n(λ) = A + B / λ², λ in µm.
    Cauchy([f64; 2]),
    /// n(λ)² = 1 + Σ bᵢ λ² / (λ² − cᵢ), λ in µm, cᵢ in µm² (a glass catalogue's B1..B3, C1..C3).
    Sellmeier(SellmeierDesc),
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SellmeierDesc {
    pub b: [f64; 3],
    pub c: [f64; 3],
}

impl<'de> Deserialize<'de> for IorDesc {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = IorDesc;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "a number, an array of three numbers, or {\"cauchy\": [A, B]} or \
                     {\"sellmeier\": {\"b\": [..], \"c\": [..]}}",
                )
            }
            fn visit_f64<E>(self, v: f64) -> Result<IorDesc, E> {
                Ok(IorDesc::Single(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<IorDesc, E> {
                Ok(IorDesc::Single(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<IorDesc, E> {
                Ok(IorDesc::Single(v as f64))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, seq: A) -> Result<IorDesc, A::Error> {
                let v = <[f64; 3]>::deserialize(serde::de::value::SeqAccessDeserializer::new(seq))?;
                Ok(IorDesc::PerChannel(v))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<IorDesc, A::Error> {
                let v = SpectralIorDesc::deserialize(
                    serde::de::value::MapAccessDeserializer::new(map),
                )?;
                Ok(IorDesc::Spectral(v))
            }
        }
        d.deserialize_any(V)
    }
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TextureDesc {
    #[serde(rename = "type")]
    pub kind: TextureKind,
    #[serde(default = "one")]
    pub size: f64,
    #[serde(default = "checker_colors")]
    pub colors: [Color; 2],
}

fn one() -> f64 {
    1.0
}

fn checker_colors() -> [Color; 2] {
    [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0]]
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum TextureKind {
    Checker,
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BoundsDesc {
    pub min: Vec3,
    pub max: Vec3,
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HalfSpaceDesc {
    pub normal: Vec3,
    /// The contract's default: the half-space p·normal − 1 <= 0.
    #[serde(default = "minus_one")]
    pub offset: f64,
}

/// A run of a mesh's triangles with its own material.
#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MeshGroupDesc {
    /// Index of the run's first triangle.
    pub first: u32,
    pub material: String,
}

/// Another copy of the object named `of`, placed by `transform` (after the object's own).
#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct InstanceDesc {
    pub of: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transform: Option<TransformDesc>,
    /// A material of its own (by name); the object's when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
}

/// An affine placement: one step, or a list of steps applied first to last.
#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(
    untagged,
    expecting = "a transform: {\"scale\", \"rotate\", \"translate\"} (each optional), {\"matrix\": 4 rows of 4} or a list of those"
)]
pub enum TransformDesc {
    Steps(Vec<TransformStepDesc>),
    Step(TransformStepDesc),
}

/// Scale, then rotate, then translate; or a 4×4 matrix (rows; the last must be 0 0 0 1).
#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(untagged)]
pub enum TransformStepDesc {
    Matrix(MatrixDesc),
    Srt(SrtDesc),
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MatrixDesc {
    pub matrix: [[f64; 4]; 4],
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SrtDesc {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<ScaleDesc>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotate: Option<RotateDesc>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub translate: Option<Vec3>,
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(untagged)]
pub enum ScaleDesc {
    Uniform(f64),
    PerAxis(Vec3),
}

#[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RotateDesc {
    pub axis: Vec3,
    pub degrees: f64,
}

fn is_false(b: &bool) -> bool {
    !*b
}

fn minus_one() -> f64 {
    -1.0
}

macro_rules! object_structs {
    ($( $(#[$doc:meta])* $variant:ident($name:ident, $tag:literal) { $( $(#[$fdoc:meta])* $field:ident : $ty:ty ),* $(,)? } )*) => {
        $(
            $(#[$doc])*
            #[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
            #[serde(deny_unknown_fields)]
            pub struct $name {
                $( $(#[$fdoc])* pub $field: $ty, )*
                /// Name of a material in `materials`.
                pub material: String,
                #[serde(default, skip_serializing_if = "Option::is_none")]
                pub name: Option<String>,
                /// Placed by this transform (its own coordinates are then object space).
                // Boxed: inline, its 4×4 matrix made every object of a scene ~130 bytes larger,
                // which a list of 66 000 spheres wrote into fresh memory at load.
                #[serde(default, skip_serializing_if = "Option::is_none")]
                pub transform: Option<Box<TransformDesc>>,
            }
        )*

        /// An object of the scene, tagged by `type`.
        #[derive(Clone, Debug, Serialize, Deserialize, JsonSchema, PartialEq)]
        #[serde(tag = "type", rename_all = "snake_case")]
        pub enum ObjectDesc {
            $( $variant($name), )*
        }

        impl ObjectDesc {
            /// The `type` tags, in declaration order.
            pub const TYPES: &'static [&'static str] = &[$($tag),*];

            pub fn material(&self) -> &str {
                match self { $( ObjectDesc::$variant(o) => &o.material, )* }
            }
            pub fn name(&self) -> Option<&str> {
                match self { $( ObjectDesc::$variant(o) => o.name.as_deref(), )* }
            }
            pub fn transform(&self) -> Option<&TransformDesc> {
                match self { $( ObjectDesc::$variant(o) => o.transform.as_deref(), )* }
            }
            /// Type one object given its tag and its other fields as JSON, keeping the path of
            /// any error inside it.
            #[cfg(feature = "server")]
            pub(crate) fn from_tagged<F: Fields>(tag: &str, rest: F) -> Option<Result<Self, F::Error>> {
                Some(match tag {
                    $( $tag => rest.typed().map(ObjectDesc::$variant), )*
                    _ => return None,
                })
            }
        }
    };
}

object_structs! {
    /// `inside_only`: only the inside is seen (NFF's negative radius), a one-sided thin sheet.
    Sphere(SphereDesc, "sphere") {
        center: Vec3,
        radius: f64,
        #[serde(default, skip_serializing_if = "is_false")]
        inside_only: bool
    }
    /// The points p with p·normal + offset = 0.
    Plane(PlaneDesc, "plane") { normal: Vec3, #[serde(default)] offset: f64 }
    /// A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0, clipped to `bounds`.
    Quadric(QuadricDesc, "quadric") { coefficients: [f64; 10], bounds: BoundsDesc }
    /// Convex: the intersection of the half-spaces p·normal + offset <= 0; must be bounded.
    Polyhedron(PolyhedronDesc, "polyhedron") { planes: Vec<HalfSpaceDesc> }
    Box(BoxDesc, "box") { min: Vec3, max: Vec3 }
    /// Planar and simple (convex or concave), at least 3 vertices.
    Polygon(PolygonDesc, "polygon") { vertices: Vec<Vec3> }
    Triangle(TriangleDesc, "triangle") { vertices: [Vec3; 3] }
    /// An open cone (no caps): radius `base_radius` at `base`, `apex_radius` at `apex`,
    /// linear in between; equal radii make a cylinder.
    /// `inside_only`: only the side toward the axis is seen (NFF's negative radii).
    Cone(ConeDesc, "cone") {
        base: Vec3,
        base_radius: f64,
        apex: Vec3,
        apex_radius: f64,
        #[serde(default, skip_serializing_if = "is_false")]
        inside_only: bool
    }
    /// Triangles given as arrays, or read from OBJ text (`obj`) or a file (`file`, `.obj` or
    /// `.ply`, resolved next to the scene file by the CLI and under `--assets` by a server).
    Mesh(MeshDesc, "mesh") {
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        positions: Vec<Vec3>,
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        triangles: Vec<[u32; 3]>,
        /// Per-vertex normals for smooth shading.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        normals: Option<Vec<Vec3>>,
        /// Per-vertex colours (linear RGB in 0..1, a PLY's red/green/blue), interpolated like
        /// normals, in place of the material's `color`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        colors: Option<Vec<Color>>,
        /// Runs of triangles with a material of their own (an OBJ file's `usemtl`): triangle
        /// i takes the material of the last run starting at or before it.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        groups: Vec<MeshGroupDesc>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        obj: Option<String>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        file: Option<String>
    }
}

impl MeshDesc {
    /// A mesh given as arrays, with nothing else set.
    pub fn arrays(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>, material: &str) -> MeshDesc {
        MeshDesc {
            positions,
            triangles,
            normals: None,
            colors: None,
            groups: Vec::new(),
            obj: None,
            file: None,
            material: material.to_owned(),
            name: None,
            transform: None,
        }
    }
}

impl SceneDesc {
    /// Rough heap size of the description (kept beside the compiled world while a job's result
    /// is stored): the structs, their vectors and every string, names included.
    pub fn approx_bytes(&self) -> usize {
        use std::mem::size_of;
        let objects: usize = self
            .objects
            .iter()
            .map(|o| {
                let vectors = match o {
                    ObjectDesc::Polyhedron(p) => p.planes.len() * size_of::<HalfSpaceDesc>(),
                    ObjectDesc::Polygon(p) => p.vertices.len() * size_of::<Vec3>(),
                    ObjectDesc::Mesh(m) => {
                        (m.positions.len()
                            + m.normals.as_ref().map_or(0, Vec::len)
                            + m.colors.as_ref().map_or(0, Vec::len))
                            * size_of::<Vec3>()
                            + m.triangles.len() * size_of::<[u32; 3]>()
                    }
                    _ => 0,
                };
                size_of::<ObjectDesc>()
                    + vectors
                    + o.material().len()
                    + o.name().map_or(0, str::len)
            })
            .sum();
        // A B-tree entry costs about its key, its value and a few words of node.
        let materials: usize = self
            .materials
            .keys()
            .map(|k| k.len() + size_of::<String>() + size_of::<MaterialDesc>() + 16)
            .sum();
        size_of::<Self>() + objects + materials + self.lights.len() * size_of::<LightDesc>()
    }
}
