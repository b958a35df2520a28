"""A full robot description for tests: an authored 6-joint arm with one of the embedded hands under its flange.

Written here (not copied from anywhere): primitive links with inertials, the arm's joints named arm_joint_1..6,
a fixed flange and tool0 (a tool frame beside the hand, for pose_link tests), a transmission element for an arm
joint (what a real description carries and the hand's cut must drop), and the hand's own links and joints
appended unchanged under a fixed joint `flange_to_hand`.
"""

from __future__ import annotations

from lxml import etree

from unimorph_grasp_ros.morphology import embedded_hands_dir

ARM_JOINTS = [f'arm_joint_{i}' for i in range(1, 7)]
FLANGE, TOOL = 'flange', 'tool0'
FLANGE_TO_HAND_XYZ, FLANGE_TO_HAND_RPY = (0.0, 0.0, 0.012), (0.0, 0.0, 0.7853981633974483)


def _link(robot: etree._Element, name: str, length: float, radius: float = 0.04, mass: float = 1.5) -> None:
    link = etree.SubElement(robot, 'link', name=name)
    inertial = etree.SubElement(link, 'inertial')
    etree.SubElement(inertial, 'origin', xyz=f'0 0 {length / 2}', rpy='0 0 0')
    etree.SubElement(inertial, 'mass', value=str(mass))
    i = mass * (3 * radius ** 2 + length ** 2) / 12
    etree.SubElement(inertial, 'inertia', ixx=str(i), iyy=str(i), izz=str(mass * radius ** 2 / 2),
                     ixy='0', ixz='0', iyz='0')
    for tag in ('visual', 'collision'):
        el = etree.SubElement(link, tag)
        etree.SubElement(el, 'origin', xyz=f'0 0 {length / 2}', rpy='0 0 0')
        geom = etree.SubElement(el, 'geometry')
        etree.SubElement(geom, 'cylinder', radius=str(radius), length=str(length))


def _joint(robot: etree._Element, name: str, jtype: str, parent: str, child: str, xyz, rpy=(0, 0, 0),
           axis=(0, 0, 1)) -> None:
    j = etree.SubElement(robot, 'joint', name=name, type=jtype)
    etree.SubElement(j, 'parent', link=parent)
    etree.SubElement(j, 'child', link=child)
    etree.SubElement(j, 'origin', xyz=' '.join(map(str, xyz)), rpy=' '.join(map(str, rpy)))
    if jtype != 'fixed':
        etree.SubElement(j, 'axis', xyz=' '.join(map(str, axis)))
        etree.SubElement(j, 'limit', lower='-3.1', upper='3.1', effort='100', velocity='2')


def arm_with_hand(hand: str, robot_name: str | None = None) -> str:
    """URDF text: arm_base -> 6 revolute joints -> flange (fixed) -> the hand's root (fixed); tool0 fixed on
    the flange beside it."""
    hand_root = etree.parse(str(embedded_hands_dir() / f'{hand}.urdf')).getroot()
    robot = etree.Element('robot', name=robot_name or f'arm_with_{hand}')
    lengths = [0.10, 0.30, 0.25, 0.08, 0.08, 0.06]
    axes = [(0, 0, 1), (0, 1, 0), (0, 1, 0), (0, 0, 1), (0, 1, 0), (0, 0, 1)]
    _link(robot, 'arm_base', 0.05, 0.06, 4.0)
    parent, z = 'arm_base', 0.05
    for i, (length, axis) in enumerate(zip(lengths, axes), start=1):
        _link(robot, f'arm_link_{i}', length)
        _joint(robot, f'arm_joint_{i}', 'revolute', parent, f'arm_link_{i}', (0, 0, z), axis=axis)
        parent, z = f'arm_link_{i}', length
    etree.SubElement(robot, 'link', name=FLANGE)
    _joint(robot, 'link_6_to_flange', 'fixed', parent, FLANGE, (0, 0, z))
    etree.SubElement(robot, 'link', name=TOOL)
    _joint(robot, 'flange_to_tool0', 'fixed', FLANGE, TOOL, (0.0, 0.05, 0.1), (0.3, 0.0, 0.0))
    trans = etree.SubElement(robot, 'transmission', name='arm_joint_1_transmission')
    etree.SubElement(etree.SubElement(trans, 'joint', name='arm_joint_1'), 'hardwareInterface').text = 'position'
    root_links = {e.get('name') for e in hand_root.findall('link')} - {
        j.find('child').get('link') for j in hand_root.findall('joint')}
    (hand_base,) = root_links
    for el in hand_root:
        if isinstance(el.tag, str) and el.tag in ('link', 'joint', 'material'):
            robot.append(el)
    _joint(robot, 'flange_to_hand', 'fixed', FLANGE, hand_base, FLANGE_TO_HAND_XYZ, FLANGE_TO_HAND_RPY)
    return etree.tostring(robot, encoding='unicode', pretty_print=True)


def hand_root_link(hand: str) -> str:
    root = etree.parse(str(embedded_hands_dir() / f'{hand}.urdf')).getroot()
    children = {j.find('child').get('link') for j in root.findall('joint')}
    return next(e.get('name') for e in root.findall('link') if e.get('name') not in children)
