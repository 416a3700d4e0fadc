//! Guards on robot-file input before any parser sees it: reads bounded in size, and a cheap,
//! non-recursive scan of the XML structure (nesting depth, one root element). urdf-rs parses
//! with a recursive descent, so deep nesting must be refused here, not inside it.

use std::path::Path;

use super::error::RobotError;

/// Default largest robot file (URDF, sidecar or collision mesh) read, in bytes: the crate's
/// one input limit, [`crate::input::DEFAULT_MAX_INPUT_BYTES`] (64 MiB). The example-robot-data
/// URDFs are below 200 kB and their collision meshes below 10 MB.
///
/// ```
/// assert_eq!(footplan_core::robot::DEFAULT_MAX_FILE_BYTES, 64 << 20);
/// ```
pub const DEFAULT_MAX_FILE_BYTES: u64 = crate::input::DEFAULT_MAX_INPUT_BYTES;

/// Environment variable that overrides [`DEFAULT_MAX_FILE_BYTES`] (a byte count): the crate's
/// one, [`crate::input::MAX_INPUT_BYTES_ENV`].
///
/// ```
/// assert_eq!(footplan_core::robot::MAX_FILE_BYTES_ENV, "FOOTPLAN_MAX_INPUT_BYTES");
/// ```
pub const MAX_FILE_BYTES_ENV: &str = crate::input::MAX_INPUT_BYTES_ENV;

/// Deepest element nesting accepted in URDF text. Real URDFs nest fewer than 10 levels
/// (robot, link, collision, geometry, mesh; gazebo plugins a few more).
///
/// ```
/// assert!(footplan_core::robot::MAX_XML_DEPTH >= 64);
/// ```
pub const MAX_XML_DEPTH: usize = 256;

/// The file-size limit in force: [`crate::input::max_input_bytes`].
///
/// ```
/// assert!(footplan_core::robot::max_file_bytes() > 0);
/// ```
pub fn max_file_bytes() -> u64 {
    crate::input::max_input_bytes()
}

fn read_error(e: crate::input::ReadError) -> RobotError {
    RobotError::Io { path: e.path().to_string(), message: e.reason() }
}

/// Reads at most `limit` bytes of a file; a longer file (or an endless one such as
/// `/dev/zero`) is an error after reading `limit + 1` bytes, never more.
pub(crate) fn read_bytes_limited(path: &Path, limit: u64) -> Result<Vec<u8>, RobotError> {
    crate::input::read_bytes(path, limit).map_err(read_error)
}

/// [`read_bytes_limited`] for a UTF-8 text file.
pub(crate) fn read_text_limited(path: &Path, limit: u64) -> Result<String, RobotError> {
    crate::input::read_text(path, limit).map_err(read_error)
}

/// Scans XML text once, without recursion, and refuses what the parser below must never see:
/// nesting deeper than `max_depth` and any element after the root element has closed. Markup
/// it cannot follow (an unterminated tag or comment) is left for the parser to report.
///
/// ```
/// use footplan_core::robot::check_xml_structure;
/// assert!(check_xml_structure("<robot name='r'><link name='a'/></robot>", 8).is_ok());
/// assert!(check_xml_structure("<robot/><robot/>", 8).is_err());
/// assert!(check_xml_structure(&"<a>".repeat(20), 8).is_err());
/// ```
pub fn check_xml_structure(text: &str, max_depth: usize) -> Result<(), RobotError> {
    let b = text.as_bytes();
    let mut i = 0usize;
    let mut depth = 0usize;
    let mut root: Option<String> = None;
    let mut root_closed = false;
    let find = |from: usize, pat: &[u8]| -> Option<usize> {
        b.get(from..)?.windows(pat.len()).position(|w| w == pat).map(|p| from + p)
    };
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            match find(i + 4, b"-->") {
                Some(e) => i = e + 3,
                None => return Ok(()),
            }
            continue;
        }
        if rest.starts_with(b"<![CDATA[") {
            match find(i + 9, b"]]>") {
                Some(e) => i = e + 3,
                None => return Ok(()),
            }
            continue;
        }
        if rest.starts_with(b"<?") {
            match find(i + 2, b"?>") {
                Some(e) => i = e + 2,
                None => return Ok(()),
            }
            continue;
        }
        if rest.starts_with(b"<!") {
            // DOCTYPE, possibly with an internal subset in brackets.
            let mut j = i + 2;
            let mut brackets = 0usize;
            while j < b.len() && !(b[j] == b'>' && brackets == 0) {
                match b[j] {
                    b'[' => brackets += 1,
                    b']' => brackets = brackets.saturating_sub(1),
                    _ => {}
                }
                j += 1;
            }
            i = j + 1;
            continue;
        }
        // A start, end or empty-element tag: find its '>' outside quoted attribute values.
        let mut j = i + 1;
        let mut quote = 0u8;
        while j < b.len() {
            let c = b[j];
            if quote != 0 {
                if c == quote {
                    quote = 0;
                }
            } else if c == b'"' || c == b'\'' {
                quote = c;
            } else if c == b'>' {
                break;
            }
            j += 1;
        }
        if j >= b.len() {
            return Ok(());
        }
        let tag = &b[i + 1..j];
        let closing = tag.first() == Some(&b'/');
        let empty = tag.last() == Some(&b'/');
        let name_of = |t: &[u8]| -> String {
            let t = if t.first() == Some(&b'/') { &t[1..] } else { t };
            let end = t.iter().position(|c| c.is_ascii_whitespace() || *c == b'/').unwrap_or(t.len());
            String::from_utf8_lossy(&t[..end.min(64)]).into_owned()
        };
        if closing {
            depth = depth.saturating_sub(1);
            if depth == 0 && root.is_some() {
                root_closed = true;
            }
        } else {
            if root_closed {
                let first = root.as_deref().unwrap_or("?");
                return Err(RobotError::Xml {
                    message: format!("a second root element <{}> after </{first}>", name_of(tag)),
                });
            }
            if root.is_none() {
                root = Some(name_of(tag));
            }
            if !empty {
                depth += 1;
                if depth > max_depth {
                    return Err(RobotError::Xml { message: format!("elements nested deeper than {max_depth} levels") });
                }
            } else if depth == 0 {
                root_closed = true;
            }
        }
        i = j + 1;
    }
    Ok(())
}

/// Rewrites the few valid URDF constructs urdf-rs 0.10 rejects, so it reads what Pinocchio
/// reads: a `<texture/>` without `filename` (iCub's materials) is dropped, as textures play
/// no part in kinematics. Text without such a construct is returned unchanged.
///
/// ```
/// let t = footplan_core::robot::patch_for_urdf_rs("<material name='m'><texture /></material>");
/// assert_eq!(t, "<material name='m'></material>");
/// ```
pub fn patch_for_urdf_rs(text: &str) -> std::borrow::Cow<'_, str> {
    if !text.contains("<texture") {
        return std::borrow::Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find("<texture") {
        out.push_str(&rest[..at]);
        let tail = &rest[at..];
        let Some(end) = tail.find('>') else {
            out.push_str(tail);
            return std::borrow::Cow::Owned(out);
        };
        let tag = &tail[..=end];
        let boundary = tail[8..].chars().next().is_some_and(|c| c.is_whitespace() || c == '/' || c == '>');
        if !boundary || tag.contains("filename") {
            out.push_str(tag);
            rest = &tail[end + 1..];
            continue;
        }
        rest = &tail[end + 1..];
        if !tag.ends_with("/>") {
            // <texture ...></texture>: drop the closing tag too when it follows.
            if let Some(close) = rest.find("</texture>")
                && rest[..close].trim().is_empty()
            {
                rest = &rest[close + "</texture>".len()..];
            }
        }
    }
    out.push_str(rest);
    std::borrow::Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_limit_is_exact_and_linear() {
        let ok = format!("{}{}", "<a>".repeat(8), "</a>".repeat(8));
        assert!(check_xml_structure(&ok, 8).is_ok());
        let deep = format!("{}{}", "<a>".repeat(9), "</a>".repeat(9));
        assert!(check_xml_structure(&deep, 8).is_err());
        // Self-closing elements, comments, CDATA and quoted '>' do not count as nesting.
        let tricky = "<?xml version='1.0'?><!DOCTYPE r [<!ENTITY x 'y'>]><r a='>'><!-- <b> --><![CDATA[<c>]]><d/></r>";
        assert!(check_xml_structure(tricky, 1).is_ok());
        // A million levels are refused at once, without recursion.
        let huge = "<a>".repeat(1_000_000);
        assert!(check_xml_structure(&huge, MAX_XML_DEPTH).is_err());
    }

    #[test]
    fn a_second_root_is_refused_with_both_names() {
        let e = check_xml_structure("<robot name='a'></robot>\n<robot name='b'/>", 8).unwrap_err();
        assert!(e.to_string().contains("second root element <robot> after </robot>"), "{e}");
        assert!(check_xml_structure("<robot/>  <!-- trailing comment -->\n", 8).is_ok());
    }

    #[test]
    fn textures_without_filename_are_dropped_and_others_kept() {
        assert_eq!(patch_for_urdf_rs("<a><texture /><b/></a>"), "<a><b/></a>");
        assert_eq!(patch_for_urdf_rs("<a><texture></texture></a>"), "<a></a>");
        assert_eq!(patch_for_urdf_rs("<texture filename='t.png'/>"), "<texture filename='t.png'/>");
        assert_eq!(patch_for_urdf_rs("<textures/>"), "<textures/>");
        let m = "<robot name='r'><material name='m'><texture /></material><link name='a'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link></robot>";
        assert!(urdf_rs::read_from_string(m).is_err(), "urdf-rs itself rejects it");
        assert!(crate::robot::KinematicModel::from_urdf_str(m).is_ok());
    }

    #[test]
    fn reads_stop_at_the_limit() {
        let dir = std::env::temp_dir().join(format!("footplan-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("big.urdf");
        std::fs::write(&f, vec![b'x'; 101]).unwrap();
        assert!(read_text_limited(&f, 101).is_ok());
        let e = read_text_limited(&f, 100).unwrap_err();
        assert!(e.to_string().contains("100-byte input limit"), "{e}");
        std::fs::write(&f, [0xff, 0xfe]).unwrap();
        assert!(read_text_limited(&f, 100).unwrap_err().to_string().contains("UTF-8"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
