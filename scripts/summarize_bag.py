#!/usr/bin/env python3
"""Reads a rosbag of a run and prints, per commanded slip segment, the mean drawbar pull, vertical
force and sinkage of the wheel in the driving phase. Needs no message packages (rosbag rebuilds the
classes from the bag). Usage: summarize_bag.py RUN.bag [--topic /ns/wheel_state] [--csv OUT.csv]
(default: the bag's one topic of type fedem_terramechanics/WheelState)"""
import argparse
import sys

import rosbag


def state_topic(bag):
    topics = [t for t, info in bag.get_type_and_topic_info().topics.items()
              if info.msg_type == "fedem_terramechanics/WheelState"]
    if len(topics) != 1:
        raise SystemExit("summarize_bag: %d WheelState topics in the bag (%s); name one with --topic"
                         % (len(topics), ", ".join(topics) or "none"))
    return topics[0]


def segments(bag_path, topic):
    rows = {}
    n = 0
    with rosbag.Bag(bag_path) as bag:
        topic = topic or state_topic(bag)
        for _, m, _ in bag.read_messages(topics=[topic]):
            n += 1
            if m.phase != "driving":
                continue
            key = round(m.slip, 2)
            rows.setdefault(key, []).append((m.drawbar_pull, m.normal_force, m.sinkage))
    return n, rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bag")
    ap.add_argument("--csv")
    ap.add_argument("--topic", default="")
    a = ap.parse_args()
    n, rows = segments(a.bag, a.topic)
    if n == 0:
        print("no wheel_state messages in %s" % a.bag, file=sys.stderr)
        return 1
    print("%d wheel_state messages in %s" % (n, a.bag))
    print(" slip  drawbar_pull_N  normal_force_N  sinkage_mm  samples")
    out = []
    for s in sorted(rows):
        v = rows[s]
        k = len(v)
        dp, p, z = (sum(c) / k for c in zip(*v))
        out.append((s, dp, p, z, k))
        print("%5.2f %15.1f %15.1f %11.3f %8d" % (s, dp, p, z * 1e3, k))
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("slip,drawbar_pull_n,normal_force_n,sinkage_m,samples\n")
            for r in out:
                f.write(",".join(str(x) for x in r) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
