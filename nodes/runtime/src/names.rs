//! ROS 2 name expansion and remapping: relative names resolve against the node's namespace,
//! `~` against the node itself, and `-r from:=to` rules match on the expanded names.

use crate::args::RosArgs;

/// Expands `name` for a node `node` in namespace `ns` (`/` or `/a/b`).
pub fn expand(name: &str, ns: &str, node: &str) -> String {
    let ns = ns.trim_end_matches('/');
    if name == "~" {
        format!("{ns}/{node}")
    } else if let Some(rest) = name.strip_prefix("~/") {
        format!("{ns}/{node}/{rest}")
    } else if name.starts_with('/') {
        name.to_string()
    } else {
        format!("{ns}/{name}")
    }
}

/// Expands `name`, then applies the first remap rule whose expanded `from` equals it.
pub fn resolve(args: &RosArgs, name: &str, ns: &str, node: &str) -> String {
    let expanded = expand(name, ns, node);
    args.name_remaps(node)
        .find(|r| expand(&r.from, ns, node) == expanded)
        .map(|r| expand(&r.to, ns, node))
        .unwrap_or(expanded)
}

/// Normalizes a namespace from `__ns:=` (always absolute, no trailing slash except root).
pub fn normalize_namespace(ns: &str) -> String {
    let trimmed = ns.trim_matches('/');
    if trimmed.is_empty() {
        "/".into()
    } else {
        format!("/{trimmed}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expansion() {
        assert_eq!(expand("chatter", "/", "n"), "/chatter");
        assert_eq!(expand("chatter", "/robot", "n"), "/robot/chatter");
        assert_eq!(expand("~/debug", "/robot", "n"), "/robot/n/debug");
        assert_eq!(expand("/abs", "/robot", "n"), "/abs");
        assert_eq!(normalize_namespace("robot/"), "/robot");
        assert_eq!(normalize_namespace("/"), "/");
    }

    #[test]
    fn remaps_match_expanded_names() {
        let (args, _) = RosArgs::parse([
            "--ros-args",
            "-r",
            "points:=/fused",
            "-r",
            "/joint_states:=js",
        ])
        .unwrap();
        assert_eq!(resolve(&args, "points", "/r", "n"), "/fused");
        assert_eq!(resolve(&args, "/r/points", "/r", "n"), "/fused");
        assert_eq!(resolve(&args, "/joint_states", "/r", "n"), "/r/js");
        assert_eq!(resolve(&args, "other", "/r", "n"), "/r/other");
    }
}
