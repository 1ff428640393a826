"""Photos to scan: structure from motion (pycolmap), person masks and 2D joints, a dense person surface
carved from the masks, colours from the photos, and the multi-view silhouette term of the photos recipe."""
