# A ROS user's own rospy client of the simulator node's command topics (tests/hal/ros_test.cpp;
# Debian's /usr/bin/python3 with python3-rospy and python3-trajectory-msgs, tools/setup.sh).
#
#   ros_client.py NS:JOINT=RAD,JOINT=RAD ... [--bad NS]
#
# For each NS (a robot's namespace, "" for the root) it reads the arm's joint states, sends one
# trajectory_msgs/JointTrajectory naming only the given joints, with no efforts, as
# rqt_joint_trajectory_controller and most scripts send it, waits 4 s and reads them again.
# With --bad NS it then sends that robot malformed commands and reports the warnings /rosout
# carried. Lines out: "joint NS NAME BEFORE AFTER", "warning TEXT", "alive NS".
import math
import sys
import time

import rospy
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint


def topic(ns, name):
    return (ns + "/" if ns else "") + "trisk/arm/" + name


def arm(ns):
    m = rospy.wait_for_message(topic(ns, "joint_states"), JointState, timeout=60)
    return dict(zip(m.name, m.position))


def publisher(ns):
    pub = rospy.Publisher(topic(ns, "command"), JointTrajectory, queue_size=10)
    for _ in range(600):
        if pub.get_num_connections() > 0:
            break
        time.sleep(0.05)
    return pub


def send(pub, names, positions):
    m = JointTrajectory(joint_names=names)
    m.points = [JointTrajectoryPoint(positions=positions, time_from_start=rospy.Duration(2.0))]
    pub.publish(m)


def main():
    args = sys.argv[1:]
    bad = args[args.index("--bad") + 1] if "--bad" in args else None
    goals = [a for a in args if ":" in a]
    rospy.init_node("osm_test_client", anonymous=True, disable_signals=True)
    warnings = []
    rospy.Subscriber("/rosout", Log, lambda m: m.level >= Log.WARN and warnings.append(m.msg))
    plans = []
    for g in goals:
        ns, _, joints = g.partition(":")
        goal = {j.split("=")[0]: float(j.split("=")[1]) for j in joints.split(",")}
        plans.append((ns, goal, publisher(ns)))
    before = {ns: arm(ns) for ns, _, _ in plans}
    for ns, goal, pub in plans:
        send(pub, list(goal), list(goal.values()))
    time.sleep(4)
    for ns, _, _ in plans:
        after = arm(ns)
        for name, q in before[ns].items():
            print("joint %s %s %.4f %.4f" % (ns or "/", name, q, after[name]), flush=True)
    if bad is not None:
        pub = publisher(bad)
        send(pub, ["shoulder_yaw", "wrist_bogus"], [0.1, 0.2])
        time.sleep(1.2)  # (the node's warnings are throttled to one a second)
        send(pub, ["elbow"], [math.nan])
        time.sleep(1.2)
        send(pub, ["elbow"], [9.0])
        time.sleep(1.5)
        for w in warnings:
            print("warning " + w, flush=True)
        arm(bad)
        print("alive " + (bad or "/"), flush=True)


main()
