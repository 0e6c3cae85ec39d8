"""Task files (the YAML format of coactive_core/scene_yaml.h) as coactive_msgs/Scene messages, with that format's
checks: unknown keys, missing required keys, shape dimensions, attribute names and pose forms are TaskError naming
the file and the key, as the C++ loader's messages do."""
import math

import yaml
from coactive_msgs.msg import HeldObject, Scene, SceneObject
from geometry_msgs.msg import Pose
from shape_msgs.msg import SolidPrimitive
from std_msgs.msg import Header

ATTRIBUTES = ['heavy', 'fragile', 'sharp', 'hot', 'liquid', 'electronic', 'human']  # SceneObject.HEAVY .. HUMAN
CATEGORIES = {'manipulation_centric': Scene.MANIPULATION_CENTRIC, 'environment_centric': Scene.ENVIRONMENT_CENTRIC,
              'human_centric': Scene.HUMAN_CENTRIC}
ACTIVITIES = {'pick_place': Scene.PICK_PLACE, 'pour': Scene.POUR, 'insert': Scene.INSERT}
TOP_KEYS = {'id', 'frame_id', 'robot', 'arm', 'environment', 'category', 'activity', 'joint_names', 'start', 'goal',
            'held_object', 'objects', 'description'}


class TaskError(ValueError):
    """A task file that does not follow the format; the message names the file and the key."""


def _check_keys(node, where, allowed, required=()):
    if not isinstance(node, dict):
        raise TaskError('%s: expected a mapping' % (where or 'task'))
    for key in node:
        if key not in allowed:
            raise TaskError('%s: unknown key (known: %s)' % (_join(where, key), ', '.join(sorted(allowed))))
    for key in required:
        if node.get(key) is None:
            raise TaskError('%s: required key is missing' % _join(where, key))


def _join(where, key):
    return '%s.%s' % (where, key) if where else str(key)


def _numbers(value, where, count=None):
    if not isinstance(value, list) or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                              for v in value):
        raise TaskError('%s: expected a list of numbers' % where)
    if any(not math.isfinite(v) for v in value):
        raise TaskError('%s: numbers must be finite' % where)
    if count is not None and len(value) != count:
        raise TaskError('%s: expected %d numbers, got %d' % (where, count, len(value)))
    return [float(v) for v in value]


def _pose(node, where):
    _check_keys(node, where, {'position', 'rpy', 'quaternion'}, ('position',))
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = _numbers(node['position'], _join(where, 'position'), 3)
    if 'rpy' in node and 'quaternion' in node:
        raise TaskError('%s: give either rpy or quaternion, not both' % where)
    x, y, z, w = 0.0, 0.0, 0.0, 1.0
    if 'rpy' in node:
        roll, pitch, yaw = _numbers(node['rpy'], _join(where, 'rpy'), 3)
        cr, sr = math.cos(roll / 2), math.sin(roll / 2)
        cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
        cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
        # R = Rz(yaw) Ry(pitch) Rx(roll), as the C++ loader
        w, x = cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy
        y, z = cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy
    elif 'quaternion' in node:
        x, y, z, w = _numbers(node['quaternion'], _join(where, 'quaternion'), 4)
        norm = math.sqrt(x * x + y * y + z * z + w * w)
        if norm < 1e-9:
            raise TaskError('%s: must not be zero' % _join(where, 'quaternion'))
        x, y, z, w = x / norm, y / norm, z / norm, w / norm
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = x, y, z, w
    return pose


def _shape(node, where):
    _check_keys(node, where, {'type', 'dimensions'}, ('type', 'dimensions'))
    kinds = {'box': (SolidPrimitive.BOX, 3), 'cylinder': (SolidPrimitive.CYLINDER, 2),
             'sphere': (SolidPrimitive.SPHERE, 1)}
    if node['type'] not in kinds:
        raise TaskError("%s: unknown shape '%s' (box, cylinder, sphere)" % (_join(where, 'type'), node['type']))
    kind, count = kinds[node['type']]
    dims = _numbers(node['dimensions'], _join(where, 'dimensions'), count)
    if any(d <= 0 for d in dims):
        raise TaskError('%s: dimensions must be positive' % _join(where, 'dimensions'))
    shape = SolidPrimitive(type=kind)
    if kind == SolidPrimitive.CYLINDER:  # the file says (radius, length); the message (height, radius)
        shape.dimensions = [0.0, 0.0]
        shape.dimensions[SolidPrimitive.CYLINDER_RADIUS] = dims[0]
        shape.dimensions[SolidPrimitive.CYLINDER_HEIGHT] = dims[1]
    else:
        shape.dimensions = dims
    return shape


def _attributes(values, where, extra=()):
    values = values or []
    if not isinstance(values, list):
        raise TaskError('%s: expected a list of attributes' % where)
    out = set(extra)
    for i, name in enumerate(values):
        if name not in ATTRIBUTES:
            raise TaskError("%s[%d]: unknown attribute '%s' (%s)" % (where, i, name, ', '.join(ATTRIBUTES)))
        if ATTRIBUTES.index(name) in out and ATTRIBUTES.index(name) not in extra:
            raise TaskError("%s[%d]: attribute '%s' listed twice" % (where, i, name))
        out.add(ATTRIBUTES.index(name))
    return sorted(out)


def scene_from_dict(task, source='task'):
    """The Scene message of a parsed task file (a dict as yaml.safe_load gives it)."""
    try:
        _check_keys(task, '', TOP_KEYS, ('id', 'frame_id', 'category', 'activity', 'joint_names', 'start', 'goal',
                                         'held_object'))
        scene = Scene(id=str(task['id']), header=Header(frame_id=str(task['frame_id'])),
                      robot=str(task.get('robot', '')), arm=str(task.get('arm', '')),
                      environment=str(task.get('environment', '')))
        if task['category'] not in CATEGORIES:
            raise TaskError("category: unknown category '%s' (%s)" % (task['category'], ', '.join(CATEGORIES)))
        if task['activity'] not in ACTIVITIES:
            raise TaskError("activity: unknown activity '%s' (%s)" % (task['activity'], ', '.join(ACTIVITIES)))
        scene.category, scene.activity = CATEGORIES[task['category']], ACTIVITIES[task['activity']]
        scene.joint_names = [str(n) for n in task['joint_names']]
        scene.start_positions = _numbers(task['start'], 'start', len(scene.joint_names))
        scene.goal_pose = _pose(task['goal'], 'goal')
        held = task['held_object']
        _check_keys(held, 'held_object', {'name', 'type', 'shape', 'attributes', 'grasp'}, ('name', 'shape', 'grasp'))
        scene.held_object = HeldObject(name=str(held['name']), type=str(held.get('type', '')),
                                       shape=_shape(held['shape'], 'held_object.shape'),
                                       attributes=_attributes(held.get('attributes'), 'held_object.attributes'),
                                       grasp=_pose(held['grasp'], 'held_object.grasp'))
        for i, node in enumerate(task.get('objects') or []):
            where = 'objects[%d]' % i
            _check_keys(node, where, {'id', 'type', 'shape', 'pose', 'attributes', 'table', 'human'},
                        ('id', 'shape', 'pose'))
            human = bool(node.get('human', False))
            scene.objects.append(SceneObject(
                id=str(node['id']), type=str(node.get('type', '')), shape=_shape(node['shape'], where + '.shape'),
                pose=_pose(node['pose'], where + '.pose'),
                attributes=_attributes(node.get('attributes'), where + '.attributes',
                                       (ATTRIBUTES.index('human'),) if human else ()),
                is_table=bool(node.get('table', False)), is_human=human))
        ids = [o.id for o in scene.objects]
        if len(set(ids)) != len(ids):
            raise TaskError('objects: ids must be unique')
        return scene
    except TaskError as e:
        raise TaskError('%s: %s' % (source, e)) from None


def load_task(path):
    """Reads a task file into a coactive_msgs/Scene (TaskError naming the file and the key when it is malformed)."""
    try:
        with open(path) as f:
            task = yaml.safe_load(f)
    except OSError as e:
        raise TaskError('%s: cannot open (%s)' % (path, e.strerror)) from None
    except yaml.YAMLError as e:
        raise TaskError('%s: YAML syntax error: %s' % (path, e)) from None
    return scene_from_dict(task, path)
