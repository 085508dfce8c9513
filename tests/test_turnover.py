"""The turn-over graph: resting faces of a hull, which faces one pick-and-place links, and how
many placements a turn-over needs."""

import itertools

import numpy as np

from regrasp_tamp.turnover import TurnGraph, resting_faces

# A 20 x 10 x 6 cm box (O at its centre).
CORNERS_O = np.array(list(itertools.product((-0.1, 0.1), (-0.05, 0.05), (-0.03, 0.03))))


def test_a_box_rests_on_its_six_faces_largest_first():
    faces = resting_faces(CORNERS_O)
    assert len(faces) == 6
    up_O = [X_PO[:3, :3].T @ [0.0, 0.0, 1.0] for X_PO in faces]
    assert abs(up_O[0][2]) > 0.99 and abs(up_O[1][2]) > 0.99  # the 20 x 10 cm faces
    for X_PO in faces:  # each pose rests on the plane z_P = 0
        assert abs((CORNERS_O @ X_PO[:3, :3].T + X_PO[:3, 3])[:, 2].min()) < 1e-6


# Faces 0 upright, 1 on its side, 2 upside down; grasp 0 works upright and on the side, grasp 1
# on the side and upside down; the goal grasp only upside down.
GRASP_OK = np.array([[True, False], [True, True], [False, True]])
GOAL_OK = np.array([False, False, True])


def test_turning_over_takes_two_placements_through_the_side():
    graph = TurnGraph(GRASP_OK, GOAL_OK)
    np.testing.assert_array_equal(graph.to_goal, [2, 1, 0])
    upright = graph.reachable([True, False])  # resting upright, only grasp 0 is usable
    np.testing.assert_array_equal(upright, [True, True, False])
    assert graph.placements_needed(False, upright) == 2.0
    assert graph.next_faces(upright) == [1]
    assert graph.placements_needed(True, upright) == 0.0  # the goal grasp usable where it is
    np.testing.assert_array_equal(graph.progress, [1, 0])  # grasp 1 can put it on the goal face


def test_without_a_grasp_for_the_side_there_is_no_turn_over():
    graph = TurnGraph(GRASP_OK[:, :1], GOAL_OK)
    upright = graph.reachable([True])
    assert graph.placements_needed(False, upright) == np.inf
    assert graph.next_faces(upright) == []
    assert graph.progress[0] == np.inf
