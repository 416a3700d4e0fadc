//! The scene file format: a hand-written walk over `serde_json::Value` so that every error
//! names its field path (`obstacles[3] (id 7).corners[1][0]`), and the writer.

use std::collections::{HashMap, HashSet};

use nalgebra::Point2;
use serde::Serialize;
use serde_json::{Map, Value};

use super::obstacle::{check_coordinate, check_height, check_outline};
use super::{Goal, Obstacle, Scene, SceneError, StartFeet, one_line};
use crate::geometry::{Foot, Pose2};

const SCENE_FIELDS: &[&str] = &["name", "start", "goal", "obstacles"];
const POSE_FIELDS: &[&str] = &["x", "y", "theta"];
const FEET_FIELDS: &[&str] = &["left", "right", "first_swing"];
const OBSTACLE_FIELDS: &[&str] = &["id", "corners", "height"];

pub(super) fn parse(text: &str) -> Result<Scene, SceneError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(SceneError::Empty);
    }
    let v: Value = super::parse::parse_json(text).map_err(|e| SceneError::Json(one_line(&e)))?;
    from_value(&v)
}

/// A short description of a JSON value's type, for "expected X, got Y" messages.
fn kind(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("boolean {b}"),
        Value::Number(n) => format!("number {n}"),
        Value::String(_) => "a string".into(),
        Value::Array(a) => format!("an array of {} elements", a.len()),
        Value::Object(_) => "an object".into(),
    }
}

fn object<'a>(v: &'a Value, path: &str, allowed: &[&str]) -> Result<&'a Map<String, Value>, SceneError> {
    let Value::Object(m) = v else {
        return Err(SceneError::invalid(path, format!("expected an object, got {}", kind(v))));
    };
    if let Some(k) = m.keys().find(|k| !allowed.contains(&k.as_str())) {
        let shown: String = k.chars().take(40).collect();
        let sep = if path.is_empty() { "" } else { "." };
        return Err(SceneError::invalid(
            format!("{path}{sep}{shown:?}"),
            format!("unknown field (expected one of: {})", allowed.join(", ")),
        ));
    }
    Ok(m)
}

fn join(path: &str, field: &str) -> String {
    if path.is_empty() { field.to_string() } else { format!("{path}.{field}") }
}

fn required<'a>(m: &'a Map<String, Value>, path: &str, field: &str) -> Result<&'a Value, SceneError> {
    m.get(field).ok_or_else(|| SceneError::invalid(join(path, field), "missing required field"))
}

fn number(v: &Value, path: &str) -> Result<f64, SceneError> {
    match v {
        Value::Number(n) => match n.as_f64() {
            Some(x) => Ok(x),
            None => Err(SceneError::invalid(path, format!("unrepresentable number {n}"))),
        },
        other => Err(SceneError::invalid(path, format!("expected a number, got {}", kind(other)))),
    }
}

fn coordinate(v: &Value, path: &str) -> Result<f64, SceneError> {
    let x = number(v, path)?;
    check_coordinate(x).map_err(|m| SceneError::invalid(path, m))
}

fn pose_fields(v: &Value, path: &str) -> Result<(f64, f64, Option<f64>), SceneError> {
    let m = object(v, path, POSE_FIELDS)?;
    let x = coordinate(required(m, path, "x")?, &join(path, "x"))?;
    let y = coordinate(required(m, path, "y")?, &join(path, "y"))?;
    // `null` (Python's None through json.dumps) says "no heading", as leaving it out does.
    let theta = match m.get("theta") {
        Some(Value::Null) | None => None,
        Some(t) => Some(coordinate(t, &join(path, "theta"))?),
    };
    Ok((x, y, theta))
}

/// The start: a body pose `{x, y, theta}`, or the feet `{left: pose, right: pose,
/// first_swing: "left" | "right"}` (each pose needs its `theta`).
fn start_fields(v: &Value) -> Result<(Pose2, Option<StartFeet>), SceneError> {
    let feet_form = v.as_object().is_some_and(|m| FEET_FIELDS.iter().any(|k| m.contains_key(*k)));
    if !feet_form {
        let (x, y, theta) = pose_fields(v, "start")?;
        return Ok((Pose2::new(x, y, theta.unwrap_or(0.0)), None));
    }
    let m = object(v, "start", FEET_FIELDS)?;
    let sole = |foot: &str| -> Result<Pose2, SceneError> {
        let path = format!("start.{foot}");
        let (x, y, theta) = pose_fields(required(m, "start", foot)?, &path)?;
        let theta = theta.ok_or_else(|| SceneError::invalid(join(&path, "theta"), "missing required field"))?;
        Ok(Pose2::new(x, y, theta))
    };
    let (left, right) = (sole("left")?, sole("right")?);
    let first_swing = match m.get("first_swing") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) if s == "left" => Some(Foot::Left),
        Some(Value::String(s)) if s == "right" => Some(Foot::Right),
        Some(other) => {
            return Err(SceneError::invalid(
                "start.first_swing",
                format!("expected \"left\" or \"right\", got {}", kind(other)),
            ));
        }
    };
    let feet = StartFeet::new(left, right, first_swing)?;
    Ok((feet.body(), Some(feet)))
}

fn obstacle_id(v: &Value, path: &str) -> Result<u32, SceneError> {
    let bad = || SceneError::invalid(path, format!("must be a positive integer, got {}", kind(v)));
    let Value::Number(n) = v else { return Err(bad()) };
    match n.as_u64() {
        Some(0) | None => Err(bad()),
        Some(k) => u32::try_from(k)
            .map_err(|_| SceneError::invalid(path, format!("id {k} exceeds the largest allowed id {}", u32::MAX))),
    }
}

/// One obstacle as read, before id assignment.
struct Parsed {
    id: Option<u32>,
    corners: [Point2<f64>; 4],
    height: f64,
}

fn obstacle(v: &Value, index: usize) -> Result<Parsed, SceneError> {
    let base = format!("obstacles[{index}]");
    // The id first, so that every later message can name it.
    let id = match v.as_object().and_then(|m| m.get("id")) {
        Some(idv) => Some(obstacle_id(idv, &format!("{base}.id"))?),
        None => None,
    };
    let label = match id {
        Some(id) => format!("{base} (id {id})"),
        None => base,
    };
    let m = object(v, &label, OBSTACLE_FIELDS)?;
    let cpath = format!("{label}.corners");
    let cv = required(m, &label, "corners")?;
    let Value::Array(list) = cv else {
        return Err(SceneError::invalid(&cpath, format!("expected an array of 4 corners, got {}", kind(cv))));
    };
    if list.len() != 4 {
        return Err(SceneError::invalid(&cpath, format!("expected 4 corners, got {}", list.len())));
    }
    let mut corners = [Point2::origin(); 4];
    for (i, c) in list.iter().enumerate() {
        let p = format!("{cpath}[{i}]");
        let xy = match c {
            Value::Array(xy) if xy.len() == 2 => xy,
            other => return Err(SceneError::invalid(&p, format!("expected a corner [x, y], got {}", kind(other)))),
        };
        corners[i] = Point2::new(coordinate(&xy[0], &format!("{p}[0]"))?, coordinate(&xy[1], &format!("{p}[1]"))?);
    }
    let corners = check_outline(&corners).map_err(|msg| SceneError::invalid(&cpath, msg))?;
    let hpath = format!("{label}.height");
    let height = number(required(m, &label, "height")?, &hpath)?;
    let height = check_height(height).map_err(|msg| SceneError::invalid(&hpath, msg))?;
    Ok(Parsed { id, corners, height })
}

pub(super) fn from_value(v: &Value) -> Result<Scene, SceneError> {
    let m = object(v, "", SCENE_FIELDS).map_err(|e| match e {
        SceneError::Invalid { path, message } if path.is_empty() => {
            SceneError::Invalid { path: "scene".into(), message }
        }
        other => other,
    })?;
    let name = match m.get("name") {
        None => None,
        Some(Value::String(s)) => Some(s.clone()),
        Some(other) => return Err(SceneError::invalid("name", format!("expected a string, got {}", kind(other)))),
    };
    let (start, feet) = start_fields(required(m, "", "start")?)?;
    let (gx, gy, gt) = pose_fields(required(m, "", "goal")?, "goal")?;
    let ov = required(m, "", "obstacles")?;
    let Value::Array(list) = ov else {
        return Err(SceneError::invalid("obstacles", format!("expected an array, got {}", kind(ov))));
    };
    let mut parsed = Vec::with_capacity(list.len());
    let mut first_with: HashMap<u32, usize> = HashMap::new();
    for (i, o) in list.iter().enumerate() {
        let p = obstacle(o, i)?;
        if let Some(id) = p.id
            && let Some(first) = first_with.insert(id, i)
        {
            return Err(SceneError::DuplicateId {
                id,
                first: format!("obstacles[{first}]"),
                second: format!("obstacles[{i}] (id {id})"),
            });
        }
        parsed.push(p);
    }
    let taken: HashSet<u32> = first_with.keys().copied().collect();
    let mut next: u32 = 1;
    let mut obstacles = Vec::with_capacity(parsed.len());
    for (i, p) in parsed.into_iter().enumerate() {
        let id = match p.id {
            Some(id) => id,
            None => {
                while taken.contains(&next) {
                    next = next.checked_add(1).ok_or_else(|| {
                        SceneError::invalid(format!("obstacles[{i}].id"), "no unused id left to assign")
                    })?;
                }
                let id = next;
                next = next.saturating_add(1);
                id
            }
        };
        obstacles.push(Obstacle { id, corners: p.corners, height: p.height });
    }
    Ok(Scene { name, start, feet, goal: Goal::new(gx, gy, gt), obstacles })
}

#[derive(Serialize)]
pub(super) struct FilePose {
    x: f64,
    y: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    theta: Option<f64>,
}

#[derive(Serialize)]
pub(super) struct FileObstacle {
    id: u32,
    corners: [[f64; 2]; 4],
    height: f64,
}

/// The start feet, for writing.
#[derive(Serialize)]
pub(super) struct FileFeet {
    left: FilePose,
    right: FilePose,
    #[serde(skip_serializing_if = "Option::is_none")]
    first_swing: Option<&'static str>,
}

/// Either form of the start.
#[derive(Serialize)]
#[serde(untagged)]
pub(super) enum FileStart {
    Pose(FilePose),
    Feet(FileFeet),
}

/// The file shape, for writing.
#[derive(Serialize)]
pub(super) struct FileScene {
    #[serde(skip_serializing_if = "Option::is_none")]
    name: Option<String>,
    start: FileStart,
    goal: FilePose,
    obstacles: Vec<FileObstacle>,
}

impl From<&Goal> for FilePose {
    fn from(g: &Goal) -> FilePose {
        FilePose { x: g.x, y: g.y, theta: g.theta }
    }
}

impl From<&Obstacle> for FileObstacle {
    fn from(o: &Obstacle) -> FileObstacle {
        FileObstacle { id: o.id, corners: o.corners.map(|c| [c.x, c.y]), height: o.height }
    }
}

impl From<&Scene> for FileScene {
    fn from(s: &Scene) -> FileScene {
        FileScene {
            name: s.name.clone(),
            start: match &s.feet {
                None => FileStart::Pose(FilePose { x: s.start.x, y: s.start.y, theta: Some(s.start.theta) }),
                Some(f) => FileStart::Feet(FileFeet {
                    left: FilePose { x: f.left.x, y: f.left.y, theta: Some(f.left.theta) },
                    right: FilePose { x: f.right.x, y: f.right.y, theta: Some(f.right.theta) },
                    first_swing: f.first_swing.map(Foot::name),
                }),
            },
            goal: FilePose::from(&s.goal),
            obstacles: s.obstacles.iter().map(FileObstacle::from).collect(),
        }
    }
}

/// The shortest decimal that parses back to exactly `x` (the reader parses numbers with
/// correct rounding, so this round-trips bit for bit); `null` for non-finite values.
fn number_text(x: f64) -> String {
    if x.is_finite() { format!("{x:?}") } else { "null".to_string() }
}

fn pose_text(x: f64, y: f64, theta: Option<f64>) -> String {
    match theta {
        Some(t) => format!(r#"{{"x": {}, "y": {}, "theta": {}}}"#, number_text(x), number_text(y), number_text(t)),
        None => format!(r#"{{"x": {}, "y": {}}}"#, number_text(x), number_text(y)),
    }
}

pub(super) fn write(s: &Scene) -> String {
    let mut out = String::from("{\n");
    if let Some(name) = &s.name {
        // Serialising a string cannot fail.
        let quoted = serde_json::to_string(name).unwrap_or_else(|_| "\"\"".to_string());
        out.push_str(&format!("  \"name\": {quoted},\n"));
    }
    match &s.feet {
        None => out.push_str(&format!("  \"start\": {},\n", pose_text(s.start.x, s.start.y, Some(s.start.theta)))),
        Some(f) => {
            let first = f.first_swing.map_or(String::new(), |foot| format!(", \"first_swing\": \"{}\"", foot.name()));
            out.push_str(&format!(
                "  \"start\": {{\"left\": {}, \"right\": {}{first}}},\n",
                pose_text(f.left.x, f.left.y, Some(f.left.theta)),
                pose_text(f.right.x, f.right.y, Some(f.right.theta))
            ));
        }
    }
    out.push_str(&format!("  \"goal\": {},\n", pose_text(s.goal.x, s.goal.y, s.goal.theta)));
    if s.obstacles.is_empty() {
        out.push_str("  \"obstacles\": []\n}\n");
        return out;
    }
    out.push_str("  \"obstacles\": [\n");
    for (i, o) in s.obstacles.iter().enumerate() {
        let corners: Vec<String> =
            o.corners.iter().map(|c| format!("[{}, {}]", number_text(c.x), number_text(c.y))).collect();
        let sep = if i + 1 == s.obstacles.len() { "" } else { "," };
        out.push_str(&format!(
            "    {{\"id\": {}, \"corners\": [{}], \"height\": {}}}{sep}\n",
            o.id,
            corners.join(", "),
            number_text(o.height)
        ));
    }
    out.push_str("  ]\n}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const OK: &str = r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0}, "obstacles": []}"#;

    #[test]
    fn minimal_scene_parses() {
        let s = parse(OK).unwrap();
        assert_eq!(s.start, Pose2::new(0.0, 0.0, 0.0));
        assert!(s.obstacles.is_empty() && s.name.is_none() && s.goal.theta.is_none());
    }

    #[test]
    fn a_null_heading_is_no_heading() {
        let s = parse(
            r#"{"start": {"x": 0, "y": 0, "theta": null}, "goal": {"x": 3, "y": 0, "theta": null}, "obstacles": []}"#,
        )
        .unwrap();
        assert_eq!((s.start.theta, s.goal.theta), (0.0, None));
        let e = parse(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0, "theta": "n"}, "obstacles": []}"#)
            .unwrap_err();
        assert_eq!(e.to_string(), "invalid scene: goal.theta: expected a number, got a string");
    }

    #[test]
    fn paths_in_messages() {
        let e = parse(r#"{"start": {"x": 0, "y": "a"}, "goal": {"x": 3, "y": 0}, "obstacles": []}"#).unwrap_err();
        assert_eq!(e.to_string(), "invalid scene: start.y: expected a number, got a string");
        let e = parse(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0}}"#).unwrap_err();
        assert_eq!(e.to_string(), "invalid scene: obstacles: missing required field");
        let e = parse(r#"[1]"#).unwrap_err();
        assert_eq!(e.to_string(), "invalid scene: scene: expected an object, got an array of 1 elements");
        let e = parse(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0}, "obstacles": [], "nmae": "x"}"#)
            .unwrap_err();
        assert!(e.to_string().contains("\"nmae\": unknown field"), "{e}");
    }

    #[test]
    fn unknown_field_with_newline_stays_one_line() {
        let e =
            parse("{\"start\": {\"x\": 0, \"y\": 0, \"a\\nb\": 1}, \"goal\": {\"x\": 3, \"y\": 0}, \"obstacles\": []}")
                .unwrap_err();
        assert!(!e.to_string().contains('\n'), "{e}");
        assert!(e.to_string().contains("start."), "{e}");
    }

    #[test]
    fn ids_assigned_around_explicit_ones() {
        let sq = |x: f64| format!(r#"[[{x},5],[{},5],[{},6],[{x},6]]"#, x + 0.5, x + 0.5);
        let text = format!(
            r#"{{"start": {{"x": 0, "y": 0}}, "goal": {{"x": 3, "y": 0}}, "obstacles": [
              {{"corners": {}, "height": 1}}, {{"id": 1, "corners": {}, "height": 1}},
              {{"corners": {}, "height": 1}}, {{"id": 3, "corners": {}, "height": 1}},
              {{"corners": {}, "height": 1}}]}}"#,
            sq(0.0),
            sq(1.0),
            sq(2.0),
            sq(3.0),
            sq(4.0)
        );
        let ids: Vec<u32> = parse(&text).unwrap().obstacles.iter().map(|o| o.id).collect();
        assert_eq!(ids, vec![2, 1, 4, 3, 5]);
    }

    #[test]
    fn number_text_parses_back_exactly() {
        for x in [
            0.0,
            -0.0,
            1.0,
            0.1,
            1e-7,
            123456.789,
            0.9088565756040213,
            0.30000000000000004,
            41.682617194948804,
            1e-300,
            -5e-324,
            999999.9999999999,
        ] {
            let t = number_text(x);
            assert_eq!(
                super::super::parse::parse_json(&t).unwrap().as_f64().unwrap().to_bits(),
                x.to_bits(),
                "{x} -> {t}"
            );
        }
        assert_eq!(number_text(f64::NAN), "null");
    }

    #[test]
    fn writer_round_trips() {
        let s = parse(
            r#"{"name": "n", "start": {"x": 0.1, "y": -0.3, "theta": 3}, "goal": {"x": 3, "y": 0, "theta": -1e-300},
            "obstacles": [{"corners": [[1,0],[1,1],[2,1],[2,0]], "height": 0.25}]}"#,
        )
        .unwrap();
        assert_eq!(parse(&write(&s)).unwrap(), s);
    }
}
