//! Integration tests of the scene module: the JSON format, every rejection rule, geometry of
//! (non-convex) obstacles, classification, validation against a robot, and property tests.

use footplan::geometry::{Foot, Pose2, sole_corners};
use footplan::robot::WalkingParams;
use footplan::scene::{Goal, Obstacle, ObstacleType, Scene, SceneError};
use nalgebra::{Point2, Vector2};
use proptest::prelude::*;

const SQUARE: &str = "[[1.0, 0.2], [1.3, 0.2], [1.3, 0.5], [1.0, 0.5]]";

/// A scene with the given obstacle list (JSON text inside the brackets).
fn with_obstacles(list: &str) -> String {
    format!(r#"{{"start": {{"x": 0.0, "y": 0.0}}, "goal": {{"x": 4.0, "y": 2.5}}, "obstacles": [{list}]}}"#)
}

/// A scene with one obstacle whose corners and height are given.
fn one(id: &str, corners: &str, height: &str) -> String {
    with_obstacles(&format!(r#"{{{id}"corners": {corners}, "height": {height}}}"#))
}

fn err(text: &str) -> String {
    match Scene::from_json(text) {
        Ok(s) => panic!("accepted invalid scene {text}: {s:?}"),
        Err(e) => {
            let m = e.to_string();
            assert!(!m.contains('\n') && !m.contains('\r'), "multi-line message: {m:?}");
            m
        }
    }
}

fn assert_names(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} does not contain {p:?}");
    }
}

// ---------------------------------------------------------------------------------------
// Acceptance and the example from the format description.

#[test]
fn documented_example_parses() {
    let s = Scene::from_json(
        r#"{
          "name": "optional label",
          "start": {"x": 0.0, "y": 0.0, "theta": 0.0},
          "goal":  {"x": 4.0, "y": 2.5},
          "obstacles": [
            {"id": 1, "corners": [[1.0, 0.2], [1.3, 0.2], [1.3, 0.5], [1.0, 0.5]], "height": 0.08}
          ]
        }"#,
    )
    .unwrap();
    assert_eq!(s.name.as_deref(), Some("optional label"));
    assert_eq!(s.start, Pose2::new(0.0, 0.0, 0.0));
    assert_eq!(s.goal, Goal::new(4.0, 2.5, None));
    assert_eq!(s.obstacles.len(), 1);
    assert_eq!(s.obstacle(1).unwrap().height, 0.08);
    s.validate_for(&WalkingParams::example()).unwrap();
}

#[test]
fn optional_fields_default() {
    let s = Scene::from_json(&with_obstacles("")).unwrap();
    assert!(s.name.is_none());
    assert_eq!(s.start.theta, 0.0);
    assert!(s.goal.theta.is_none());
    assert!(s.obstacles.is_empty());
}

#[test]
fn start_equal_to_goal_is_allowed() {
    let s = Scene::from_json(
        r#"{"start": {"x": 1, "y": 1, "theta": 0.5}, "goal": {"x": 1, "y": 1, "theta": 0.5}, "obstacles": []}"#,
    )
    .unwrap();
    s.validate_for(&WalkingParams::example()).unwrap();
}

#[test]
fn utf8_bom_is_tolerated() {
    assert!(Scene::from_json(&format!("\u{feff}{}", with_obstacles(""))).is_ok());
}

// ---------------------------------------------------------------------------------------
// Every rejection rule; messages name the field and the obstacle's id (or index).

#[test]
fn rejects_wrong_corner_count() {
    let three = "[[1.0, 0.2], [1.3, 0.2], [1.3, 0.5]]";
    assert_eq!(
        err(&one(r#""id": 7, "#, three, "0.1")),
        "invalid scene: obstacles[0] (id 7).corners: expected 4 corners, got 3"
    );
    let five = "[[1.0, 0.2], [1.3, 0.2], [1.3, 0.5], [1.0, 0.5], [0.9, 0.3]]";
    assert_names(&err(&one(r#""id": 7, "#, five, "0.1")), &["id 7", "corners", "got 5"]);
    assert_names(&err(&one("", "[]", "0.1")), &["obstacles[0]", "corners", "got 0"]);
    assert_names(&err(&one(r#""id": 7, "#, "{}", "0.1")), &["id 7", "corners", "expected an array"]);
    // A corner that is not a pair.
    let bad_pair = "[[1.0, 0.2, 0.0], [1.3, 0.2], [1.3, 0.5], [1.0, 0.5]]";
    assert_names(&err(&one(r#""id": 7, "#, bad_pair, "0.1")), &["id 7", "corners[0]", "[x, y]"]);
    let bad_coord = r#"[[1.0, 0.2], [1.3, "0.2"], [1.3, 0.5], [1.0, 0.5]]"#;
    assert_names(&err(&one(r#""id": 7, "#, bad_coord, "0.1")), &["id 7", "corners[1][1]", "expected a number"]);
}

#[test]
fn rejects_self_intersecting_outline() {
    let bowtie = "[[0, 0], [1, 1], [1, 0], [0, 1]]";
    assert_names(&err(&one(r#""id": 4, "#, bowtie, "0.1")), &["id 4", "corners", "self-intersecting"]);
    let bowtie2 = "[[0, 0], [1, 0], [0, 1], [1, 1]]";
    assert_names(&err(&one("", bowtie2, "0.1")), &["obstacles[0]", "corners", "self-intersecting"]);
    // Fourth corner on the first edge: the outline touches itself.
    let touching = "[[0, 0], [2, 0], [2, 2], [1, 0]]";
    assert_names(&err(&one(r#""id": 4, "#, touching, "0.1")), &["id 4", "corners"]);
}

#[test]
fn rejects_degenerate_outline() {
    let repeated = "[[0, 0], [1, 0], [1, 0], [0, 1]]";
    assert_names(&err(&one(r#""id": 3, "#, repeated, "0.1")), &["id 3", "corners", "coincide"]);
    let all_same = "[[1, 1], [1, 1], [1, 1], [1, 1]]";
    assert_names(&err(&one(r#""id": 3, "#, all_same, "0.1")), &["id 3", "corners", "degenerate"]);
    let line = "[[0, 0], [1, 0], [2, 0], [3, 0]]";
    assert_names(&err(&one(r#""id": 3, "#, line, "0.1")), &["id 3", "corners", "degenerate"]);
    let flat_corner = "[[0, 0], [1, 0], [2, 0], [0, 1]]";
    assert_names(&err(&one(r#""id": 3, "#, flat_corner, "0.1")), &["id 3", "corners", "collinear"]);
    let folded = "[[0, 0], [2, 0], [1, 0], [0, 1]]";
    assert_names(&err(&one(r#""id": 3, "#, folded, "0.1")), &["id 3", "corners", "degenerate"]);
}

#[test]
fn rejects_absurd_and_non_finite_numbers() {
    let far = "[[0, 0], [1, 0], [1, 1], [0, 2000000]]";
    assert_names(&err(&one(r#""id": 2, "#, far, "0.1")), &["id 2", "corners[3][1]", "absurdly large"]);
    assert_names(&err(&one(r#""id": 2, "#, SQUARE, "1000.5")), &["id 2", "height", "absurdly large"]);
    assert!(Scene::from_json(&one(r#""id": 2, "#, SQUARE, "1000")).is_ok());
    // JSON has no NaN or infinity; an overflowing literal is a JSON error.
    assert_names(&err(&one(r#""id": 2, "#, SQUARE, "1e400")), &["invalid scene JSON", "out of range"]);
    assert_names(&err(&one(r#""id": 2, "#, SQUARE, "NaN")), &["invalid scene JSON"]);
    assert_names(
        &err(r#"{"start": {"x": 1e7, "y": 0}, "goal": {"x": 4, "y": 2}, "obstacles": []}"#),
        &["start.x", "absurdly large"],
    );
    // The value in scientific notation, the limit still in view (1e308 in full is 309 digits).
    assert_names(
        &err(r#"{"start": {"x": 1e308, "y": 0}, "goal": {"x": 4, "y": 2}, "obstacles": []}"#),
        &["start.x: absurdly large value 1e308 (limit |value| <= 1e6)"],
    );
    assert_names(
        &err(r#"{"start": {"x": 0, "y": 0, "theta": -1e9}, "goal": {"x": 4, "y": 2}, "obstacles": []}"#),
        &["start.theta", "absurdly large"],
    );
    assert_names(
        &err(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 4, "y": 2, "theta": 2e6}, "obstacles": []}"#),
        &["goal.theta", "absurdly large"],
    );
}

#[test]
fn rejects_non_positive_height() {
    assert_names(&err(&one(r#""id": 5, "#, SQUARE, "0")), &["id 5", "height", "> 0"]);
    assert_names(&err(&one(r#""id": 5, "#, SQUARE, "-0.1")), &["id 5", "height", "> 0"]);
    assert_names(&err(&one(r#""id": 5, "#, SQUARE, "-0.0")), &["id 5", "height"]);
    assert_names(&err(&one("", SQUARE, "\"tall\"")), &["obstacles[0]", "height", "expected a number"]);
}

#[test]
fn rejects_duplicate_ids() {
    let a = format!(r#"{{"id": 7, "corners": {SQUARE}, "height": 0.1}}"#);
    let b = r#"{"id": 7, "corners": [[2, 2], [3, 2], [3, 3], [2, 3]], "height": 0.1}"#;
    let m = err(&with_obstacles(&format!("{a}, {b}")));
    assert_eq!(m, "invalid scene: obstacles[1] (id 7).id: duplicate obstacle id 7 (already used by obstacles[0])");
    let e = Scene::from_json(&with_obstacles(&format!("{a}, {b}"))).unwrap_err();
    assert!(matches!(e, SceneError::DuplicateId { id: 7, .. }));
}

#[test]
fn rejects_bad_ids() {
    for (id, what) in [
        ("0", "number 0"),
        ("-3", "number -3"),
        ("1.5", "number 1.5"),
        ("2.0", "number 2.0"),
        ("\"1\"", "a string"),
        ("null", "null"),
    ] {
        let m = err(&one(&format!(r#""id": {id}, "#), SQUARE, "0.1"));
        assert_names(&m, &["obstacles[0].id", "positive integer", what]);
    }
    let m = err(&one(r#""id": 4294967296, "#, SQUARE, "0.1"));
    assert_names(&m, &["obstacles[0].id", "4294967296"]);
    assert!(Scene::from_json(&one(r#""id": 4294967295, "#, SQUARE, "0.1")).is_ok());
}

#[test]
fn rejects_unknown_fields_everywhere() {
    let m = err(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 4, "y": 2}, "obstacles": [], "nmae": "x"}"#);
    assert_names(&m, &["\"nmae\"", "unknown field"]);
    let m = err(r#"{"start": {"x": 0, "y": 0, "heading": 1}, "goal": {"x": 4, "y": 2}, "obstacles": []}"#);
    assert_names(&m, &["start.\"heading\"", "unknown field"]);
    let m = err(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 4, "y": 2, "z": 0}, "obstacles": []}"#);
    assert_names(&m, &["goal.\"z\"", "unknown field"]);
    let m = err(&with_obstacles(&format!(r#"{{"id": 9, "corners": {SQUARE}, "heigth": 0.1}}"#)));
    assert_names(&m, &["obstacles[0] (id 9).\"heigth\"", "unknown field"]);
    let m = err(&with_obstacles(&format!(r#"{{"corners": {SQUARE}, "height": 0.1, "colour": "red"}}"#)));
    assert_names(&m, &["obstacles[0].\"colour\"", "unknown field"]);
}

#[test]
fn rejects_wrong_types() {
    assert_names(
        &err(r#"{"start": [0, 0], "goal": {"x": 4, "y": 2}, "obstacles": []}"#),
        &["start", "expected an object"],
    );
    assert_names(
        &err(r#"{"start": {"x": 0, "y": true}, "goal": {"x": 4, "y": 2}, "obstacles": []}"#),
        &["start.y", "expected a number"],
    );
    assert_names(
        &err(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": null, "y": 2}, "obstacles": []}"#),
        &["goal.x", "got null"],
    );
    assert_names(
        &err(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 4, "y": 2}, "obstacles": {}}"#),
        &["obstacles", "expected an array"],
    );
    assert_names(
        &err(r#"{"name": 3, "start": {"x": 0, "y": 0}, "goal": {"x": 4, "y": 2}, "obstacles": []}"#),
        &["name", "expected a string"],
    );
    assert_names(&err(&with_obstacles("[1, 2]")), &["obstacles[0]", "expected an object"]);
    assert_names(&err("42"), &["scene", "expected an object"]);
    assert_names(&err("null"), &["scene", "expected an object"]);
}

#[test]
fn rejects_malformed_json() {
    let full = with_obstacles(&format!(r#"{{"id": 1, "corners": {SQUARE}, "height": 0.1}}"#));
    for cut in [1, 10, full.len() / 2, full.len() - 1] {
        assert_names(&err(&full[..cut]), &["invalid scene JSON"]);
    }
    assert_names(&err("{\"start\": {\"x\": 0,, \"y\": 0}}"), &["invalid scene JSON"]);
    assert_names(&err(&format!("{full} trailing")), &["invalid scene JSON"]);
    assert_names(&err("{'start': 1}"), &["invalid scene JSON"]);
}

#[test]
fn rejects_empty_text() {
    for t in ["", " ", "\n\t \r\n"] {
        assert_eq!(err(t), "invalid scene JSON: the scene text is empty");
        assert!(matches!(Scene::from_json(t), Err(SceneError::Empty)));
    }
}

#[test]
fn rejects_missing_required_fields() {
    assert_names(&err(r#"{"goal": {"x": 4, "y": 2}, "obstacles": []}"#), &["start", "missing"]);
    assert_names(&err(r#"{"start": {"x": 0, "y": 0}, "obstacles": []}"#), &["goal", "missing"]);
    assert_names(&err(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 4, "y": 2}}"#), &["obstacles", "missing"]);
    assert_names(&err(r#"{"start": {"y": 0}, "goal": {"x": 4, "y": 2}, "obstacles": []}"#), &["start.x", "missing"]);
    assert_names(&err(r#"{"start": {"x": 0, "y": 0}, "goal": {"x": 4}, "obstacles": []}"#), &["goal.y", "missing"]);
    assert_names(&err(&with_obstacles(r#"{"id": 6, "height": 0.1}"#)), &["obstacles[0] (id 6).corners", "missing"]);
    assert_names(
        &err(&with_obstacles(&format!(r#"{{"id": 6, "corners": {SQUARE}}}"#))),
        &["obstacles[0] (id 6).height", "missing"],
    );
}

#[test]
fn later_obstacle_is_named_by_index_and_id() {
    let ok = format!(r#"{{"corners": {SQUARE}, "height": 0.1}}"#);
    let bad = r#"{"id": 12, "corners": [[0, 0], [1, 1], [1, 0], [0, 1]], "height": 0.1}"#;
    let m = err(&with_obstacles(&format!("{ok}, {ok}, {bad}")));
    assert_names(&m, &["obstacles[2] (id 12).corners", "self-intersecting"]);
}

#[test]
fn huge_and_deep_inputs_do_not_panic() {
    let many_corners = format!("[{}]", vec!["[0, 0]"; 100_000].join(","));
    assert_names(&err(&one(r#""id": 1, "#, &many_corners, "0.1")), &["id 1", "got 100000"]);
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    assert_names(&err(&deep), &["invalid scene JSON"]);
    let deep_obj = format!(r#"{{"start": {}0{}}}"#, "{\"x\":".repeat(10_000), "}".repeat(10_000));
    assert_names(&err(&deep_obj), &["invalid scene JSON"]);
    // Many valid obstacles are fine.
    let list: Vec<String> = (0..5_000)
        .map(|i| {
            let x = 10.0 + i as f64;
            format!(r#"{{"corners": [[{x}, 10], [{}, 10], [{}, 10.5], [{x}, 10.5]], "height": 0.2}}"#, x + 0.5, x + 0.5)
        })
        .collect();
    let s = Scene::from_json(&with_obstacles(&list.join(","))).unwrap();
    assert_eq!(s.obstacles.len(), 5_000);
    assert_eq!(s.obstacles[4_999].id, 5_000);
}

// ---------------------------------------------------------------------------------------
// Ids, winding, round trip, load.

#[test]
fn ids_assigned_in_file_order_skipping_explicit_ones() {
    let sq = |x: i32| format!(r#"[[{x}, 5], [{}, 5], [{}, 6], [{x}, 6]]"#, x + 1, x + 1);
    let list = [
        format!(r#"{{"corners": {}, "height": 1}}"#, sq(0)),
        format!(r#"{{"id": 2, "corners": {}, "height": 1}}"#, sq(2)),
        format!(r#"{{"corners": {}, "height": 1}}"#, sq(4)),
        format!(r#"{{"corners": {}, "height": 1}}"#, sq(6)),
        format!(r#"{{"id": 1, "corners": {}, "height": 1}}"#, sq(8)),
        format!(r#"{{"id": 10, "corners": {}, "height": 1}}"#, sq(10)),
    ];
    let s = Scene::from_json(&with_obstacles(&list.join(","))).unwrap();
    let ids: Vec<u32> = s.obstacles.iter().map(|o| o.id).collect();
    assert_eq!(ids, vec![3, 2, 4, 5, 1, 10]);
}

#[test]
fn winding_is_normalised_to_counter_clockwise() {
    let cw = "[[1.0, 0.2], [1.0, 0.5], [1.3, 0.5], [1.3, 0.2]]";
    let s = Scene::from_json(&one("", cw, "0.1")).unwrap();
    let o = &s.obstacles[0];
    assert!(o.signed_area() > 0.0);
    assert_eq!(o.corners[0], Point2::new(1.0, 0.2));
    assert_eq!(o.corners[1], Point2::new(1.3, 0.2));
    assert_eq!(o.corners[3], Point2::new(1.0, 0.5));
    // Counter-clockwise input is kept as given.
    let s = Scene::from_json(&one("", SQUARE, "0.1")).unwrap();
    assert_eq!(s.obstacles[0].corners[2], Point2::new(1.3, 0.5));
    // A clockwise non-convex outline too.
    let dart_cw = "[[0, 0], [0.5, 1], [0, 2], [2, 1]]";
    let s = Scene::from_json(&one("", dart_cw, "0.1")).unwrap();
    assert!(s.obstacles[0].signed_area() > 0.0);
    assert!(!s.obstacles[0].is_convex());
}

#[test]
fn round_trip_preserves_everything() {
    let text = r#"{"name": "line\nbreak \"quoted\" ünïcode", "start": {"x": 0.1, "y": -0.7, "theta": 2.5},
      "goal": {"x": 123456.789, "y": 1e-7, "theta": -3.1},
      "obstacles": [{"corners": [[0, 0], [0.5, 1], [0, 2], [2, 1]], "height": 0.1},
                    {"id": 8, "corners": [[5, 5], [6, 5], [6, 6], [5, 6]], "height": 999.5}]}"#;
    let s = Scene::from_json(text).unwrap();
    let back = Scene::from_json(&s.to_json()).unwrap();
    assert_eq!(back, s);
    assert!(s.to_json().contains("\"id\": 1"));
    // Serde impls use the same format.
    let via_serde: Scene = serde_json::from_str(&serde_json::to_string(&s).unwrap()).unwrap();
    assert_eq!(via_serde, s);
    assert!(serde_json::from_str::<Scene>("{}").unwrap_err().to_string().contains("start"));
}

#[test]
fn load_reads_files_and_names_the_path() {
    let dir = std::env::temp_dir().join(format!("footplan-scene-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("s.json");
    std::fs::write(&path, with_obstacles("")).unwrap();
    assert!(Scene::load(&path).is_ok());
    let missing = dir.join("missing.json");
    let m = Scene::load(&missing).unwrap_err().to_string();
    assert_names(&m, &["cannot read scene file", &missing.display().to_string()]);
    std::fs::write(&path, [0xff_u8, 0xfe, 0x00]).unwrap();
    assert!(Scene::load(&path).unwrap_err().to_string().contains("s.json"));
    std::fs::remove_dir_all(&dir).unwrap();
}

// ---------------------------------------------------------------------------------------
// Geometry: non-convex quads, classification thresholds.

fn dart() -> Obstacle {
    // Arrow-head pointing +x with its notch at (0.5, 1).
    Obstacle::new(1, [[0.0, 0.0], [2.0, 1.0], [0.0, 2.0], [0.5, 1.0]], 0.1).unwrap()
}

#[test]
fn non_convex_contains() {
    let d = dart();
    assert!(!d.is_convex());
    assert!(d.contains_point(&Point2::new(1.0, 1.0)));
    assert!(d.contains_point(&Point2::new(0.3, 0.3)));
    assert!(d.contains_point(&Point2::new(0.3, 1.7)));
    assert!(!d.contains_point(&Point2::new(0.3, 1.0))); // in the notch, inside the hull
    assert!(!d.contains_point(&Point2::new(0.1, 1.0)));
    assert!(!d.contains_point(&Point2::new(2.1, 1.0)));
    assert!(d.contains_point(&Point2::new(2.0, 1.0))); // corners are on the boundary
}

#[test]
fn non_convex_overlap() {
    let d = dart();
    let sole = |x: f64, y: f64, t: f64| sole_corners(&Pose2::new(x, y, t), 0.2, 0.1);
    assert!(!d.overlaps_polygon(&sole(0.2, 1.0, 0.0))); // inside the notch
    assert!(d.overlaps_polygon(&sole(0.4, 1.0, 0.0))); // reaches past the notch tip
    assert!(d.overlaps_polygon(&sole(1.0, 1.0, 0.7)));
    assert!(!d.overlaps_polygon(&sole(3.0, 1.0, 0.0)));
    // Touching along an edge is not an overlap.
    let sq = Obstacle::new(2, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.1).unwrap();
    assert!(!sq.overlaps_polygon(&sole(1.1, 0.5, 0.0)));
    assert!(sq.overlaps_polygon(&sole(1.09, 0.5, 0.0)));
}

#[test]
fn extents_centroid_aabb_edges() {
    let d = dart();
    assert_eq!(d.extent_along(&Vector2::new(1.0, 0.0)), (0.0, 2.0));
    assert_eq!(d.extent_along(&Vector2::new(0.0, -1.0)), (-2.0, 0.0));
    let (lo, hi) = d.aabb();
    assert_eq!((lo, hi), (Point2::new(0.0, 0.0), Point2::new(2.0, 2.0)));
    let c = d.centroid();
    assert!((c.y - 1.0).abs() < 1e-12 && c.x > 0.5 && c.x < 1.0);
    let e = d.edges();
    for i in 0..4 {
        assert_eq!(e[i].1, e[(i + 1) % 4].0);
    }
}

#[test]
fn classification_thresholds() {
    let p = WalkingParams::example();
    let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let ty = |h: f64| Obstacle::new(1, sq, h).unwrap().classify(&p);
    let below = |v: f64| v - v * 1e-9;
    let above = |v: f64| v + v * 1e-9;
    assert_eq!(ty(0.001), ObstacleType::StepOver);
    assert_eq!(ty(below(p.step_over_height)), ObstacleType::StepOver);
    assert_eq!(ty(p.step_over_height), ObstacleType::StepOver);
    assert_eq!(ty(above(p.step_over_height)), ObstacleType::Low);
    assert_eq!(ty(below(p.arm_height)), ObstacleType::Low);
    assert_eq!(ty(p.arm_height), ObstacleType::Tall);
    assert_eq!(ty(above(p.arm_height)), ObstacleType::Tall);
    assert_eq!(ty(500.0), ObstacleType::Tall);
    assert_eq!(
        [ObstacleType::StepOver, ObstacleType::Low, ObstacleType::Tall].map(|t| (t.number(), t.name())),
        [(1, "step_over"), (2, "low"), (3, "tall")]
    );
    // The thresholds come from the parameters, not from constants.
    let mut q = p;
    q.step_over_height = 0.2;
    q.enhanced_swing_height = 0.25;
    q.arm_height = 0.3;
    assert_eq!(Obstacle::new(1, sq, 0.15).unwrap().classify(&q), ObstacleType::StepOver);
    assert_eq!(Obstacle::new(1, sq, 0.3).unwrap().classify(&q), ObstacleType::Tall);
    // Type 1 also needs the enhanced swing to lift the foot above it (strictly, as the
    // legality rule passes over only what lies below the lift).
    q.enhanced_swing_height = 0.15;
    assert_eq!(Obstacle::new(1, sq, 0.149).unwrap().classify(&q), ObstacleType::StepOver);
    assert_eq!(Obstacle::new(1, sq, 0.15).unwrap().classify(&q), ObstacleType::Low);
}

// ---------------------------------------------------------------------------------------
// Validation against the robot.

fn scene(start: (f64, f64, f64), goal: Goal, obstacles: Vec<Obstacle>) -> Scene {
    Scene::new(None, Pose2::new(start.0, start.1, start.2), goal, obstacles).unwrap()
}

fn rect(id: u32, x0: f64, y0: f64, x1: f64, y1: f64) -> Obstacle {
    Obstacle::new(id, [[x0, y0], [x1, y0], [x1, y1], [x0, y1]], 0.3).unwrap()
}

#[test]
fn start_stance_soles() {
    let p = WalkingParams::example();
    let s = scene((1.0, 2.0, 0.0), Goal::new(3.0, 2.0, None), vec![]);
    let (l, r) = s.start_stance(&p);
    assert_eq!((l.x, r.x), (1.0, 1.0));
    assert!((l.y - (2.0 + p.stance_width / 2.0)).abs() < 1e-12);
    assert!((r.y - (2.0 - p.stance_width / 2.0)).abs() < 1e-12);
    assert_eq!((l.theta, r.theta), (0.0, 0.0));
}

#[test]
fn start_overlap_is_rejected_naming_the_obstacle() {
    let p = WalkingParams::example();
    let goal = Goal::new(3.0, 0.0, None);
    // Under the left sole only (left sole spans y 0.03..0.13).
    let s = scene((0.0, 0.0, 0.0), goal, vec![rect(1, 5.0, 5.0, 6.0, 6.0), rect(6, -0.05, 0.1, 0.05, 0.2)]);
    let e = s.validate_for(&p).unwrap_err();
    assert_eq!(e.to_string(), "start: the left sole of the start stance overlaps obstacle 6");
    // Under the right sole only.
    let s = scene((0.0, 0.0, 0.0), goal, vec![rect(3, -0.05, -0.2, 0.05, -0.1)]);
    assert_eq!(
        s.validate_for(&p).unwrap_err(),
        SceneError::StanceOverlap { stance: "start", foot: Foot::Right, obstacle: 3 }
    );
    // Between the feet: fine.
    let s = scene((0.0, 0.0, 0.0), goal, vec![rect(3, -0.05, -0.02, 0.05, 0.02)]);
    s.validate_for(&p).unwrap();
    // Rotated start: facing +y, the soles are left/right along x.
    let s = scene((0.0, 0.0, std::f64::consts::FRAC_PI_2), goal, vec![rect(3, -0.02, -0.05, 0.02, 0.05)]);
    s.validate_for(&p).unwrap();
    let s = scene((0.0, 0.0, std::f64::consts::FRAC_PI_2), goal, vec![rect(3, -0.1, -0.02, -0.07, 0.02)]);
    assert_names(&s.validate_for(&p).unwrap_err().to_string(), &["start", "left sole", "obstacle 3"]);
}

#[test]
fn goal_overlap_with_theta() {
    let p = WalkingParams::example();
    let post = rect(4, 2.98, -0.12, 3.02, -0.04);
    let s = scene((0.0, 0.0, 0.0), Goal::new(3.0, 0.0, Some(0.0)), vec![post]);
    assert_eq!(
        s.validate_for(&p).unwrap_err().to_string(),
        "goal: the right sole of the goal stance overlaps obstacle 4"
    );
    let s = scene((0.0, 0.0, 0.0), Goal::new(3.0, 0.0, Some(std::f64::consts::FRAC_PI_2)), vec![post]);
    s.validate_for(&p).unwrap();
}

#[test]
fn goal_without_theta_rejected_only_when_every_heading_overlaps() {
    let p = WalkingParams::example();
    let post = rect(4, 2.98, -0.12, 3.02, -0.04);
    scene((0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), vec![post]).validate_for(&p).unwrap();
    // Two posts that together cover every heading.
    let ring = vec![rect(2, 2.9, -0.3, 3.1, -0.03), rect(9, 2.9, 0.03, 3.1, 0.3)];
    let s = scene((0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), ring);
    let e = s.validate_for(&p).unwrap_err();
    assert_eq!(e, SceneError::GoalBlocked { headings: 32, obstacles: vec![2, 9] });
    assert_eq!(
        e.to_string(),
        "goal: the goal stance overlaps an obstacle at every one of 32 headings (obstacles 2, 9)"
    );
}

#[test]
fn invalid_walking_params_are_reported() {
    let mut p = WalkingParams::example();
    p.stance_width = 0.05;
    let s = scene((0.0, 0.0, 0.0), Goal::new(3.0, 0.0, None), vec![]);
    assert!(s.validate_for(&p).unwrap_err().to_string().contains("stance_width"));
}

#[test]
fn scene_new_checks() {
    let g = Goal::new(3.0, 0.0, None);
    let a = rect(1, 1.0, 1.0, 2.0, 2.0);
    let e = Scene::new(None, Pose2::default(), g, vec![a, rect(2, 3.0, 3.0, 4.0, 4.0), a]).unwrap_err();
    assert_eq!(e.to_string(), "invalid scene: obstacles[2].id: duplicate obstacle id 1 (already used by obstacles[0])");
    let e = Scene::new(None, Pose2::default(), Goal::new(f64::INFINITY, 0.0, None), vec![]).unwrap_err();
    assert_names(&e.to_string(), &["goal.x", "finite"]);
    let e = Scene::new(None, Pose2::default(), Goal::new(0.0, 0.0, Some(f64::NAN)), vec![]).unwrap_err();
    assert_names(&e.to_string(), &["goal.theta"]);
    let mut zero = a;
    zero.id = 0;
    let e = Scene::new(None, Pose2::default(), g, vec![zero]).unwrap_err();
    assert_names(&e.to_string(), &["obstacles[0]", "id", "positive"]);
    let mut tall = a;
    tall.height = 2000.0;
    let e = Scene::new(None, Pose2::default(), g, vec![tall]).unwrap_err();
    assert_names(&e.to_string(), &["obstacles[0] (id 1).height", "absurdly large"]);
}

// ---------------------------------------------------------------------------------------
// Property tests.

const VALID: &str = r#"{"name": "demo", "start": {"x": 0.0, "y": 0.0, "theta": 0.0}, "goal": {"x": 4.0, "y": 2.5, "theta": 1.0},
  "obstacles": [{"id": 1, "corners": [[1.0, 0.2], [1.3, 0.2], [1.3, 0.5], [1.0, 0.5]], "height": 0.08},
                {"corners": [[2, 0], [2.5, 1], [2, 2], [2.2, 1]], "height": 0.4}]}"#;

fn check_result(text: &str) {
    match Scene::from_json(text) {
        Ok(s) => {
            // Whatever is accepted satisfies the invariants and round-trips.
            let again = Scene::new(s.name.clone(), s.start, s.goal, s.obstacles.clone()).unwrap();
            assert_eq!(again, s);
            assert!(s.obstacles.iter().all(|o| o.signed_area() > 0.0 && o.id > 0));
            assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
            let _ = s.validate_for(&WalkingParams::example());
        }
        Err(e) => {
            let m = e.to_string();
            assert!(!m.contains('\n') && !m.contains('\r'), "{m:?}");
        }
    }
}

fn json_value() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::Value;
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<i64>().prop_map(Value::from),
        (-1e7f64..1e7).prop_map(Value::from),
        prop_oneof![Just(0.0), Just(-1.0), Just(1e-300), Just(1e300)].prop_map(|f: f64| Value::from(f)),
        "[a-z]{0,6}".prop_map(Value::String),
        prop_oneof![Just("id"), Just("corners"), Just("height"), Just("x"), Just("theta")]
            .prop_map(|s| Value::String(s.into())),
    ];
    leaf.prop_recursive(4, 32, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(serde_json::Value::Array),
            prop::collection::vec(
                (
                    prop_oneof![
                        Just("id".to_string()),
                        Just("corners".to_string()),
                        Just("height".to_string()),
                        Just("x".to_string()),
                        Just("y".to_string()),
                        "[a-z]{1,4}"
                    ],
                    inner
                ),
                0..5
            )
            .prop_map(|kv| serde_json::Value::Object(kv.into_iter().collect())),
        ]
    })
}

/// Replaces the node reached by following `path` (indices taken modulo the child count).
fn replace_node(v: &mut serde_json::Value, path: &[usize], new: serde_json::Value) {
    let Some((&k, rest)) = path.split_first() else {
        *v = new;
        return;
    };
    match v {
        serde_json::Value::Array(a) if !a.is_empty() => {
            let n = a.len();
            replace_node(&mut a[k % n], rest, new)
        }
        serde_json::Value::Object(m) if !m.is_empty() => {
            let n = m.len();
            if let Some((_, child)) = m.iter_mut().nth(k % n) {
                replace_node(child, rest, new)
            }
        }
        _ => *v = new,
    }
}

/// Four points in some boundary order that makes a valid outline, if any of the three
/// cyclic orders does.
fn quad_from(pts: [[f64; 2]; 4]) -> Option<Obstacle> {
    let [a, b, c, d] = pts;
    [[a, b, c, d], [a, b, d, c], [a, c, b, d]].into_iter().find_map(|q| Obstacle::new(1, q, 0.2).ok())
}

fn point() -> impl Strategy<Value = [f64; 2]> {
    (-1.0f64..1.0, -1.0f64..1.0).prop_map(|(x, y)| [x, y])
}

fn obstacle_strategy() -> impl Strategy<Value = Obstacle> {
    let random_quad = prop::array::uniform4(point()).prop_filter_map("no simple order", quad_from);
    let rectangle =
        (-1.0f64..1.0, -1.0f64..1.0, -4.0f64..4.0, 0.01f64..1.0, 0.01f64..1.0).prop_map(|(x, y, t, l, w)| {
            let c = sole_corners(&Pose2::new(x, y, t), l, w).map(|p| [p.x, p.y]);
            Obstacle::new(1, c, 0.2).unwrap()
        });
    prop_oneof![random_quad, rectangle]
}

/// Independent crossing-number point-in-polygon test.
fn crossing_inside(poly: &[Point2<f64>; 4], p: &Point2<f64>) -> bool {
    let mut inside = false;
    for i in 0..4 {
        let (a, b) = (poly[i], poly[(i + 1) % 4]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

fn dist_to_segment(p: &Point2<f64>, a: &Point2<f64>, b: &Point2<f64>) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

/// Area of `subject` (any simple polygon) clipped by the convex counter-clockwise `clip`
/// (Sutherland–Hodgman).
fn clipped_area(subject: &[Point2<f64>], clip: &[Point2<f64>]) -> f64 {
    let mut out: Vec<Point2<f64>> = subject.to_vec();
    for i in 0..clip.len() {
        let (a, b) = (clip[i], clip[(i + 1) % clip.len()]);
        let side = |p: &Point2<f64>| (b - a).perp(&(p - a));
        let input = std::mem::take(&mut out);
        for j in 0..input.len() {
            let (p, q) = (input[j], input[(j + 1) % input.len()]);
            let (sp, sq) = (side(&p), side(&q));
            if sp >= 0.0 {
                out.push(p);
            }
            if (sp >= 0.0) != (sq >= 0.0) {
                let t = sp / (sp - sq);
                out.push(p + (q - p) * t);
            }
        }
        if out.is_empty() {
            return 0.0;
        }
    }
    let mut s = 0.0;
    for i in 0..out.len() {
        s += out[i].coords.perp(&out[(i + 1) % out.len()].coords);
    }
    (s / 2.0).abs()
}

fn scene_strategy() -> impl Strategy<Value = Scene> {
    let coord = prop_oneof![-1e6f64..1e6, -10.0f64..10.0];
    (
        prop::option::of(any::<String>()),
        (coord.clone(), coord.clone(), -1e6f64..1e6),
        (coord.clone(), coord, prop::option::of(-7.0f64..7.0)),
        prop::collection::vec(
            (obstacle_strategy(), -100.0f64..100.0, -100.0f64..100.0, 1e-6f64..1e3, any::<bool>()),
            0..6,
        ),
    )
        .prop_map(|(name, (sx, sy, st), (gx, gy, gt), obs)| {
            let obstacles = obs
                .into_iter()
                .enumerate()
                .map(|(i, (o, dx, dy, h, flip))| {
                    let mut c = o.corners.map(|p| [p.x + dx, p.y + dy]);
                    if flip {
                        c.reverse();
                    }
                    Obstacle::new(3 * i as u32 + 1, c, h)
                })
                .collect::<Result<Vec<_>, _>>();
            Scene::new(name, Pose2::new(sx, sy, st), Goal::new(gx, gy, gt), obstacles.unwrap_or_default()).unwrap()
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]

    #[test]
    fn arbitrary_strings_never_panic(s in any::<String>()) {
        check_result(&s);
    }

    #[test]
    fn json_looking_strings_never_panic(s in r#"[\[\]{}",:0-9a-z .e\-]{0,80}"#) {
        check_result(&s);
    }

    #[test]
    fn text_mutations_of_valid_scene_never_panic(at in 0usize..1000, len in 0usize..20, insert in r#"[\[\]{}",:0-9.e\-a-z ]{0,6}"#) {
        let at = at % VALID.len();
        let end = (at + len).min(VALID.len());
        let text = format!("{}{}{}", &VALID[..at], insert, &VALID[end..]);
        check_result(&text);
    }

    #[test]
    fn structural_mutations_of_valid_scene_never_panic(path in prop::collection::vec(any::<usize>(), 0..5), new in json_value()) {
        let mut v: serde_json::Value = serde_json::from_str(VALID).unwrap();
        replace_node(&mut v, &path, new);
        check_result(&v.to_string());
    }

    #[test]
    fn random_valid_scenes_round_trip(s in scene_strategy()) {
        let text = s.to_json();
        let back = Scene::from_json(&text);
        prop_assert_eq!(back.as_ref().ok(), Some(&s), "{:?}", back);
    }

    #[test]
    fn contains_point_agrees_with_crossing_number(o in obstacle_strategy(), p in point()) {
        let p = Point2::new(p[0], p[1]);
        let near = o.edges().iter().any(|(a, b)| dist_to_segment(&p, a, b) < 1e-9);
        prop_assume!(!near);
        prop_assert_eq!(o.contains_point(&p), crossing_inside(&o.corners, &p));
    }

    #[test]
    fn overlap_agrees_with_sampling(o in obstacle_strategy(), x in -1.2f64..1.2, y in -1.2f64..1.2, t in -4.0f64..4.0,
                                     l in 0.02f64..0.8, w in 0.02f64..0.8) {
        let pose = Pose2::new(x, y, t);
        let sole = sole_corners(&pose, l, w);
        let got = o.overlaps_polygon(&sole);
        // Sample the sole's interior on a grid; a sample inside the obstacle proves overlap.
        const N: usize = 40;
        let mut hit = false;
        for i in 0..N {
            for j in 0..N {
                let u = ((i as f64 + 0.5) / N as f64 - 0.5) * l;
                let v = ((j as f64 + 0.5) / N as f64 - 0.5) * w;
                let q = pose.position() + pose.forward() * u + pose.left() * v;
                if crossing_inside(&o.corners, &q) {
                    hit = true;
                }
            }
        }
        if hit {
            prop_assert!(got, "a sample lies in both but overlaps_polygon is false");
        }
        let area = clipped_area(&o.corners, &sole);
        if got {
            prop_assert!(area > 1e-12, "overlap reported with clipped area {}", area);
        } else {
            prop_assert!(area < 1e-9, "no overlap reported but clipped area {}", area);
        }
        // A grid this fine always finds an overlap of a sizeable area.
        if area > 0.05 * l * w {
            prop_assert!(hit);
        }
    }
}

#[test]
fn format_document_example_is_valid() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/scene-format.md")).unwrap();
    let start = doc.find("```json\n").unwrap() + "```json\n".len();
    let end = start + doc[start..].find("```").unwrap();
    let s = Scene::from_json(&doc[start..end]).unwrap();
    assert_eq!(s.obstacles.iter().map(|o| o.id).collect::<Vec<_>>(), vec![1, 2, 7]);
    assert!(!s.obstacles[1].is_convex());
    assert_eq!(s.obstacles[2].corners[1], Point2::new(3.5, 0.0)); // clockwise input reversed
    let p = WalkingParams::example();
    let types: Vec<u8> = s.obstacles.iter().map(|o| o.classify(&p).number()).collect();
    assert_eq!(types, vec![1, 2, 3]);
    s.validate_for(&p).unwrap();
}

/// Issue 12, finding 6: `footplan plan /dev/zero` grew past 3 GB. The read stops at the limit.
#[test]
fn scene_from_dev_zero_fails_fast_at_the_input_limit() {
    let started = std::time::Instant::now();
    let e = Scene::load_with_limit("/dev/zero", 1 << 20).unwrap_err();
    assert!(e.to_string().contains("1048576-byte input limit"), "{e}");
    assert!(e.to_string().starts_with("cannot read scene file /dev/zero: "), "{e}");
    assert!(started.elapsed() < std::time::Duration::from_secs(2));
    // The default limit applies to `load` too.
    let e = Scene::load("/dev/zero").unwrap_err();
    assert!(e.to_string().contains("input limit"), "{e}");
}
