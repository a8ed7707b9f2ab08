"""What the example controllers read about the rig from the parameter server."""
import xml.etree.ElementTree as ET

import rospy


def wheel_radius_from_urdf():
    """The radius of the wheel link's collision cylinder in robot_description (the link named by
    fedem_sim/node/wheel_link); 0.0 when it has none."""
    link = rospy.get_param("fedem_sim/node/wheel_link", "wheel")
    for l in ET.fromstring(rospy.get_param("robot_description")).iter("link"):
        if l.get("name") == link:
            cyl = l.find("collision/geometry/cylinder")
            if cyl is not None:
                return float(cyl.get("radius"))
    return 0.0
