"""Forward kinematics peer for twinloop-robot's tests, computed by pybullet.

  pybullet_fk.py urdf-path            -> prints the path of pybullet_data/franka_panda/panda.urdf
  pybullet_fk.py fk URDF < configs    -> configs: JSON {"joints": [names], "q": [[...], ...]}
                                          prints JSON {"links": [names], "poses": [[[x,y,z,qx,qy,qz,qw]...]...]}
Poses are URDF link frames expressed in the base link's URDF frame.
"""
import json
import os
import sys

import pybullet as p
import pybullet_data


def urdf_path():
    path = os.path.join(pybullet_data.getDataPath(), "franka_panda", "panda.urdf")
    if not os.path.isfile(path):
        sys.exit(f"pybullet_data has no franka_panda/panda.urdf at {path}")
    print(path)


def fk(urdf):
    req = json.load(sys.stdin)
    p.connect(p.DIRECT)
    body = p.loadURDF(urdf, useFixedBase=True)
    n = p.getNumJoints(body)
    info = [p.getJointInfo(body, i) for i in range(n)]
    joint_index = {i[1].decode(): i[0] for i in info}
    links = [i[12].decode() for i in info]
    idx = [joint_index[name] for name in req["joints"]]
    # Base: pybullet reports the inertial frame; recover the URDF link frame.
    dyn = p.getDynamicsInfo(body, -1)
    com_pos, com_orn = p.getBasePositionAndOrientation(body)
    inv_pos, inv_orn = p.invertTransform(dyn[3], dyn[4])
    base_pos, base_orn = p.multiplyTransforms(com_pos, com_orn, inv_pos, inv_orn)
    wb_pos, wb_orn = p.invertTransform(base_pos, base_orn)
    poses = []
    for q in req["q"]:
        for j, v in zip(idx, q):
            p.resetJointState(body, j, v)
        states = p.getLinkStates(body, list(range(n)), computeForwardKinematics=True)
        row = []
        for s in states:
            pos, orn = p.multiplyTransforms(wb_pos, wb_orn, s[4], s[5])
            row.append(list(pos) + list(orn))
        poses.append(row)
    json.dump({"links": links, "poses": poses}, sys.stdout)


if __name__ == "__main__":
    if sys.argv[1:2] == ["urdf-path"]:
        urdf_path()
    elif sys.argv[1:2] == ["fk"] and len(sys.argv) == 3:
        fk(sys.argv[2])
    else:
        sys.exit(__doc__)
