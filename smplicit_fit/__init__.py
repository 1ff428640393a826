"""smplicit-fit: a body plus separate, editable garment meshes from 3D scans of dressed people.

Built on the method of SMPLicit (Corona et al., CVPR 2021) with the free Anny body model by default.
"""
__version__ = "0.1.0"
