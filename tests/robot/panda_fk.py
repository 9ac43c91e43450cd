"""Independent Panda kinematics and limits for Python test peers (the DDS suite), from the
repository's own assets/panda/panda.urdf and limits.toml, computed by pinocchio.

    from panda_fk import PandaFk
    fk = PandaFk()                      # or PandaFk(prefix="fr3_") for fr3_ joint names
    xyz, quat_xyzw = fk.tcp_pose(q)     # q: 7 arm joint positions, TCP = panda_hand_tcp
    fk.limits                           # dict: lower, upper, velocity, acceleration, jerk (lists)
    fk.joint_names                      # ["panda_joint1", ...]

  panda_fk.py tcp < {"q": [[...7...], ...]}  -> {"poses": [[x, y, z, qx, qy, qz, qw], ...]}
"""
import json
import os
import sys
import tomllib

import numpy as np
import pinocchio as pin

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
URDF = os.path.join(ROOT, "assets", "panda", "panda.urdf")
LIMITS = os.path.join(ROOT, "assets", "panda", "limits.toml")


class PandaFk:
    def __init__(self, prefix="panda_"):
        full = pin.buildModelFromUrdf(URDF)
        fingers = [full.getJointId(n) for n in ("panda_finger_joint1", "panda_finger_joint2")]
        self.model = pin.buildReducedModel(full, fingers, pin.neutral(full))
        self.data = self.model.createData()
        self.tcp = self.model.getFrameId("panda_hand_tcp")
        self.joint_names = [f"{prefix}joint{i}" for i in range(1, 8)]
        with open(LIMITS, "rb") as f:
            dyn = tomllib.load(f)
        self.limits = {
            "lower": list(self.model.lowerPositionLimit),
            "upper": list(self.model.upperPositionLimit),
            "velocity": list(self.model.velocityLimit),
            "acceleration": dyn["max_acc_rad_s2"],
            "jerk": dyn["max_jerk_rad_s3"],
        }

    def tcp_pose(self, q):
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, dtype=float))
        m = self.data.oMf[self.tcp]
        return list(m.translation), list(pin.Quaternion(m.rotation).coeffs())


if __name__ == "__main__":
    if sys.argv[1:2] != ["tcp"]:
        sys.exit(__doc__)
    fk = PandaFk()
    qs = json.load(sys.stdin)["q"]
    json.dump({"poses": [sum(fk.tcp_pose(q), []) for q in qs], "limits": fk.limits}, sys.stdout)
