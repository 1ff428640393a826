"""Fitting a body and garments to scans: recipes and the stages they schedule, losses, initialisation,
segmentation, and `fit_scan` (in `fitting.fit`)."""
