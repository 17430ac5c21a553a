"""A scripted lockstep consumer for the rostests (the protocol of the package README):
answers every odom (the boundary of step k) with a TwistStamped on sim/lockstep_cmd_vel
stamped with that odom's stamp and frame_id = its consumer name, and (as 'mapper')
acknowledges every points message with a go2_msgs/LockstepAck on sim/lockstep_ack."""
import hashlib
import threading

import rospy
from geometry_msgs.msg import TwistStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Image, PointCloud2
from go2_msgs.msg import LockstepAck
from std_msgs.msg import Header


def scripted_cmd(k):
    """The scripted command for step k (0.02 s steps): walk, then walk and turn, then stop."""
    if k < 60:
        return 0.5, 0.0, 0.0
    if k < 120:
        return 0.4, 0.1, 0.6
    return 0.0, 0.0, 0.0


class ScriptedConsumer:
    def __init__(self, ns, steps, name="controller", mapper=None, period_s=0.02, victims=None):
        self.ns = ns.rstrip("/") + "/" if ns else ""
        self.steps = steps
        self.name = name
        self.period_s = period_s
        self.odoms = []
        self.scans = []
        self.frames = []  # (stamp, sha1 of the depth image)
        self.victims = victims
        self.done = threading.Event()
        self.cmd_pub = rospy.Publisher(self.ns + "sim/lockstep_cmd_vel", TwistStamped,
                                       queue_size=10, tcp_nodelay=True)
        self.ack_pub = rospy.Publisher(self.ns + "sim/lockstep_ack", LockstepAck, queue_size=100,
                                       tcp_nodelay=True)
        self.mapper = mapper
        # Answer only once the sim is connected to our publishers: a message published
        # before the connection exists is lost, and the sim would wait for it.
        deadline = rospy.get_time() + 30.0
        while self.cmd_pub.get_num_connections() == 0 or (
                (mapper or victims) and self.ack_pub.get_num_connections() == 0):
            if rospy.get_time() > deadline:
                raise RuntimeError(self.ns + ": the sim did not subscribe to our answers")
            rospy.sleep(0.05)
        if mapper:
            self.points_sub = rospy.Subscriber(self.ns + "points", PointCloud2, self.on_points,
                                               queue_size=100, tcp_nodelay=True)
        if victims:
            self.depth_sub = rospy.Subscriber(self.ns + "camera/depth/image_raw", Image,
                                              self.on_depth, queue_size=100, tcp_nodelay=True)
        self.odom_sub = rospy.Subscriber(self.ns + "odom", Odometry, self.on_odom,
                                         queue_size=100, tcp_nodelay=True)

    def on_points(self, msg):
        self.scans.append(msg.header.stamp.to_sec())
        self.ack_pub.publish(LockstepAck(header=Header(stamp=msg.header.stamp, frame_id=self.mapper)))

    def on_depth(self, msg):
        self.frames.append((msg.header.stamp.to_nsec(), hashlib.sha1(msg.data).hexdigest()))
        self.ack_pub.publish(LockstepAck(header=Header(stamp=msg.header.stamp, frame_id=self.victims)))

    def on_odom(self, msg):
        if self.done.is_set():
            return
        # rospy can deliver a latched odom again over a doubled connection, even after a
        # newer one (the victims lockstep test stopped a step early on it in CI): one entry
        # and one answer per stamp, in order.
        if self.odoms and msg.header.stamp.to_nsec() <= self.odoms[-1][0]:
            return
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        v, w = msg.twist.twist.linear, msg.twist.twist.angular
        self.odoms.append((msg.header.stamp.to_nsec(), p.x, p.y, p.z, q.x, q.y, q.z, q.w,
                           v.x, v.y, v.z, w.x, w.y, w.z))
        if len(self.odoms) >= self.steps:
            self.done.set()
            return
        k = int(round(msg.header.stamp.to_sec() / self.period_s))
        cmd = TwistStamped()
        cmd.header.stamp = msg.header.stamp
        cmd.header.frame_id = self.name
        cmd.twist.linear.x, cmd.twist.linear.y, cmd.twist.angular.z = scripted_cmd(k)
        self.cmd_pub.publish(cmd)
