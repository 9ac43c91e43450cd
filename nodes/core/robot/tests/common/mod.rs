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

/// example-robot-data's Panda (`panda.urdf`, STL collision meshes) and the directory its
/// `package://example-robot-data/...` names resolve in: the pip package installs it under the
/// venv's `site-packages/cmeel.prefix/share` (tests/requirements/robot.txt). Panics with
/// instructions when it is missing (these tests never skip).
pub fn example_robot_data_panda() -> (PathBuf, PathBuf) {
    let py = python();
    let out = Command::new(&py)
        .args([
            "-c",
            "import sysconfig; print(sysconfig.get_paths()['purelib'])",
        ])
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "Python {} not runnable ({e}); run tests/setup.sh or set TWINLOOP_PYTHON",
                py.display()
            )
        });
    let share =
        PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()).join("cmeel.prefix/share");
    let urdf = share.join("example-robot-data/robots/panda_description/urdf/panda.urdf");
    assert!(
        urdf.is_file(),
        "{} missing: example-robot-data is not installed for {} (tests/requirements/robot.txt; run tests/setup.sh)",
        urdf.display(),
        py.display()
    );
    (urdf, share)
}
