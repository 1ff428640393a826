"""SMPLicit-core: the per-class garment networks, their latent spaces, mesh extraction and posing.

The garment model knows nothing of how it is fitted; it reads training samples as data files.
"""
