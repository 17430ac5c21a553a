#!/usr/bin/python3
"""Stand-in for tf2_ros static_transform_publisher (Debian ships the library,
not the executable): static_tf.py x y z yaw pitch roll frame_id child_frame_id"""
import math
import sys

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped


def quaternion(yaw, pitch, roll):
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def main():
    args = rospy.myargv(sys.argv)[1:]
    if len(args) != 8:
        sys.exit("usage: static_tf.py x y z yaw pitch roll frame_id child_frame_id")
    rospy.init_node("static_tf", anonymous=True)
    t = TransformStamped()
    t.header.stamp = rospy.Time(0)
    t.header.frame_id, t.child_frame_id = args[6], args[7]
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = map(
        float, args[0:3])
    q = quaternion(*map(float, args[3:6]))
    (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
     t.transform.rotation.w) = q
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    broadcaster.sendTransform(t)
    rospy.spin()


if __name__ == "__main__":
    main()
