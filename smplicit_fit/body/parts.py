"""Body-part labels per vertex, derived from skinning weights so that every body model gets the same parts."""
import numpy as np

PART_NAMES = (
    "torso",
    "neck",
    "head",
    "upperarm_l",
    "upperarm_r",
    "lowerarm_l",
    "lowerarm_r",
    "hand_l",
    "hand_r",
    "upperleg_l",
    "upperleg_r",
    "lowerleg_l",
    "lowerleg_r",
    "foot_l",
    "foot_r",
)
PART_INDEX = {name: i for i, name in enumerate(PART_NAMES)}
# Each limb's parts, per side.
ARM_PARTS_L = [PART_INDEX[p] for p in ("upperarm_l", "lowerarm_l", "hand_l")]
ARM_PARTS_R = [PART_INDEX[p] for p in ("upperarm_r", "lowerarm_r", "hand_r")]
LEG_PARTS_L = [PART_INDEX[p] for p in ("upperleg_l", "lowerleg_l", "foot_l")]
LEG_PARTS_R = [PART_INDEX[p] for p in ("upperleg_r", "lowerleg_r", "foot_r")]


def parts_from_weights(weights: np.ndarray, bone_parts: list[str]) -> np.ndarray:
    """Part index (V,) of each vertex: the part of the bone that weighs most on it.

    weights: (V, B) skinning weights; bone_parts: the part name of each of the B bones.
    """
    lookup = np.array([PART_INDEX[p] for p in bone_parts])
    return lookup[np.asarray(weights).argmax(axis=1)]
