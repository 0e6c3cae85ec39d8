"""A 6-DoF arm of our own (UR5-like proportions, written here, used by no other test) whose collision geometry is
meshes, generated as STL files with its URDF, robot config and task file into a directory."""
import math
import os

# link: (parent joint origin xyz, joint axis, joint limits), mesh box (x0, x1, y half, z0, z1) in the link frame
JOINTS = [
    ('shoulder_pan_joint', 'base_link', 'shoulder_link', (0, 0, 0.10), (0, 0, 1)),
    ('shoulder_lift_joint', 'shoulder_link', 'upper_arm_link', (0, 0, 0.06), (0, 1, 0)),
    ('elbow_joint', 'upper_arm_link', 'forearm_link', (0.40, 0, 0), (0, 1, 0)),
    ('wrist_1_joint', 'forearm_link', 'wrist_1_link', (0.35, 0, 0), (0, 1, 0)),
    ('wrist_2_joint', 'wrist_1_link', 'wrist_2_link', (0.08, 0, 0), (0, 0, 1)),
    ('wrist_3_joint', 'wrist_2_link', 'wrist_3_link', (0, 0, -0.08), (1, 0, 0)),
]
BOXES = {
    'base_link': (-0.06, 0.06, 0.06, 0.01, 0.10),
    'shoulder_link': (-0.05, 0.05, 0.05, -0.05, 0.05),
    'upper_arm_link': (0.06, 0.36, 0.04, -0.04, 0.04),
    'forearm_link': (0.05, 0.31, 0.035, -0.035, 0.035),
    'wrist_1_link': (0.0, 0.06, 0.03, -0.03, 0.03),
    'wrist_2_link': (-0.03, 0.03, 0.03, -0.06, 0.0),
    'wrist_3_link': (0.01, 0.04, 0.03, -0.03, 0.03),
}
JOINT_NAMES = [j[0] for j in JOINTS]


def write_box_stl(path, x0, x1, h, z0, z1):
    c = [(x, y, z) for z in (z0, z1) for y in (-h, h) for x in (x0, x1)]
    faces = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4),
             (2, 6, 7), (2, 7, 3), (1, 3, 7), (1, 7, 5), (0, 4, 6), (0, 6, 2)]
    with open(path, 'w') as f:
        f.write('solid box\n')
        for a, b, d in faces:
            f.write(' facet normal 0 0 0\n  outer loop\n')
            for v in (c[a], c[b], c[d]):
                f.write('   vertex %.6f %.6f %.6f\n' % v)
            f.write('  endloop\n endfacet\n')
        f.write('endsolid box\n')


def urdf(mesh_dir, missing=()):
    """The arm's URDF; links in `missing` point at mesh files that do not exist."""
    out = ['<robot name="own_arm">']
    for link, box in BOXES.items():
        name = ('missing_' if link in missing else '') + link + '.stl'
        out.append('<link name="%s"><collision><geometry><mesh filename="file://%s"/></geometry></collision></link>'
                   % (link, os.path.join(mesh_dir, name)))
    out.append('<link name="tool0"/>')
    for name, parent, child, xyz, axis in JOINTS:
        out.append('<joint name="%s" type="revolute"><parent link="%s"/><child link="%s"/><origin xyz="%g %g %g"/>'
                   '<axis xyz="%g %g %g"/><limit lower="-3.1" upper="3.1" velocity="2.0" effort="50"/></joint>'
                   % ((name, parent, child) + xyz + axis))
    out.append('<joint name="tool_joint" type="fixed"><parent link="wrist_3_link"/><child link="tool0"/>'
               '<origin xyz="0.05 0 0"/></joint>')
    out.append('</robot>')
    return '\n'.join(out)


CONFIG = """# Robot config of the test's own 6-DoF arm (tests/test/own_robot.py).
acceleration_limits: {shoulder_pan_joint: 2.0, shoulder_lift_joint: 2.0, elbow_joint: 2.0}
velocity_limits: {wrist_3_joint: 3.0}
arm_links: {shoulder: upper_arm_link, elbow: forearm_link, wrist: wrist_2_link}
rviz_fixed_frame: base_link
"""

START = [0.0, -1.0, 1.7, -0.7, 0.0, 0.0]


def task(goal_xyz=(0.25, 0.35, 0.30)):
    return """id: own/pick_place_over_box
frame_id: base_link
robot: own_arm
arm: single
environment: bench
category: environment_centric
activity: pick_place
joint_names: [%s]
start: [%s]
goal: {position: [%g, %g, %g], rpy: [0, 0, 0]}
held_object:
  name: block
  type: block
  shape: {type: box, dimensions: [0.04, 0.04, 0.04]}
  grasp: {position: [0.04, 0, 0], rpy: [0, 0, 0]}
objects:
  - {id: bench, type: table, shape: {type: box, dimensions: [1.2, 1.2, 0.4]}, pose: {position: [0.2, 0, -0.2]}, table: true}
  - {id: crate, type: crate, shape: {type: box, dimensions: [0.12, 0.12, 0.12]}, pose: {position: [0.35, -0.35, 0.06]}}
""" % ((', '.join(JOINT_NAMES), ', '.join('%g' % q for q in START)) + tuple(goal_xyz))


def write_robot(directory):
    """Writes meshes/, own_arm.urdf, own_arm_missing.urdf (forearm mesh missing), own_arm_config.yaml and
    own_task.yaml into `directory`; returns their paths by name."""
    meshes = os.path.join(directory, 'meshes')
    os.makedirs(meshes, exist_ok=True)
    for link, box in BOXES.items():
        write_box_stl(os.path.join(meshes, link + '.stl'), *box)
    paths = {'urdf': os.path.join(directory, 'own_arm.urdf'),
             'urdf_missing': os.path.join(directory, 'own_arm_missing.urdf'),
             'config': os.path.join(directory, 'own_arm_config.yaml'),
             'task': os.path.join(directory, 'own_task.yaml')}
    with open(paths['urdf'], 'w') as f:
        f.write(urdf(meshes))
    with open(paths['urdf_missing'], 'w') as f:
        f.write(urdf(meshes, missing=('forearm_link',)))
    with open(paths['config'], 'w') as f:
        f.write(CONFIG)
    with open(paths['task'], 'w') as f:
        f.write(task())
    return paths
