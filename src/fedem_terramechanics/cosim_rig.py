"""The single-wheel rig as a co-simulation partner of terrain_node: a reference client.

It is the rig of core/rig/wheel_simulation.h written again outside the terrain node (the carriage
moving the wheel along x at the commanded speed, the wheel centre free in z under the vertical load,
the spin imposed; semi-implicit Euler; lowered at approach speed until it touches, the load ramped with
extra damping, held, then driven), integrated once per exchange period with the terrain's mean wrench
over the period. With a period of one terrain step it is the in-process rig; a longer period holds
the wheel's twist over the period (docs/cosim.md).
"""
import math
import threading
import time

import rospy
from fedem_terramechanics.msg import BodyStates, BodyWrenches
from fedem_terramechanics.srv import TerrainHeight
from geometry_msgs.msg import Pose, Twist

GRAVITY = 9.81
# The rig's defaults (core/rig/scene_config.h, RigConfig), read from the terrain node's scene.
RIG_DEFAULTS = {"vertical_load_n": 1295.0, "vertical_mass_kg": 0.0, "initial_x_m": 0.0, "lane_y_m": 0.0,
                "initial_clearance_m": 0.005, "approach_speed_m_s": 0.05, "load_ramp_time_s": 0.2,
                "settle_time_s": 0.3, "settle_damping_rate_per_s": 30.0}


class ExchangeError(RuntimeError):
    """The terrain refused an exchange, stopped, or did not answer."""


def slip_ratio(radius, omega, v):
    rw = radius * omega
    denom = max(abs(rw), abs(v))
    return 0.0 if denom < 1e-9 else (rw - v) / denom


class Exchanger:
    """Sends BodyStates to the terrain node in namespace `ns` and waits for each answer; an
    exchange not answered within `resend_s` is sent again (the node answers a repeated exchange from
    its last answer), and one not answered within `timeout_s` raises ExchangeError."""

    def __init__(self, ns="", timeout_s=60.0, resend_s=1.0):
        self.ns = ns.rstrip("/") + "/" if ns else ""
        self.timeout_s, self.resend_s = timeout_s, resend_s
        self.cv = threading.Condition()
        self.answers = {}
        self.pub = rospy.Publisher(self.ns + "body_states", BodyStates, queue_size=100)
        self.sub = rospy.Subscriber(self.ns + "body_wrenches", BodyWrenches, self._on_answer, queue_size=100,
                                    tcp_nodelay=True)
        self.count = 0
        end = time.time() + timeout_s
        loaded = self.ns + "fedem_terrain/loaded/"  # written once the node has loaded its terrain
        while not rospy.has_param(loaded + "body_widths_m"):
            if time.time() > end or rospy.is_shutdown():
                raise ExchangeError("no terrain node has loaded its terrain in %s" % (self.ns or "/"))
            time.sleep(0.05)
        self.names = rospy.get_param(loaded + "body_links")
        self.period = float(rospy.get_param(loaded + "exchange_period_s"))
        self.radii = [float(r) for r in rospy.get_param(loaded + "body_radii_m")]
        self.widths = [float(r) for r in rospy.get_param(loaded + "body_widths_m")]
        while self.pub.get_num_connections() == 0 or self.sub.get_num_connections() == 0:
            if time.time() > end or rospy.is_shutdown():
                raise ExchangeError("no terrain node on %s" % self.pub.resolved_name)
            time.sleep(0.01)

    def _on_answer(self, msg):
        with self.cv:
            self.answers[msg.header.stamp] = msg
            self.cv.notify_all()

    def stamp(self):
        """The stamp of the next exchange: its start in the terrain's time, to the nanosecond."""
        t = self.count * self.period
        sec = math.floor(t)
        nsec = math.floor((t - sec) * 1e9 + 0.5)  # (the node's rounding: conversions.cc, toRosTime)
        return rospy.Time(int(sec), 0) + rospy.Duration(0, int(nsec))

    def exchange(self, poses, twists):
        msg = BodyStates()
        msg.header.stamp = self.stamp()
        msg.names, msg.poses, msg.twists = self.names, poses, twists
        end = time.time() + self.timeout_s
        with self.cv:
            while msg.header.stamp not in self.answers:
                if time.time() > end or rospy.is_shutdown():
                    raise ExchangeError("no answer from %s to the exchange at t = %.6f s" %
                                        (self.sub.resolved_name, msg.header.stamp.to_sec()))
                self.pub.publish(msg)
                self.cv.wait(self.resend_s)
            answer = self.answers.pop(msg.header.stamp)
            for stale in [k for k in self.answers if k <= msg.header.stamp]:  # (answers to a resend)
                del self.answers[stale]
        if answer.error:
            raise ExchangeError(answer.error)
        self.count += 1
        return answer

    def height(self, x, y, half_x, half_y):
        name = self.ns + "fedem_terrain/height"
        rospy.wait_for_service(name, self.timeout_s)
        return rospy.ServiceProxy(name, TerrainHeight)(x, y, half_x, half_y)


class RigClient:
    """The rig over an Exchanger's one body; step() takes one exchange period."""

    def __init__(self, exchanger, rig):
        self.x = exchanger
        self.rig = dict(RIG_DEFAULTS, **{k: v for k, v in rig.items() if k in RIG_DEFAULTS})
        self.mass = self.rig["vertical_mass_kg"] or self.rig["vertical_load_n"] / GRAVITY
        self.radius = exchanger.radii[0]
        self.t, self.phase, self.phase_start = 0.0, "lowering", 0.0
        self.px, self.vx, self.vz, self.spin, self.omega = self.rig["initial_x_m"], 0.0, 0.0, 0.0, 0.0
        self.py = self.rig["lane_y_m"]
        h = exchanger.height(self.px, self.py, self.radius, 0.5 * exchanger.widths[0])
        if not math.isfinite(h.surface_z):
            raise ExchangeError("rig.initial_x_m = %r, rig.lane_y_m = %r is not over the terrain" % (self.px, self.py))
        self.pz = max(h.surface_z, h.highest_z) + self.radius + self.rig["initial_clearance_m"]
        self.command = (0.0, 0.0)
        self.last = None  # the last answer

    def body(self):
        pose, twist = Pose(), Twist()
        pose.position.x, pose.position.y, pose.position.z = self.px, self.py, self.pz
        pose.orientation.w, pose.orientation.y = math.cos(0.5 * self.spin), math.sin(0.5 * self.spin)
        twist.linear.x, twist.linear.z, twist.angular.y = self.vx, self.vz, self.omega
        return pose, twist

    def step(self):
        pose, twist = self.body()
        a = self.x.exchange([pose], [twist])
        self.last = a
        fz, dt, rig = a.wrenches[0].force.z, self.x.period, self.rig
        since, was_driving = self.t - self.phase_start, self.phase == "driving"
        if self.phase == "lowering":
            self.vz = -rig["approach_speed_m_s"]
            if a.contact_count[0] > 0:
                self.phase, self.phase_start = "loading", self.t
        elif self.phase == "loading":
            ramp = min(1.0, since / rig["load_ramp_time_s"]) if rig["load_ramp_time_s"] > 0.0 else 1.0
            acc = (fz - ramp * rig["vertical_load_n"]) / self.mass - rig["settle_damping_rate_per_s"] * self.vz
            self.vz += acc * dt
            if since >= rig["load_ramp_time_s"] + rig["settle_time_s"]:
                self.phase, self.phase_start = "driving", self.t
        else:
            self.vz += (fz - rig["vertical_load_n"]) / self.mass * dt
        self.omega, self.vx = self.command if was_driving else (0.0, 0.0)
        self.pz += self.vz * dt
        self.px += self.vx * dt
        self.spin = math.remainder(self.spin + self.omega * dt, 2.0 * math.pi)
        self.t += dt
        return a

    def row(self):
        """The pass CSV's row (scripts/pass_controller.py's columns) of the state after the last step."""
        a = self.last
        g, r = a.gross_traction[0], a.resistance[0]
        return (self.t, self.px, self.pz, self.phase, slip_ratio(self.radius, self.omega, self.vx), self.omega,
                self.vx, a.wrenches[0].force.z, g - abs(r), g, r, -a.wrenches[0].torque.y, a.sinkage[0],
                a.contact_count[0])
