//! Our Panda URDF is usable by a physics engine: proper inertials, primitive collision shapes.
mod common;

use nalgebra::Matrix3;
use twinloop_robot::UrdfModel;

#[test]
fn panda_urdf_has_physical_inertials_and_primitive_collisions() {
    let model = UrdfModel::from_file(common::panda_urdf(), &[]).unwrap();
    let mut names: Vec<&str> = model.robot.links.iter().map(|l| l.name.as_str()).collect();
    names.sort();
    let mut want: Vec<String> = (0..=8).map(|i| format!("panda_link{i}")).collect();
    want.extend(
        [
            "panda_hand",
            "panda_hand_tcp",
            "panda_leftfinger",
            "panda_rightfinger",
        ]
        .map(String::from),
    );
    want.sort();
    assert_eq!(names, want);
    assert!(model.mesh_paths().is_empty(), "no meshes");
    for l in &model.robot.links {
        let m = l.inertial.mass.value;
        let i = &l.inertial.inertia;
        let t = Matrix3::new(
            i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
        );
        assert!(m > 0.0, "{}: mass", l.name);
        let ev = t.symmetric_eigen().eigenvalues;
        assert!(
            ev.iter().all(|e| *e > 0.0),
            "{}: inertia not positive definite {ev:?}",
            l.name
        );
        let (a, b, c) = (ev[0], ev[1], ev[2]);
        assert!(
            a + b >= c && a + c >= b && b + c >= a,
            "{}: triangle inequality {ev:?}",
            l.name
        );
        let moving = l.name != "panda_link8" && l.name != "panda_hand_tcp";
        assert_eq!(
            !l.collision.is_empty(),
            moving,
            "{}: collision geometry",
            l.name
        );
    }
    let fingers: Vec<_> = model
        .robot
        .joints
        .iter()
        .filter(|j| j.name.starts_with("panda_finger_joint"))
        .collect();
    assert_eq!(fingers.len(), 2);
    for f in fingers {
        assert_eq!(f.joint_type, urdf_rs::JointType::Prismatic);
        assert_eq!((f.limit.lower, f.limit.upper), (0.0, 0.04));
    }
}
