"""The procedural wardrobe: garments of real topological variety on bodies of varied shape, their training
samples, and labelled synthetic scans. It does not depend on the garment models it trains."""
