"""franka_gripper's ROS interface around a FrankaHand (tests/cell/franka_gripper.py): the
`~/homing`, `~/move`, `~/grasp` and `~/gripper_action` action servers, the `~/stop` service and
`~/joint_states`, on the node the cell names (`panda_gripper`). The host owns the physics: it
drives the fingers to `hand.drive()`, calls `hand.update(t, width)` every cycle and then
`release_finished()`, holding `lock` around all three."""
import threading

from control_msgs.action import GripperCommand
from franka_msgs.action import Grasp, Homing, Move
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

TASKS = {"homing": "Homing", "move": "Moving", "grasp": "Grasping", "gripper_action": "GripperCommand"}
FEEDBACK_HZ = 30.0  # franka_gripper's feedback_publish_rate


class GripperActions:
    def __init__(self, node, hand, lock, now, finger_names, callback_group=None):
        """`now()`: the host's time in seconds, the clock `hand.update` is called with."""
        self.node, self.hand, self.lock, self.now = node, hand, lock, now
        self.finger_names = finger_names
        self.waiting = []  # (Command, Event) of the goals waiting for the hand
        for name, typ, run in (("homing", Homing, self.run_homing), ("move", Move, self.run_move),
                               ("grasp", Grasp, self.run_grasp), ("gripper_action", GripperCommand, self.run_gripper_command)):
            ActionServer(node, typ, f"~/{name}", run, callback_group=callback_group, goal_callback=self.on_goal(name),
                         cancel_callback=lambda _: CancelResponse.ACCEPT)
        node.create_service(Trigger, "~/stop", self.on_stop, callback_group=callback_group)
        self.js_pub = node.create_publisher(JointState, "~/joint_states", 1)

    def log(self):
        return self.node.get_logger()

    def publish_joint_states(self, stamp):
        w = self.hand.width
        m = JointState(name=list(self.finger_names), position=[w / 2, w / 2], velocity=[0.0, 0.0], effort=[0.0, 0.0])
        m.header.stamp = stamp
        self.js_pub.publish(m)

    def release_finished(self):
        """Wakes the goals whose command the hand has finished (call with `lock` held)."""
        for cmd, ev in self.waiting:
            if cmd.outcome is not None:
                ev.set()
        self.waiting = [(c, e) for c, e in self.waiting if c.outcome is None]

    def close(self):
        """Ends every goal still waiting (an executor's threads must finish to shut down)."""
        with self.lock:
            self.hand.reset()
            for _, ev in self.waiting:
                ev.set()

    def on_goal(self, name):
        task = TASKS[name]

        def accept(_goal):
            self.log().info(f"Received {task} request")
            return GoalResponse.ACCEPT
        return accept

    def run_homing(self, gh):
        with self.lock:
            cmd, why = self.hand.homing(self.now())
        return self.run(gh, cmd, why, Homing, "Homing")

    def run_move(self, gh):
        g = gh.request
        with self.lock:
            cmd, why = self.hand.move(g.width, g.speed, self.now())
        return self.run(gh, cmd, why, Move, "Moving")

    def run_grasp(self, gh):
        g = gh.request
        with self.lock:
            cmd, why = self.hand.grasp(g.width, g.speed, g.force, g.epsilon.inner, g.epsilon.outer, self.now())
        return self.run(gh, cmd, why, Grasp, "Grasping")

    def wait(self, gh, cmd, feedback):
        """franka_gripper's loop: waits for the hand's reply, publishing feedback at 30 Hz; a
        cancel stops the hand. True when canceled."""
        ev = threading.Event()
        with self.lock:
            self.waiting.append((cmd, ev))
        canceled = False
        while not ev.wait(1.0 / FEEDBACK_HZ):
            with self.lock:
                if gh.is_cancel_requested and not canceled:
                    self.hand.stop()
                    canceled = True
                fb = feedback(self.hand.width)
            gh.publish_feedback(fb)
        return canceled

    def run(self, gh, cmd, why, typ, task):
        log = self.log()
        log.info(f"Gripper {task}...")
        if why:
            log.error(why)
        canceled = self.wait(gh, cmd, lambda w: typ.Feedback(current_width=w))
        o = cmd.outcome
        result = typ.Result(success=o.success, error=o.error)
        if canceled:
            log.info(f"Gripper {task} canceled")
            gh.canceled()
        elif o.success:
            log.info(f"Gripper {task} succeeded")
            gh.succeed()
        else:
            log.info(f"Gripper {task} failed")
            gh.abort()
        return result

    def run_gripper_command(self, gh):
        c, log = gh.request.command, self.log()
        with self.lock:
            plan = self.hand.gripper_command(c.position, c.max_effort, self.now())
        if plan.log:
            log.error(plan.log)
        if plan.immediate:
            (gh.succeed if plan.succeed else gh.abort)()
            return GripperCommand.Result(position=plan.position, reached_goal=plan.reached_goal)
        log.info("Gripper GripperCommand...")
        canceled = self.wait(gh, plan.command, lambda w: GripperCommand.Feedback(position=w))
        o = plan.command.outcome
        if o.error:
            log.error(o.error)
        with self.lock:
            result = GripperCommand.Result(position=self.hand.width, effort=0.0, reached_goal=o.success)
        if canceled:
            log.info("Gripper GripperCommand canceled")
            gh.canceled()
        else:
            log.info(f"Gripper GripperCommand {'succeeded' if o.success else 'failed'}")
            (gh.succeed if o.success else gh.abort)()
        return result

    def on_stop(self, _req, resp):
        self.log().info("Stopping gripper_...")
        with self.lock:
            o = self.hand.stop()
        resp.success, resp.message = o.success, o.error
        self.log().info("Gripper stopped")
        return resp
