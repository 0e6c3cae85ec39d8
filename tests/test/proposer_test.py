#!/usr/bin/python3
"""rostest: proposer_node's ~propose. A profile that has learned nothing gets no proposals; after re-rank feedback
the proposals for the top three score higher than their seeds, both by the node's w . phi and by the learner's own
rank service, keep the seeds' endpoints, and pass the planner's dense validation (complete_trajectory); empty
profiles, too many or no seeds, a seed outside the joint limits and held waypoints that are no interior ones (or
not one list per seed) are refused by name, and the node answers again afterwards; held waypoints come back exactly
as sent."""
import copy
import sys
import unittest

import rospy
import rostest
from coactive_msgs.msg import HeldWaypoints, Status
from coactive_msgs.srv import CompleteTrajectory, CompleteTrajectoryRequest, ProposeTrajectories, \
    ProposeTrajectoriesRequest

import coactive

PROFILE = 'proposer_test@baxter'


class Proposer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('proposer_test', anonymous=True)
        rospy.wait_for_service('/coactive_proposer/propose', 60)
        cls.propose = rospy.ServiceProxy('/coactive_proposer/propose', ProposeTrajectories)
        cls.complete = rospy.ServiceProxy('/coactive_planner/complete_trajectory', CompleteTrajectory)
        cls.planner, cls.learner = coactive.Planner(), coactive.Learner()
        cls.scene = coactive.load_task(rospy.get_param('~task'))
        cls.candidates = cls.planner.sample(cls.scene, count=30, seed=4)

    def ask(self, seeds, profile=PROFILE, seed=1, held=()):
        return self.propose(ProposeTrajectoriesRequest(profile=profile, scene=self.scene, seeds=seeds, seed=seed,
                                                       held=[HeldWaypoints(indices=list(h)) for h in held]))

    def top(self, k):
        ranking = self.learner.rank(PROFILE, self.scene, self.candidates)
        return [self.candidates[i] for i in ranking.order[:k]]

    def test_1_nothing_is_proposed_before_the_profile_learned(self):
        response = self.ask(self.candidates[:3])
        self.assertEqual(response.status.code, Status.OK, response.status.message)
        self.assertEqual(len(response.proposals), 0)
        self.assertIn('learned nothing', response.status.message)

    def test_2_proposals_score_higher_and_are_valid(self):
        for _ in range(3):  # a user who prefers what the current ranking puts last
            ranking = self.learner.rank(PROFILE, self.scene, self.candidates)
            self.learner.feedback(PROFILE, self.scene, shown=self.candidates[ranking.order[0]],
                                  better=self.candidates[ranking.order[-1]])
        seeds = self.top(3)
        response = self.ask(seeds)
        self.assertEqual(response.status.code, Status.OK, response.status.message)
        self.assertGreater(len(response.proposals), 0, response.status.message)
        self.assertEqual(response.weight_version, self.learner.weights(PROFILE).version)
        for proposal, index, score, seed_score in zip(response.proposals, response.seed_indices, response.scores,
                                                       response.seed_scores):
            seed = seeds[index]
            self.assertGreater(score, seed_score)
            self.assertEqual(proposal.id, seed.id + '_p')
            self.assertEqual(proposal.scene_id, self.scene.id)
            self.assertEqual(list(proposal.joint_trajectory.points[0].positions),
                             list(seed.joint_trajectory.points[0].positions))
            self.assertEqual(list(proposal.joint_trajectory.points[-1].positions),
                             list(seed.joint_trajectory.points[-1].positions))
            # The learner's own score agrees: the proposal ranks above its seed.
            both = self.learner.rank(PROFILE, self.scene, [seed, proposal])
            self.assertEqual(both.order[0], 1, 'the learner ranks %s below its seed' % proposal.id)
            self.assertAlmostEqual(both.scores[1], score, places=6)
            # Valid as the planner validates any path.
            check = self.complete(CompleteTrajectoryRequest(scene=self.scene, path=proposal.joint_trajectory))
            self.assertEqual(check.status.code, Status.OK, check.status.message)

    def test_3_bad_requests_are_refused_and_the_node_stays_up(self):
        self.assertEqual(self.ask(self.candidates[:3], profile='').status.code, Status.INVALID_ARGUMENT)
        self.assertEqual(self.ask([]).status.code, Status.COUNT_OUT_OF_RANGE)
        self.assertEqual(self.ask(self.candidates[:11]).status.code, Status.COUNT_OUT_OF_RANGE)
        bad = copy.deepcopy(self.candidates[0])
        bad.joint_trajectory.points[10].positions = [50.0] * len(bad.joint_trajectory.points[10].positions)
        refused = self.ask([self.candidates[1], bad])
        self.assertEqual(refused.status.code, Status.INVALID_TRAJECTORY, refused.status.message)
        self.assertIn('seed 1', refused.status.message)
        self.assertEqual(len(refused.proposals), 0)
        self.assertEqual(self.ask(self.top(2)).status.code, Status.OK)
        mismatched = self.ask(self.top(2), held=[[5]])
        self.assertEqual(mismatched.status.code, Status.INVALID_ARGUMENT, mismatched.status.message)
        self.assertIn('held', mismatched.status.message)
        endpoint = self.ask(self.top(1), held=[[0]])
        self.assertEqual(endpoint.status.code, Status.INVALID_ARGUMENT, endpoint.status.message)
        self.assertIn('held waypoint 0', endpoint.status.message)

    def test_4_held_waypoints_stay_as_they_are(self):
        # A refinement of a person's correction: the waypoints they moved come back exactly as sent.
        seeds = self.top(3)
        response = self.ask(seeds, held=[[8, 9], [12], []])
        self.assertEqual(response.status.code, Status.OK, response.status.message)
        self.assertGreater(len(response.proposals), 0, response.status.message)
        held = {0: [8, 9], 1: [12], 2: []}
        for proposal, index in zip(response.proposals, response.seed_indices):
            for k in held[index]:
                self.assertEqual(list(proposal.joint_trajectory.points[k].positions),
                                 list(seeds[index].joint_trajectory.points[k].positions),
                                 '%s moved held waypoint %d' % (proposal.id, k))


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'proposer', Proposer, sys.argv)
