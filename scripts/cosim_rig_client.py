#!/usr/bin/env python3
"""Reference client of the co-simulation interface: one pass of the seed's experiment with the
single-wheel rig simulated here and the terrain in terrain_node (fedem_terramechanics.cosim_rig).

It reads the rig's settings from the terrain node's scene (fedem_terrain/rig/...), places the wheel
with the node's ~height service, and steps the rig one exchange period at a time: lowered, loaded,
then driven at w = ~angular_velocity and v = (1 - ~slip) r w until the wheel centre reaches ~end_x_m
(exit 0) or ~max_time_s of driving pass (exit 1, stuck). The rows, from the start of the drive, one at
the first exchange past each multiple of ~sample_period_s of simulated time and one at the end, go to ~csv in scripts/pass_controller.py's format,
so that the same summaries (fedem_terramechanics.sand_runs) read both. A refused exchange, a terrain
that stopped or one that does not answer within ~timeout_s: exit 2, with the reason.
"""
import math
import os
import sys

import rospy

from fedem_terramechanics import sand_runs
from fedem_terramechanics.cosim_rig import ExchangeError, Exchanger, RigClient

COLUMNS = sand_runs.PASS_COLUMNS


def write_csv(path, header, rows):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(header + "\n" + COLUMNS + "\n")
        for r in rows:
            f.write(",".join(str(v) for v in r) + "\n")
    os.replace(tmp, path)


def main():
    rospy.init_node("cosim_rig_client")
    slip = float(rospy.get_param("~slip", 0.3))
    w = float(rospy.get_param("~angular_velocity", 5.0))
    end_x = float(rospy.get_param("~end_x_m", 0.4))
    max_time = float(rospy.get_param("~max_time_s", 30.0))
    period = float(rospy.get_param("~sample_period_s", 0.01))
    csv = rospy.get_param("~csv", "")
    if not (math.isfinite(slip) and -1.0 < slip < 1.0) or not (math.isfinite(w) and w > 0.0):
        rospy.logfatal("cosim_rig_client: ~slip must be in (-1, 1) and ~angular_velocity positive")
        return 1
    try:
        exchanger = Exchanger(rospy.get_param("~terrain_ns", ""), float(rospy.get_param("~timeout_s", 60.0)))
        rig = RigClient(exchanger, rospy.get_param(exchanger.ns + "fedem_terrain/rig", {}))
    except (ExchangeError, KeyError, rospy.ROSException) as e:
        rospy.logfatal("cosim_rig_client: %s", e)
        return 2
    v = (1.0 - slip) * rig.radius * w
    rows, start_t, next_sample, result, next_report = [], None, 0.0, None, 0.1
    try:
        while result is None and not rospy.is_shutdown():
            rig.step()
            if rig.phase == "driving" and start_t is None:
                start_t = rig.t
                rig.command = (w, v)
                rospy.loginfo("cosim_rig_client: driving from x = %.3f m at slip %.2f (w %.2f rad/s, v %.3f m/s)",
                              rig.px, slip, w, v)
            if start_t is None:
                continue
            ended = rig.px >= end_x
            if rig.t >= next_sample - 1e-9 or ended:  # on the grid of ~sample_period_s, and the last
                next_sample = (math.floor(rig.t / period + 1e-9) + 1.0) * period if period > 0.0 else rig.t
                rows.append(rig.row())
            frac = (rig.px - rows[0][1]) / (end_x - rows[0][1]) if rows and end_x > rows[0][1] else 0.0
            if frac >= next_report:  # (as scripts/pass_controller.py reports, for scripts/sand_sweep.py)
                a = rig.last
                print("pass s=%.2f: %3.0f %% x %.3f m  t %.2f s  P %.0f N  N %.0f N  sinkage %.1f mm" %
                      (slip, 100 * min(frac, 1.0), rig.px, rig.t, a.wrenches[0].force.z,
                       a.gross_traction[0] - abs(a.resistance[0]), 1e3 * a.sinkage[0]), flush=True)
                next_report = math.floor(frac * 10 + 1e-9) / 10 + 0.1
            if ended:
                result = 0
            elif rig.t - start_t > max_time:
                rospy.logerr("cosim_rig_client: the wheel is stuck: x = %.3f m after %.1f s", rig.px, max_time)
                result = 1
    except ExchangeError as e:
        rospy.logerr("cosim_rig_client: %s", e)
        result = 2
    if csv:
        write_csv(csv, "# slip_cmd=%r angular_velocity_cmd=%r linear_velocity_cmd=%r wheel_radius=%r" %
                  (slip, w, v, rig.radius), rows)
    rospy.loginfo("cosim_rig_client: %d exchanges of %g s, to x = %.3f m", exchanger.count, exchanger.period,
                  rig.px)
    return 1 if result is None else result


if __name__ == "__main__":
    sys.exit(main())
