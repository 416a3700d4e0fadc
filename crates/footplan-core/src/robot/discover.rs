//! What the URDF tree says about walking, found from its shape rather than its names: the two
//! legs (the chains from the base that end lowest at q = 0), each foot's sole (the lowest face
//! of its collision geometry) and the upper-body links that give the arm band.

use nalgebra::Point3;

use super::error::RobotError;
use super::model::KinematicModel;
use super::shapes::{MeshSource, Shape};

/// Chain ends within this fraction of the robot's height above the lowest one count as legs.
const LEG_BAND: f64 = 0.1;
/// Points within this height (m) of a foot's lowest point form its sole.
const SOLE_TOL: f64 = 1e-3;

/// Movable-joint children: the links that begin a rigid body.
fn body_links(model: &KinematicModel, link: usize) -> Vec<usize> {
    // The link plus every descendant reached through fixed joints only.
    let mut out = vec![link];
    let mut k = 0;
    while k < out.len() {
        let l = out[k];
        for j in model.joints() {
            if j.parent == l && !j.kind.is_movable() {
                out.push(j.child);
            }
        }
        k += 1;
    }
    out
}

/// The two foot links (higher root y first): the ends of the two lowest chains from the base, grouped by
/// the first movable joint of their path (so a gripper's two fingers are one chain).
pub(crate) fn find_feet(model: &KinematicModel) -> Result<[usize; 2], RobotError> {
    let t0 = model.fk_unchecked(&vec![0.0; model.dof()]);
    let n = model.links().len();
    // Which links have a movable joint somewhere below them.
    let mut movable_below = vec![false; n];
    for j in model.joints() {
        if j.kind.is_movable() {
            let mut l = j.parent;
            loop {
                if movable_below[l] {
                    break;
                }
                movable_below[l] = true;
                match model.links()[l].parent_joint {
                    Some(pj) => l = model.joints()[pj].parent,
                    None => break,
                }
            }
        }
    }
    let ends: Vec<usize> = (0..n)
        .filter(|&l| {
            model.links()[l].parent_joint.is_some_and(|j| model.joints()[j].kind.is_movable()) && !movable_below[l]
        })
        .collect();
    let low = |l: usize| body_links(model, l).iter().map(|&b| t0[b].translation.vector.z).fold(f64::INFINITY, f64::min);
    let zs: Vec<f64> = ends.iter().map(|&e| low(e)).collect();
    let (lo, zmax) = t0.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
        (a.min(t.translation.vector.z), b.max(t.translation.vector.z))
    });
    let zmin = zs.iter().copied().fold(f64::INFINITY, f64::min);
    let band = LEG_BAND * (zmax - lo).max(1e-9);
    // Group the low ends by the first movable joint on their path from the base.
    let mut groups: Vec<(usize, usize, f64)> = Vec::new(); // (first joint, end, z)
    for (&e, &z) in ends.iter().zip(&zs) {
        if z > zmin + band {
            continue;
        }
        let first = model.chain_to(e).into_iter().find(|&j| model.joints()[j].kind.is_movable()).unwrap_or(usize::MAX);
        match groups.iter_mut().find(|g| g.0 == first) {
            Some(g) if z < g.2 => *g = (first, e, z),
            Some(_) => {}
            None => groups.push((first, e, z)),
        }
    }
    if groups.len() != 2 {
        let names: Vec<&str> = groups.iter().map(|g| model.links()[g.1].name.as_str()).collect();
        return Err(RobotError::NotBiped { count: groups.len(), chains: names.join(", ") });
    }
    // Ordered by root y; the loader reorders them by the robot's own left (heading.rs).
    let (a, b) = (groups[0].1, groups[1].1);
    Ok(if t0[a].translation.vector.y >= t0[b].translation.vector.y { [a, b] } else { [b, a] })
}

/// The sole of a foot found from its geometry at q = 0: centre in the **foot link** frame (on
/// the lowest point's height), length along root x and width along root y.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FoundSole {
    pub centre: Point3<f64>,
    pub length: f64,
    pub width: f64,
}

/// Surface points of one shape: (link, shape index in that link, points in the root frame).
type ShapePoints = (usize, usize, Vec<Point3<f64>>);

/// The lowest face of the foot's collision geometry (visual geometry when it has none): the
/// bounding rectangle of the surface points within 1 mm of the lowest one. When that face is
/// the bottom of one root-aligned box on the foot link, it is taken from the box exactly.
pub(crate) fn find_sole(model: &KinematicModel, foot: usize, src: &MeshSource) -> Result<FoundSole, RobotError> {
    let t0 = model.fk_unchecked(&vec![0.0; model.dof()]);
    let bodies = body_links(model, foot);
    // Points per shape, remembering the shape so a lone box can be read exactly.
    let gather = |visual: bool| -> Result<Vec<ShapePoints>, RobotError> {
        let mut out = Vec::new();
        for &b in &bodies {
            let link = &model.links()[b];
            let shapes = if visual { &link.visuals } else { &link.shapes };
            for (k, (p, s)) in shapes.iter().enumerate() {
                out.push((b, k, s.points(&t0[b], p, src)?));
            }
        }
        Ok(out)
    };
    let mut sets = gather(false)?;
    let mut visual = false;
    if sets.iter().all(|s| s.2.is_empty()) {
        sets = gather(true)?;
        visual = true;
    }
    let name = &model.links()[foot].name;
    let zlow = sets.iter().flat_map(|s| s.2.iter()).map(|p| p.z).fold(f64::INFINITY, f64::min);
    if !zlow.is_finite() {
        return Err(RobotError::Feet {
            message: format!(
                "foot link '{name}' (and the frames fixed to it) has no collision or visual geometry; give the sole in a sidecar"
            ),
        });
    }
    let touching: Vec<&ShapePoints> = sets.iter().filter(|s| s.2.iter().any(|p| p.z <= zlow + SOLE_TOL)).collect();
    if let [(b, k, _)] = touching.as_slice() {
        let link = &model.links()[*b];
        let (p, s) = if visual { &link.visuals[*k] } else { &link.shapes[*k] };
        if *b == foot
            && let Shape::Box { size } = s
            && (t0[foot] * p).rotation.angle() < 1e-12
        {
            return Ok(FoundSole { centre: p * Point3::new(0.0, 0.0, -size.z / 2.0), length: size.x, width: size.y });
        }
    }
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for p in touching.iter().flat_map(|s| s.2.iter()).filter(|p| p.z <= zlow + SOLE_TOL) {
        x0 = x0.min(p.x);
        x1 = x1.max(p.x);
        y0 = y0.min(p.y);
        y1 = y1.max(p.y);
    }
    let centre = t0[foot].inverse() * Point3::new((x0 + x1) / 2.0, (y0 + y1) / 2.0, zlow);
    Ok(FoundSole { centre, length: x1 - x0, width: y1 - y0 })
}

/// Upper-body links for the arm band: every link on a path from the base to a chain end
/// that is not a leg, except the base and the links of the legs.
pub(crate) fn upper_body_links(model: &KinematicModel, feet: &[usize; 2]) -> Vec<usize> {
    let n = model.links().len();
    let mut leg = vec![false; n];
    for &f in feet {
        for j in model.chain_to(f) {
            leg[model.joints()[j].child] = true;
        }
        for b in body_links(model, f) {
            leg[b] = true;
        }
    }
    let root = model.root();
    (0..n).filter(|&l| l != root && !leg[l] && !model.links()[l].shapes.is_empty()).collect()
}
