"""Double-precision forward kinematics peer (pinocchio), same protocol as pybullet_fk.py:

  pinocchio_fk.py fk URDF < {"joints": [names], "q": [[...], ...]}
  -> {"links": [names], "poses": [[[x,y,z,qx,qy,qz,qw]...]...]}  (links relative to the root link)
"""
import json
import sys

import numpy as np
import pinocchio as pin


def fk(urdf):
    req = json.load(sys.stdin)
    model = pin.buildModelFromUrdf(urdf)
    data = model.createData()
    bodies = [f for f in model.frames if f.type == pin.FrameType.BODY]
    links = [f.name for f in bodies]
    ids = [model.getFrameId(n) for n in links]
    slots = [model.joints[model.getJointId(n)].idx_q for n in req["joints"]]
    poses = []
    for q in req["q"]:
        qv = pin.neutral(model)
        for s, v in zip(slots, q):
            qv[s] = v
        pin.framesForwardKinematics(model, data, qv)
        row = []
        for i in ids:
            m = data.oMf[i]
            quat = pin.Quaternion(m.rotation).coeffs()  # x, y, z, w
            row.append(list(np.asarray(m.translation)) + list(np.asarray(quat)))
        poses.append(row)
    json.dump({"links": links, "poses": poses}, sys.stdout)


if __name__ == "__main__":
    if sys.argv[1:2] == ["fk"] and len(sys.argv) == 3:
        fk(sys.argv[2])
    else:
        sys.exit(__doc__)
