#![allow(dead_code)]
use std::path::PathBuf;
use std::process::{Command, Stdio};

pub fn workspace() -> PathBuf {
    twinloop_common::repo_root()
}

/// The TCP pose of the arm at `q` as a target: position, quaternion x, y, z, w.
pub fn target_of(q: &[f64; twinloop_robot::panda::DOF]) -> ([f64; 3], [f64; 4]) {
    let s = twinloop_robot::panda::default_solver().unwrap();
    let t = s.arm().fk(q);
    let r = t.rotation.coords;
    (
        [t.translation.x, t.translation.y, t.translation.z],
        [r.x, r.y, r.z, r.w],
    )
}

pub fn panda_urdf() -> PathBuf {
    workspace().join("assets/panda/panda.urdf")
}

pub fn python() -> PathBuf {
    std::env::var_os("TWINLOOP_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join(".venv/bin/python"))
}

/// Runs `tests/robot/SCRIPT args` with the peer interpreter; panics with a clear message when the
/// peer is missing or fails (these tests never skip).
pub fn run_peer(script: &str, args: &[&str], stdin: &str) -> String {
    let py = python();
    let path = workspace().join("tests/robot").join(script);
    let mut child = Command::new(&py)
        .arg(&path)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| {
            panic!(
                "Python peer {} not runnable ({e}); run tests/setup.sh or set TWINLOOP_PYTHON",
                py.display()
            )
        });
    use std::io::Write;
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(stdin.as_bytes())
        .expect("write stdin");
    let out = child.wait_with_output().expect("peer output");
    assert!(
        out.status.success(),
        "peer {} failed (is pybullet installed? tests/requirements/robot.txt):\n{}",
        path.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf8")
}
