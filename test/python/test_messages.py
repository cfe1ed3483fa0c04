#!/usr/bin/python3
"""The package's messages work from Python, as `rostopic echo`, `rosbag` and
rqt load them: every message module imports (with the message packages it
depends on), each message serializes and deserializes, and rostopic resolves
the type by name. Run by catkin's run_tests (rosunit writes the JUnit XML)."""
import io
import sys
import unittest

import genpy
import rosunit

PKG = "human_friendly_robot"
MESSAGES = ["SensorFrame", "PirState", "ZoneState", "HumanZones", "NavigationStatus", "GroundTruth"]


class MessagesFromPython(unittest.TestCase):
    def test_every_message_round_trips(self):
        import human_friendly_robot.msg as msgs  # fails if a dependency's Python module is missing

        for name in MESSAGES:
            with self.subTest(message=name):
                cls = getattr(msgs, name)
                original = cls()
                buf = io.BytesIO()
                original.serialize(buf)
                copy = cls()
                copy.deserialize(buf.getvalue())
                self.assertEqual(copy, original)
                self.assertEqual(cls._type, f"{PKG}/{name}")

    def test_rostopic_resolves_the_types(self):
        import roslib.message

        for name in MESSAGES:
            with self.subTest(message=name):
                cls = roslib.message.get_message_class(f"{PKG}/{name}")
                self.assertIsNotNone(cls, f"cannot load message class {PKG}/{name}")
                self.assertTrue(issubclass(cls, genpy.Message))

    def test_sensor_frame_carries_the_odometry_pose(self):
        from human_friendly_robot.msg import SensorFrame

        f = SensorFrame()
        f.odom_valid = True
        f.odom_pose.x, f.odom_pose.y, f.odom_pose.theta = 1.5, -2.0, 0.25
        f.range_m = [0.5, float("inf")]
        buf = io.BytesIO()
        f.serialize(buf)
        g = SensorFrame()
        g.deserialize(buf.getvalue())
        self.assertTrue(g.odom_valid)
        self.assertAlmostEqual(g.odom_pose.theta, 0.25)
        self.assertEqual(g.range_m[1], float("inf"))


if __name__ == "__main__":
    rosunit.unitrun(PKG, "messages_from_python", MessagesFromPython, sysargs=sys.argv)
