"""Changing a fitted outfit: pose it anew (`repose`), or change its garments and body (`edit`)."""
