//! Collision and visual shapes of URDF links, the meshes behind them (STL, COLLADA, OBJ via
//! `mesh-loader`, located by `package://` resolution), and surface points for finding soles.

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Point3, Vector3};

use super::error::RobotError;
use super::input::{max_file_bytes, read_bytes_limited};

/// A URDF geometry with validated, finite, positive dimensions (metres).
///
/// ```
/// use footplan_core::robot::Shape;
/// let s = Shape::Sphere { radius: 0.1 };
/// assert!(matches!(s, Shape::Sphere { .. }));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A box of full size (x, y, z), centred on its frame.
    Box {
        /// Full size.
        size: Vector3<f64>,
    },
    /// A cylinder along its frame's z axis, centred on its frame.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Length along z.
        length: f64,
    },
    /// A capsule along z: a cylinder of `length` with hemispherical caps.
    Capsule {
        /// Radius.
        radius: f64,
        /// Length of the cylindrical part.
        length: f64,
    },
    /// A sphere centred on its frame.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// A mesh file as the URDF names it (`package://`, `file://`, absolute or relative).
    Mesh {
        /// The `filename` attribute.
        filename: String,
        /// Per-axis scale.
        scale: Vector3<f64>,
    },
}

/// Where meshes are looked up: the URDF's folder (for relative names and for the packages
/// above it) and explicit package folders; `ROS_PACKAGE_PATH` is read at lookup time.
///
/// ```
/// let s = footplan_core::robot::MeshSource::default();
/// assert!(s.urdf_dir.is_none() && s.package_dirs.is_empty());
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct MeshSource {
    /// Folder of the URDF file, when loaded from a file.
    pub urdf_dir: Option<PathBuf>,
    /// Folders that are packages themselves or hold packages (like `--package-dir`).
    pub package_dirs: Vec<PathBuf>,
}

impl Shape {
    /// Converts a URDF geometry; `None` for non-finite or non-positive dimensions.
    pub(crate) fn from_urdf(g: &urdf_rs::Geometry) -> Option<Shape> {
        let pos = |v: f64| v.is_finite() && v > 0.0;
        match g {
            urdf_rs::Geometry::Box { size } => {
                let s = Vector3::new(size[0], size[1], size[2]);
                s.iter().all(|v| pos(*v)).then_some(Shape::Box { size: s })
            }
            urdf_rs::Geometry::Cylinder { radius, length } => {
                (pos(*radius) && pos(*length)).then_some(Shape::Cylinder { radius: *radius, length: *length })
            }
            urdf_rs::Geometry::Capsule { radius, length } => (pos(*radius) && length.is_finite() && *length >= 0.0)
                .then_some(Shape::Capsule { radius: *radius, length: *length }),
            urdf_rs::Geometry::Sphere { radius } => pos(*radius).then_some(Shape::Sphere { radius: *radius }),
            urdf_rs::Geometry::Mesh { filename, scale } => {
                let s = scale.map_or(Vector3::new(1.0, 1.0, 1.0), |s| Vector3::new(s[0], s[1], s[2]));
                (s.iter().all(|v| v.is_finite() && *v != 0.0) && !filename.is_empty())
                    .then(|| Shape::Mesh { filename: filename.clone(), scale: s })
            }
        }
    }

    /// Surface points of the shape placed at `outer * local` (applied as `outer * (local * p)`,
    /// the order the arm band has always used), dense enough that the lowest ones outline
    /// the face it would stand on: box corners, 64 points round each cylinder rim, the
    /// lowest point of each sphere, every mesh vertex.
    pub(crate) fn points(
        &self,
        outer: &Isometry3<f64>,
        local: &Isometry3<f64>,
        src: &MeshSource,
    ) -> Result<Vec<Point3<f64>>, RobotError> {
        const RIM: usize = 64;
        let tf = &Place(*outer, *local);
        let down = Vector3::new(0.0, 0.0, -1.0);
        Ok(match self {
            Shape::Box { size } => (0..8)
                .map(|k| {
                    let s = |bit: usize, v: f64| if k & bit == 0 { -v / 2.0 } else { v / 2.0 };
                    tf * Point3::new(s(1, size.x), s(2, size.y), s(4, size.z))
                })
                .collect(),
            Shape::Cylinder { radius, length } => {
                let mut out = Vec::with_capacity(2 * RIM);
                for z in [-length / 2.0, length / 2.0] {
                    for k in 0..RIM {
                        let a = std::f64::consts::TAU * k as f64 / RIM as f64;
                        out.push(tf * Point3::new(radius * a.cos(), radius * a.sin(), z));
                    }
                }
                out
            }
            Shape::Capsule { radius, length } => {
                [-length / 2.0, length / 2.0].iter().map(|z| tf * Point3::new(0.0, 0.0, *z) + down * *radius).collect()
            }
            Shape::Sphere { radius } => vec![tf * Point3::origin() + down * *radius],
            Shape::Mesh { filename, scale } => {
                let path = resolve_mesh(filename, src)?;
                load_vertices(&path)?
                    .into_iter()
                    .map(|v| {
                        tf * Point3::new(
                            f64::from(v[0]) * scale.x,
                            f64::from(v[1]) * scale.y,
                            f64::from(v[2]) * scale.z,
                        )
                    })
                    .collect()
            }
        })
    }
}

/// A placement applied as `outer * (local * p)`.
struct Place(Isometry3<f64>, Isometry3<f64>);

impl std::ops::Mul<Point3<f64>> for &Place {
    type Output = Point3<f64>;
    fn mul(self, p: Point3<f64>) -> Point3<f64> {
        self.0 * (self.1 * p)
    }
}

/// Finds the file a URDF mesh name refers to. `package://NAME/rest` is looked up, in order,
/// in the explicit package folders (a folder named NAME, or holding NAME), the folders above
/// the URDF's folder, and the `ROS_PACKAGE_PATH` entries.
///
/// ```
/// use footplan_core::robot::{MeshSource, resolve_mesh};
/// let e = resolve_mesh("package://nowhere/m.stl", &MeshSource::default()).unwrap_err();
/// assert!(e.to_string().contains("nowhere"));
/// ```
pub fn resolve_mesh(filename: &str, src: &MeshSource) -> Result<PathBuf, RobotError> {
    let missing = |m: String| RobotError::Mesh { file: filename.to_string(), message: m };
    if let Some(rest) = filename.strip_prefix("package://") {
        let (pkg, sub) = rest.split_once('/').unwrap_or((rest, ""));
        let mut roots: Vec<PathBuf> = src.package_dirs.clone();
        if let Some(d) = &src.urdf_dir {
            roots.extend(d.ancestors().map(Path::to_path_buf));
        }
        if let Some(ros) = std::env::var_os("ROS_PACKAGE_PATH") {
            roots.extend(std::env::split_paths(&ros));
        }
        for r in &roots {
            let named = r.file_name().is_some_and(|n| n == pkg);
            for base in [named.then(|| r.clone()), Some(r.join(pkg))].into_iter().flatten() {
                let p = base.join(sub);
                if p.is_file() {
                    return Ok(p);
                }
            }
        }
        return Err(missing(format!(
            "package '{pkg}' not found above the URDF's folder, in the package folders given or in ROS_PACKAGE_PATH"
        )));
    }
    let path = filename.strip_prefix("file://").unwrap_or(filename);
    let p = Path::new(path);
    let p = match (&src.urdf_dir, p.is_relative()) {
        (Some(d), true) => d.join(p),
        _ => p.to_path_buf(),
    };
    if p.is_file() { Ok(p) } else { Err(missing(format!("no such file {}", p.display()))) }
}

/// Every vertex of a mesh file (all its sub-meshes), read within the file-size limit.
fn load_vertices(path: &Path) -> Result<Vec<[f32; 3]>, RobotError> {
    let bytes = read_bytes_limited(path, max_file_bytes())?;
    let fail = |m: String| RobotError::Mesh { file: path.display().to_string(), message: m };
    let is_stl = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("stl"));
    let v = match binary_stl_vertices(&bytes).filter(|_| is_stl) {
        Some(v) => v,
        None => parsed_vertices(&bytes, path)?,
    };
    if v.is_empty() || !v.iter().all(|p| p.iter().all(|c| c.is_finite())) {
        return Err(fail("no vertices, or vertices that are not finite".into()));
    }
    Ok(v)
}

/// Every vertex of a mesh file through `mesh-loader` (COLLADA turned z-up).
fn parsed_vertices(bytes: &[u8], path: &Path) -> Result<Vec<[f32; 3]>, RobotError> {
    let fail = |m: String| RobotError::Mesh { file: path.display().to_string(), message: m };
    let loader = mesh_loader::Loader::default();
    // The mesh parsers are third-party: contain a panic on a hostile file.
    let scene = std::panic::catch_unwind(|| {
        loader.load_from_slice_with_reader(bytes, path, |p: &Path| {
            read_bytes_limited(p, max_file_bytes()).map_err(|e| std::io::Error::other(e.to_string()))
        })
    })
    .map_err(|_| fail("the mesh parser failed on this file".into()))?
    .map_err(|e| fail(super::error::one_line(&e.to_string())))?;
    let mut v: Vec<[f32; 3]> = scene.meshes.into_iter().flat_map(|m| m.vertices).collect();
    if collada_y_up(bytes) {
        // mesh-loader leaves COLLADA's up axis alone; URDF is z-up. Y_UP to Z_UP is a
        // quarter turn about x: (x, y, z) -> (x, -z, y). (iCub's feet are drawn y-up.)
        v.iter_mut().for_each(|p| *p = [p[0], -p[2], p[1]]);
    }
    Ok(v)
}

/// The vertices of a binary STL file: an 80-byte header, a triangle count, then 50 bytes a
/// triangle (normal, three corners, attribute). `None` unless the size is exactly that. Read
/// here because exporters often begin a binary header with "solid", which makes the parser
/// take the file for ASCII STL and fail on it (Bolt's feet in example-robot-data).
fn binary_stl_vertices(bytes: &[u8]) -> Option<Vec<[f32; 3]>> {
    let count = u32::from_le_bytes(bytes.get(80..84)?.try_into().ok()?) as usize;
    if count.checked_mul(50)?.checked_add(84)? != bytes.len() {
        return None;
    }
    let f = |b: &[u8]| f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
    let mut v = Vec::with_capacity(3 * count);
    for tri in bytes[84..].chunks_exact(50) {
        for corner in tri[12..48].chunks_exact(12) {
            v.push([f(&corner[0..4]), f(&corner[4..8]), f(&corner[8..12])]);
        }
    }
    Some(v)
}

/// True for a COLLADA document whose `<asset>` declares `<up_axis>Y_UP</up_axis>`.
fn collada_y_up(bytes: &[u8]) -> bool {
    // The asset block comes first; look no further than its end.
    let head = &bytes[..bytes.len().min(1 << 16)];
    let text = String::from_utf8_lossy(head);
    let asset = text.split("</asset>").next().unwrap_or("");
    text.contains("<COLLADA") && asset.contains("<up_axis>Y_UP</up_axis>")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A binary STL whose header begins with "solid" (as many exporters write it) is read
    /// as binary, whatever the parser would take it for; ASCII STL and other sizes are not.
    #[test]
    fn binary_stl_with_a_solid_header_is_read_as_binary() {
        let tri = |c: [[f32; 3]; 3]| {
            let mut b = vec![0u8; 12];
            for p in c {
                for x in p {
                    b.extend_from_slice(&x.to_le_bytes());
                }
            }
            b.extend_from_slice(&[0, 0]);
            b
        };
        let mut bytes = b"solid foot".to_vec();
        bytes.resize(80, b' ');
        bytes.extend_from_slice(&2u32.to_le_bytes());
        bytes.extend(tri([[0.0, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 0.1, 0.0]]));
        bytes.extend(tri([[0.2, 0.1, -0.05], [0.2, 0.0, 0.0], [0.0, 0.1, 0.0]]));
        let v = binary_stl_vertices(&bytes).unwrap();
        assert_eq!(v.len(), 6);
        assert_eq!(v[3], [0.2, 0.1, -0.05]);
        // Through the loader, from a file.
        let path = std::env::temp_dir().join(format!("footplan-solid-{}.stl", std::process::id()));
        std::fs::write(&path, &bytes).unwrap();
        assert_eq!(load_vertices(&path).unwrap(), v);
        // One byte more or less is not binary STL; nor is ASCII STL.
        assert!(binary_stl_vertices(&bytes[..bytes.len() - 1]).is_none());
        let ascii = b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
        assert!(binary_stl_vertices(ascii).is_none());
        std::fs::write(&path, ascii).unwrap();
        assert_eq!(load_vertices(&path).unwrap().len(), 3);
        // A count that overflows the size arithmetic is refused, not read.
        let mut huge = bytes.clone();
        huge[80..84].copy_from_slice(&u32::MAX.to_le_bytes());
        assert!(binary_stl_vertices(&huge).is_none());
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn package_urls_resolve_by_every_rule() {
        let root = std::env::temp_dir().join(format!("footplan-shapes-{}", std::process::id()));
        let pkg = root.join("share").join("my_pkg");
        let urdf_dir = pkg.join("robots").join("r").join("urdf");
        std::fs::create_dir_all(&urdf_dir).unwrap();
        std::fs::create_dir_all(pkg.join("meshes")).unwrap();
        let mesh = pkg.join("meshes").join("foot.obj");
        std::fs::write(&mesh, "v 0 0 0\nv 1 0 0\nv 0 1 -0.5\nf 1 2 3\n").unwrap();
        // Above the URDF's folder.
        let src = MeshSource { urdf_dir: Some(urdf_dir.clone()), package_dirs: vec![] };
        assert_eq!(resolve_mesh("package://my_pkg/meshes/foot.obj", &src).unwrap(), mesh);
        // Explicit: the package itself or its parent.
        for d in [pkg.clone(), root.join("share")] {
            let src = MeshSource { urdf_dir: None, package_dirs: vec![d] };
            assert_eq!(resolve_mesh("package://my_pkg/meshes/foot.obj", &src).unwrap(), mesh);
        }
        // Relative to the URDF, and file://.
        let rel = MeshSource { urdf_dir: Some(pkg.join("robots")), package_dirs: vec![] };
        assert_eq!(resolve_mesh("../meshes/foot.obj", &rel).unwrap(), pkg.join("robots").join("../meshes/foot.obj"));
        let url = format!("file://{}", mesh.display());
        assert_eq!(resolve_mesh(&url, &MeshSource::default()).unwrap(), mesh);
        let e = resolve_mesh("package://other/x.stl", &src).unwrap_err();
        assert!(e.to_string().contains("package 'other' not found"), "{e}");
        // The vertices come back scaled and placed.
        let s = Shape::Mesh { filename: "package://my_pkg/meshes/foot.obj".into(), scale: Vector3::new(2.0, 2.0, 2.0) };
        let pts = s.points(&Isometry3::translation(0.0, 0.0, 1.0), &Isometry3::identity(), &src).unwrap();
        assert_eq!(pts.len(), 3);
        assert!((pts[2].z - 0.0).abs() < 1e-6 && (pts[1].x - 2.0).abs() < 1e-6);
        let _ = std::fs::remove_dir_all(&root);
    }

    #[test]
    fn collada_y_up_meshes_are_turned_z_up() {
        let dae = |up: &str| {
            format!(
                r##"<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1"><asset><unit meter="1"/><up_axis>{up}</up_axis></asset>
<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 2 0</float_array><technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices><triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles></mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes><scene><instance_visual_scene url="#s"/></scene></COLLADA>"##
            )
        };
        let dir = std::env::temp_dir().join(format!("footplan-dae-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for (up, top) in [("Z_UP", 0.0), ("Y_UP", 2.0)] {
            let f = dir.join(format!("{up}.dae"));
            std::fs::write(&f, dae(up)).unwrap();
            let v = load_vertices(&f).unwrap();
            let zmax = v.iter().map(|p| p[2]).fold(f32::MIN, f32::max);
            assert!((f64::from(zmax) - top).abs() < 1e-6, "{up}: {v:?}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn primitive_points_outline_their_lowest_face() {
        let tf = Isometry3::translation(0.0, 0.0, 0.5);
        let src = MeshSource::default();
        let cyl = Shape::Cylinder { radius: 0.1, length: 0.2 }.points(&tf, &Isometry3::identity(), &src).unwrap();
        let low: Vec<_> = cyl.iter().filter(|p| p.z < 0.4 + 1e-9).collect();
        assert_eq!(low.len(), 64);
        let sph = Shape::Sphere { radius: 0.05 }.points(&tf, &Isometry3::identity(), &src).unwrap();
        assert!((sph[0].z - 0.45).abs() < 1e-12);
        let bx = Shape::Box { size: Vector3::new(0.2, 0.1, 0.04) }.points(&tf, &Isometry3::identity(), &src).unwrap();
        assert_eq!(bx.iter().filter(|p| (p.z - 0.48).abs() < 1e-12).count(), 4);
    }
}
