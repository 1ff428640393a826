"""The garment classes and their fixed facts, shared by the wardrobe (data), the garment models and fitting.

Class names are the same everywhere: CLI, files, labels, weights. Pants and skirts live on the A*-pose
(T-pose with the hips opened) so that pant legs do not merge; the distance targets are clipped at d_max,
as in the original release.
"""
CLASSES = ("upper", "pants", "skirt", "shoes", "hair")
CANONICAL_POSE = {"upper": "t_pose", "pants": "a_star", "skirt": "a_star", "shoes": "t_pose", "hair": "t_pose"}
D_MAX = {"upper": 0.10, "pants": 0.10, "skirt": 0.10, "shoes": 0.01, "hair": 0.10}
# Scan labels per vertex; 255 means "ignore".
LABELS = {"skin": 0, "upper": 1, "pants": 2, "skirt": 3, "shoes": 4, "hair": 5}
IGNORE_LABEL = 255
