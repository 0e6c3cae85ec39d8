#!/usr/bin/python3
"""The README's worked example of coactive's Python API, against running planner and learner nodes
(roslaunch coactive_bringup planner.launch and learner.launch, or any robot launch):

    rosrun coactive_bringup coactive_example.py TASK_FILE [PROFILE]

It loads a task file, samples candidates, ranks them for PROFILE, tells the learner that the last-ranked candidate
is better than the top (a re-rank click), ranks again, then corrects the new top's middle waypoint with the planner
and prints what changed."""
import sys

import rospy

import coactive


def main():
    task = sys.argv[1]
    profile = sys.argv[2] if len(sys.argv) > 2 else 'example_user'
    rospy.init_node('coactive_example', anonymous=True)
    scene = coactive.load_task(task)
    planner, learner = coactive.Planner(), coactive.Learner()

    candidates = planner.sample(scene, count=20, seed=7)
    ranked = learner.rank(profile, scene, candidates)
    top, last = candidates[ranked.order[0]], candidates[ranked.order[-1]]
    print('sampled %d candidates for %s; top %s, last %s' % (len(candidates), scene.id, top.id, last.id))

    version = learner.feedback(profile, scene, shown=top, better=last, kind=coactive.Learner.RERANK)
    again = learner.rank(profile, scene, candidates)
    new_top = candidates[again.order[0]]
    print('feedback learned (weights version %d); the new top is %s (it was %s)' % (version, new_top.id, top.id))

    points = new_top.joint_trajectory.points
    middle = len(points) // 2
    target = list(points[middle].positions)
    target[0] += 0.05  # nudge the first joint of the middle waypoint
    corrected = planner.correct(scene, new_top, middle, joint_positions=target)
    print('corrected waypoint %d of %s: %s' % (middle, new_top.id, corrected.status.message))
    return 0


if __name__ == '__main__':
    try:
        sys.exit(main())
    except coactive.CoactiveError as e:
        print('coactive_example: %s' % e, file=sys.stderr)
        sys.exit(1)
