"""The turn-over graph of resting faces: which faces one pick-and-place links, and how many
placements a turn-over needs."""

import itertools

import numpy as np

from regrasp_tamp.turnover import TurnGraph

# A 20 x 10 x 6 cm box (O at its centre): six resting faces.
CORNERS_O = np.array(list(itertools.product((-0.1, 0.1), (-0.05, 0.05), (-0.03, 0.03))))
UPRIGHT = np.eye(3)  # z_O up
DIAGONAL_1 = np.array([0.0, -1.0, -1.0]) / np.sqrt(2)  # points down with z_O up and with y_O up
DIAGONAL_2 = np.array([0.0, -1.0, 1.0]) / np.sqrt(2)  # points down with y_O up and with z_O down
GOAL = np.array([0.0, 0.0, 1.0])  # the goal grasp approaches along +z_O: down once the box is upside down


def up_O(R_WO: np.ndarray) -> np.ndarray:
    return R_WO.T @ [0.0, 0.0, 1.0]


def test_turning_a_box_over_takes_two_placements_through_its_side():
    graph = TurnGraph(CORNERS_O, np.stack([DIAGONAL_1, DIAGONAL_2]), GOAL)
    assert len(graph.faces_R_WO) == 6
    assert not graph.at_goal(UPRIGHT)
    assert graph.placements_needed(UPRIGHT) == 2.0
    (side,) = graph.next_faces(UPRIGHT)
    np.testing.assert_allclose(up_O(side), [0.0, 1.0, 0.0], atol=1e-6)
    assert graph.placements_needed(side) == 1.0
    flipped = np.diag([1.0, -1.0, -1.0])
    assert graph.at_goal(flipped) and graph.placements_needed(flipped) == 0.0
    # The second diagonal grasp can put the box on its goal face; the first only on its side.
    np.testing.assert_array_equal(graph.progress(np.stack([DIAGONAL_1, DIAGONAL_2])), [1.0, 0.0])


def test_without_a_grasp_through_the_side_the_box_cannot_be_turned_over():
    graph = TurnGraph(CORNERS_O, DIAGONAL_1[None], GOAL)
    assert graph.placements_needed(UPRIGHT) == np.inf
    assert graph.next_faces(UPRIGHT) == []


def test_the_held_grasp_limits_the_faces_one_placement_reaches():
    graph = TurnGraph(CORNERS_O, np.stack([DIAGONAL_1, DIAGONAL_2]), GOAL)
    top_down = np.array([[0.0, 0.0, -1.0]])  # a grasp from above keeps z_O up
    assert [np.round(up_O(graph.faces_R_WO[k]), 6).tolist() for k in graph.reachable(UPRIGHT, top_down)] == \
        [[0.0, 0.0, 1.0]]
    # Without a goal every face is one; the faces come most probable (largest) first.
    free = TurnGraph(CORNERS_O, top_down)
    assert free.at_goal(UPRIGHT) and free.placements_needed(UPRIGHT) == 0.0
    assert abs(up_O(free.faces_R_WO[0])[2]) > 0.99
